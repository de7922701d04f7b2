// Match (csf/match/match.hpp).
#include "csf/match/match.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <numbers>
#include <optional>

#include <csf/dsl/action_selection.hpp>
#include <csf/dsl/compiler.hpp>
#include <csf/error.hpp>
#include <csf/global_integration/status.hpp>
#include <csf/match/rushers.hpp>
#include <csf/model/all.hpp>
#include <csf/planning/planner.hpp>
#include <csf/plugin_loader.hpp>
#include <csf/registry.hpp>
#include <csf/sim/field_frame.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>
#include <csf/transport.hpp>

namespace csf::match {

namespace {

constexpr int kTeamSize = 4;  // goalkeeper (robot 0, shirt 1) and three field players

RawParameter param(std::string name, ParameterValue value) {
  return {std::move(name), std::move(value), {}};
}

std::shared_ptr<const dsl::Network> compile(const std::filesystem::path& file) {
  const dsl::CompileResult result = dsl::compile_file(file);
  if (!result.ok() || !result.network) {
    std::string text;
    for (const auto& d : result.diagnostics.items()) text += "\n" + dsl::render(d);
    throw Error(ErrorCode::config_invalid,
                fmt::format("network {} does not compile:{}", file.string(), text));
  }
  return result.network;
}

}  // namespace

void MatchOptions::validate() const {
  auto fail = [](const std::string& what) { throw Error(ErrorCode::config_invalid, what); };
  if (!(half_seconds > 0.0)) fail(fmt::format("seconds must be positive, not {}", half_seconds));
  if (halves < 1 || halves > 10) fail(fmt::format("halves must be in [1, 10], not {}", halves));
  if (opponent != "rushers" && opponent != "freiburg" && opponent != "none") {
    fail(fmt::format("unknown opponent '{}'; known: rushers, freiburg, none", opponent));
  }
  if (field != "2001" && field != "2002") {
    fail(fmt::format("unknown field '{}'; known: 2001, 2002", field));
  }
  if (localization != "LineLocalization" && localization != "MonteCarloLocalization") {
    fail(fmt::format("unknown localization '{}'; known: LineLocalization, MonteCarloLocalization",
                     localization));
  }
  if (!(rusher_speed > 0.0 && rusher_speed <= 3.0)) {
    fail(fmt::format("rusher speed must be in (0, 3] m/s, not {}", rusher_speed));
  }
  if (rusher_perception != "camera" && rusher_perception != "omniscient") {
    fail(fmt::format("unknown rusher perception '{}'; known: camera, omniscient",
                     rusher_perception));
  }
  if (!(rusher_camera_fov_deg > 0.0 && rusher_camera_fov_deg <= 360.0)) {
    fail(fmt::format("rusher camera field of view must be in (0, 360] degrees, not {}",
                     rusher_camera_fov_deg));
  }
  if (!(rusher_camera_range > 0.0 && rusher_camera_range <= 20.0)) {
    fail(fmt::format("rusher camera range must be in (0, 20] m, not {}", rusher_camera_range));
  }
  if (plan_iterations < 0 || plan_iterations > 100000) {
    fail(fmt::format("plan iterations must be in [0, 100000], not {}", plan_iterations));
  }
}

// One CS Freiburg team in the world: its robots (goalkeeper first), its own bus and host (its
// messages are its own), and the field frame its players work in — the world's for the own
// team, mirrored for a second CS Freiburg team, which defends +x while its stack assumes its
// own goal at −x (csf/sim/field_frame.hpp).
struct FreiburgTeam {
  sim::Team side = sim::Team::own;
  model::TeamId team = 0;  // the team field of its addresses
  std::string prefix;      // of its robots' names
  int first_robot = 0;     // the world index of its goalkeeper; field players follow
  sim::FieldFrame frame;
  std::optional<InProcessBus> bus;
  std::optional<sim::TeamHost> host;
  sim::HostCycle last;
  std::vector<PlayerView> views;
};

struct Match::Impl {
  MatchOptions options;
  ComponentRegistry registry;
  std::optional<sim::World> world;
  std::optional<sim::SensorSuite> sensors;
  std::optional<sim::SensorSuite> rusher_cameras;  // the rushers' own camera model
  FreiburgTeam own;
  std::optional<FreiburgTeam> second;  // opponent "freiburg"
  std::optional<sim::Referee> referee;
  std::vector<int> opponents;  // robot indices of Team::opponent (rushers or the second team)
  std::optional<Rushers> rusher_team;  // their controller, with --opponent rushers
  Eigen::Vector2d ball_at_sensing = Eigen::Vector2d::Zero();
  std::vector<model::Pose2D> opponents_at_sensing;
  std::vector<sim::RefereeEvent> new_events;
  std::uint64_t failures = 0;
  std::vector<std::string> first_failures;

