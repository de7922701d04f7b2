// Scenario files: TOML into a Scenario. Same style as the kernel's configuration parser
// (kernel/src/config.cpp): every problem is collected, not thrown, each at the file, line and
// column of the key it is about, unknown keys with "did you mean". Placement (robots outside the
// field, overlapping robots, the ball inside a wall) is not re-implemented here: the World's own
// checks run on the parsed configuration and their message is attached to the robot's line.
#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <csf/error.hpp>
#include <csf/suggest.hpp>
#include <csf/toml_reader.hpp>

#include "csf/sim/scenario.hpp"
#include "scenario_sections.hpp"

namespace csf::sim {
namespace {

class Parser : TomlReader {
 public:
  Parser(ParsedScenario& out, std::string source)
      // The scenario format's wording predates the shared reader (and matches the messages
      // this file words itself): "must be a number", "allowed: one of {...}".
      : TomlReader(out.problems, std::move(source), {.finite_numbers = false, .say_one_of = true}),
        out_(out) {}

  void parse(const toml::table& root) {
    Scenario& s = scenario_;
    s.source = source();
    allow(root, "",
          {"description", "duration_s", "field", "robot", "ball", "sensors", "faults", "channel",
           "referee"});
    if (auto d = string(root, "description", "")) s.description = *d;
    if (auto d = number(root, "duration_s", "", 0.0, 86400.0)) s.duration_s = *d;
    // The field first: the variant replaces the whole Field, overrides go on top of it.
    if (auto* t = table(root, "field")) field(*t);
    if (auto* t = table(root, "ball")) ball(*t);
    robots(root);
    if (auto* t = table(root, "sensors")) detail::read_sensors(*this, *t, s.sensors);
    if (auto* t = table(root, "faults")) faults(*t);
    if (auto* t = table(root, "channel")) channel(*t);
    if (auto* t = table(root, "referee")) {
      s.referee.emplace();
      detail::read_referee(*this, *t, *s.referee);
      for (std::size_t i = 0; i < s.scripts.size(); ++i) {
        if (s.scripts[i].kind == RobotKind::goalkeeper)
          s.referee->config.goalkeepers.push_back(static_cast<int>(i));
      }
    }
    if (out_.problems.empty()) place(root);
    if (out_.problems.empty()) out_.scenario = std::move(scenario_);
  }

 private:
  void field(const toml::table& t) {
    allow(t, "field.",
          {"variant", "length", "width", "goal_width", "goal_depth", "penalty_area_depth",
           "penalty_area_width", "centre_circle_radius", "pole_spacing", "wall_restitution",
           "wall_friction", "removed_poles", "remove_every_other_pole"});
    Field& f = scenario_.world.field;
    if (auto v = value<std::string>(t, "variant", "field.", "a string (\"2001\" or \"2002\")")) {
      if (*v == "2001") {
        f = Field::rules_2001();
      } else if (*v == "2002") {
        f = Field::rules_2002();
      } else {
        problem(*t.get("variant"), fmt::format("'field.variant' = \"{}\" is not allowed; allowed: "
                                               "one of {{2001, 2002}}{}",
                                               *v, did_you_mean(*v, {"2001", "2002"})));
      }
    }
    // Sizes are checked against each other by Field::validate (through the World, in place()).
    const std::pair<const char*, double*> sizes[] = {
        {"length", &f.length},
        {"width", &f.width},
        {"goal_width", &f.goal_width},
        {"goal_depth", &f.goal_depth},
        {"penalty_area_depth", &f.penalty_area_depth},
        {"penalty_area_width", &f.penalty_area_width},
        {"centre_circle_radius", &f.centre_circle_radius},
        {"pole_spacing", &f.pole_spacing}};
    for (const auto& [key, target] : sizes) {
      if (auto v = number(t, key, "field.", 0.01, 100.0)) *target = *v;
    }
    removed_poles(t, f);
    Surface& walls = scenario_.world.walls;
    if (auto v = number(t, "wall_restitution", "field.", 0.0, 1.0)) walls.restitution = *v;
    if (auto v = number(t, "wall_friction", "field.", 0.0, 10.0)) walls.friction = *v;
  }

