// The whole perception stack of section III, as a match runs it: four CS Freiburg robots, each a
// kernel player made of the plugins a user gets (simulated sensors, localization, player
// extraction, local world model, observation reporter) plus a patrolling test component that
// steers by the robot's OWN localization, four opponents driving around, and the global sensor
// integration as an off-field player, all talking through the simulated channel (TeamHost).
// Measured against the simulator's ground truth over a simulated minute:
//  - localization error (paper: about 2 cm and 1° on the walled field; poles and MCL reported),
//  - fused ball error against the best single robot's own ball error,
//  - the share of ball sightings the Markov grid rejects in normal play (paper: 0.8 %),
//  - teammate/opponent identity in every robot's world model,
//  - and that no component ever fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <csf/component.hpp>
#include <csf/error.hpp>
#include <csf/global_integration/status.hpp>
#include <csf/model/all.hpp>
#include <csf/registry.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/team_host.hpp>
#include <csf/sim/world.hpp>
#include <csf/transport.hpp>

namespace {

using csf::ComponentConfig;
using csf::PlayerSetup;
using csf::RawParameter;
using csf::model::normalize_angle;
using csf::model::Pose2D;

constexpr double kPi = std::numbers::pi;

// Drives a loop of waypoints by the robot's own localization (a test component: the skills come
// with the next issue). Parameter `route` picks one of four loops.
class Patrol : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("Patrol", csf::ComponentKind::strategy)
        .summary("Drives a loop of waypoints by the localized pose (test component)")
        .parameter(csf::ParameterSpec::integer("route", 0, "which loop").range(0, 3))
        .requires_<csf::model::SelfLocalization>()
        .provides<csf::model::MotionCommand>();
  }
  void configure(const csf::Parameters& p) override {
    static const std::vector<std::vector<Eigen::Vector2d>> routes = {
        {{-3.0, -1.5}, {-1.0, -1.5}, {-1.0, 1.5}, {-3.0, 1.5}},
        {{-0.5, 1.8}, {2.5, 1.8}, {2.5, 0.2}, {-0.5, 0.2}},
        {{0.5, -0.3}, {3.5, -0.3}, {3.5, -2.0}, {0.5, -2.0}},
        {{-3.8, 0.0}, {-2.0, 1.0}, {0.0, 0.0}, {-2.0, -1.0}}};
    route_ = routes.at(static_cast<std::size_t>(p.integer("route")));
  }
  void tick(csf::Context& ctx) override {
    const auto& loc = ctx.read<csf::model::SelfLocalization>();
    auto& command = ctx.write<csf::model::MotionCommand>();
    if (!loc.localized) return;  // stand still until localized
    const Eigen::Vector2d to = route_[next_] - loc.pose.position();
    if (to.norm() < 0.3) next_ = (next_ + 1) % route_.size();
    const double error = normalize_angle(std::atan2(to.y(), to.x()) - loc.pose.theta);
    command.omega = std::clamp(2.0 * error, -2.0, 2.0);
    command.v = std::abs(error) < 0.8 ? 0.8 * std::cos(error) : 0.0;
  }

 private:
  std::vector<Eigen::Vector2d> route_;
  std::size_t next_ = 0;
};
CSF_COMPONENT(Patrol);

RawParameter real(std::string name, double v) {
  return {std::move(name), v, {}};
}
RawParameter integer(std::string name, std::int64_t v) {
  return {std::move(name), v, {}};
}
RawParameter text(std::string name, std::string v) {
  return {std::move(name), std::move(v), {}};
}

struct Variant {
  const char* name;
  csf::sim::Field field;
  const char* localization;  // component
  bool strategy = false;     // also run the strategy plugin (roles of section IV-B)
};

struct Errors {
  double position_sum = 0.0, heading_sum = 0.0, position_max = 0.0;
  long samples = 0;
  long off = 0;  // samples more than 0.25 m off: the robot is lost
  double off_share() const { return samples ? static_cast<double>(off) / samples : NAN; }
  double mean_position() const { return samples ? position_sum / samples : NAN; }
  double mean_heading_deg() const { return samples ? heading_sum / samples * 180 / kPi : NAN; }
};

