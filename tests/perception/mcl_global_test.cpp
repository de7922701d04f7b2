// Monte-Carlo localization (paper III-A) against the simulator's laser and odometry at 10 Hz:
// global localization from an unknown start, recovery after the robot is displaced, the 2002
// field with every other pole removed, other robots in view, the mirror with and without goals.
#include "perception/mcl_test_support.hpp"

namespace {
using namespace mcl_test;

// ---------------------------------------------------------------------------------------------
// Global localization from an unknown start in the own half (kick-off): the own half contains
// the true pose but not its mirror, so the field's point symmetry cannot fool the filter.

void expect_global_localization(const csf::sim::Field& field, const char* what,
                                std::vector<Pose2D> others = {}) {
  SimRun run(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 11, std::move(others));
  run.drive(30.0);
  const auto settled = run.settled_since(0.0);
  report(what, run, settled, 0.0);
  ASSERT_TRUE(settled.has_value());
  EXPECT_LT(*settled, 10.0);
  const auto e = run.errors_from(*settled);
  EXPECT_LT(e.mean_position, 0.05);
  EXPECT_LT(e.mean_heading, 2 * kDeg);
  EXPECT_TRUE(run.samples().back().estimate.localized);
  EXPECT_GT(e.localized, e.count * 9 / 10);
}

TEST(Mcl, GlobalLocalizationOnThe2001FieldFromTheOwnHalf) {
  expect_global_localization(csf::sim::Field::rules_2001(), "2001 walls");
}

TEST(Mcl, GlobalLocalizationOnThe2002FieldFromTheOwnHalf) {
  expect_global_localization(csf::sim::Field::rules_2002(), "2002 poles");
}

TEST(Mcl, GlobalLocalizationWithEveryOtherPoleRemovedAndAllOfThemInTheMap) {
  auto field = csf::sim::Field::rules_2002();
  field.remove_every_other_pole();
  ASSERT_EQ(field.poles().size() * 2, field.all_poles().size());
  expect_global_localization(field, "2002, half the poles");
}

TEST(Mcl, GlobalLocalizationWithThreeOtherRobotsInView) {
  // Standing beside the loop, in the laser's view for most of it.
  const std::vector<Pose2D> others{{-2.2, 0.0, 0.0}, {0.5, 1.0, kPi}, {-4.1, 0.0, 0.0}};
  expect_global_localization(csf::sim::Field::rules_2001(), "2001, 3 robots", others);
  expect_global_localization(csf::sim::Field::rules_2002(), "2002, 3 robots", others);
}

// From a uniform start over the whole field the laser alone may settle on the true pose or on
// its point mirror (−x, −y, θ + π), which sees the same scan (see mcl.hpp). With the camera's goal
// sightings it must be the true pose.
void expect_whole_field_localization(const csf::sim::Field& field, const char* what,
                                     std::uint64_t seed) {
  MclConfig config;
  config.region = region_of(field.playing_area());
  config.goals = goals_of(field);
  SimRun run(field, {2.0, 1.0, -2.5}, kOpponentLoop, config, seed);
  run.drive(30.0);
  const auto truth = run.settled_since(0.0), mirrored = run.settled_since(0.0, true);
  report(truth ? what : (std::string(what) + " (MIRROR)").c_str(), run, truth ? truth : mirrored,
         0.0, !truth);
  ASSERT_TRUE(truth.has_value()) << what;
  EXPECT_FALSE(mirrored.has_value()) << what;
  EXPECT_LT(*truth, 15.0) << what;
  EXPECT_GT(run.sightings(), 0) << what;
  EXPECT_TRUE(run.samples().back().estimate.localized) << what;
}

TEST(Mcl, WholeFieldStartWithGoalSightingsSettlesOnTheTruePose) {
  // Without goals some seeds settle on the mirror: 2 to 5 of 10 per field (DISABLED_MirrorSweep).
  for (const std::uint64_t seed : {2u, 3u, 5u}) {
    expect_whole_field_localization(csf::sim::Field::rules_2001(), "2001, whole field", seed);
    expect_whole_field_localization(csf::sim::Field::rules_2002(), "2002, whole field", seed);
    auto half = csf::sim::Field::rules_2002();
    half.remove_every_other_pole();
    expect_whole_field_localization(half, "2002 half the poles, whole field", seed);
  }
}

// Kidnapping: tracking in the own half, the robot is carried into the opponent half and drives
// on; the filter is not told. Random particles over the whole field find the new pose — without
// the camera possibly its mirror, which fits the scans as well; with it, the true pose.
struct Recovery {
  std::optional<double> truth, mirrored;  // settled since the kidnapping (s)
};
Recovery run_recovery(const csf::sim::Field& field, const char* what, std::uint64_t seed,
                      bool goals) {
  auto config = own_half_start(field);
  if (goals) config.goals = goals_of(field);
  SimRun run(field, {-2.5, -1.5, 0.4}, kOwnLoop, config, seed);
  // From the kick-off pose, known: this test is about the displacement (global starts are the
  // tests above; a global start that settles on a wrong pose is not detected, see
  // docs/perception_mcl.md).
  run.start_at({-2.5, -1.5, 0.4});
  run.drive(15.0);
  EXPECT_TRUE(run.settled_since(0.0).has_value()) << what;
  EXPECT_TRUE(close(run.samples().back().estimate.pose, run.samples().back().truth)) << what;
  const double kidnapped_at = run.time();
  const long injected_before = run.injected();
  run.kidnap({2.0, 0.5, 2.0});
  run.drive(45.0);  // drives the own-half loop from there: back through the centre
  const auto truth = run.settled_since(kidnapped_at),
             mirrored = run.settled_since(kidnapped_at, true);
  report(truth ? what : (std::string(what) + " (MIRROR)").c_str(), run, truth ? truth : mirrored,
         kidnapped_at, !truth);
  EXPECT_TRUE(truth || mirrored) << what;
  if (truth || mirrored) {
    EXPECT_LT((truth ? *truth : *mirrored) - kidnapped_at, 20.0) << what;
  }
  EXPECT_TRUE(run.samples().back().estimate.localized) << what;
  // It noticed: random particles were injected after the kidnapping (none while tracking).
  EXPECT_EQ(injected_before, 0) << what;
  EXPECT_GT(run.injected(), 0) << what;
  const auto since = [&](std::optional<double> t) {
    return t ? std::optional<double>(*t - kidnapped_at) : std::nullopt;
  };
  return {since(truth), since(mirrored)};
}

TEST(Mcl, RecoversTheTruePoseAfterTheRobotIsDisplacedWithGoalSightings) {
  // Without goals seed 3 picks the mirror on the 2001 field, 2 and 3 on the 2002 one.
  for (const std::uint64_t seed : {3u, 5u, 7u}) {
    EXPECT_TRUE(run_recovery(csf::sim::Field::rules_2001(), "2001 kidnapped, goals", seed, true)
                    .truth.has_value());
    EXPECT_TRUE(run_recovery(csf::sim::Field::rules_2002(), "2002 kidnapped, goals", seed, true)
                    .truth.has_value());
  }
}

// Without the camera the laser cannot tell the ends apart: with seed 3 on the 2001 field and
// seed 2 on the 2002 one (the same runs as above, minus the goal sightings) the filter recovers
// onto the mirror. This documents that the mirror happens; should a change to the filter make
// these seeds pick the true pose, pick seeds that show the mirror (DISABLED_MirrorSweep lists
// them) rather than drop the test.
TEST(Mcl, WithoutGoalSightingsRecoveryAfterDisplacementCanSettleOnTheMirror) {
  const auto a = run_recovery(csf::sim::Field::rules_2001(), "2001 kidnapped", 3, false);
  EXPECT_TRUE(a.mirrored.has_value());
  EXPECT_FALSE(a.truth.has_value());
  const auto b = run_recovery(csf::sim::Field::rules_2002(), "2002 kidnapped", 2, false);
  EXPECT_TRUE(b.mirrored.has_value());
  EXPECT_FALSE(b.truth.has_value());
}

// How often the mirror wins, with and without the camera, over seeds 1–10 (run by hand with
// --gtest_also_run_disabled_tests; the numbers are in docs/perception_mcl.md).
TEST(Mcl, DISABLED_MirrorSweep) {
  auto half = csf::sim::Field::rules_2002();
  half.remove_every_other_pole();
  const std::vector<std::pair<const char*, csf::sim::Field>> fields{
      {"2001", csf::sim::Field::rules_2001()},
      {"2002", csf::sim::Field::rules_2002()},
      {"2002 half", half}};
  for (const bool goals : {false, true}) {
    for (const auto& [name, field] : fields) {
      int truth = 0, mirror_count = 0, worst_settle_tenths = 0;
      long flips = 0;
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        MclConfig config;
        config.region = region_of(field.playing_area());
        if (goals) config.goals = goals_of(field);
        SimRun run(field, {2.0, 1.0, -2.5}, kOpponentLoop, config, seed);
        run.drive(30.0);
        const auto t = run.settled_since(0.0);
        truth += t.has_value();
        mirror_count += run.settled_since(0.0, true).has_value();
        if (t) worst_settle_tenths = std::max(worst_settle_tenths, static_cast<int>(*t * 10));
        flips += run.mcl().mirror_flips();
        std::printf("    seed %d: %s after %.1f s\n", static_cast<int>(seed),
                    t                              ? "truth"
                    : run.settled_since(0.0, true) ? "MIRROR"
                                                   : "neither",
                    t ? *t : run.settled_since(0.0, true).value_or(-1.0));
      }
      std::printf(
          "  whole field %s, goals %d: truth %d, mirror %d of 10, slowest %.1f s, %ld flips\n",
          name, goals, truth, mirror_count, worst_settle_tenths / 10.0, flips);
    }
    for (const auto& [name, field] : fields) {
      int truth = 0, mirror_count = 0;
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const auto r = run_recovery(field, name, seed, goals);
        truth += r.truth.has_value();
        mirror_count += r.mirrored.has_value();
      }
      std::printf("  kidnapped %s, goals %d: truth %d, mirror %d of 10\n", name, goals, truth,
                  mirror_count);
    }
  }
}

