// The replay of `csf fuse`: input parsing, the configuration file and the fusion loop.
#include "csf/perception/fusion_replay.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "csf/error.hpp"

namespace csf::perception {
namespace {

using nlohmann::json;

TimePoint to_time(double s) {
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s)));
}

// Thrown inside parse_fusion_line only; the message has no line prefix.
struct LineError {
  std::string message;
};

double number(const json& v, const std::string& what) {
  if (!v.is_number()) throw LineError{fmt::format("'{}' must be a number", what)};
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw LineError{fmt::format("'{}' is not a finite number", what)};
  return d;
}

// An array of n numbers (one of `sizes`), all finite.
std::vector<double> numbers(const json& v, const std::string& what, std::size_t a,
                            std::size_t b = 0) {
  const std::string sizes = b == 0 ? fmt::format("{}", a) : fmt::format("{} or {}", a, b);
  bool ok = v.is_array() && (v.size() == a || (b != 0 && v.size() == b));
  if (ok) {
    for (const auto& e : v) ok = ok && e.is_number();
  }
  if (!ok) throw LineError{fmt::format("'{}' must be an array of {} numbers", what, sizes)};
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(number(v[i], fmt::format("{}[{}]", what, i)));
  return out;
}

const json& required(const json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end()) throw LineError{fmt::format("missing '{}'", key)};
  return *it;
}

std::string fixed(double v) {
  return fmt::format("{:.6f}", v);
}

}  // namespace

std::variant<FusionRecord, std::string> parse_fusion_line(std::string_view line, long line_number) {
  try {
    json j;
    try {
      j = json::parse(line);
    } catch (const json::parse_error& e) {
      throw LineError{fmt::format("not valid JSON ({})", e.what())};
    } catch (const json::exception& e) {  // 1e999: JSON has no infinity, nlohmann says overflow
      throw LineError{fmt::format("a number is not finite ({})", e.what())};
    }
    if (!j.is_object()) throw LineError{"not a JSON object"};
    FusionRecord r;
    r.t = number(required(j, "t"), "t");
    const json& robot = required(j, "robot");
    if (!robot.is_number_integer() || robot.get<long long>() < 1 || robot.get<long long>() > 255)
      throw LineError{"'robot' must be an integer from 1 to 255 (a shirt number)"};
    r.robot = robot.get<int>();
    const auto pose = numbers(required(j, "pose"), "pose", 3);
    r.pose = {pose[0], pose[1], pose[2]};
    if (const auto it = j.find("ball"); it != j.end() && !it->is_null()) {
      const auto ball = numbers(*it, "ball", 2);
      r.ball = Eigen::Vector2d{ball[0], ball[1]};
    }
    if (const auto it = j.find("players"); it != j.end() && !it->is_null()) {
      if (!it->is_array()) throw LineError{"'players' must be an array"};
      for (std::size_t i = 0; i < it->size(); ++i) {
        const auto p = numbers((*it)[i], fmt::format("players[{}]", i), 2, 5);
        SeenPlayer s;
        s.position = {p[0], p[1]};
        if (p.size() == 5) s.motion = Eigen::Vector3d{p[2], p[3], p[4]};
        r.players.push_back(s);
      }
    }
    return r;
  } catch (const LineError& e) {
    return fmt::format("line {}: {}", line_number, e.message);
  }
}

// ---------------------------------------------------------------------------------------------
// Configuration

void FusionConfig::validate() const {
  ball_filter.validate();
  player_tracker.validate();
}

namespace {

struct Key {
  const char* name;
  double* value;
};

class ConfigReader {
 public:
  explicit ConfigReader(std::string source) : source_(std::move(source)) {}

