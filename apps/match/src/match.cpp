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
#include <csf/model/all.hpp>
#include <csf/planning/planner.hpp>
#include <csf/plugin_loader.hpp>
#include <csf/registry.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>
#include <csf/transport.hpp>

#include "rushers.hpp"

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
  if (opponent != "rushers" && opponent != "none") {
    fail(fmt::format("unknown opponent '{}'; known: rushers, none", opponent));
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
}

struct Match::Impl {
  MatchOptions options;
  ComponentRegistry registry;
  std::optional<sim::World> world;
  std::optional<sim::SensorSuite> sensors;
  std::optional<InProcessBus> bus;
  std::optional<sim::TeamHost> host;
  std::optional<sim::Referee> referee;
  std::vector<int> rushers;  // robot indices
  RusherConfig rusher_config;
  sim::HostCycle last;
  std::vector<PlayerView> views;
  Eigen::Vector2d ball_at_sensing = Eigen::Vector2d::Zero();
  std::vector<model::Pose2D> opponents_at_sensing;
  std::vector<sim::RefereeEvent> new_events;
  std::uint64_t failures = 0;
  std::vector<std::string> first_failures;

  void build();
  PlayerSetup field_setup(int robot, const model::Pose2D& start, const dsl::Network& network,
                          const std::filesystem::path& file) const;
  void observe_players(const std::vector<model::Pose2D>& sensed);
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
  for (int i = 0; i < kTeamSize; ++i) {
    sim::RobotConfig r;
    r.name = i == 0 ? "freiburg-keeper" : fmt::format("freiburg-{}", i + 1);
    r.team = sim::Team::own;
    if (i == 0) r.limits.max_speed = 1.5;  // the keeper's intercept (skills_goalkeeper.md)
    r.pose = {-1.0 - 0.8 * i, -1.8, 0.0};  // anywhere free: the kick-off places them
    config.robots.push_back(r);
  }
  if (options.opponent == "rushers") {
    for (int i = 0; i < kTeamSize; ++i) {
      sim::RobotConfig r;
      r.name = fmt::format("rusher-{}", i + 1);
      r.team = sim::Team::opponent;
      r.drive = sim::Drive::omnidirectional;
      r.limits.max_speed = options.rusher_speed;
      r.pose = {1.0 + 0.8 * i, 1.8, std::numbers::pi};
      rushers.push_back(static_cast<int>(config.robots.size()));
      config.robots.push_back(r);
    }
  }
  rusher_config.speed = options.rusher_speed;
  world.emplace(config);
  sim::RefereeConfig rules;
  rules.half_duration_s = options.half_seconds;
  rules.halves = options.halves;
  rules.goalkeepers = {0};
  if (!rushers.empty()) rules.goalkeepers.push_back(rushers.front());
  referee.emplace(*world, rules);
  referee->kick_off(sim::Team::own);  // places every robot: the starts the filters begin from

  sim::SensorConfig sensing;
  sensing.mounts = {sim::kGoalkeeperMount};  // robot 0
  sensors.emplace(*world, sensing, options.seed);
  bus.emplace(options.seed);
  host.emplace(*world, *sensors, *bus, registry);

  const std::filesystem::path field_file = options.networks / "field_player.ebn";
  const std::filesystem::path keeper_file = options.networks / "goalkeeper.ebn";
  const auto field_network = compile(field_file);
  const auto keeper_network = compile(keeper_file);
  for (int i = 0; i < kTeamSize; ++i) {
    const bool keeper = i == 0;
    host->add_robot_player(
        i, {0, static_cast<model::PlayerId>(i + 1)},
        field_setup(i, world->robot(i).pose, keeper ? *keeper_network : *field_network,
                    keeper ? keeper_file : field_file));
  }
  PlayerSetup integration;
  integration.name = "global-integration";
  integration.components = {ComponentConfig{"GlobalIntegration", {}}};
  host->add_offfield_player({0, model::kGlobalIntegrator}, integration);
}

