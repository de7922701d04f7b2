// Monte-Carlo localization's pieces on their own: the likelihood field, the config checks, the
// motion update, the estimate.
#include "perception/mcl_test_support.hpp"

namespace {
using namespace mcl_test;

// ---------------------------------------------------------------------------------------------
// The pieces on their own.

TEST(LikelihoodField, DistancesAreExactOnHandComputedPoints) {
  const auto map = small_map();
  const double res = map->config().resolution;
  // Grid nodes hold exact distances (float storage: 1e-6).
  const Eigen::Vector2d o = map->origin();
  for (int i = 0; i < map->columns(); i += 37) {
    for (int j = 0; j < map->rows(); j += 23) {
      const Eigen::Vector2d p = o + res * Eigen::Vector2d(i, j);
      EXPECT_NEAR(map->distance(p), map->exact_distance(p), 1e-6) << p.transpose();
    }
  }
  // Hand-computed points, off the nodes. Beside the segment the distance is linear in y, so
  // bilinear interpolation is exact there; near the end and the circle it is within
  // resolution² / (8 r) of the truth.
  EXPECT_NEAR(map->distance({0.5, 0.3}), 0.3, 1e-6);         // above the segment
  EXPECT_NEAR(map->distance({0.513, -0.217}), 0.217, 1e-6);  // below it
  EXPECT_NEAR(map->distance({-0.3, 0.4}), 0.5, 1e-3);        // beyond its end: to (0, 0)
  EXPECT_NEAR(map->distance({3.0, 1.2}), 0.7, 1e-3);         // above the circle
  EXPECT_NEAR(map->distance({3.0, 0.2}), 0.3, 1e-3);         // inside it: to its surface
  EXPECT_NEAR(map->distance({3.5, 0.0}), 0.0, 1e-3);         // on it
  EXPECT_NEAR(map->distance({2.0, 0.0}), 0.5, 1e-3);         // between both: circle 0.5, segment 1
  EXPECT_NEAR(map->exact_distance({2.0, 0.0}), 0.5, 1e-12);
  // Clamped at max_distance, inside and outside the grid.
  EXPECT_DOUBLE_EQ(map->distance({0.5, 1.5}), 1.0);
  EXPECT_DOUBLE_EQ(map->distance({50.0, -20.0}), 1.0);
  EXPECT_DOUBLE_EQ(map->distance({std::nan(""), 0.0}), 1.0);
  // The grid covers the obstacles with a margin of max_distance.
  EXPECT_NEAR(o.x(), -1.0, 1e-12);
  EXPECT_NEAR(o.y(), -1.5, 1e-12);
}

TEST(LikelihoodField, BeamLikelihoodIsAGaussianOnTheDistanceMixedWithAUniform) {
  LikelihoodFieldConfig config;
  config.sigma_hit = 0.1;
  config.z_hit = 0.8;
  config.z_rand = 0.2;
  config.max_range = 8.0;
  const auto map = small_map(config);
  const double peak = 0.8 / (std::sqrt(2 * kPi) * 0.1), floor = 0.2 / 8.0;
  EXPECT_NEAR(map->beam_likelihood({0.5, 0.0}), peak + floor, 1e-9);
  EXPECT_NEAR(map->beam_likelihood({0.5, 0.1}), peak * std::exp(-0.5) + floor, 1e-6);
  EXPECT_NEAR(map->beam_likelihood({0.5, 0.2}), peak * std::exp(-2.0) + floor, 1e-6);
  EXPECT_NEAR(map->beam_likelihood({0.5, 5.0}), peak * std::exp(-50.0) + floor, 1e-9);
  // The filter's tables agree with the formula (between entries and beyond max_distance).
  for (double d : {0.0, 0.01234, 0.1, 0.25321, 0.6, 0.99999, 1.0, 3.0}) {
    const double exact = map->likelihood_of_distance(std::min(d, 1.0));
    EXPECT_NEAR(map->tabled_likelihood_of_distance(d), exact, 1e-4 * exact) << d;
    EXPECT_NEAR(map->log_likelihood_of_distance(d), std::log(exact), 1e-4) << d;
  }
}

TEST(LikelihoodField, BadConfigsAndObstaclesThrowNamingTheKey) {
  const auto message = [](LikelihoodFieldConfig c,
                          std::vector<StaticCircle> circles = {{{0, 0}, 1}}) -> std::string {
    try {
      LikelihoodField f({}, std::move(circles), c);
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "no error";
  };
  LikelihoodFieldConfig c;
  c.resolution = 0.0;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.resolution = 0"));
  c = {};
  c.sigma_hit = -0.1;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.sigma_hit = -0.1"));
  c = {};
  c.max_distance = 0.01;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.max_distance = 0.01"));
  c = {};
  c.z_hit = 0.0;
  c.z_rand = 0.0;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.z_rand = 0"));
  c = {};
  c.max_range = std::nan("");
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.max_range = nan"));
  c = {};
  c.resolution = 1e-4;
  EXPECT_THAT(message(c), HasSubstr("at most 50 million"));
  EXPECT_THAT(message({}, {}), HasSubstr("no obstacles"));
  EXPECT_THAT(message({}, {{{0, 0}, -1.0}}), HasSubstr("circle 0 has radius -1"));
}

TEST(Mcl, BadConfigsThrowNamingTheKey) {
  const auto map = small_map();
  const auto message = [&](const MclConfig& c) -> std::string {
    try {
      MonteCarloLocalizer mcl(map, c, 1);
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "no error";
  };
  const auto with = [](auto change) {
    MclConfig c;
    change(c);
    return c;
  };
  EXPECT_THAT(message(with([](MclConfig& c) { c.particles = 5; })), HasSubstr("mcl.particles = 5"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.global_particles = 100; })),
              HasSubstr("mcl.global_particles = 100 must be in [mcl.particles = 500"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.beams = 0; })), HasSubstr("mcl.beams = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.alpha_rot_per_rot = -1; })),
              HasSubstr("mcl.alpha_rot_per_rot = -1"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.min_trans_sigma = std::nan(""); })),
              HasSubstr("mcl.min_trans_sigma = nan"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.resample_threshold = 1.5; })),
              HasSubstr("mcl.resample_threshold = 1.5"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.alpha_fast = 0.001; })),
              HasSubstr("mcl.alpha_fast = 0.001 must be in (mcl.alpha_slow = 0.01, 1]"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.injection_ratio = 0; })),
              HasSubstr("mcl.injection_ratio = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.max_random_share = 2; })),
              HasSubstr("mcl.max_random_share = 2"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.region.x_max = -10; })),
              HasSubstr("mcl.region.x_max = -10"));
  EXPECT_THAT(message(with([](MclConfig& c) {
                c.recovery_region = MclRegion{0, 1, 1, 1};
              })),
              HasSubstr("mcl.recovery_region.y_max = 1"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.cluster_angle = 4; })),
              HasSubstr("mcl.cluster_angle = 4"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.localized_weight = 0; })),
              HasSubstr("mcl.localized_weight = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.localized_sigma_xy = 0; })),
              HasSubstr("mcl.localized_sigma_xy = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.goal_sigma = 0; })),
              HasSubstr("mcl.goal_sigma = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.goal_outlier = 1; })),
              HasSubstr("mcl.goal_outlier = 1 must be in [0, 1)"));
  EXPECT_THAT(message(with([](MclConfig& c) {
                c.goals = MclGoals{{1, 0}, {1, 0}};
              })),
              HasSubstr("mcl.goals.blue.x = 1 must be finite, and the goals apart"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.goal_flip_evidence = -1; })),
              HasSubstr("mcl.goal_flip_evidence = -1"));
  EXPECT_EQ(message(with([](MclConfig& c) { c.goals = MclGoals{}; })), "no error");
  EXPECT_EQ(message(MclConfig{}), "no error");
  EXPECT_THROW(MonteCarloLocalizer(nullptr, {}, 1), csf::Error);
  MonteCarloLocalizer mcl(map, {}, 1);
  EXPECT_THROW(mcl.set_particles({}), csf::Error);
  EXPECT_THROW(mcl.set_particles({{{0, 0, 0}, -1.0}}), csf::Error);
  EXPECT_THROW(mcl.reset_at({}, -1.0, 0.1), csf::Error);
}

