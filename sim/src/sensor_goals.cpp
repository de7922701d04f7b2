// The camera's goal percept: the bearing of each goal's goal-line centre, labelled by colour.
// Judged in the camera's field of view at the mount; no range limit and no occlusion by robots
// (a goal is 2 m wide: a robot hides part of it, not all, assumed).
#include <cmath>

#include "sensor_internal.hpp"

namespace csf::sim::sensor_detail {
namespace {

csf::model::GoalColour model_colour(GoalColour colour) {
  switch (colour) {
    case GoalColour::yellow:
      return csf::model::GoalColour::yellow;
    case GoalColour::blue:
      return csf::model::GoalColour::blue;
  }
  return csf::model::GoalColour::yellow;  // not reached: every colour is named above
}

}  // namespace

csf::model::GoalPercept GoalModel::percept(const World& world, int robot,
                                           const csf::model::Pose2D& mount, Rng& rng,
                                           TimePoint now) const {
  const GoalSensorConfig& g = config_.goals;
  const Field& field = world.config().field;
  const csf::model::Pose2D pose = world.robot(robot).pose;
  const csf::model::Pose2D camera = pose * mount;

  csf::model::GoalPercept out;
  out.stamp = now;
  for (const End end : {End::own, End::opponent}) {
    // A fixed number of draws per goal, whatever is seen: the stream does not depend on the scene.
    const double u_miss = rng.uniform();
    const double n_heading = rng.normal();

    const Goal goal = field.goal(end);
    const Eigen::Vector2d d = goal.centre - camera.position();
    const double in_camera = csf::model::normalize_angle(std::atan2(d.y(), d.x()) - camera.theta);
    if (std::abs(in_camera) > config_.ball.fov / 2 || u_miss < g.miss_probability) continue;

    const Eigen::Vector2d local = pose.to_local(goal.centre);
    csf::model::GoalSighting sighting;
    sighting.colour = model_colour(field.goal_colour(end));
    sighting.bearing =
        csf::model::normalize_angle(std::atan2(local.y(), local.x()) + g.heading_sigma * n_heading);
    sighting.bearing_variance = g.heading_sigma * g.heading_sigma;
    out.goals.push_back(sighting);
  }
  return out;
}

}  // namespace csf::sim::sensor_detail
