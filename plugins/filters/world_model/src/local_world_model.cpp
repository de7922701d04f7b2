// LocalWorldModel: the world as this robot believes it (paper III-B, Fig. 4/5). Own pose from
// self-localization (speeds from odometry); the ball from the robot's own sightings (LocalBall:
// eqs. 7–8 and a ball Kalman filter); players from the laser percepts with heading and speeds by
// differentiation (LocalPlayers). The global model from the global sensor integration is merged
// in as the paper says:
//  * "Each robot usually knows its own pose with high accuracy, therefore the information about
//    a robot's pose in the global model is not taken into account": the global track of this
//    robot (a teammate with our shirt number, or any track within self_gate of our pose) is
//    dropped;
//  * "only objects not observed by the robot are integrated from the global model": the global
//    ball only when there is no local ball track, global players only when no local player is
//    within identity_gate of them (optimal gated assignment), all with Source::global;
//  * "the identification of players (teammate or opponent) is taken from the global model": a
//    local player matched to a global track takes its identity and shirt number, and keeps them
//    while the match is lost for a while.
// Ageing: a local object not seen for stale_after seconds is dropped; a global model sent more
// than global_stale_after seconds ago is dropped. When neither the robot nor the global model has
// a ball, the last estimate is kept as Source::remembered while it could be hidden (BallMemory,
// ball_memory.hpp): out of the camera's view or range, behind a tracked player, or carried by
// the opponent it lay at; a spot in plain view without a sighting is soon forgotten.
//
// Not localized (SelfLocalization::localized false): percepts cannot be placed on the field, so
// they are not integrated; WorldModel::localized is false, self carries the filter's pose as it
// is, local entries age out, and the global model fills in everything (only our own global track
// is dropped, by shirt number only — proximity to an unreliable pose proves nothing).
#include <csf/model/localization.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/perception/assignment.hpp>
#include <csf/plugin.hpp>

#include <cmath>
#include <memory>

#include "ball_memory.hpp"
#include "config_errors.hpp"
#include "global_entries.hpp"
#include "local_ball.hpp"
#include "local_players.hpp"
#include "world_model_parameters.hpp"