  // After the sizes, which decide how many poles there are. Indices are checked against the
  // field by Field::validate (through the World, in place()).
  void removed_poles(const toml::table& t, Field& f) {
    if (auto every = value<bool>(t, "remove_every_other_pole", "field.", "true or false")) {
      if (*every && f.boundary != Boundary::poles) {
        problem(*t.get("remove_every_other_pole"),
                "'field.remove_every_other_pole' needs the pole field (variant = \"2002\")");
      } else if (*every) {
        f.remove_every_other_pole();
      }
    }
    const toml::node* node = t.get("removed_poles");
    if (node == nullptr) return;
    if (t.get("remove_every_other_pole") != nullptr) {
      problem(*node,
              "'field.removed_poles' and 'field.remove_every_other_pole' exclude each other");
      return;
    }
    const toml::array* a = node->as_array();
    std::vector<int> indices;
    bool ok = a != nullptr;
    if (a != nullptr) {
      for (const auto& e : *a) {
        const auto i = e.value_exact<std::int64_t>();
        if (!i || *i < 0 || *i > 100000) {
          ok = false;
          break;
        }
        indices.push_back(static_cast<int>(*i));
      }
    }
    if (!ok) {
      problem(*node, "'field.removed_poles' must be an array of pole indices (integers >= 0)");
      return;
    }
    f.removed_poles = std::move(indices);
  }

  void ball(const toml::table& t) {
    allow(t, "ball.", {"position", "velocity", "deceleration"});
    WorldConfig& w = scenario_.world;
    if (auto p = tuple(t, "position", "ball.", 2, "[x, y] (m)"))
      w.ball_position = {(*p)[0], (*p)[1]};
    if (auto v = tuple(t, "velocity", "ball.", 2, "[vx, vy] (m/s)"))
      w.ball_velocity = {(*v)[0], (*v)[1]};
    if (auto a = number(t, "deceleration", "ball.", 0.0, 10.0)) w.ball.deceleration = *a;
  }

  void robots(const toml::table& root) {
    const toml::node* node = root.get("robot");
    if (node == nullptr) return;
    const toml::array* array = node->as_array();
    if (array == nullptr || !array->is_array_of_tables()) {
      problem(*node, "'robot' must be an array of tables ([[robot]])");
      return;
    }
    int counts[2] = {0, 0};
    for (const auto& element : *array) robot(*element.as_table(), counts);
  }

  void robot(const toml::table& t, int (&counts)[2]) {
    const std::string where = "robot.";
    allow(t, where,
          {"name", "team", "kind", "pose", "waypoints", "velocities", "kick_at", "kick",
           "max_speed", "max_omega"});
    RobotConfig rc;
    RobotScript script;
    script.where = at(t);
    if (const toml::node* team = t.get("team")) {
      const auto s = team->value_exact<std::string>();
      const auto i = team->value_exact<std::int64_t>();
      if ((s && *s == "opponent") || (i && *i == 1))
        rc.team = Team::opponent;
      else if (!((s && *s == "own") || (i && *i == 0)))
        problem(*team, fmt::format("'robot.team' must be \"own\" or \"opponent\" (or 0 or 1){}",
                                   s ? did_you_mean(*s, {"own", "opponent"}) : ""));
    }
    const int team_index = rc.team == Team::own ? 0 : 1;
    ++counts[team_index];
    rc.name = fmt::format("{}-{}", team_index == 0 ? "own" : "opp", counts[team_index]);
    if (auto name = string(t, "name", where)) {
      if (name->empty()) problem(*t.get("name"), "'robot.name' must not be empty");
      rc.name = *name;
    }
    for (const auto& other : scenario_.world.robots) {
      if (other.name == rc.name)
        problem(t.get("name") ? *t.get("name") : static_cast<const toml::node&>(t),
                fmt::format("robot name '{}' is used twice", rc.name));
    }
    if (auto kind = string(t, "kind", where)) {
      const std::vector<std::string> kinds = {"field", "goalkeeper", "omni"};
      const auto it = std::find(kinds.begin(), kinds.end(), *kind);
      if (it == kinds.end())
        problem(*t.get("kind"), fmt::format("'robot.kind' = \"{}\" is not allowed; allowed: one of "
                                            "{{field, goalkeeper, omni}}{}",
                                            *kind, did_you_mean(*kind, kinds)));
      else
        script.kind = static_cast<RobotKind>(it - kinds.begin());
    }
    if (script.kind == RobotKind::omni) rc.drive = Drive::omnidirectional;
    // The goalkeeper's laser and camera look to its left (sensors.hpp, kGoalkeeperMount); the
    // others keep the default mount.
    auto& mounts = scenario_.sensors.mounts;
    mounts.resize(scenario_.world.robots.size(), scenario_.sensors.default_mount);
    mounts.push_back(script.kind == RobotKind::goalkeeper ? kGoalkeeperMount
                                                          : scenario_.sensors.default_mount);
    if (auto p = tuple(t, "pose", where, 3, "[x, y, theta_deg] (m, m, degrees)")) {
      // Degrees in the file (people think in them), radians in (-π, π] everywhere else.
      const double theta = std::remainder((*p)[2] * std::numbers::pi / 180.0, 2 * std::numbers::pi);
      rc.pose = {(*p)[0], (*p)[1], theta};
    } else if (t.get("pose") == nullptr) {
      problem(t, fmt::format("robot '{}' needs a 'pose = [x, y, theta_deg]'", rc.name));
    }
    if (auto v = number(t, "max_speed", where, 0.01, 10.0)) rc.limits.max_speed = *v;
    if (auto v = number(t, "max_omega", where, 0.01, 50.0)) rc.limits.max_omega = *v;
    for (const auto& r : timed_rows(t, "waypoints", where, "[t_s, x, y]"))
      script.waypoints.push_back({r[0], r[1], r[2]});
    for (const auto& r : timed_rows(t, "velocities", where, "[t_s, v, omega]"))
      script.velocities.push_back({r[0], r[1], r[2]});
    if (t.get("waypoints") != nullptr && t.get("velocities") != nullptr)
      problem(*t.get("velocities"),
              fmt::format("robot '{}' has both 'waypoints' and 'velocities'; a robot follows one "
                          "script",
                          rc.name));
    kicks(t, script);
    scenario_.world.robots.push_back(std::move(rc));
    scenario_.scripts.push_back(std::move(script));
  }