struct StackResult {
  std::vector<Errors> localization;  // per own robot
  Errors all_localization;
  double fused_ball_error = NAN;            // mean, over cycles with a fused ball
  std::vector<double> own_ball_error;       // per own robot: mean over its own sightings
  std::vector<double> fused_when_own_sees;  // per own robot: the fused ball at those moments
  double rejected_share = NAN;
  long sightings = 0;
  long identity_checks = 0, identity_wrong = 0;
  long failures = 0;
  std::string first_failure;
  long role_cycles = 0, roles_unique = 0, keeper_kept = 0;  // with the strategy plugin
};

const std::vector<Pose2D> kStarts = {
    {-3.0, -1.5, 0.0}, {-0.5, 1.8, 0.0}, {0.5, -0.3, 0.0}, {-3.8, 0.0, 0.5}};

StackResult run_stack(const Variant& variant, double seconds, std::uint64_t seed) {
  csf::sim::WorldConfig config;
  config.field = variant.field;
  for (int i = 0; i < 4; ++i) {
    csf::sim::RobotConfig r;
    r.name = "own-" + std::to_string(i + 1);
    r.team = csf::sim::Team::own;
    r.pose = kStarts[static_cast<std::size_t>(i)];
    config.robots.push_back(r);
  }
  const std::vector<Pose2D> opponents = {
      {2.0, 1.0, kPi}, {1.0, -1.0, 2.0}, {3.0, 0.0, kPi}, {-1.5, 0.5, -1.0}};
  for (int i = 0; i < 4; ++i) {
    csf::sim::RobotConfig r;
    r.name = "opp-" + std::to_string(i + 1);
    r.team = csf::sim::Team::opponent;
    r.pose = opponents[static_cast<std::size_t>(i)];
    config.robots.push_back(r);
  }
  config.ball_position = {0.5, 0.8};
  csf::sim::World world(config);
  csf::sim::SensorSuite sensors(world, {}, seed);
  csf::InProcessBus bus(seed);

  csf::ComponentRegistry registry;
  const auto refused = registry.load_all({CSF_BUILD_PLUGIN_DIR});
  for (const auto& e : refused) ADD_FAILURE() << "plugin refused: " << e.message;
  registry.add_builtin<Patrol>();

  const std::string field = variant.field.boundary == csf::sim::Boundary::poles ? "2002" : "2001";
  csf::sim::TeamHost host(world, sensors, bus, registry);
  for (int i = 0; i < 4; ++i) {
    const Pose2D& s = kStarts[static_cast<std::size_t>(i)];
    PlayerSetup setup;
    setup.name = "own-" + std::to_string(i + 1);
    setup.components = {
        ComponentConfig{"SimLaser", {}},
        ComponentConfig{"SimBallSensor", {}},
        ComponentConfig{"SimOdometry", {}},
        ComponentConfig{"SimGoalSensor", {}},
        ComponentConfig{
            variant.localization,
            {text("field", field), real("start_x", s.x), real("start_y", s.y),
             real("start_theta", s.theta), integer("seed", static_cast<std::int64_t>(seed) + i)}},
        ComponentConfig{"PlayerExtraction", {text("field", field)}},
        ComponentConfig{"LocalWorldModel", {integer("player", i + 1)}},
        ComponentConfig{"ObservationReporter", {}},
        ComponentConfig{"Patrol", {integer("route", i)}},
    };
    if (variant.strategy) {
      const auto player = integer("player", i + 1);
      setup.components.push_back(ComponentConfig{"CompetenceFallback", {player}});
      setup.components.push_back(ComponentConfig{"RoleUtilities", {player}});
      setup.components.push_back(ComponentConfig{"RoleNegotiation", {}});
    }
    host.add_robot_player(i, {0, static_cast<csf::model::PlayerId>(i + 1)}, setup);
  }
  PlayerSetup integration;
  integration.name = "global-integration";
  integration.components = {ComponentConfig{"GlobalIntegration", {}}};
  auto& global = host.add_offfield_player({0, csf::model::kGlobalIntegrator}, integration);

  StackResult result;
  result.localization.resize(4);
  std::vector<double> own_ball_sum(4, 0.0);
  std::vector<long> own_ball_n(4, 0);
  std::vector<double> fused_on_own_sum(4, 0.0);
  std::vector<long> fused_on_own_n(4, 0);
  int last_seen = -100;
  double fused_sum = 0.0;
  long fused_n = 0;
  const int cycles = static_cast<int>(std::lround(seconds * 10));
  for (int k = 0; k < cycles; ++k) {
    // Opponents wander: a turn rate that changes every 3 s; the ball gets a kick every 6 s.
    for (int o = 4; o < 8; ++o) {
      const double phase = static_cast<double>((k / 30 + o) % 4);
      world.set_command(o, {.v = 0.5, .omega = (phase - 1.5) * 0.5});
    }
    if (k % 60 == 30) {
      const auto b = world.ball();
      const double a = 0.7 * static_cast<double>(k / 60) + 1.0;
      try {
        world.place_ball(std::clamp(b.x, -3.5, 3.5), std::clamp(b.y, -2.0, 2.0), 1.5 * std::cos(a),
                         1.5 * std::sin(a));
      } catch (const csf::Error&) {
        // The clamped spot is inside a robot: no kick this time.
      }
    }
    // The players sense the world as it is before this cycle's physics step: that is the
    // pose their estimates are of.
    std::vector<Pose2D> sensed(4);
    for (int i = 0; i < 4; ++i) sensed[static_cast<std::size_t>(i)] = world.robot(i).pose;
    const auto ball = world.ball();
    const auto cycle = host.step();
    for (const auto& f : cycle.failures()) {
      if (result.failures++ == 0) result.first_failure = f;
    }
    if (k < 10) continue;  // the first second: filters settle
    const Eigen::Vector2d true_ball(ball.x, ball.y);
    for (int i = 0; i < 4; ++i) {
      auto& player = host.player({0, static_cast<csf::model::PlayerId>(i + 1)});
      const auto& loc = player.blackboard().get<csf::model::SelfLocalization>();
      const auto truth = sensed[static_cast<std::size_t>(i)];
      const double dp = (loc.pose.position() - truth.position()).norm();
      const double dh = std::abs(normalize_angle(loc.pose.theta - truth.theta));
      for (Errors* e :
           {&result.localization[static_cast<std::size_t>(i)], &result.all_localization}) {
        e->position_sum += dp;
        e->heading_sum += dh;
        e->position_max = std::max(e->position_max, dp);
        e->off += dp > 0.25;
        ++e->samples;
      }
      const auto& wm = player.blackboard().get<csf::model::WorldModel>();
      const auto& percept = player.blackboard().get<csf::model::BallPercept>();
      if (percept.seen && wm.ball && wm.ball->source == csf::model::Source::local) {
        own_ball_sum[static_cast<std::size_t>(i)] += (wm.ball->track.position() - true_ball).norm();
        ++own_ball_n[static_cast<std::size_t>(i)];
        // The global model at the same moments, as this robot receives it (its last message).
        const auto& g = global.blackboard().get<csf::model::GlobalModel>();
        if (g.ball) {
          fused_on_own_sum[static_cast<std::size_t>(i)] += (g.ball->position() - true_ball).norm();
          ++fused_on_own_n[static_cast<std::size_t>(i)];
        }
      }
      // Identity: every player this robot locates near a true robot has that robot's team.
      if (k % 10 == 0 && k > 50) {
        for (const auto* list : {&wm.teammates, &wm.opponents}) {
          for (const auto& p : *list) {
            if (p.track.identity != csf::model::ObjectIdentity::teammate &&
                p.track.identity != csf::model::ObjectIdentity::opponent) {
              continue;
            }
            int nearest = -1;
            double best = 0.5;
            for (int r = 0; r < 8; ++r) {
              const double d = (world.robot(r).pose.position() - p.track.position()).norm();
              if (d < best) best = d, nearest = r;
            }
            if (nearest < 0) continue;
            ++result.identity_checks;
            const bool teammate = p.track.identity == csf::model::ObjectIdentity::teammate;
            if (teammate != (nearest < 4)) ++result.identity_wrong;
          }
        }
      }
    }
    // Roles (strategy variant): the field players' roles distinct, the keeper's never changed.
    if (variant.strategy) {
      std::vector<csf::model::Role> roles;
      for (int i = 0; i < 4; ++i) {
        roles.push_back(host.player({0, static_cast<csf::model::PlayerId>(i + 1)})
                            .blackboard()
                            .get<csf::model::RoleState>()
                            .role);
      }
      ++result.role_cycles;
      result.keeper_kept += roles[0] == csf::model::Role::goalkeeper;
      const bool distinct = roles[1] != roles[2] && roles[2] != roles[3] && roles[1] != roles[3];
      const bool assigned = std::none_of(roles.begin() + 1, roles.end(), [](auto r) {
        return r == csf::model::Role::none || r == csf::model::Role::goalkeeper;
      });
      result.roles_unique += distinct && assigned;
    }
    // The fused ball is judged while someone sees the ball (in this cycle or the last two: the
    // global model integrates the observations a cycle late); a ball nobody has seen for a while
    // is only a prediction, and a single robot's error is not counted then either.
    bool seen_now = false;
    for (int i = 0; i < 4; ++i) {
      seen_now = seen_now || host.player({0, static_cast<csf::model::PlayerId>(i + 1)})
                                 .blackboard()
                                 .get<csf::model::BallPercept>()
                                 .seen;
    }
    last_seen = seen_now ? k : last_seen;
    const auto& model = global.blackboard().get<csf::model::GlobalModel>();
    if (model.ball && k - last_seen <= 2) {
      fused_sum += (model.ball->position() - true_ball).norm();
      ++fused_n;
    }
  }
  const auto& status = global.blackboard().get<csf::global_integration::GlobalIntegrationStatus>();
  result.rejected_share = status.rejected_share();
  result.sightings = status.ball.sightings;
  result.fused_ball_error = fused_n ? fused_sum / fused_n : NAN;
  for (int i = 0; i < 4; ++i) {
    const auto n = fused_on_own_n[static_cast<std::size_t>(i)];
    result.fused_when_own_sees.push_back(n ? fused_on_own_sum[static_cast<std::size_t>(i)] / n
                                           : NAN);
    result.own_ball_error.push_back(own_ball_n[static_cast<std::size_t>(i)]
                                        ? own_ball_sum[static_cast<std::size_t>(i)] /
                                              own_ball_n[static_cast<std::size_t>(i)]
                                        : NAN);
  }
  return result;
}