  void read(const toml::table& root, FusionConfig& c) {
    auto& b = c.ball_filter;
    auto& p = c.player_tracker;
    for (const auto& [key, node] : root) {
      const std::string name(key.str());
      if (name == "ball_filter") {
        const auto* t = as_table(key, node, name);
        section(*t, name,
                {{"gate_distance", &b.gate_distance},
                 {"reinit_distance", &b.reinit_distance},
                 {"reinit_radius", &b.reinit_radius},
                 {"track_timeout", &b.track_timeout},
                 {"field_length", &b.field_length},
                 {"field_width", &b.field_width},
                 {"margin", &b.margin}},
                [&](const toml::key& k, const toml::node& n) {
                  const std::string sub(k.str());
                  if (sub == "grid") {
                    section(*as_table(k, n, name + ".grid"), name + ".grid",
                            {{"cell_size", &b.grid.cell_size},
                             {"sigma_v", &b.grid.sigma_v},
                             {"outlier_probability", &b.grid.outlier_probability}});
                    return true;
                  }
                  if (sub == "kalman") {
                    section(*as_table(k, n, name + ".kalman"), name + ".kalman",
                            {{"deceleration", &b.kalman.deceleration}});
                    return true;
                  }
                  return false;
                });
      } else if (name == "player_tracker") {
        section(*as_table(key, node, name), name,
                {{"gate_distance", &p.gate_distance}, {"track_timeout", &p.track_timeout}});
      } else {
        fail(key, fmt::format("unknown key '{}' (known: ball_filter, player_tracker)", name));
      }
    }
  }

 private:
  [[noreturn]] void fail(const toml::source_region& where, const std::string& message) const {
    throw Error(ErrorCode::config_invalid, fmt::format("{}:{}:{}: {}", source_, where.begin.line,
                                                       where.begin.column, message));
  }
  [[noreturn]] void fail(const toml::key& key, const std::string& message) const {
    fail(key.source(), message);
  }
  const toml::table* as_table(const toml::key& key, const toml::node& node,
                              const std::string& name) const {
    const auto* t = node.as_table();
    if (t == nullptr) fail(key, fmt::format("'{}' must be a table", name));
    return t;
  }

  template <typename Nested = bool (*)(const toml::key&, const toml::node&)>
  void section(const toml::table& t, const std::string& prefix, std::vector<Key> keys,
               Nested nested = nullptr) const {
    for (const auto& [key, node] : t) {
      const std::string name(key.str());
      bool found = false;
      for (const auto& k : keys) {
        if (name != k.name) continue;
        found = true;
        if (!node.is_number())
          fail(node.source(), fmt::format("'{}.{}' must be a number", prefix, name));
        *k.value = node.template value<double>().value_or(0.0);
      }
      if (found) continue;
      if constexpr (!std::is_same_v<Nested, bool (*)(const toml::key&, const toml::node&)>) {
        if (nested(key, node)) continue;
      }
      std::string known;
      for (const auto& k : keys) known += (known.empty() ? "" : ", ") + std::string(k.name);
      fail(key, fmt::format("unknown key '{}.{}' (known: {})", prefix, name, known));
    }
  }

  std::string source_;
};

}  // namespace

FusionConfig parse_fusion_config_string(std::string_view text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw Error(ErrorCode::config_syntax,
                fmt::format("{}:{}:{}: TOML syntax error: {}", source_name, begin.line,
                            begin.column, e.description()));
  }
  FusionConfig config;
  ConfigReader(source_name).read(root, config);
  config.validate();
  return config;
}

