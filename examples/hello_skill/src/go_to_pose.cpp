// GoToPose: drives a differential-drive robot to a target pose with the classic polar-coordinate
// proportional controller (distance ρ, bearing α, final-heading error β):
//   v = k_rho·ρ,  ω = k_alpha·α − k_beta·β,
// stable for k_rho > 0, k_beta > 0, k_alpha > k_rho. Within position tolerance it turns in place
// to the target heading, then stops. Speeds are clamped to the robot's limits.
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

using csf::model::normalize_angle;

class GoToPose final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    using P = csf::ParameterSpec;
    return csf::ComponentSpec("GoToPose", csf::ComponentKind::skill)
        .summary("Drives to a target pose with a proportional polar-coordinate controller")
        .parameter(P::real("target_x", 0.0, "m", "target position, x").range(-10, 10))
        .parameter(P::real("target_y", 0.0, "m", "target position, y").range(-10, 10))
        .parameter(P::real("target_theta", 0.0, "rad", "target heading")
                       .range(-std::numbers::pi, std::numbers::pi))
        .parameter(
            P::real("k_rho", 0.8, "1/s", "gain on the distance to the target").range(0.01, 10))
        .parameter(
            P::real("k_alpha", 2.0, "1/s", "gain on the bearing to the target").range(0.01, 20))
        .parameter(P::real("k_beta", 0.6, "1/s", "gain on the final-heading error").range(0, 10))
        .parameter(
            P::real("position_tolerance", 0.05, "m", "distance counted as arrived").range(0.001, 1))
        .parameter(P::real("angle_tolerance", 0.05, "rad", "heading error counted as arrived")
                       .range(0.001, 1))
        .parameter(P::real("max_speed", 1.0, "m/s", "translational speed limit").range(0.01, 5))
        .parameter(P::real("max_turn_rate", 3.0, "rad/s", "rotational speed limit").range(0.01, 20))
        .parameter(P::boolean("allow_reverse", true, "drive backwards to targets behind the robot"))
        .requires_<csf::model::WorldModel>()
        .provides<csf::model::MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    target_ = {p.real("target_x"), p.real("target_y"), p.real("target_theta")};
    k_rho_ = p.real("k_rho");
    k_alpha_ = p.real("k_alpha");
    k_beta_ = p.real("k_beta");
    position_tolerance_ = p.real("position_tolerance");
    angle_tolerance_ = p.real("angle_tolerance");
    max_speed_ = p.real("max_speed");
    max_turn_rate_ = p.real("max_turn_rate");
    allow_reverse_ = p.boolean("allow_reverse");
  }

  void tick(csf::Context& context) override {
    const csf::model::Pose2D self = context.read<csf::model::WorldModel>().self.pose();
    auto& command = context.write<csf::model::MotionCommand>();
    command = {};

    const double dx = target_.x - self.x;
    const double dy = target_.y - self.y;
    const double rho = std::hypot(dx, dy);
    if (rho < position_tolerance_) {
      // Arrived at the position: only the heading is left.
      const double heading_error = normalize_angle(target_.theta - self.theta);
      if (std::abs(heading_error) > angle_tolerance_)
        command.omega = clamp_turn(k_alpha_ * heading_error);
      return;
    }
    const double bearing = std::atan2(dy, dx);
    double alpha = normalize_angle(bearing - self.theta);
    double direction = 1.0;
    if (allow_reverse_ && std::abs(alpha) > std::numbers::pi / 2) {
      // Backing up is shorter than turning around.
      direction = -1.0;
      alpha = normalize_angle(alpha + std::numbers::pi);
    }
    const double beta =
        normalize_angle(target_.theta - bearing - (direction < 0 ? std::numbers::pi : 0.0));
    // Slow down while the target is far off the heading, so the robot turns before it drives.
    const double alignment = std::max(0.0, std::cos(alpha));
    command.v = direction * std::clamp(k_rho_ * rho * alignment, 0.0, max_speed_);
    command.omega = clamp_turn(k_alpha_ * alpha - k_beta_ * normalize_angle(beta));
  }

 private:
  double clamp_turn(double omega) const {
    return std::clamp(omega, -max_turn_rate_, max_turn_rate_);
  }

  csf::model::Pose2D target_;
  double k_rho_ = 0, k_alpha_ = 0, k_beta_ = 0;
  double position_tolerance_ = 0, angle_tolerance_ = 0;
  double max_speed_ = 0, max_turn_rate_ = 0;
  bool allow_reverse_ = true;
};

}  // namespace

CSF_COMPONENT(GoToPose);
