#pragma once
// Pictures of the global ball filter for `csf fuse --grid-pictures`: the Markov grid as a heat
// map (the evolution of the position probability grid, Fig. 8 of the paper), every robot that
// reported at that time, its ball sightings (fused: cyan, rejected: red) and the fused ball.
#include <filesystem>
#include <string>

#include "csf/perception/fusion_replay.hpp"
#include "csf/sim/field.hpp"

namespace csf::app {

class GridPictures {
 public:
  /// Creates `directory` if needed; throws csf::Error(io) if it cannot.
  GridPictures(std::filesystem::path directory, double every_s, sim::Field field);
  /// Writes a picture if `every_s` has passed since the last one (the first step always).
  void operator()(const perception::FusionStep& step);
  int written() const { return written_; }

 private:
  std::filesystem::path directory_;
  double every_s_;
  sim::Field field_;
  double next_t_ = -1e300;
  int written_ = 0;
};

}  // namespace csf::app