PlayerSetup Match::Impl::field_setup(int robot, const model::Pose2D& start,
                                     const dsl::Network& network,
                                     const std::filesystem::path& file) const {
  const std::int64_t number = robot + 1;
  PlayerSetup setup;
  setup.name = world->robot_config(robot).name;
  const ParameterValue field = options.field;
  setup.components = {
      {"SimLaser", {}},
      {"SimBallSensor", {}},
      {"SimOdometry", {}},
      {"SimGoalSensor", {}},
      {options.localization,
       {param("field", field), param("start_x", start.x), param("start_y", start.y),
        param("start_theta", start.theta),
        param("seed", static_cast<std::int64_t>(options.seed % 1000000) * 10 + number)}},
      {"PlayerExtraction", {param("field", field)}},
      {"LocalWorldModel", {param("player", number)}},
      {"ObservationReporter", {}},
      {"CompetenceFallback", {param("player", number)}},
      {"RoleUtilities", {param("player", number)}},
      {"RoleNegotiation", {}},
      {"PathSharing", {}},
      {"SoccerInputs", {param("field", field), param("bump_defense", options.bump_defense)}},
      {"ActionSelection", {param("network", file.string()), param("watch", options.watch)}},
  };
  // One skill instance per module; the rules variant goes to every skill that has a `field`.
  setup.skills = dsl::skill_instances(network);
  for (auto& s : setup.skills) {
    const ComponentType* type = registry.find(s.type);
    if (type == nullptr || type->spec.find_parameter("field") == nullptr) continue;
    const bool given = std::any_of(s.parameters.begin(), s.parameters.end(),
                                   [](const RawParameter& p) { return p.name == "field"; });
    if (!given) s.parameters.push_back(param("field", field));
  }
  return setup;
}

bool Match::step() {
  Impl& m = *impl_;
  if (m.referee->finished()) return false;
  // The opponents act on the world as it is now; the own players sense it in host.step().
  const auto commands = rusher_commands(*m.world, m.rushers, m.rusher_config);
  for (std::size_t k = 0; k < m.rushers.size(); ++k)
    m.world->set_command(m.rushers[k], commands[k]);
  std::vector<model::Pose2D> sensed;
  for (int i = 0; i < kTeamSize; ++i) sensed.push_back(m.world->robot(i).pose);
  const sim::BallState b = m.world->ball();
  m.ball_at_sensing = {b.x, b.y};
  m.opponents_at_sensing.clear();
  for (int r : m.rushers) m.opponents_at_sensing.push_back(m.world->robot(r).pose);
  m.last = m.host->step();
  for (const auto& f : m.last.failures()) {
    if (m.first_failures.size() < 20) m.first_failures.push_back(f);
    ++m.failures;
  }
  m.referee->observe();
  m.new_events = m.referee->take_new_events();
  m.observe_players(sensed);
  return !m.referee->finished();
}

void Match::Impl::observe_players(const std::vector<model::Pose2D>& sensed) {
  views.resize(kTeamSize);
  for (int i = 0; i < kTeamSize; ++i) {
    PlayerView& v = views[static_cast<std::size_t>(i)];
    const Blackboard& board = host->player({0, static_cast<model::PlayerId>(i + 1)}).blackboard();
    v.number = i + 1;
    v.truth = sensed[static_cast<std::size_t>(i)];
    const auto& wm = board.get<model::WorldModel>();
    v.believed = wm.self.pose();
    v.localized = wm.localized;
    v.ball.reset();
    if (wm.ball) v.ball = wm.ball->track.position();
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
  return impl_->host->cycles();
}
sim::Score Match::score() const {
  return impl_->referee->score();
}
int Match::half() const {
  return impl_->referee->half();
}
const sim::HostCycle& Match::last_cycle() const {
  return impl_->last;
}
const std::vector<PlayerView>& Match::players() const {
  return impl_->views;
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
  const auto& board = impl_->host->player({0, model::kGlobalIntegrator}).blackboard();
  const auto& global = board.get<model::GlobalModel>();
  if (!global.ball) return std::nullopt;
  return global.ball->position();
}

BallFilterCounts Match::ball_filter() const {
  const auto& board = impl_->host->player({0, model::kGlobalIntegrator}).blackboard();
  const auto& status = board.get<global_integration::GlobalIntegrationStatus>();
  return {static_cast<std::uint64_t>(status.ball.sightings),
          static_cast<std::uint64_t>(status.ball.rejected)};
}

std::vector<ComponentTiming> Match::timings(int number) const {
  return impl_->host->player({0, static_cast<model::PlayerId>(number)}).timings();
}

}  // namespace csf::match
