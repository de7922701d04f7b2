#pragma once
// Repeatable random numbers for FreeFromStall's random moves. The standard distributions are
// implementation-defined, so the uniform draw is made from the engine's bits here: the same
// seed gives the same moves with any standard library.
#include <cstdint>
#include <random>

namespace csf::skills::free_from_stall {

class RandomMoves {
 public:
  explicit RandomMoves(std::uint64_t seed = 1) : engine_(seed) {}

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
    const double unit = static_cast<double>(engine_() >> 11) * kScale;
    return lo + (hi - lo) * unit;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace csf::skills::free_from_stall
