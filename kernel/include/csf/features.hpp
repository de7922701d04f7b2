#pragma once
// Features: the named numbers the world model offers to behavior networks (ball.distance,
// goal.free_angle, ...), each with the quantity it measures, so `csf lint` can check units (a
// length where an angle is expected is an error). The perception and skill plugins that compute
// them register here; until they exist, builtin() lists those the shipped networks use.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "csf/export.hpp"

namespace csf {

enum class Quantity : std::uint8_t { truth, scalar, length, angle, time, speed, angular_speed };
CSF_API const char* to_string(Quantity q);
/// The SI unit a quantity is stored in: "", "", "m", "rad", "s", "m/s", "rad/s".
CSF_API const char* si_unit(Quantity q);

struct Feature {
  std::string name;  // dotted: ball.distance
  Quantity quantity = Quantity::scalar;
  std::string description;
};

class CSF_API FeatureRegistry {
 public:
  /// Adds a feature; a second one of the same name replaces the first.
  void add(Feature feature);
  const Feature* find(std::string_view name) const;
  const std::vector<Feature>& all() const { return features_; }

  /// The features of the kernel's world model.
  static const FeatureRegistry& builtin();
  /// The input propositions the world model offers (truth values: ball_seen, have_ball, ...),
  /// as features of quantity truth.
  static const FeatureRegistry& builtin_propositions();

 private:
  std::vector<Feature> features_;
};

}  // namespace csf