  void kicks(const toml::table& t, RobotScript& script) {
    if (auto k = value<std::string>(t, "kick", "robot.", "a string (\"normal\" or \"strong\")")) {
      if (*k == "normal" || *k == "strong")
        script.kick = *k == "normal" ? csf::model::Kick::normal : csf::model::Kick::strong;
      else
        problem(*t.get("kick"), fmt::format("'robot.kick' = \"{}\" is not allowed; allowed: one of "
                                            "{{normal, strong}}{}",
                                            *k, did_you_mean(*k, {"normal", "strong"})));
    }
    const toml::node* node = t.get("kick_at");
    if (node == nullptr) return;
    const toml::array* a = node->as_array();
    if (a == nullptr) {
      problem(*node, "'robot.kick_at' must be an array of times in seconds");
      return;
    }
    for (const auto& e : *a) {
      std::optional<double> v = e.value_exact<double>();
      if (auto i = e.value_exact<std::int64_t>()) v = static_cast<double>(*i);
      if (!v || !std::isfinite(*v) || *v < 0.0 ||
          (!script.kick_at.empty() && *v < script.kick_at.back())) {
        problem(e, "'robot.kick_at' must hold non-negative, non-decreasing times in seconds");
        continue;
      }
      script.kick_at.push_back(*v);
    }
  }

  void faults(const toml::table& t) {
    allow(t, "faults.", {"false_ball"});
    const toml::node* node = t.get("false_ball");
    if (node == nullptr) return;
    // One inline table or several ([[faults.false_ball]]).
    std::vector<const toml::table*> tables;
    if (node->is_table()) {
      tables.push_back(node->as_table());
    } else if (node->is_array_of_tables()) {
      for (const auto& e : *node->as_array()) tables.push_back(e.as_table());
    } else {
      problem(*node,
              "'faults.false_ball' must be a table { robot, position, probability } or an "
              "array of them ([[faults.false_ball]])");
      return;
    }
    for (const toml::table* f : tables) false_ball(*f);
  }

  void false_ball(const toml::table& t) {
    const std::string where = "faults.false_ball.";
    allow(t, where, {"robot", "position", "probability"});
    FalseBall fb;
    if (auto r = value<std::string>(t, "robot", where, "a string (a robot name)")) {
      fb.robot = robot_named(*t.get("robot"), *r, where + "robot");
    } else if (t.get("robot") == nullptr) {
      problem(t, "a false ball needs 'robot', the name of the robot that sees it");
    }
    if (auto p = tuple(t, "position", where, 2, "[x, y] (m)"))
      fb.position = {(*p)[0], (*p)[1]};
    else if (t.get("position") == nullptr)
      problem(t, "a false ball needs 'position = [x, y]'");
    if (auto p = number(t, "probability", where, 0.0, 1.0)) fb.probability = *p;
    scenario_.sensors.false_balls.push_back(fb);
  }

  void channel(const toml::table& t) {
    allow(t, "channel.", {"latency_ms", "jitter_ms", "loss", "link"});
    Channel& c = scenario_.channel;
    link_figures(t, "channel.", c.latency_ms, c.jitter_ms, c.loss);
    const toml::node* node = t.get("link");
    if (node == nullptr) return;
    if (!node->is_array_of_tables()) {
      problem(*node, "'channel.link' must be an array of tables ([[channel.link]])");
      return;
    }
    for (const auto& e : *node->as_array()) link(*e.as_table());
  }

