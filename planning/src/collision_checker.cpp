// FCL models the plane in 3-D: every shape is centred on z = 0. A wall is a vertical box much
// taller than the robot; a disc obstacle is a sphere of the disc's radius; the robot is a sphere
// (a position) or a capsule lying in the plane z = 0 (a straight motion). Spheres and the capsule
// meet exactly when their z = 0 slices, the 2-D shapes, overlap (the nearest points of two
// shapes centred in the plane lie in the plane), and so do they and a box that reaches through
// the plane; and FCL decides sphere–sphere and sphere–capsule in closed form, without GJK.
#include "collision_checker.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

#include <vector>

namespace csf::planning::detail {
namespace {

// Walls are far taller than anything the robot can be, so no contact is missed in z.
constexpr double kObstacleHeight = 10.0;  // m

fcl::Transform3d planar(const Eigen::Vector2d& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
  return tf;
}

}  // namespace

struct CollisionChecker::Fcl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::shared_ptr<fcl::Sphered> robot;

  bool collides(fcl::CollisionObjectd& probe) const {
    if (obstacles.empty()) return false;
    probe.computeAABB();
    fcl::DefaultCollisionData<double> data;
    manager.collide(&probe, &data, fcl::DefaultCollisionFunction<double>);
    return data.result.isCollision();
  }
};

CollisionChecker::CollisionChecker(const Scene& scene, double radius)
    : fcl_(std::make_unique<Fcl>()), bounds_(scene.bounds), radius_(radius) {
  for (const Disc& d : scene.obstacles) {
    auto shape = std::make_shared<fcl::Sphered>(d.radius);
    fcl_->obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(shape, planar(d.centre)));
  }
  for (const Block& b : scene.walls) {
    const Eigen::Vector2d size = b.max - b.min;
    if (size.x() <= 0.0 || size.y() <= 0.0) continue;  // degenerate: nothing to hit
    auto shape = std::make_shared<fcl::Boxd>(size.x(), size.y(), kObstacleHeight);
    fcl_->obstacles.push_back(
        std::make_unique<fcl::CollisionObjectd>(shape, planar((b.min + b.max) / 2.0)));
  }
  for (auto& o : fcl_->obstacles) {
    o->computeAABB();
    fcl_->manager.registerObject(o.get());
  }
  fcl_->manager.setup();
  fcl_->robot = std::make_shared<fcl::Sphered>(radius);
}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::in_bounds(const Eigen::Vector2d& p) const {
  return p.x() >= bounds_.min.x() && p.x() <= bounds_.max.x() && p.y() >= bounds_.min.y() &&
         p.y() <= bounds_.max.y();
}

bool CollisionChecker::point_free(const Eigen::Vector2d& p) const {
  if (!in_bounds(p)) return false;
  // A probe object per call (the shape is shared) keeps concurrent checks independent.
  fcl::CollisionObjectd probe(fcl_->robot, planar(p));
  return !fcl_->collides(probe);
}

bool CollisionChecker::segment_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (!in_bounds(a) || !in_bounds(b)) return false;  // the bounds are convex: the rest is inside
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len < 1e-9) return point_free(a);
  // FCL's capsule lies along its local z axis: turn z onto the segment's direction in the plane.
  const Eigen::Vector3d dir(d.x() / len, d.y() / len, 0.0);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
  const Eigen::Vector2d mid = (a + b) / 2.0;
  tf.translation() = Eigen::Vector3d(mid.x(), mid.y(), 0.0);
  fcl::CollisionObjectd probe(std::make_shared<fcl::Capsuled>(radius_, len), tf);
  return !fcl_->collides(probe);
}

}  // namespace csf::planning::detail
