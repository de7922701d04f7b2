// Monte-Carlo localization among other robots: the likelihood field's "behind a surface" scoring,
// the echoes too close to be the field (min_range, min_beams), the average of Augmented MCL over
// the far beams (occlusion_range), and the tempered scan likelihood (beam_exponent). Each was
// found necessary in the whole-stack test (tests/integration/perception_stack_test.cpp), where
// robots steer by MCL among opponents that end up pinned at the walls.
#include "perception/mcl_test_support.hpp"

namespace {
using namespace mcl_test;
using csf::perception::MapRect;
using csf::perception::MapSpace;

// A wall face along y = 0 from x = 0 to 1, seen from y > 0; a pole of radius 0.5 at (3, 0).
LikelihoodField walled_map(MapSpace space, LikelihoodFieldConfig config = {}) {
  return LikelihoodField({{{0.0, 0.0}, {1.0, 0.0}}}, {{{3.0, 0.0}, 0.5}}, config, std::move(space));
}

TEST(LikelihoodField, BehindAWallFaceTheDistanceIsScaledBySigmaHitOverSigmaBehind) {
  const auto map = walled_map({{{-5.0, 0.0, 5.0, 5.0}}, {}});  // free: y >= 0
  // In front: the plain distance. Behind: the first 3 cm (behind_tolerance) as they are, the
  // rest × σ_hit / σ_behind = 0.10 / 0.02 = 5: 6 cm behind scores 0.03 + 0.03 · 5 = 0.18.
  EXPECT_NEAR(map.exact_distance({0.5, 0.06}), 0.06, 1e-12);
  EXPECT_NEAR(map.exact_distance({0.5, -0.06}), 0.18, 1e-12);
  EXPECT_NEAR(map.exact_distance({0.5, -0.02}), 0.02, 1e-12);  // within the laser's noise
  EXPECT_NEAR(map.distance(0.5, 0.06), 0.06, 1e-6);            // on grid nodes: exact
  EXPECT_NEAR(map.distance(0.5, -0.06), 0.18, 1e-6);
  EXPECT_TRUE(map.behind_surface(0.5, -0.06));
  EXPECT_FALSE(map.behind_surface(0.5, 0.06));
  // Far behind: clamped to max_distance, the uniform floor.
  EXPECT_NEAR(map.distance(0.5, -0.4), 1.0, 1e-6);
  // Inside the pole (the free region holds it): behind its surface, 0.2 from it → 0.88.
  EXPECT_TRUE(map.behind_surface(3.0, 0.3));
  EXPECT_NEAR(map.exact_distance({3.0, 0.3}), 0.88, 1e-12);
  EXPECT_NEAR(map.exact_distance({3.0, 0.6}), 0.1, 1e-12);
  // So a beam 6 cm behind the face is far less likely than one 6 cm in front (exp(−1.44)).
  EXPECT_LT(map.beam_likelihood({0.5, -0.06}), 0.3 * map.beam_likelihood({0.5, 0.06}));
}

TEST(LikelihoodField, ASolidRegionIsBehindASurfaceAndNoSpaceMeansThePlainField) {
  // The wall block under the face: solid.
  const auto solid = walled_map({{}, {{-1.0, -0.2, 2.0, 0.0}}});
  EXPECT_NEAR(solid.exact_distance({0.5, -0.06}), 0.18, 1e-12);
  EXPECT_FALSE(solid.behind_surface(0.5, -0.5));  // below the block, in no free region: free
  const auto plain = walled_map({});
  EXPECT_FALSE(plain.behind_surface(0.5, -0.06));
  EXPECT_FALSE(plain.behind_surface(3.0, 0.3));
  EXPECT_NEAR(plain.exact_distance({0.5, -0.06}), 0.06, 1e-12);
  EXPECT_NEAR(plain.distance(0.5, -0.06), 0.06, 1e-6);
}

TEST(LikelihoodField, BadRegionsAndSigmaBehindAreRefusedNamingThem) {
  const auto message = [](MapSpace space, LikelihoodFieldConfig config = {}) -> std::string {
    try {
      walled_map(std::move(space), config);
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_THAT(message({{{1.0, 0.0, 0.0, 1.0}}, {}}), HasSubstr("free region 0"));
  EXPECT_THAT(message({{}, {{0.0, 0.0, 1.0, 1.0}, {0.0, NAN, 1.0, 1.0}}}),
              HasSubstr("solid region 1"));
  LikelihoodFieldConfig bad;
  bad.sigma_behind = 0.0;
  EXPECT_THAT(message({}, bad), HasSubstr("likelihood_field.sigma_behind"));
  bad = {};
  bad.behind_tolerance = -0.01;
  EXPECT_THAT(message({}, bad), HasSubstr("likelihood_field.behind_tolerance"));
}

// A scan of `n` beams over 180°, every range `r`.
csf::model::LaserScan uniform_scan(float r, int n = 361) {
  csf::model::LaserScan scan;
  scan.angle_increment = kPi / (n - 1);
  scan.ranges.assign(static_cast<std::size_t>(n), r);
  return scan;
}

MclConfig small_config() {
  MclConfig c;
  c.particles = 50;
  c.global_particles = 50;
  return c;
}

TEST(Mcl, EchoesCloserThanMinRangeAreLeftOutAndTooFewBeamsSkipTheScan) {
  const auto cloud = [](MonteCarloLocalizer& mcl) {
    mcl.reset_at({-2.0, 2.2, kPi / 2}, 0.05, 0.05);  // facing the side wall 0.3 m away
    return mcl.particles();
  };
  const auto same = [](const std::vector<Particle>& a, const std::vector<Particle>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].pose.x != b[i].pose.x || a[i].weight != b[i].weight) return false;
    }
    return true;
  };
  const auto map = map_of(csf::sim::Field::rules_2001());
  {  // Everything at 0.3 m, inside min_range = 0.4 m: a robot touching this one. Nothing changes.
    MonteCarloLocalizer mcl(map, small_config(), 3);
    const auto before = cloud(mcl);
    mcl.correct(uniform_scan(0.3f));
    EXPECT_TRUE(same(before, mcl.particles()));
    EXPECT_EQ(mcl.w_slow(), 0.0);
  }
  {  // With min_range below the echoes, the same scan weighs the particles.
    auto config = small_config();
    config.min_range = 0.2;
    MonteCarloLocalizer mcl(map, config, 3);
    const auto before = cloud(mcl);
    mcl.correct(uniform_scan(0.3f));
    EXPECT_FALSE(same(before, mcl.particles()));
    EXPECT_EQ(mcl.w_slow(), 0.0);  // no beam ends occlusion_range away: nothing to judge by
  }
  // 4 usable beams (the rest without echo): below min_beams = 5 the scan is skipped; with
  // min_beams = 4 it is used.
  auto four = uniform_scan(0.0f);
  for (const int i : {0, 12, 24, 36}) four.ranges[static_cast<std::size_t>(i)] = 2.0f;
  for (const int min_beams : {5, 4}) {
    auto config = small_config();
    config.min_beams = min_beams;
    MonteCarloLocalizer mcl(map, config, 3);
    const auto before = cloud(mcl);
    mcl.correct(four);
    EXPECT_EQ(same(before, mcl.particles()), min_beams == 5) << min_beams;
  }
}