  void link_figures(const toml::table& t, const std::string& where, double& latency, double& jitter,
                    double& loss) {
    if (auto v = number(t, "latency_ms", where, 0, 60000)) latency = *v;
    if (auto v = number(t, "jitter_ms", where, 0, 60000)) jitter = *v;
    if (auto v = number(t, "loss", where, 0, 1)) loss = *v;
  }

  // [[channel.link]] from = "own-1", to = "own-2", and the figures of that directed link; the
  // figures not given are the channel's.
  void link(const toml::table& t) {
    const std::string where = "channel.link.";
    allow(t, where, {"from", "to", "latency_ms", "jitter_ms", "loss"});
    const Channel& c = scenario_.channel;
    ChannelLink l{0, 0, c.latency_ms, c.jitter_ms, c.loss};
    const auto robot = [&](const char* key, int& index) {
      if (auto name = value<std::string>(t, key, where, "a string (a robot name)")) {
        index = robot_named(*t.get(key), *name, where + key);
      } else if (t.get(key) == nullptr) {
        problem(t, fmt::format("a channel link needs '{}', a robot name", key));
      }
    };
    robot("from", l.from);
    robot("to", l.to);
    link_figures(t, where, l.latency_ms, l.jitter_ms, l.loss);
    scenario_.channel.links.push_back(l);
  }

  // The index of the robot called `name`, or a problem at `node` (with "did you mean").
  int robot_named(const toml::node& node, const std::string& name, const std::string& key) {
    std::vector<std::string> names;
    for (const auto& rc : scenario_.world.robots) names.push_back(rc.name);
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return static_cast<int>(it - names.begin());
    problem(node, fmt::format("'{}' = \"{}\" names no robot of the scenario{}", key, name,
                              did_you_mean(name, names)));
    return 0;
  }

  // The World's checks on the finished configuration: the field's figures, the ball spot, then
  // each robot in order. A robot that fails is not in the world, so the ones after it would get
  // other indices in the World's messages: placement stops at the first bad robot.
  void place(const toml::table& root) {
    WorldConfig empty = scenario_.world;
    empty.robots.clear();
    std::optional<World> world;
    try {
      world.emplace(empty);
    } catch (const Error& e) {
      const std::string message = e.what();
      const toml::node* near = message.rfind("ball", 0) == 0 ? root.get("ball") : root.get("field");
      problem(near != nullptr ? at(*near) : SourceLocation{source(), 1, 1}, message);
      return;
    }
    const toml::array* array = root.get("robot") ? root.get("robot")->as_array() : nullptr;
    for (std::size_t i = 0; i < scenario_.world.robots.size(); ++i) {
      try {
        world->add_robot(scenario_.world.robots[i]);
      } catch (const Error& e) {
        const toml::node* pose =
            array != nullptr ? array->get(i)->as_table()->get("pose") : nullptr;
        problem(pose != nullptr ? at(*pose) : scenario_.scripts[i].where, e.what());
        return;
      }
    }
    // The referee checks its figures (and at most one goalkeeper per team) against the world.
    if (scenario_.referee) {
      try {
        Referee check(*world, scenario_.referee->config);
      } catch (const Error& e) {
        problem(referee_key(root, e.what()), e.what());
      }
    }
    // The sensor models check their own figures (and the false balls' robots) against the world.
    try {
      SensorSuite check(*world, scenario_.sensors, 0);
    } catch (const Error& e) {
      const toml::node* near = root.get("sensors") ? root.get("sensors") : root.get("faults");
      problem(near != nullptr ? at(*near) : SourceLocation{source(), 1, 1}, e.what());
    }
  }

  // The referee names the key in its message ("referee.stuck_speed = -1 must be ..."): point at
  // it if the file has it, else at the [referee] table.
  SourceLocation referee_key(const toml::table& root, const std::string& message) const {
    const toml::table* t = root.get("referee")->as_table();
    const std::string prefix = "referee.";
    if (message.rfind(prefix, 0) == 0) {
      const std::string key = message.substr(prefix.size(), message.find(' ') - prefix.size());
      if (const toml::node* node = t->get(key)) return at(*node);
    }
    return at(*t);
  }

  ParsedScenario& out_;
  Scenario scenario_;
};

}  // namespace

ParsedScenario parse_scenario_string(std::string_view text, const std::string& source_name) {
  ParsedScenario result;
  const auto root = parse_toml(text, source_name, result.problems);
  if (!root) return result;
  Parser(result, source_name).parse(*root);
  sort_problems(result.problems);
  return result;
}

ParsedScenario parse_scenario_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCode::io, fmt::format("{}: cannot open scenario file", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario_string(text.str(), file.string());
}

}  // namespace csf::sim
