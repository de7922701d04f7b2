// Competence areas: the shipped file, clamping and the loader's refusals.
#include <gtest/gtest.h>

#include <csf/error.hpp>
#include <csf/strategy/competence.hpp>

namespace {

using csf::model::Role;

TEST(CompetenceAreas, TheShippedFileCoversGoalDefenceMidfieldAndAttackWithoutOverlap) {
  const auto areas =
      csf::strategy::load_competence_areas(CSF_STRATEGY_DATA_DIR "/competence_areas.toml");
  ASSERT_EQ(areas.areas.size(), 4u);
  ASSERT_NE(areas.of(1), nullptr);
  EXPECT_EQ(areas.of(1)->role, Role::goalkeeper);
  EXPECT_EQ(areas.of(2)->role, Role::active);
  EXPECT_EQ(areas.of(3)->role, Role::strategic);
  EXPECT_EQ(areas.of(4)->role, Role::support);
  EXPECT_EQ(areas.of(5), nullptr);
  // Every point of the playing field in front of the goal area is some field player's.
  for (double x = -3.4; x <= 4.4; x += 0.2) {
    for (double y = -2.4; y <= 2.4; y += 0.2) {
      int owners = 0;
      for (const auto& a : areas.areas) owners += a.contains({x, y}) ? 1 : 0;
      EXPECT_GE(owners, 1) << x << ", " << y;
    }
  }
}

TEST(CompetenceArea, ClampsIntoTheAreaShrunkByTheMargin) {
  const csf::strategy::CompetenceArea a{4, Role::support, -1.0, 1.0, -2.5, 2.5};
  EXPECT_EQ(a.clamp(Eigen::Vector2d(0.2, 0.3), 0.35), Eigen::Vector2d(0.2, 0.3));
  EXPECT_TRUE(a.clamp(Eigen::Vector2d(3.0, -4.0), 0.35).isApprox(Eigen::Vector2d(0.65, -2.15)));
  const auto pose = a.clamp(csf::model::Pose2D{-3, 0, 1.2}, 0.35);
  EXPECT_DOUBLE_EQ(pose.x, -0.65);
  EXPECT_DOUBLE_EQ(pose.theta, 1.2);
  // Narrower than two margins: the centre line.
  EXPECT_DOUBLE_EQ(a.clamp(Eigen::Vector2d(3.0, 0.0), 1.5).x(), 0.0);
}

void expect_refused(const std::string& text, const std::string& fragment) {
  try {
    csf::strategy::parse_competence_areas(text, "areas.toml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("areas.toml:", 0), 0u) << e.what();
  }
}

TEST(CompetenceAreas, RefusesBadFilesWithTheirLocation) {
  const std::string ok = "[[area]]\nplayer = 2\nrole = \"active\"\nx = [0, 1]\ny = [0, 1]\n";
  EXPECT_EQ(csf::strategy::parse_competence_areas(ok, "areas.toml").areas.size(), 1u);
  expect_refused("[[area]\n", "areas.toml:1");
  expect_refused("x = 1\n", "at least one [[area]]");
  expect_refused("[[area]]\nplayer = 2\nrole = \"keeper\"\nx = [0, 1]\ny = [0, 1]\n", "'role'");
  expect_refused("[[area]]\nplayer = 0\nrole = \"active\"\nx = [0, 1]\ny = [0, 1]\n", "'player'");
  expect_refused("[[area]]\nplayer = 2\nrole = \"active\"\nx = [1, 0]\ny = [0, 1]\n", "min < max");
  expect_refused("[[area]]\nplayer = 2\nrole = \"active\"\nx = [0]\ny = [0, 1]\n", "'x'");
  expect_refused(ok + "[[area]]\nplayer = 2\nrole = \"support\"\nx = [2, 3]\ny = [0, 1]\n",
                 "two areas");
  expect_refused(ok + "[[area]]\nplayer = 3\nrole = \"support\"\nx = [0.5, 3]\ny = [0, 1]\n",
                 "overlaps");
  // Unknown keys get a suggestion; every problem of the file is reported, in file order.
  expect_refused("[[area]]\nplayr = 2\nrole = \"active\"\nx = [0, 1]\ny = [0, 1]\n",
                 "did you mean 'player'");
  expect_refused("[[area]]\nplayer = 2\nrole = \"active\"\nx = [0, 1]\n", "needs 'y'");
  try {
    csf::strategy::parse_competence_areas(
        "[[area]]\nplayer = 0\nrole = \"keeper\"\nx = [0, 1]\ny = [0, 1]\n", "areas.toml");
    ADD_FAILURE() << "accepted";
  } catch (const csf::Error& e) {
    const std::string m = e.what();
    EXPECT_LT(m.find("areas.toml:2:"), m.find("areas.toml:3:")) << m;
    EXPECT_NE(m.find("areas.toml:3:"), std::string::npos) << m;
  }
  // Touching edges are no overlap.
  EXPECT_NO_THROW(csf::strategy::parse_competence_areas(
      ok + "[[area]]\nplayer = 3\nrole = \"support\"\nx = [1, 3]\ny = [0, 1]\n", "areas.toml"));
  EXPECT_THROW(csf::strategy::load_competence_areas("/nonexistent/areas.toml"), csf::Error);
}

}  // namespace