// Ten particles, one at the true pose and nine 5 cm off, weighed by one simulated scan: the log of
// the first two's weight ratio scales with beam_exponent.
TEST(Mcl, BeamExponentScalesTheScansLogLikelihood) {
  const auto field = csf::sim::Field::rules_2001();
  csf::sim::WorldConfig wc;
  wc.field = field;
  csf::sim::RobotConfig robot;
  robot.name = "own";
  robot.pose = {-2.0, 0.5, 0.3};
  wc.robots.push_back(robot);
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, 5);
  const auto scan = suite.laser(0, csf::perception::testing::at_seconds(0.0));
  const auto log_ratio = [&](double exponent) {
    MclConfig config;
    config.particles = 10;
    config.alpha_slow = 0.0;          // no injection
    config.resample_threshold = 0.0;  // no resampling: the posterior weights stay readable
    config.beam_exponent = exponent;
    MonteCarloLocalizer mcl(map_of(field), config, 1);
    std::vector<Particle> particles(10, Particle{{-2.0, 0.55, 0.3}, 0.1});
    particles[0].pose = robot.pose;
    mcl.set_particles(particles);
    mcl.correct(scan);
    return std::log(mcl.particles()[0].weight / mcl.particles()[1].weight);
  };
  const double full = log_ratio(1.0);
  EXPECT_GT(full, 1.0);  // the true pose is clearly better
  EXPECT_NEAR(log_ratio(0.5), 0.5 * full, 1e-9 * std::abs(full));
  EXPECT_NEAR(log_ratio(0.25), 0.25 * full, 1e-9 * std::abs(full));
}

// Tracking for 3 s, then three opponents drive up side by side 0.65 m in front of the laser and
// stand there, hiding over half the view. With the defaults only the beams past them judge the
// fit, and they still fit: no displacement; with occlusion_range = 0 (every beam judges the fit)
// it is taken for one (so this test can fail) and random particles are injected.
struct HiddenView {
  int injected = 0;        // random particles, after the opponents arrived
  double max_error = 0.0;  // m, over the whole run
};
HiddenView half_the_view_hidden(double occlusion_range) {
  const auto field = csf::sim::Field::rules_2001();
  csf::sim::WorldConfig wc;
  wc.field = field;
  const Pose2D own{-2.5, 0.0, 0.0};
  for (const Pose2D& p :
       {own, Pose2D{3.0, 2.0, 0.0}, Pose2D{3.0, -2.0, 0.0}, Pose2D{3.0, 0.0, 0.0}}) {
    csf::sim::RobotConfig r;
    r.name = "robot-" + std::to_string(wc.robots.size());
    r.pose = p;
    wc.robots.push_back(r);
  }
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, 9);
  MclConfig config;
  config.occlusion_range = occlusion_range;
  MonteCarloLocalizer mcl(map_of(field), config, 9);
  mcl.reset_at(own, 0.02, 0.02);
  HiddenView out;
  for (int k = 0; k < 60; ++k) {
    if (k == 30) {
      world.place_robot(1, {-1.6, 0.55, kPi});
      world.place_robot(2, {-1.6, -0.55, kPi});
      world.place_robot(3, {-1.6, 0.0, kPi});
    }
    world.step_cycle();
    const auto now = csf::perception::testing::at_seconds(world.time());
    const auto estimate = mcl.update(suite.odometry(0, now), suite.laser(0, now));
    if (k >= 30) out.injected += mcl.last_injected();
    out.max_error = std::max(out.max_error, position_error(estimate.pose, world.robot(0).pose));
  }
  return out;
}

TEST(Mcl, ARobotHidingHalfTheViewIsNotTakenForADisplacement) {
  const auto r = half_the_view_hidden(MclConfig{}.occlusion_range);
  EXPECT_EQ(r.injected, 0);
  EXPECT_LT(r.max_error, 0.05);
}

TEST(Mcl, JudgingByEveryBeamTakesAHiddenViewForADisplacement) {
  EXPECT_GT(half_the_view_hidden(0.0).injected, 0);
}

}  // namespace