// The odometry motion model: the cloud moves by the odometry's motion in each particle's frame,
// spread by σ = a_tt·d + a_tr·|Δθ| + σ_min (and likewise for the heading).
TEST(Mcl, MotionUpdateMovesTheCloudByTheOdometryWithProportionalNoise) {
  MclConfig config;
  config.particles = 4000;
  config.global_particles = 4000;
  MonteCarloLocalizer mcl(small_map(), config, 5);
  mcl.reset_at({1.0, 2.0, kPi / 2}, 0.0, 0.0);
  csf::model::Odometry odometry;
  odometry.pose = {10.0, -3.0, 0.0};  // the odometry frame is its own
  mcl.predict(odometry);              // first reading: no motion
  odometry.pose = {11.0, -3.0, 0.2};  // 1 m forward, turning 0.2 rad
  mcl.predict(odometry);
  double mx = 0, my = 0, mt = 0;
  for (const auto& p : mcl.particles()) {
    mx += p.pose.x;
    my += p.pose.y;
    mt += p.pose.theta;
  }
  const double n = static_cast<double>(mcl.particles().size());
  mx /= n, my /= n, mt /= n;
  double vx = 0, vt = 0;
  for (const auto& p : mcl.particles()) {
    vx += (p.pose.x - mx) * (p.pose.x - mx);
    vt += (p.pose.theta - mt) * (p.pose.theta - mt);
  }
  const double sigma_t = config.alpha_trans_per_trans * 1.0 + config.alpha_trans_per_rot * 0.2 +
                         config.min_trans_sigma;
  const double sigma_r =
      config.alpha_rot_per_rot * 0.2 + config.alpha_rot_per_trans * 1.0 + config.min_rot_sigma;
  // Heading π/2: forward is +y, the robot's left (its sideways noise) is −x.
  EXPECT_NEAR(mx, 1.0, 4 * sigma_t / std::sqrt(n));
  EXPECT_NEAR(my, 3.0, 4 * sigma_t / std::sqrt(n));
  EXPECT_NEAR(mt, kPi / 2 + 0.2, 4 * sigma_r / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(vx / n), sigma_t, 0.1 * sigma_t);
  EXPECT_NEAR(std::sqrt(vt / n), sigma_r, 0.1 * sigma_r);
}

