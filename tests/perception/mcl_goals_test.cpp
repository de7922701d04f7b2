// Monte-Carlo localization's goal update on its own: the camera's goal sightings tell the true
// pose from its point mirror.
#include "perception/mcl_test_support.hpp"

namespace {
using namespace mcl_test;

// ---------------------------------------------------------------------------------------------
// The goal update on its own.

// The sighting likelihood is (1 − outlier)·N(wrap(β − β̂); 0, σ_β² + goal_sigma²) + outlier/2π:
// two particles, hand-computed ratio.
TEST(Mcl, GoalSightingWeighsByTheWrappedBearingMixture) {
  MclConfig config;
  config.goals = MclGoals{};  // yellow (−4.5, 0), blue (4.5, 0)
  MonteCarloLocalizer mcl(small_map(), config, 1);
  // All at the centre spot: facing blue (β̂ = 0), turned by 0.3 rad (β̂ = −0.3), facing yellow
  // (β̂ = π); the sighting: blue at β = 0.1, σ_β² = 0.01.
  mcl.set_particles({{{0.0, 0.0, 0.0}, 1.0}, {{0.0, 0.0, 0.3}, 1.0}, {{0.0, 0.0, kPi}, 1.0}});
  GoalPercept percept;
  percept.goals.push_back({csf::model::GoalColour::blue, 0.1, 0.01});
  mcl.correct_goals(percept);
  const double var = 0.01 + 0.1 * 0.1;
  const auto p = [&](double d) {
    return 0.95 * std::exp(-0.5 * d * d / var) / std::sqrt(2 * kPi * var) + 0.05 / (2 * kPi);
  };
  const double p0 = p(0.1), p1 = p(0.4), p2 = p(normalize_angle(0.1 + kPi));
  const double sum = p0 + p1 + p2;
  ASSERT_EQ(mcl.particles().size(), 3u);  // not the tracking count: never resampled
  EXPECT_NEAR(mcl.particles()[0].weight, p0 / sum, 1e-12);
  EXPECT_NEAR(mcl.particles()[1].weight, p1 / sum, 1e-12);
  EXPECT_NEAR(mcl.particles()[2].weight, p2 / sum, 1e-12);
  // The bearing wraps: yellow behind at β = −π + 0.05 is 0.1 from β̂ = π − 0.05 (heading 0.05)
  // and 0.05 from β̂ = π (heading 0); σ_β² = 0, so σ² = goal_sigma².
  mcl.set_particles({{{0.0, 0.0, 0.05}, 1.0}, {{0.0, 0.0, 0.0}, 1.0}});
  percept.goals = {{csf::model::GoalColour::yellow, -kPi + 0.05, 0.0}};
  mcl.correct_goals(percept);
  const double q = [&] {
    const double v = 0.01;
    const auto f = [&](double d) {
      return 0.95 * std::exp(-0.5 * d * d / v) / std::sqrt(2 * kPi * v) + 0.05 / (2 * kPi);
    };
    return f(0.1) / (f(0.1) + f(0.05));
  }();
  EXPECT_NEAR(mcl.particles()[0].weight, q, 1e-12);
  // Without goals in the config, or without sightings, nothing changes.
  MonteCarloLocalizer plain(small_map(), {}, 1);
  plain.set_particles({{{0.0, 0.0, 0.0}, 1.0}, {{0.0, 0.0, kPi}, 3.0}});
  plain.correct_goals(percept);
  EXPECT_DOUBLE_EQ(plain.particles()[0].weight, 0.25);
  mcl.set_particles({{{0.0, 0.0, 0.0}, 1.0}, {{0.0, 0.0, kPi}, 3.0}});
  mcl.correct_goals(GoalPercept{});
  EXPECT_DOUBLE_EQ(mcl.particles()[0].weight, 0.25);
  // A sighting that is not a number is skipped.
  mcl.correct_goals({{}, {{csf::model::GoalColour::blue, std::nan(""), 0.0}}});
  EXPECT_DOUBLE_EQ(mcl.particles()[0].weight, 0.25);
}

// A cloud split 50/50 between the true pose and its mirror: the laser cannot choose, a few goal
// sightings from the true pose do.
TEST(Mcl, GoalSightingsCollapseACloudSplitBetweenThePoseAndItsMirror) {
  MclConfig config;
  config.goals = MclGoals{};
  MonteCarloLocalizer mcl(small_map(), config, 3);
  const Pose2D truth{2.0, 1.0, 0.2};  // the blue goal (4.5, 0) at −0.58 rad: in view
  csf::perception::testing::Noise noise(17);
  std::vector<Particle> cloud;
  for (const Pose2D& centre : {truth, mirror(truth)}) {
    for (int i = 0; i < 250; ++i) {
      cloud.push_back({{centre.x + 0.03 * noise.gaussian(), centre.y + 0.03 * noise.gaussian(),
                        normalize_angle(centre.theta + 0.02 * noise.gaussian())},
                       1.0});
    }
  }
  mcl.set_particles(cloud);
  EXPECT_FALSE(mcl.estimate().localized);  // 0.5 each
  const auto share_near_truth = [&] {
    double w = 0.0;
    for (const auto& p : mcl.particles()) w += close(p.pose, truth, 0.3, 0.3) ? p.weight : 0.0;
    return w;
  };
  std::vector<double> shares;
  for (int i = 0; i < 3; ++i) {
    const auto percept = camera(truth, *config.goals, noise);
    ASSERT_EQ(percept.goals.size(), 1u);
    mcl.correct_goals(percept);
    shares.push_back(share_near_truth());
    std::printf("  after sighting %d: %.6f of the weight at the true pose, %zu particles\n", i + 1,
                shares.back(), mcl.particles().size());
  }
  EXPECT_GT(shares[0], 0.99);  // one sighting already: the mirror loses a factor of hundreds
  EXPECT_GT(shares[2], 0.999999);
  EXPECT_EQ(mcl.resamplings(), 1);   // the effective sample size halved at the first sighting
  EXPECT_EQ(mcl.mirror_flips(), 0);  // half the cloud as is, half mirrored: no evidence either way
  const auto e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
  // After the resampling no particle is left at the mirror.
  for (const auto& p : mcl.particles()) EXPECT_TRUE(close(p.pose, truth, 0.3, 0.3));
}

// A cloud that has converged on the mirror (no particle near the true pose, so reweighting
// cannot help) is mirrored as a whole after two sightings from the true pose.
TEST(Mcl, GoalSightingsMirrorACloudThatConvergedOnTheMirror) {
  MclConfig config;
  config.goals = MclGoals{};
  MonteCarloLocalizer mcl(small_map(), config, 6);
  const Pose2D truth{2.0, 1.0, 0.2};
  mcl.reset_at(mirror(truth), 0.03, 0.02);
  csf::perception::testing::Noise noise(8);
  mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_EQ(mcl.mirror_flips(), 0);
  EXPECT_TRUE(close(mcl.estimate().pose, mirror(truth), 0.02, 0.01));
  mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_EQ(mcl.mirror_flips(), 1);
  EXPECT_EQ(mcl.mirror_evidence(), 0.0);
  const auto e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
  for (const auto& p : mcl.particles()) EXPECT_TRUE(close(p.pose, truth, 0.3, 0.3));
  // Further sightings from the true pose keep it there.
  for (int i = 0; i < 5; ++i) mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_EQ(mcl.mirror_flips(), 1);
  EXPECT_TRUE(close(mcl.estimate().pose, truth, 0.02, 0.01));
}

// One wrong blob (the other colour where the blue goal is, or a bearing nothing explains) does not
// destroy a converged cloud: the uniform term bounds its effect on every particle alike.
TEST(Mcl, AWrongColourSightingDoesNotDestroyAConvergedCloud) {
  MclConfig config;
  config.goals = MclGoals{};
  MonteCarloLocalizer mcl(small_map(), config, 4);
  const Pose2D truth{2.0, 1.0, 0.2};
  mcl.reset_at(truth, 0.03, 0.02);
  const auto before = mcl.particles();
  GoalPercept wrong;
  const Eigen::Vector2d d = config.goals->blue - truth.position();
  wrong.goals.push_back({csf::model::GoalColour::yellow,
                         normalize_angle(std::atan2(d.y(), d.x()) - truth.theta),
                         kCameraSigma * kCameraSigma});
  mcl.correct_goals(wrong);
  EXPECT_EQ(mcl.resamplings(), 0);
  // It is evidence for the mirror (from there the yellow goal is where blue is seen from here),
  // but one sighting's worth, log(peak / floor) ≈ 6.2, below the flip threshold.
  EXPECT_GT(mcl.mirror_evidence(), 5.0);
  EXPECT_LT(mcl.mirror_evidence(), config.goal_flip_evidence);
  EXPECT_EQ(mcl.mirror_flips(), 0);
  EXPECT_GT(mcl.effective_sample_size(), 0.99 * static_cast<double>(before.size()));
  auto e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
  // The same with the goal_outlier term switched off: the evidence for the mirror is no longer
  // bounded (about e^330 for this blob), and one wrong blob mirrors the whole cloud.
  config.goal_outlier = 0.0;
  MonteCarloLocalizer strict(small_map(), config, 4);
  strict.reset_at(truth, 0.03, 0.02);
  strict.correct_goals(wrong);
  std::printf(
      "  wrong colour: effective sample size %.1f of %zu, mirror evidence %.2f; without "
      "the outlier term %lld flip(s)\n",
      mcl.effective_sample_size(), before.size(), mcl.mirror_evidence(),
      static_cast<long long>(strict.mirror_flips()));
  EXPECT_EQ(strict.mirror_flips(), 1);
  EXPECT_TRUE(close(strict.estimate().pose, mirror(truth), 0.02, 0.01));
  // Afterwards a right sighting is used as usual.
  csf::perception::testing::Noise noise(5);
  mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_LT(mcl.mirror_evidence(), 1.0);  // the right sighting took the evidence back
  EXPECT_EQ(mcl.mirror_flips(), 0);
  e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
}

}  // namespace
