// The ground truth and the sensor readings as JSON lines. Formatted by hand (not through a JSON
// library) so that the bytes depend only on the state: fixed-point numbers, a fixed key order, no
// locale. Same seed, same bytes.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "csf/sim/scenario.hpp"

namespace csf::sim {
namespace {

// Fixed-point, and never "-0.000000": -1e-9 and 1e-9 are the same state at this precision.
std::string number(double v, int decimals = 6) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Angles in (-π, π], as documented: remainder() alone may give -π.
double wrap(double angle) {
  const double a = std::remainder(angle, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

}  // namespace

std::string truth_line(const World& world) {
  const BallState b = world.ball();
  std::string line =
      fmt::format(R"({{"t":{},"ball":[{},{},{},{}],"robots":[)", number(world.time(), 3),
                  number(b.x), number(b.y), number(b.vx), number(b.vy));
  for (int i = 0; i < world.robot_count(); ++i) {
    const RobotConfig& rc = world.robot_config(i);
    const auto pose = world.robot(i).pose;
    line += fmt::format(R"({}{{"id":{},"team":{},"pose":[{},{},{}]}})", i == 0 ? "" : ",",
                        json_string(rc.name), rc.team == Team::own ? 0 : 1, number(pose.x),
                        number(pose.y), number(wrap(pose.theta)));
  }
  return line + "]}";
}

std::string sensor_line(double t, const std::string& robot, const SensorReadings& readings) {
  const auto& o = readings.odometry;
  const auto& b = readings.ball;
  std::string line = fmt::format(
      R"({{"t":{},"robot":{},"odometry":{{"pose":[{},{},{}],"velocity":[{},{},{}]}},"ball":)",
      number(t, 3), json_string(robot), number(o.pose.x), number(o.pose.y),
      number(wrap(o.pose.theta)), number(o.velocity.vx), number(o.velocity.vy),
      number(o.velocity.omega));
  if (b.seen) {
    line += fmt::format(
        R"({{"seen":true,"heading":{},"range":{},"heading_variance":{},"range_variance":{}}})",
        number(b.heading), number(b.range), number(b.heading_variance, 9),
        number(b.range_variance, 9));
  } else {
    line += R"({"seen":false})";
  }
  // Before the laser, so that the short percepts are not hidden behind 361 ranges.
  line += R"(,"goals":[)";
  for (std::size_t i = 0; i < readings.goals.goals.size(); ++i) {
    const csf::model::GoalSighting& g = readings.goals.goals[i];
    line +=
        fmt::format(R"({}{{"colour":"{}","bearing":{},"bearing_variance":{}}})", i == 0 ? "" : ",",
                    g.colour == csf::model::GoalColour::yellow ? "yellow" : "blue",
                    number(wrap(g.bearing)), number(g.bearing_variance, 9));
  }
  line += ']';
  const auto& l = readings.laser;
  line += fmt::format(R"(,"laser":{{"angle_min":{},"angle_increment":{},"max_range":{},"ranges":[)",
                      number(l.angle_min), number(l.angle_increment, 9), number(l.max_range));
  for (std::size_t i = 0; i < l.ranges.size(); ++i) {
    if (i != 0) line += ',';
    line += number(l.ranges[i], 4);  // 0.1 mm, well below the laser's 1 cm
  }
  return line + "]}}";
}

std::string event_line(const RefereeEvent& event) {
  const std::string team =
      event.team ? (*event.team == Team::own ? "\"own\"" : "\"opponent\"") : "null";
  const std::string robot = event.robot >= 0 ? std::to_string(event.robot) : "null";
  return fmt::format(R"({{"t":{},"event":"{}","team":{},"robot":{},"text":{}}})",
                     number(event.t_s, 3), to_string(event.kind), team, robot,
                     json_string(event.text));
}

}  // namespace csf::sim