void print(const char* name, const StackResult& r) {
  std::printf(
      "[%s] localization: mean %.4f m, %.3f deg, max %.3f m, %.1f %% over 0.25 m; per robot:", name,
      r.all_localization.mean_position(), r.all_localization.mean_heading_deg(),
      r.all_localization.position_max, 100 * r.all_localization.off_share());
  for (const auto& e : r.localization)
    std::printf(" %.4f m/%.2f deg", e.mean_position(), e.mean_heading_deg());
  std::printf("\n[%s] ball: fused %.3f m; own:", name, r.fused_ball_error);
  for (double e : r.own_ball_error) std::printf(" %.3f", e);
  std::printf(" m; fused at those moments:");
  for (double e : r.fused_when_own_sees) std::printf(" %.3f", e);
  std::printf(" m; rejected %.2f %% of %ld sightings; identity wrong %ld of %ld; failures %ld\n",
              100 * r.rejected_share, r.sightings, r.identity_wrong, r.identity_checks, r.failures);
}

// Errors are taken against the world as the players sensed it, before the cycle's physics
// step (comparing with the world after the step adds up to 8 cm of motion per cycle).
// Measured (seed 7): 0.4 mm / 0.01° mean, 7 mm max; fused ball 0.085 m while someone sees it;
// 0 of 321 sightings rejected; identity never wrong. The fused ball is NOT better than a robot's
// own ball at the moments that robot sees it (0.14/0.04/0.10/0.03 m against 0.10/0.03/0.07/0.05):
// the global model is a cycle older (the paper: "usually 100 - 200 ms old ... information about
// objects observed directly by the robot's sensors is more recent and more accurate"), which is
// why LocalWorldModel prefers its own ball. The synchronous comparison of the issue (fused below
// the best single robot) is tests/perception/ball_fusion_test.cpp.
TEST(PerceptionStack, WalledFieldLineLocalizationAMinuteOfPlay) {
  const auto r =
      run_stack({"2001 lines", csf::sim::Field::rules_2001(), "LineLocalization"}, 60, 7);
  print("2001 lines", r);
  EXPECT_EQ(r.failures, 0) << r.first_failure;
  // The paper's figures for the walled field: about 2 cm and 1°.
  EXPECT_LE(r.all_localization.mean_position(), 0.02);
  EXPECT_LE(r.all_localization.mean_heading_deg(), 1.0);
  EXPECT_LE(r.all_localization.position_max, 0.05);
  // The fused ball, sent to everyone, while someone sees the ball.
  EXPECT_LT(r.fused_ball_error, 0.15);
  // Normal play: few rejections (paper: 0.8 %; the simulated sensors' false balls are off here).
  EXPECT_GT(r.sightings, 200);
  EXPECT_LT(r.rejected_share, 0.02);
  // Every player a robot has an identity for is on that team.
  EXPECT_GT(r.identity_checks, 500);
  EXPECT_LE(r.identity_wrong, r.identity_checks / 100);
}