namespace {

using csf::model::ObjectIdentity;
using csf::model::PlayerEstimate;
using csf::model::Source;
using csf::model::TrackedObject;
using csf::model::WorldModel;

// Global tracks get this bit in their id so they never collide with local ids.
constexpr std::uint32_t kGlobalIdBit = 1u << 31;

class LocalWorldModel final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    auto spec = csf::ComponentSpec("LocalWorldModel", csf::ComponentKind::filter)
                    .summary(
                        "Own pose, ball and players from the percepts, merged with the "
                        "global model (paper III-B)");
    csf::world_model::declare_local_world_model_parameters(spec);
    return spec.requires_<csf::model::SelfLocalization>()
        .requires_<csf::model::Odometry>()
        .requires_<csf::model::BallPercept>()
        .requires_<csf::model::PlayerPercepts>()
        .requires_<csf::model::TeamInbox>()
        .provides<WorldModel>();
  }

  void configure(const csf::Parameters& p) override {
    settings_ = csf::world_model::read_local_world_model_parameters(p);
    ball_ = std::make_unique<csf::world_model::LocalBall>(settings_.ball);
    players_ = std::make_unique<csf::world_model::LocalPlayers>(settings_.players);
    global_ = std::make_unique<csf::world_model::GlobalEntries>(settings_.global);
    memory_ = std::make_unique<csf::world_model::BallMemory>(settings_.memory);
  }

  void tick(csf::Context& context) override {
    const csf::TimePoint now = context.now();
    const auto& self = context.read<csf::model::SelfLocalization>();
    const auto& odometry = context.read<csf::model::Odometry>();
    const bool localized = self.localized && finite(self.pose);

    if (context.updated<csf::model::TeamInbox>())
      global_->receive(context.read<csf::model::TeamInbox>());
    global_->expire(now);

    if (localized) integrate_percepts(context, self.pose, now);
    ball_->expire(now);
    players_->expire(now);

    WorldModel& world = context.write<WorldModel>();
    world = {};
    world.stamp = now;
    world.localized = localized;
    world.self = own_track(self, odometry, now);

    std::optional<csf::TimePoint> observed;  // the chosen estimate's last sighting
    if (const auto b = ball_->estimate(now)) {
      world.ball = csf::model::BallEstimate{*b, Source::local};
      observed = ball_->last_seen();
    } else if (const auto g = global_->ball(now)) {
      world.ball = csf::model::BallEstimate{*g, Source::global};
      observed = global_->ball_observed();
    }
    merge_players(world, self.pose, localized, now);
    recall_ball(world, observed, localized, now);
  }

 private:
  // An estimate without a sighting for ball_memory_after (a global one stands still for
  // seconds where the team last saw the ball, until the fusion's track timeout) gives way to the
  // memory: the same spot while it may be hidden, carried by an opponent, or no ball once it
  // should have been seen. Not localized, the robot cannot tell what is in its view: the
  // estimate stays as it is.
  void recall_ball(WorldModel& world, std::optional<csf::TimePoint> observed, bool localized,
                   csf::TimePoint now) {
    if (!memory_->enabled()) return;  // estimates as they come
    const bool fresh =
        world.ball && observed && csf::seconds(now - *observed) <= settings_.memory_after;
    // A stale estimate is remembered only when nothing is (the memory moves on from the last
    // fresh one; a spot it disproved is not taken back).
    if (world.ball && observed && (fresh || !memory_->remembers()))
      memory_->refresh(world.ball->track, *observed, world.opponents);
    if (fresh || !localized) return;
    world.ball.reset();
    if (auto m = memory_->recall(world.self.pose(), world.teammates, world.opponents, now))
      world.ball = csf::model::BallEstimate{*m, Source::remembered};
  }

  static bool finite(const csf::model::Pose2D& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
  }

  void integrate_percepts(csf::Context& context, const csf::model::Pose2D& pose,
                          csf::TimePoint now) {
    if (context.updated<csf::model::BallPercept>()) {
      const auto& b = context.read<csf::model::BallPercept>();
      if (b.seen && std::isfinite(b.range) && std::isfinite(b.heading) && b.range >= 0.0)
        ball_->observe(pose, b.range, b.heading, now);
    }
    if (context.updated<csf::model::PlayerPercepts>()) {
      std::vector<Eigen::Vector2d> positions;
      for (const auto& p : context.read<csf::model::PlayerPercepts>().players) {
        if (!p.position.allFinite()) continue;
        positions.push_back(
            (pose * csf::model::Pose2D{p.position.x(), p.position.y(), 0.0}).position());
      }
      players_->observe(positions, now);
    }
  }

  TrackedObject own_track(const csf::model::SelfLocalization& self,
                          const csf::model::Odometry& odometry, csf::TimePoint now) const {
    TrackedObject o;
    o.identity = ObjectIdentity::self;
    o.player = settings_.player;
    o.stamp = now;
    o.state << self.pose.x, self.pose.y, self.pose.theta, odometry.velocity.vx,
        odometry.velocity.omega;
    o.covariance.setZero();
    o.covariance.topLeftCorner<3, 3>() = self.covariance;
    o.covariance(3, 3) = settings_.own_sigma_speed * settings_.own_sigma_speed;
    o.covariance(4, 4) = settings_.own_sigma_turn_rate * settings_.own_sigma_turn_rate;
    return o;
  }

  bool is_self(const TrackedObject& g, const csf::model::Pose2D& pose, bool localized) const {
    if (settings_.player != 0 && g.identity == ObjectIdentity::teammate &&
        g.player == settings_.player)
      return true;
    return localized && (g.position() - pose.position()).norm() <= settings_.self_gate;
  }

  void merge_players(WorldModel& world, const csf::model::Pose2D& pose, bool localized,
                     csf::TimePoint now) {
    std::vector<TrackedObject> global;
    for (auto& g : global_->players(now)) {
      if (!is_self(g, pose, localized)) global.push_back(g);
    }
    auto& locals = players_->entries();
    std::vector<TrackedObject> local_tracks;
    for (const auto& e : locals) local_tracks.push_back(players_->track(e, now));

    // Which local player is which global track: optimal gated assignment on squared distances.
    std::vector<bool> observed(global.size(), false);
    if (!locals.empty() && !global.empty()) {
      Eigen::MatrixXd cost(static_cast<Eigen::Index>(locals.size()),
                           static_cast<Eigen::Index>(global.size()));
      for (std::size_t i = 0; i < locals.size(); ++i)
        for (std::size_t j = 0; j < global.size(); ++j)
          cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              (local_tracks[i].position() - global[j].position()).squaredNorm();
      const double gate = settings_.identity_gate * settings_.identity_gate;
      const auto match = csf::perception::gated_assignment(cost, gate);
      for (std::size_t i = 0; i < locals.size(); ++i) {
        if (match[i] < 0) continue;
        const auto& g = global[static_cast<std::size_t>(match[i])];
        observed[static_cast<std::size_t>(match[i])] = true;
        locals[i].identity = g.identity;
        locals[i].player = g.identity == ObjectIdentity::teammate ? g.player : 0;
        local_tracks[i].identity = locals[i].identity;
        local_tracks[i].player = locals[i].player;
      }
    }
    for (const auto& t : local_tracks) add(world, t, Source::local);
    for (std::size_t j = 0; j < global.size(); ++j) {
      if (observed[j]) continue;
      TrackedObject g = global[j];
      g.id |= kGlobalIdBit;
      add(world, g, Source::global);
    }
  }

  // Teammates are the players known to be teammates; every other player (opponent or not yet
  // identified) is in `opponents`, its track.identity says which.
  static void add(WorldModel& world, const TrackedObject& t, Source source) {
    auto& list = t.identity == ObjectIdentity::teammate ? world.teammates : world.opponents;
    list.push_back(PlayerEstimate{t, source});
  }

  csf::world_model::LocalWorldModelSettings settings_;
  std::unique_ptr<csf::world_model::LocalBall> ball_;
  std::unique_ptr<csf::world_model::LocalPlayers> players_;
  std::unique_ptr<csf::world_model::GlobalEntries> global_;
  std::unique_ptr<csf::world_model::BallMemory> memory_;
};

}  // namespace

CSF_COMPONENT(LocalWorldModel);
