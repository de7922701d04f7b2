// SearchBall (paper V-B): from its position a player "search[es] the ball if not visible ...
// by rotating constantly". It turns on the spot at `turn_speed` until the world model has the
// ball, then stands. If it saw the ball not long ago (within `remember_for`), it turns the short
// way towards where the ball was last seen, which is where it most likely still is; otherwise
// counter-clockwise.
//
// Turning alone does not find a ball jammed at a wall or hidden behind robots far away: the
// camera sees it from nowhere on this spot. So, after one full turn without the ball (at once if
// the last sighting is farther than `drive_at_once_beyond`), a player that saw the ball less than
// `go_to_last_seen_for` ago drives on a Navigator path to `approach_distance` short of that
// sighting, facing it, and turns on the spot again there (docs/skills_approach.md).
#include <chrono>
#include <cmath>
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/navigator.hpp>
#include <csf/skills/skill_parameters.hpp>
#include <numbers>
#include <optional>
#include <utility>

namespace {

using csf::model::MotionCommand;

constexpr double kFullTurn = 2.0 * std::numbers::pi;
// The turned angle is a sum of per-cycle heading changes, which rounding leaves a hair short of
// 2π after exactly one turn; without the slack the drive would start a cycle late.
constexpr double kFullTurnSlack = 1e-3;
// A sighting less than this beyond approach_distance is not worth a path: the robot would
// creep a few centimetres and turn again where it already turned.
constexpr double kMinDrive = 0.25;  // m
// No path for this long (the sighting enclosed by robots, the planner timing out again and
// again): the drive is given up and the robot searches on the spot, as without it.
constexpr std::chrono::duration<double> kGiveUpWithoutPath{2.0};

class SearchBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("SearchBall", csf::ComponentKind::skill);
    spec.summary(
        "Turns on the spot until the ball is seen; after a full turn drives towards where it "
        "was last seen");
    csf::skills::declare_navigating_skill(spec, 1.0);
    spec.parameter(csf::ParameterSpec::real("turn_speed", 1.5707963267948966, "rad/s",
                                            "rotational speed while searching")
                       .range(0.1, 6.0))
        .parameter(csf::ParameterSpec::real("remember_for", 3.0, "s",
                                            "a ball seen this recently sets the turning "
                                            "direction (0: always counter-clockwise)")
                       .range(0.0, 60.0))
        .parameter(csf::ParameterSpec::real("go_to_last_seen_for", 20.0, "s",
                                            "a ball seen this recently is driven to when "
                                            "turning does not find it (0: only turn)")
                       .range(0.0, 120.0))
        .parameter(csf::ParameterSpec::real("approach_distance", 1.0, "m",
                                            "stop this far short of the last sighting")
                       .range(0.4, 5.0))
        .parameter(csf::ParameterSpec::real("drive_at_once_beyond", 4.0, "m",
                                            "a last sighting farther than this is driven to "
                                            "without turning first")
                       .range(0.5, 20.0));
    return spec;
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    navigator_.emplace(csf::skills::navigator_config(p));
    turn_speed_ = p.real("turn_speed");
    remember_for_ = std::chrono::duration<double>(p.real("remember_for"));
    go_to_for_ = std::chrono::duration<double>(p.real("go_to_last_seen_for"));
    approach_distance_ = p.real("approach_distance");
    drive_at_once_beyond_ = p.real("drive_at_once_beyond");
  }

  // The last sighting (and whether it was already driven to) is kept across runs: SearchBall
  // typically starts right after the ball was lost, and a sighting seen in its previous run may
  // still be recent. Each run begins with turning on the spot.
  void start(csf::Context&) override { begin_turning(); }

  // A drive cut short by the network counts as done: a strategic or supporting player that
  // drives off its preferred pose gets GoToPos selected, which brings it back; driving to the
  // same sighting on every return would make the two skills take turns for as long as the
  // sighting is remembered.
  void stop(csf::Context&) override {
    if (drive_ && last_seen_) last_seen_->visited = true;
    begin_turning();
  }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    auto& outbox = context.write<csf::model::SkillOutbox>();
    outbox.messages.clear();
    if (world.ball) {
      // Seen: the search is over; stand so the ball stays in view.
      last_seen_ = Sighting{world.ball->track.position(), context.now()};
      begin_turning();
      context.write<MotionCommand>() = MotionCommand{};
      return;
    }
    if (drive_ && !keep_driving(world, context.now())) begin_turning();
    if (!drive_) {
      count_turn(world.self.pose().theta);
      if (should_drive(world, context.now())) start_drive(world.self.pose().position());
    }
    if (drive_) {
      if (auto command = drive(context, world)) {
        context.write<MotionCommand>() = *command;
        return;
      }
    }
    if (!direction_) direction_ = turning_direction(world.self.pose(), context.now());
    MotionCommand command;
    command.omega = *direction_ * turn_speed_;
    context.write<MotionCommand>() = command;
  }

 private:
  struct Sighting {
    Eigen::Vector2d ball;
    csf::TimePoint when;
    bool visited = false;  // driven to (or given up): turning there did not find it either
  };

  struct Drive {
    Eigen::Vector2d target;  // approach_distance short of the sighting, on the line from here
    double heading = 0.0;    // facing the sighting, so the camera looks where the ball was
    std::optional<csf::TimePoint> failing_since;
  };

  void begin_turning() {
    navigator_->reset();
    drive_.reset();
    direction_.reset();
    turned_ = 0.0;
    last_heading_.reset();
  }

  // The angle turned in this phase, from the heading the world model reports (not from the
  // commands), so a robot held in place by an opponent has not "turned" yet.
  void count_turn(double heading) {
    if (last_heading_) turned_ += std::abs(csf::model::normalize_angle(heading - *last_heading_));
    last_heading_ = heading;
  }

  bool recent_for_drive(csf::TimePoint now) const {
    return go_to_for_.count() > 0.0 && last_seen_ && now - last_seen_->when <= go_to_for_;
  }

  bool should_drive(const csf::model::WorldModel& world, csf::TimePoint now) const {
    // Without localization the robot does not know where it is relative to the sighting.
    if (!world.localized || !recent_for_drive(now) || last_seen_->visited) return false;
    const double distance = (last_seen_->ball - world.self.pose().position()).norm();
    if (distance < approach_distance_ + kMinDrive) return false;
    return turned_ >= kFullTurn - kFullTurnSlack || distance > drive_at_once_beyond_;
  }

  bool keep_driving(const csf::model::WorldModel& world, csf::TimePoint now) const {
    // Lost localization: where the path leads is unknown, so turn on the spot (which also helps
    // the self-localization). A sighting that got too old: the drive was not worth it anymore.
    return world.localized && recent_for_drive(now);
  }

  void start_drive(const Eigen::Vector2d& position) {
    const Eigen::Vector2d to_ball = last_seen_->ball - position;
    Drive d;
    d.target = last_seen_->ball - approach_distance_ * to_ball.normalized();
    d.heading = std::atan2(to_ball.y(), to_ball.x());
    drive_ = d;
    navigator_->reset();
  }

  // One cycle of the drive; nothing once it is over (arrived or given up), then the robot turns.
  std::optional<MotionCommand> drive(csf::Context& context, const csf::model::WorldModel& world) {
    csf::skills::NavigationRequest request =
        csf::skills::navigation_request(context, field_, world, drive_->target);
    request.heading = drive_->heading;
    const auto step = navigator_->step(request);
    // start_invalid is not a failure: the Navigator steps away from the wall by itself.
    const bool failed = step.update == csf::planning::Update::failed &&
                        step.error != csf::planning::PlanError::start_invalid;
    if (!failed) {
      drive_->failing_since.reset();
    } else if (!drive_->failing_since) {
      drive_->failing_since = context.now();
    }
    const bool given_up =
        drive_->failing_since && context.now() - *drive_->failing_since >= kGiveUpWithoutPath;
    if (step.arrived || given_up) {
      last_seen_->visited = true;
      begin_turning();
      return std::nullopt;
    }
    if (auto message = csf::skills::announcement_message(step)) {
      context.write<csf::model::SkillOutbox>().messages.push_back(std::move(*message));
    }
    return step.command;
  }

  // +1 counter-clockwise, −1 clockwise: the short way to a recent sighting, else +1. Chosen once
  // per turning phase, so the robot does not reverse when it turns past the remembered bearing.
  double turning_direction(const csf::model::Pose2D& pose, csf::TimePoint now) const {
    if (!last_seen_ || now - last_seen_->when > remember_for_) return 1.0;
    const Eigen::Vector2d local = pose.to_local(last_seen_->ball);
    return std::atan2(local.y(), local.x()) >= 0.0 ? 1.0 : -1.0;
  }

  csf::sim::Field field_;
  std::optional<csf::skills::Navigator> navigator_;
  double turn_speed_ = 1.5707963267948966;
  std::chrono::duration<double> remember_for_{3.0};
  std::chrono::duration<double> go_to_for_{20.0};
  double approach_distance_ = 1.0;
  double drive_at_once_beyond_ = 4.0;
  std::optional<Sighting> last_seen_;
  std::optional<Drive> drive_;
  std::optional<double> direction_;
  double turned_ = 0.0;  // rad, on the spot since the turning phase began
  std::optional<double> last_heading_;
};

}  // namespace

CSF_PLUGIN("csf_skill_search_ball", "0.1.0");
CSF_COMPONENT(SearchBall);
