// The shipped role fields in the shipped canonical scenes put each role's best pose where the
// paper says (IV-A, Figs. 9–11): the active player at the optimal distance to the ball, between
// ball and own goal in defence and behind the ball towards the opponent goal in offence; the
// strategic player well behind everybody, central in front of its goal; the supporter behind and
// aside the active player in defence, offering itself for a pass near the opponent goal in
// offence; all of them inside the field, even with the ball at the wall.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csf/fields/preferred_pose.hpp"
#include "csf/fields/scene.hpp"

namespace {

namespace f = csf::fields;
using csf::model::Role;
using Eigen::Vector2d;

const std::string kData = CSF_FIELDS_DATA_DIR;
constexpr double kOptimalBallDistance = 0.6;  // fields/definitions/active.toml

struct Result {
  f::Scene scene;
  f::PreferredPose pose;
  f::Situation situation;
  Vector2d at() const { return pose.pose.position(); }
  Vector2d active() const { return scene.robots[*scene.player_for(Role::active)].pose.position(); }
};

const f::RoleFields& fields() {
  static const f::RoleFields shipped = [] {
    auto loaded = f::load_role_fields(kData + "/definitions");
    if (!loaded.ok()) throw std::runtime_error(csf::format_problem(loaded.problems.front()));
    return *loaded.fields;
  }();
  return shipped;
}

Result best(const std::string& scene_name, Role role) {
  auto parsed = f::parse_scene_file(kData + "/scenes/" + scene_name + ".toml");
  if (!parsed.ok()) throw std::runtime_error(csf::format_problem(parsed.problems.front()));
  Result r{*parsed.scene, {}, {}};
  r.situation = r.scene.situation_of(*r.scene.player_for(role));
  r.pose = f::preferred_pose(f::FieldEvaluator(*fields().of(role), r.situation));
  return r;
}

double distance_to_segment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

bool in_search_area(const Vector2d& p) {
  const double margin = fields().active.area.margin;
  return std::abs(p.x()) <= 4.5 - margin + 1e-9 && std::abs(p.y()) <= 2.5 - margin + 1e-9;
}

bool in_own_penalty_area(const Vector2d& p) {
  return p.x() < -3.5 && std::abs(p.y()) < 1.5;
}

double bearing(const Vector2d& from, const Vector2d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

TEST(ActiveField, DefendsBetweenBallAndOwnGoal) {
  for (const std::string scene : {"ball_own_half", "fig9_11"}) {
    const Result r = best(scene, Role::active);
    const Vector2d ball = r.scene.ball;
    EXPECT_NEAR((r.at() - ball).norm(), kOptimalBallDistance, 0.08) << scene;
    EXPECT_LT(distance_to_segment(r.at(), ball, {-4.5, 0.0}), 0.25) << scene;
    EXPECT_LT(r.at().x(), ball.x()) << scene;
    EXPECT_NEAR(r.pose.pose.theta, bearing(r.at(), {4.5, 0.0}), 1e-9) << scene;
  }
}

TEST(ActiveField, AttacksWithTheBallBetweenItselfAndTheOpponentGoal) {
  const Result r = best("ball_opponent_half", Role::active);
  const Vector2d ball = r.scene.ball, goal(4.5, 0.0);
  EXPECT_NEAR((r.at() - ball).norm(), kOptimalBallDistance, 0.08);
  // On the far side of the ball from the goal it attacks, on the line through both.
  EXPECT_GT((r.at() - goal).norm(), (ball - goal).norm() + 0.4);
  EXPECT_LT(distance_to_segment(r.at(), ball, ball + 2.0 * (ball - goal).normalized()), 0.15);
  EXPECT_NEAR(r.pose.pose.theta, bearing(r.at(), goal), 1e-9);
}

TEST(ActiveField, StaysInsideTheFieldWithTheBallAtTheWall) {
  const Result r = best("ball_near_wall", Role::active);
  EXPECT_TRUE(in_search_area(r.at())) << r.at().transpose();
  EXPECT_NEAR((r.at() - r.scene.ball).norm(), kOptimalBallDistance, 0.1);
  EXPECT_LT(r.at().x(), r.scene.ball.x());
}

TEST(StrategicField, WellBehindEverybodyAndCentralInEveryScene) {
  for (const std::string scene :
       {"ball_own_half", "ball_opponent_half", "ball_near_wall", "fig9_11"}) {
    const Result r = best(scene, Role::strategic);
    EXPECT_LT(r.at().x(), r.scene.ball.x() - 1.0) << scene;
    EXPECT_LT(std::abs(r.at().y()), 1.2) << scene;
    EXPECT_LT(r.at().x(), 0.0) << scene;
    EXPECT_FALSE(in_own_penalty_area(r.at())) << scene;
    EXPECT_TRUE(in_search_area(r.at())) << scene;
    // Behind every field player but itself.
    for (const auto& p : r.situation.teammates) {
      if (!p.goalkeeper) {
        EXPECT_LT(r.at().x(), p.pose.x) << scene;
      }
    }
    EXPECT_NEAR(r.pose.pose.theta, bearing(r.at(), r.scene.ball), 1e-9) << scene;
  }
}

TEST(SupportField, BehindAndAsideTheActivePlayerInDefence) {
  for (const std::string scene : {"ball_own_half", "fig9_11"}) {
    const Result r = best(scene, Role::support);
    EXPECT_LT(r.at().x(), r.active().x() - 0.5) << scene;
    EXPECT_GT(std::abs(r.at().y() - r.active().y()), 0.6) << scene;
    EXPECT_FALSE(in_own_penalty_area(r.at())) << scene;
    EXPECT_NEAR(r.pose.pose.theta, bearing(r.at(), r.scene.ball), 1e-9) << scene;
  }
}

TEST(SupportField, OffersItselfForAPassNearTheOpponentGoalInOffence) {
  const Result r = best("ball_opponent_half", Role::support);
  EXPECT_GT(r.at().x(), 2.5);
  // On the other side of the field from the ball, clear of it and of everybody.
  EXPECT_LT(r.at().y() * r.scene.ball.y(), 0.0);
  EXPECT_GT((r.at() - r.scene.ball).norm(), 1.2);
  for (const auto& p : r.situation.opponents) EXPECT_GT((r.at() - p.pose.position()).norm(), 0.6);
}

TEST(SupportField, StaysInsideAndBehindTheActivePlayerWithTheBallAtTheWall) {
  const Result r = best("ball_near_wall", Role::support);
  EXPECT_TRUE(in_search_area(r.at()));
  EXPECT_LT(r.at().x(), r.active().x());
  EXPECT_GT((r.at() - r.scene.ball).norm(), 1.0);
}

TEST(RoleFields, PersistenceKeepsAPoseNextToTheBest) {
  for (const auto role : {Role::active, Role::strategic, Role::support}) {
    Result r = best("fig9_11", role);
    f::Situation near = r.situation;
    near.self = {r.at().x() + 0.04, r.at().y() - 0.03, 0.0};
    const auto kept = f::preferred_pose(f::FieldEvaluator(*fields().of(role), near));
    EXPECT_TRUE(kept.kept_current) << csf::model::to_string(role);
    EXPECT_DOUBLE_EQ(kept.pose.x, near.self.x);
  }
}

TEST(RoleFields, AllThreePosesFromOnePlayersView) {
  const Result r = best("fig9_11", Role::support);
  const f::RolePoses poses = f::preferred_poses(fields(), r.situation);
  EXPECT_DOUBLE_EQ(poses.support.pose.x, r.pose.pose.x);
  EXPECT_DOUBLE_EQ(poses.support.pose.y, r.pose.pose.y);
  EXPECT_GT((poses.active.pose.position() - poses.strategic.pose.position()).norm(), 1.0);
}

}  // namespace

// The grid search takes the field's values from FieldEvaluator::grid, which computes x-only and
// y-only terms once per column or row: every value must be the one operator() gives at that
// point, bit for bit, for each shipped field in each shipped scene and for each role's player.
namespace {

TEST(FieldEvaluator, GridValuesAreExactlyThePointValues) {
  const std::vector<double> xs{-4.2, -3.3, -1.01, 0.0, 0.77, 2.5, 4.2};
  const std::vector<double> ys{-2.2, -0.4, 0.0, 1.3, 2.2};
  for (const std::string scene_name :
       {"ball_own_half", "ball_opponent_half", "ball_near_wall", "fig9_11"}) {
    auto parsed = f::parse_scene_file(kData + "/scenes/" + scene_name + ".toml");
    ASSERT_TRUE(parsed.ok()) << scene_name;
    for (const Role role : {Role::active, Role::strategic, Role::support}) {
      const auto player = parsed.scene->player_for(role);
      ASSERT_TRUE(player.has_value());
      const f::Situation situation = parsed.scene->situation_of(*player);
      for (const Role field : {Role::active, Role::strategic, Role::support}) {
        const f::FieldEvaluator evaluator(*fields().of(field), situation);
        const std::vector<double> values = evaluator.grid(xs, ys);
        ASSERT_EQ(values.size(), xs.size() * ys.size());
        for (std::size_t iy = 0; iy < ys.size(); ++iy) {
          for (std::size_t ix = 0; ix < xs.size(); ++ix) {
            EXPECT_EQ(values[iy * xs.size() + ix], evaluator({xs[ix], ys[iy]}))
                << scene_name << ", field " << csf::model::to_string(field) << " at " << xs[ix]
                << ", " << ys[iy];
          }
        }
      }
    }
  }
  const f::Situation nobody;
  const f::FieldEvaluator evaluator(fields().strategic, nobody);
  EXPECT_TRUE(evaluator.grid({}, ys).empty());
  EXPECT_TRUE(evaluator.grid(xs, {}).empty());
}

}  // namespace