// Measured (seed 7): 1.3 mm / 0.03° mean, 8 mm max; fused ball 0.11 m; 38 of 1561 identities
// wrong (the 2002 field's goals and hall barrier give more false player clusters).
TEST(PerceptionStack, PoleFieldLineLocalizationAMinuteOfPlay) {
  const auto r =
      run_stack({"2002 lines", csf::sim::Field::rules_2002(), "LineLocalization"}, 60, 7);
  print("2002 lines", r);
  EXPECT_EQ(r.failures, 0) << r.first_failure;
  EXPECT_LE(r.all_localization.mean_position(), 0.02);
  EXPECT_LE(r.all_localization.mean_heading_deg(), 1.0);
  EXPECT_LE(r.all_localization.position_max, 0.05);
  EXPECT_LT(r.fused_ball_error, 0.2);
  EXPECT_LE(r.identity_wrong, r.identity_checks / 20);
}

// MCL in the crowded closed loop: robots steer by their own estimate, bump into each other and
// get pinned at the walls by the opponents. What it took (docs/perception_mcl.md): the map scores
// end points behind a wall face as unlikely (a robot's face near a wall otherwise fits from a
// pose inside the wall), echoes closer than 0.4 m are left out, only beams ending 1 m or further
// judge whether the robot is lost, and the scan likelihood is tempered (exponent 0.5). Measured
// (seed 7): 1.3 cm / 0.16° mean, 5 cm max; seeds 1–8: 1.0–1.4 cm mean, at most 6 cm (before:
// 0.50 m mean, robots lost for seconds). The paper's figure for its line matching is about 2 cm.
TEST(PerceptionStack, WalledFieldMonteCarloLocalizationAMinuteOfPlay) {
  const auto r =
      run_stack({"2001 MCL", csf::sim::Field::rules_2001(), "MonteCarloLocalization"}, 60, 7);
  print("2001 MCL", r);
  EXPECT_EQ(r.failures, 0) << r.first_failure;
  EXPECT_LE(r.all_localization.mean_position(), 0.02);
  EXPECT_LE(r.all_localization.mean_heading_deg(), 1.0);
  EXPECT_LE(r.all_localization.position_max, 0.15);
}