// The estimate is the best cluster's mean, not the mean of a bimodal cloud; a cloud split 60/40
// between a pose and its mirror is not localized.
TEST(Mcl, EstimateIsTheHeaviestClusterNotTheMeanOfTheCloud) {
  MonteCarloLocalizer mcl(small_map(), {}, 9);
  std::vector<Particle> cloud;
  const Pose2D a{-2.0, 1.0, 0.3};
  for (int i = 0; i < 300; ++i) {
    const double d = (i % 10 - 4.5) * 0.01;  // ±4.5 cm, ±0.9°
    cloud.push_back({{a.x + d, a.y - d, a.theta + 0.2 * d}, 1.0});
  }
  for (int i = 0; i < 200; ++i) cloud.push_back({mirror(a), 1.0});
  mcl.set_particles(cloud);
  auto e = mcl.estimate();
  EXPECT_NEAR(e.pose.x, a.x, 1e-9);
  EXPECT_NEAR(e.pose.y, a.y, 1e-9);
  EXPECT_NEAR(e.pose.theta, a.theta, 1e-9);
  EXPECT_FALSE(e.localized);  // the cluster holds 0.6 of the weight
  // The spread of ±4.5 cm in 1 cm steps, plus the 1e-8 floor.
  EXPECT_NEAR(e.covariance(0, 0), 8.25e-4 + 1e-8, 1e-12);
  // The mirror made heavier by weight, not by count: it wins.
  for (std::size_t i = 300; i < cloud.size(); ++i) cloud[i].weight = 9.0;
  mcl.set_particles(cloud);
  e = mcl.estimate();
  EXPECT_NEAR(e.pose.x, -a.x, 1e-9);
  EXPECT_NEAR(std::abs(normalize_angle(e.pose.theta - mirror(a).theta)), 0.0, 1e-9);
  EXPECT_TRUE(e.localized);  // 1800 of 2100: 0.86, one pose
  // Effective sample size (Σw)² / Σw² over the count.
  EXPECT_NEAR(e.quality, 2100.0 * 2100.0 / (300.0 + 200.0 * 81.0) / 500.0, 1e-9);
}

}  // namespace