FusionConfig parse_fusion_config(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCode::io, fmt::format("{}: cannot open for reading", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  return parse_fusion_config_string(text.str(), file.string());
}

// ---------------------------------------------------------------------------------------------
// Replay

FusionReplay::FusionReplay(const FusionConfig& config)
    : config_(config), ball_(config.ball_filter), players_(config.player_tracker) {}

std::optional<std::string> FusionReplay::feed(const FusionRecord& r) {
  if (!in_order(r.t)) throw std::invalid_argument("FusionReplay::feed: t earlier than before");
  std::optional<std::string> line;
  if (current_t_ && r.t != *current_t_ && pending_) line = emit(*current_t_);
  current_t_ = r.t;
  pending_ = true;
  ++records_;
  const TimePoint t = to_time(r.t);

  if (r.ball) {
    ++sightings_;
    const auto o = BallObservation::from_global(r.pose, *r.ball, config_.ball_filter.observation);
    const auto result = ball_.integrate(o, t, r.robot);
    if (!result.fused && result.outcome != GlobalBallFilter::Outcome::stale) {
      ++rejected_total_;
      rejected_.push_back(r.robot);
    }
    if (observer_) step_.sightings.push_back({r.robot, r.pose, *r.ball, result.fused});
  }
  if (observer_) {
    auto& reporters = step_.reporters;
    const auto same = [&](const auto& e) { return e.first == r.robot; };
    if (auto it = std::find_if(reporters.begin(), reporters.end(), same); it != reporters.end()) {
      it->second = r.pose;
    } else {
      reporters.emplace_back(r.robot, r.pose);
    }
  }

  // The own pose has no speeds in the input: x, y, θ get the own σ's, v and ω the unknown ones
  // (an own_pose() with v = ω = 0 would tell the track the robot stands still).
  const auto& oc = config_.player_tracker.observation;
  RobotReport report;
  report.robot = r.robot;
  PlayerObservation own;
  own.mean << r.pose.x, r.pose.y, r.pose.theta, 0.0, 0.0;
  own.covariance.setZero();
  own.covariance.diagonal() << oc.own_sigma_xy * oc.own_sigma_xy, oc.own_sigma_xy * oc.own_sigma_xy,
      oc.own_sigma_theta * oc.own_sigma_theta, oc.unknown_sigma_speed * oc.unknown_sigma_speed,
      oc.unknown_sigma_turn_rate * oc.unknown_sigma_turn_rate;
  report.own_pose = own;
  for (const auto& p : r.players) {
    if (p.motion) {
      TrackState s;
      s << p.position.x(), p.position.y(), (*p.motion)(0), (*p.motion)(1), (*p.motion)(2);
      report.seen.push_back(PlayerObservation::seen(s, oc));
    } else {
      report.seen.push_back(PlayerObservation::seen_position(p.position, oc));
    }
  }
  players_.integrate(report, t);
  return line;
}

std::optional<std::string> FusionReplay::finish() {
  if (!current_t_ || !pending_) return std::nullopt;
  return emit(*current_t_);
}

std::string FusionReplay::emit(double t_s) {
  const TimePoint t = to_time(t_s);
  ball_.predict_to(t);
  players_.predict_to(t);
  std::string out = fmt::format(R"({{"t":{},"ball":)", fixed(t_s));
  if (const auto b = ball_.estimate()) {
    const auto& x = b->state;
    out += fmt::format(R"({{"x":{},"y":{},"vx":{},"vy":{}}})", fixed(x(0)), fixed(x(1)),
                       fixed(x(3) * std::cos(x(2))), fixed(x(3) * std::sin(x(2))));
  } else {
    out += "null";
  }
  out += R"(,"players":[)";
  bool first = true;
  for (const auto& p : players_.estimates_at(t)) {
    out += fmt::format(R"({}{{"id":{},"x":{},"y":{},"team":"{}"}})", first ? "" : ",", p.id,
                       fixed(p.state(0)), fixed(p.state(1)), p.team == Team::own ? "own" : "opp");
    first = false;
  }
  out += R"(],"rejected":[)";
  first = true;
  for (const int robot : rejected_) {
    out += fmt::format(R"({}{{"robot":{},"kind":"ball"}})", first ? "" : ",", robot);
    first = false;
  }
  out += "]}";
  if (observer_) {
    step_.t = t_s;
    step_.ball = &ball_;
    observer_(step_);
    step_ = {};
  }
  rejected_.clear();
  pending_ = false;
  ++output_lines_;
  return out;
}

ReplaySummary replay_fusion(std::istream& in, std::ostream& out, const FusionConfig& config,
                            const std::function<void(const std::string&)>& report,
                            const StepObserver& on_step) {
  FusionReplay replay(config);
  if (on_step) replay.on_step(on_step);
  ReplaySummary s;
  std::string text;
  for (long n = 1; std::getline(in, text); ++n) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto parsed = parse_fusion_line(text, n);
    if (const auto* error = std::get_if<std::string>(&parsed)) {
      ++s.lines_skipped;
      report(*error);
      continue;
    }
    const auto& record = std::get<FusionRecord>(parsed);
    if (!replay.in_order(record.t)) {
      ++s.lines_skipped;
      report(fmt::format("line {}: 't' = {} is earlier than the previous record's t", n, record.t));
      continue;
    }
    if (auto line = replay.feed(record)) out << *line << '\n';
  }
  if (auto line = replay.finish()) out << *line << '\n';
  s.records = replay.records();
  s.output_lines = replay.output_lines();
  s.ball_sightings = replay.ball_sightings();
  s.ball_rejected = replay.ball_rejected();
  return s;
}

}  // namespace csf::perception