// Same seed, same estimates, bit for bit; another seed, other particles.
TEST(Mcl, SameSeedGivesIdenticalEstimates) {
  const auto field = csf::sim::Field::rules_2002();
  SimRun a(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 21);
  SimRun b(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 21);
  SimRun c(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 22);
  for (SimRun* r : {&a, &b, &c}) r->drive(3.0);
  ASSERT_EQ(a.samples().size(), 30u);
  ASSERT_EQ(a.samples().size(), b.samples().size());
  for (std::size_t i = 0; i < a.samples().size(); ++i) {
    const auto &x = a.samples()[i].estimate, &y = b.samples()[i].estimate;
    EXPECT_EQ(x.pose.x, y.pose.x) << i;
    EXPECT_EQ(x.pose.y, y.pose.y) << i;
    EXPECT_EQ(x.pose.theta, y.pose.theta) << i;
    EXPECT_EQ(x.covariance, y.covariance) << i;
    EXPECT_EQ(x.quality, y.quality) << i;
  }
  ASSERT_EQ(a.mcl().particles().size(), b.mcl().particles().size());
  for (std::size_t i = 0; i < a.mcl().particles().size(); ++i) {
    EXPECT_EQ(a.mcl().particles()[i].pose.x, b.mcl().particles()[i].pose.x);
  }
  EXPECT_NE(a.mcl().particles()[0].pose.x, c.mcl().particles()[0].pose.x);
}
}  // namespace
