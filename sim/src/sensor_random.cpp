// Noise streams of the sensor models: seeding and a platform-independent normal generator.
#include <array>
#include <cmath>

#include "sensor_internal.hpp"

namespace csf::sim::sensor_detail {
namespace {

// 256-layer ziggurat for the normal density f(x) = exp(-x²/2) (Marsaglia and Tsang, "The
// Ziggurat Method for Generating Random Variables", 2000): R is where the tail starts, V the
// area of each layer. x[0] is the base layer's virtual width (its rectangle plus the tail).
constexpr int kLayers = ZigguratTables::kLayers;
constexpr double kR = 3.6541528853610088;
constexpr double kV = 4.92867323399e-3;

ZigguratTables make_tables() {
  ZigguratTables z{};
  z.f[1] = std::exp(-0.5 * kR * kR);
  z.x[0] = kV / z.f[1];
  z.x[1] = kR;
  z.f[0] = 0.0;  // unused: layer 0 is the base rectangle plus the tail
  for (int i = 1; i < kLayers - 1; ++i) {
    z.f[i + 1] = z.f[i] + kV / z.x[i];
    z.x[i + 1] = std::sqrt(-2.0 * std::log(z.f[i + 1]));
  }
  z.x[kLayers] = 0.0;
  z.f[kLayers] = 1.0;
  return z;
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t stream_seed(std::uint64_t seed, int robot, SensorKind kind) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(robot)));
  return splitmix64(h ^ (static_cast<std::uint64_t>(kind) << 56));
}

const ZigguratTables& ziggurat_tables() {
  static const ZigguratTables z = make_tables();
  return z;
}

double Rng::normal_slow(std::uint64_t bits, double x) {
  for (;;) {
    const auto i = static_cast<std::size_t>(bits & 0xFF);
    const double sign = (bits & 0x100) != 0 ? -1.0 : 1.0;
    if (x < z_->x[i + 1]) return sign * x;
    if (i == 0) {
      // The tail beyond R (Marsaglia 1964).
      for (;;) {
        const double tx = -std::log1p(-uniform()) / kR;
        const double ty = -std::log1p(-uniform());
        if (2.0 * ty > tx * tx) return sign * (kR + tx);
      }
    }
    // The wedge between the layer's core and the curve.
    const double y = z_->f[i] + uniform() * (z_->f[i + 1] - z_->f[i]);
    if (y < std::exp(-0.5 * x * x)) return sign * x;
    bits = next();
    x = unit(bits) * z_->x[bits & 0xFF];
  }
}

Rng& Streams::at(int robot) {
  const auto index = static_cast<std::size_t>(robot);
  if (index >= rngs_.size()) rngs_.resize(index + 1);
  if (!rngs_[index]) rngs_[index].emplace(stream_seed(seed_, robot, kind_));
  return *rngs_[index];
}

}  // namespace csf::sim::sensor_detail
