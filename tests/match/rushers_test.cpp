// The rushers keep the 10-second rule: a rusher going for a ball it cannot reach in the CS
// Freiburg goal (it drives into the goal mouth, in the penalty area, and stays there) leaves
// the area before 10 s are up, keeps out for a while and then goes back. Without the rule (a
// limit of 10⁶ s) it stays in the area for the whole run, so the scenario does keep it there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <csf/match/rushers.hpp>
#include <csf/sim/world.hpp>

namespace {

using csf::match::RusherConfig;
using csf::match::Rushers;

struct Chase {
  double longest_in_area_s = 0.0;  // uninterrupted, any part of the body's circle in the area
  int entries = 0;                 // times the rusher came into the area
};

Chase chase_ball_in_goal(const RusherConfig& config, double seconds) {
  csf::sim::WorldConfig wc;  // the 2001 field: goal line at x = −4.5, goal 2 m wide
  csf::sim::RobotConfig rc;
  rc.name = "rusher-1";
  rc.team = csf::sim::Team::opponent;
  rc.drive = csf::sim::Drive::omnidirectional;
  rc.limits.max_speed = config.speed;
  rc.pose = {-2.0, 1.0, std::numbers::pi};
  wc.robots.push_back(rc);
  csf::sim::World world(wc);
  world.place_ball(-4.75, 0.3);  // in the goal, behind the line
  const csf::sim::Rect area = wc.field.penalty_area(csf::sim::End::own);
  const double body = 0.5 * std::hypot(rc.length, rc.width);
  Rushers rushers({0}, config);
  Chase out;
  double in_since = -1.0;
  const int cycles = static_cast<int>(seconds / 0.1);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    world.set_command(0, rushers.commands(world).front());
    world.step_cycle();
    const bool in = area.contains(world.robot(0).pose.position(), body);
    if (in && in_since < 0.0) {
      in_since = world.time();
      ++out.entries;
    }
    if (!in) in_since = -1.0;
    if (in) out.longest_in_area_s = std::max(out.longest_in_area_s, world.time() - in_since);
  }
  return out;
}

TEST(Rushers, KeepTheTenSecondRule) {
  const RusherConfig config;  // leave after 7 s, keep out 3 s
  const Chase c = chase_ball_in_goal(config, 40.0);
  RecordProperty("longest_in_area_s", std::to_string(c.longest_in_area_s));
  EXPECT_GT(c.longest_in_area_s, 6.5);  // it stayed for the ball until close to the limit
  EXPECT_LT(c.longest_in_area_s, 9.0);  // and left in time
  EXPECT_GE(c.entries, 3);              // and came back after each rest
}

TEST(Rushers, WithoutTheRuleOneStaysInTheAreaForGood) {
  RusherConfig config;
  config.area_limit_s = 1e6;
  const Chase c = chase_ball_in_goal(config, 40.0);
  EXPECT_GT(c.longest_in_area_s, 30.0);
  EXPECT_EQ(c.entries, 1);
}

}  // namespace