// The case MCL was adopted for (paper III-A: "still be applicable, even if the number of poles
// will be cut in half"): the 2002 field with every other pole taken away, the map still holding
// all of them. Line localization by virtual lines needs the pole spacing and is not expected to
// work here.
TEST(PerceptionStack, PoleFieldWithHalfThePolesMonteCarloLocalizationAMinuteOfPlay) {
  auto half = csf::sim::Field::rules_2002();
  half.remove_every_other_pole();
  const auto r = run_stack({"2002 half MCL", half, "MonteCarloLocalization"}, 60, 7);
  print("2002 half MCL", r);
  EXPECT_EQ(r.failures, 0) << r.first_failure;
  EXPECT_LE(r.all_localization.mean_position(), 0.05);
  EXPECT_LE(r.all_localization.mean_heading_deg(), 1.0);
  // Measured (seed 7): 2.6 cm / 0.24° mean; one robot lost for a moment (3.1 m max, 0.4 % of
  // the samples over 0.25 m) and found again.
  EXPECT_LE(r.all_localization.off_share(), 0.02);
}

// The strategy plugin on top of the whole stack (RoleUtilities from the local world model,
// RoleNegotiation through the simulated channel's RoleOutbox, CompetenceFallback watching the
// global model): the schedule composes with the perception plugins, player 1 stays goalkeeper
// and the three field players hold distinct roles. (The roles do not steer here: Patrol drives.)
TEST(PerceptionStack, RolesAreNegotiatedOnTopOfTheWholeStack) {
  Variant variant{"2001 lines + roles", csf::sim::Field::rules_2001(), "LineLocalization"};
  variant.strategy = true;
  const auto r = run_stack(variant, 30, 7);
  print("2001 lines + roles", r);
  std::printf("[2001 lines + roles] roles distinct in %ld of %ld cycles\n", r.roles_unique,
              r.role_cycles);
  EXPECT_EQ(r.failures, 0) << r.first_failure;
  EXPECT_EQ(r.keeper_kept, r.role_cycles);
  EXPECT_GE(r.roles_unique, r.role_cycles * 95 / 100);
}

}  // namespace