  void build();
  void add_robots(sim::WorldConfig& config, FreiburgTeam& team) const;
  void add_players(FreiburgTeam& team, std::uint64_t bus_seed, const dsl::Network& field_network,
                   const dsl::Network& keeper_network);
  PlayerSetup field_setup(int robot, int shirt, const model::Pose2D& start,
                          const dsl::Network& network, const std::filesystem::path& file) const;
  void count_failures(const sim::HostCycle& cycle);
  void observe_players(FreiburgTeam& team, const std::vector<model::Pose2D>& sensed) const;
};

Match::Match(MatchOptions options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  impl_->options = std::move(options);
  impl_->build();
}

Match::~Match() = default;

void Match::Impl::build() {
  // OMPL's random numbers are process-wide (shared by every plugin's planner) and take a seed
  // only before the first sampling run: the first match of a process is repeatable on the same
  // machine (the planners' time budgets still depend on its speed).
  planning::seed_sampling(options.seed);
  for (const auto& e : registry.load_all(plugin_search_path(options.plugin_dirs))) {
    throw Error(e.code, "plugin refused: " + e.message);
  }
  sim::WorldConfig config;
  config.field = sim::Field::of_rules(options.field);
  own.prefix = "freiburg";
  add_robots(config, own);
  if (options.opponent == "rushers") {
    for (int i = 0; i < kTeamSize; ++i) {
      opponents.push_back(static_cast<int>(config.robots.size()));
      sim::RobotConfig r;
      r.name = fmt::format("rusher-{}", i + 1);
      r.team = sim::Team::opponent;
      r.drive = sim::Drive::omnidirectional;
      r.limits.max_speed = options.rusher_speed;
      r.pose = {1.0 + 0.8 * i, 1.8, std::numbers::pi};
      config.robots.push_back(r);
    }
  } else if (options.opponent == "freiburg") {
    FreiburgTeam& b = second.emplace();
    b.side = sim::Team::opponent;
    b.team = 1;
    b.prefix = "freiburg-b";
    b.frame = sim::FieldFrame::mirrored();
    add_robots(config, b);
    for (int i = 0; i < kTeamSize; ++i) opponents.push_back(b.first_robot + i);
  }
  world.emplace(config);
  sim::RefereeConfig rules;
  rules.half_duration_s = options.half_seconds;
  rules.halves = options.halves;
  rules.goalkeepers = {own.first_robot};
  if (!opponents.empty()) rules.goalkeepers.push_back(opponents.front());
  referee.emplace(*world, rules);
  referee->kick_off(sim::Team::own);  // places every robot: the starts the filters begin from

  sim::SensorConfig sensing;
  sensing.mounts = {sim::kGoalkeeperMount};  // robot 0
  if (second) {
    sensing.mounts.resize(static_cast<std::size_t>(second->first_robot) + 1, sensing.default_mount);
    sensing.mounts.back() = sim::kGoalkeeperMount;
  }
  sensors.emplace(*world, sensing, options.seed);
  if (options.opponent == "rushers") {
    RusherConfig rc;
    rc.speed = options.rusher_speed;
    rc.charge = options.rusher_charge;
    rc.perception = options.rusher_perception == "omniscient" ? RusherPerception::omniscient
                                                              : RusherPerception::camera;
    sim::SensorConfig cameras;
    cameras.ball.fov = options.rusher_camera_fov_deg * std::numbers::pi / 180.0;
    cameras.ball.max_range = options.rusher_camera_range;
    rusher_cameras.emplace(*world, cameras, options.seed ^ 0x5275736865727321ULL);  // "Rushers!"
    rusher_team.emplace(opponents, rc, &*rusher_cameras);
  }

  const auto field_network = compile(options.networks / "field_player.ebn");
  const auto keeper_network = compile(options.networks / "goalkeeper.ebn");
  add_players(own, options.seed, *field_network, *keeper_network);
  // Another seed for the second team's channel: its losses are not a copy of the own team's.
  if (second) {
    add_players(*second, options.seed ^ 0x9E3779B97F4A7C15ULL, *field_network, *keeper_network);
  }
}

void Match::Impl::add_robots(sim::WorldConfig& config, FreiburgTeam& team) const {
  team.first_robot = static_cast<int>(config.robots.size());
  for (int i = 0; i < kTeamSize; ++i) {
    sim::RobotConfig r;
    r.name = i == 0 ? team.prefix + "-keeper" : fmt::format("{}-{}", team.prefix, i + 1);
    r.team = team.side;
    if (i == 0) r.limits.max_speed = 1.5;  // the keeper's intercept (skills_goalkeeper.md)
    // Anywhere free (the kick-off places them), in the team's own half.
    r.pose = team.frame.to_world(model::Pose2D{-1.0 - 0.8 * i, -1.8, 0.0});
    config.robots.push_back(r);
  }
}

void Match::Impl::add_players(FreiburgTeam& team, std::uint64_t bus_seed,
                              const dsl::Network& field_network,
                              const dsl::Network& keeper_network) {
  team.bus.emplace(bus_seed);
  team.host.emplace(*world, *sensors, *team.bus, registry, team.frame);
  const std::filesystem::path field_file = options.networks / "field_player.ebn";
  const std::filesystem::path keeper_file = options.networks / "goalkeeper.ebn";
  for (int i = 0; i < kTeamSize; ++i) {
    const bool keeper = i == 0;
    const int robot = team.first_robot + i;
    // The kick-off pose as the player knows it: in its own field frame.
    const model::Pose2D start = team.frame.to_player(world->robot(robot).pose);
    team.host->add_robot_player(
        robot, {team.team, static_cast<model::PlayerId>(i + 1)},
        field_setup(robot, i + 1, start, keeper ? keeper_network : field_network,
                    keeper ? keeper_file : field_file));
  }
  PlayerSetup integration;
  integration.name =
      team.prefix == "freiburg" ? "global-integration" : team.prefix + "-global-integration";
  integration.components = {ComponentConfig{"GlobalIntegration", {}}};
  team.host->add_offfield_player({team.team, model::kGlobalIntegrator}, integration);
}

// `robot` is the world's index (its name, its localization's seed), `shirt` the shirt number;
// `start` is the kick-off pose in the player's own field frame.
PlayerSetup Match::Impl::field_setup(int robot, int shirt, const model::Pose2D& start,
                                     const dsl::Network& network,
                                     const std::filesystem::path& file) const {
  const std::int64_t number = shirt;
  const bool keeper = shirt == 1;
  PlayerSetup setup;
  setup.name = world->robot_config(robot).name;
  const ParameterValue field = options.field;
  std::vector<RawParameter> role_utilities{param("player", number), param("watch", options.watch)};
  if (!options.fields.empty()) role_utilities.push_back(param("fields", options.fields.string()));
  setup.components = {
      {"SimLaser", {}},
      {"SimBallSensor", {}},
      {"SimOdometry", {}},
      {"SimGoalSensor", {}},
      {options.localization,
       {param("field", field), param("start_x", start.x), param("start_y", start.y),
        param("start_theta", start.theta),
        param("seed", static_cast<std::int64_t>(options.seed % 1000000) * 10 + robot + 1)}},
      {"PlayerExtraction", {param("field", field)}},
      // The ball memory judges whether a lost ball should be in view: the camera as simulated.
      {"LocalWorldModel",
       {param("player", number), param("camera_mount", sensors->mount(robot).theta),
        param("camera_fov", sensors->config().ball.fov),
        param("camera_range", sensors->config().ball.max_range),
        // The goalkeeper does without the ball memory: with it, it held its line for a ball
        // remembered at a post or in a corner instead of searching from the goal centre, and
        // conceded 258 goals instead of 215 in 20 matches against the rushers (docs/match.md).
        param("ball_memory_s", keeper ? 0.0 : 8.0)}},
      {"ObservationReporter", {}},
      {"CompetenceFallback", {param("player", number)}},
      {"RoleUtilities", role_utilities},
      {"RoleNegotiation", {}},
      {"PathSharing", {}},
      {"SoccerInputs",
       {param("field", field), param("bump_defense", options.bump_defense_on()),
        param("opponent_heading_tactics", options.heading_tactics())}},
      {"ActionSelection", {param("network", file.string()), param("watch", options.watch)}},
  };
  // One skill instance per module; the rules variant goes to every skill that has a `field`,
  // the planner's iteration bound to every one that plans (unless the network sets them).
  setup.skills = dsl::skill_instances(network);
  std::vector<RawParameter> commons{param("field", field)};
  if (options.plan_iterations > 0) {  // 0 leaves the skills' default, the time budget
    commons.push_back(param("plan_iterations", std::int64_t{options.plan_iterations}));
  }
  for (auto& s : setup.skills) {
    const ComponentType* type = registry.find(s.type);
    if (type == nullptr) continue;
    for (const RawParameter& common : commons) {
      if (type->spec.find_parameter(common.name) == nullptr) continue;
      const bool given = std::any_of(s.parameters.begin(), s.parameters.end(),
                                     [&](const RawParameter& p) { return p.name == common.name; });
      if (!given) s.parameters.push_back(common);
    }
  }
  return setup;
}

bool Match::step() {
  Impl& m = *impl_;
  if (m.referee->finished()) return false;
  // The opponents act on the world as it is now; the own players sense it in run_cycle().
  if (m.rusher_team) {
    const auto commands = m.rusher_team->commands(*m.world);
    const std::vector<int>& robots = m.rusher_team->robots();
    for (std::size_t k = 0; k < robots.size(); ++k) m.world->set_command(robots[k], commands[k]);
  }
  std::vector<model::Pose2D> sensed;
  for (int r = 0; r < m.world->robot_count(); ++r) sensed.push_back(m.world->robot(r).pose);
  const sim::BallState b = m.world->ball();
  m.ball_at_sensing = {b.x, b.y};
  m.opponents_at_sensing.clear();
  for (int r : m.opponents) m.opponents_at_sensing.push_back(sensed[static_cast<std::size_t>(r)]);
  // What the referee box tells each team (csf/model/game_state.hpp): a kick-off is known to
  // the players in the cycle of the whistle.
  m.own.host->set_game_state(m.referee->game_state(m.own.side));
  if (m.second) m.second->host->set_game_state(m.referee->game_state(m.second->side));
  // Both teams sense the same world and command their robots; then one physics step.
  m.own.last = m.own.host->run_cycle();
  if (m.second) m.second->last = m.second->host->run_cycle();
  m.world->step_cycle();
  m.count_failures(m.own.last);
  if (m.second) m.count_failures(m.second->last);
  m.referee->observe();
  m.new_events = m.referee->take_new_events();
  m.observe_players(m.own, sensed);
  if (m.second) m.observe_players(*m.second, sensed);
  return !m.referee->finished();
}

void Match::Impl::count_failures(const sim::HostCycle& cycle) {
  for (const auto& f : cycle.failures()) {
    if (first_failures.size() < 20) first_failures.push_back(f);
    ++failures;
  }
}

void Match::Impl::observe_players(FreiburgTeam& team,
                                  const std::vector<model::Pose2D>& sensed) const {
  team.views.resize(kTeamSize);
  for (int i = 0; i < kTeamSize; ++i) {
    PlayerView& v = team.views[static_cast<std::size_t>(i)];
    const Blackboard& board =
        team.host->player({team.team, static_cast<model::PlayerId>(i + 1)}).blackboard();
    v.number = i + 1;
    v.truth = sensed[static_cast<std::size_t>(team.first_robot + i)];
    // The world model is in the team's frame; the view is in the world's, beside the truth.
    const auto& wm = board.get<model::WorldModel>();
    v.believed = team.frame.to_world(wm.self.pose());
    v.localized = wm.localized;
    v.ball.reset();
    if (wm.ball) v.ball = team.frame.to_world(Eigen::Vector2d(wm.ball->track.position()));
    const auto& role = board.get<model::RoleState>();
    v.role = std::string(model::to_string(role.role));
    v.utility = role.utility;
    const auto& action = board.get<model::ActionState>();
    v.module = action.module;
    v.activation = action.activation;
  }
}

bool Match::finished() const {
  return impl_->referee->finished();
}
double Match::time() const {
  return impl_->world->time();
}
std::uint64_t Match::cycle() const {
  return impl_->own.host->cycles();
}
sim::Score Match::score() const {
  return impl_->referee->score();
}
int Match::half() const {
  return impl_->referee->half();
}
const sim::HostCycle& Match::last_cycle() const {
  return impl_->own.last;
}
const std::vector<PlayerView>& Match::players() const {
  return impl_->own.views;
}
const std::vector<PlayerView>& Match::opponent_players() const {
  static const std::vector<PlayerView> none;
  return impl_->second ? impl_->second->views : none;
}
Eigen::Vector2d Match::true_ball() const {
  return impl_->ball_at_sensing;
}
std::vector<model::Pose2D> Match::true_opponents() const {
  return impl_->opponents_at_sensing;
}
const std::vector<sim::RefereeEvent>& Match::events() const {
  return impl_->referee->events();
}
const std::vector<sim::RefereeEvent>& Match::new_events() const {
  return impl_->new_events;
}
std::uint64_t Match::failures() const {
  return impl_->failures;
}
const std::vector<std::string>& Match::first_failures() const {
  return impl_->first_failures;
}
const MatchOptions& Match::options() const {
  return impl_->options;
}

std::optional<Eigen::Vector2d> Match::global_ball() const {
  const auto& board = impl_->own.host->player({0, model::kGlobalIntegrator}).blackboard();
  const auto& global = board.get<model::GlobalModel>();
  if (!global.ball) return std::nullopt;
  return global.ball->position();
}

BallFilterCounts Match::ball_filter() const {
  const auto& board = impl_->own.host->player({0, model::kGlobalIntegrator}).blackboard();
  const auto& status = board.get<global_integration::GlobalIntegrationStatus>();
  return {static_cast<std::uint64_t>(status.ball.sightings),
          static_cast<std::uint64_t>(status.ball.rejected)};
}

std::vector<ComponentTiming> Match::timings(int number) const {
  return impl_->own.host->player({0, static_cast<model::PlayerId>(number)}).timings();
}

}  // namespace csf::match
