// csf fuse --input OBS.jsonl --output FUSED.jsonl: re-runs the global sensor integration on
// recorded observations (csf/perception/fusion_replay.hpp) and writes the fused world per t.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "csf/error.hpp"
#include "csf/perception/fusion_replay.hpp"
#include "fuse_pictures.hpp"

namespace csf::app {

int fuse_command(const FuseOptions& options) {
  perception::FusionConfig config;
  if (!options.config.empty()) {
    try {
      config = perception::parse_fusion_config(options.config);
    } catch (const Error& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      return e.code() == ErrorCode::io ? 2 : 1;
    }
  }
  std::ifstream in(options.input, std::ios::binary);
  if (!in) {
    fmt::print(stderr, "error: {}: cannot open for reading\n", options.input.string());
    return 2;
  }
  std::ofstream file;
  std::ostream* out = &std::cout;
  if (options.output != "-") {
    file.open(options.output, std::ios::binary | std::ios::trunc);
    if (!file) {
      fmt::print(stderr, "error: {}: cannot open for writing\n", options.output.string());
      return 2;
    }
    out = &file;
  }
  std::optional<GridPictures> pictures;
  perception::StepObserver on_step;
  if (!options.grid_pictures.empty()) {
    try {
      pictures.emplace(
          options.grid_pictures, options.grid_every,
          options.field == "2002" ? sim::Field::rules_2002() : sim::Field::rules_2001());
    } catch (const Error& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      return 2;
    }
    on_step = [&](const perception::FusionStep& step) { (*pictures)(step); };
  }
  const std::string input = options.input.string();
  perception::ReplaySummary summary;
  try {
    summary = perception::replay_fusion(
        in, *out, config,
        [&](const std::string& m) {
          fmt::print(stderr, "error: {}: {} (line skipped)\n", input, m);
        },
        on_step);
  } catch (const Error& e) {  // a picture that cannot be written
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  out->flush();
  if (!*out) {
    fmt::print(stderr, "error: {}: write failed\n", options.output.string());
    return 2;
  }
  if (!options.quiet) {
    const double share = summary.ball_sightings > 0
                             ? 100.0 * static_cast<double>(summary.ball_rejected) /
                                   static_cast<double>(summary.ball_sightings)
                             : 0.0;
    fmt::print(stderr,
               "{} records read, {} lines skipped, {} output lines, {} of {} ball sightings "
               "rejected ({:.1f}%)\n",
               summary.records, summary.lines_skipped, summary.output_lines, summary.ball_rejected,
               summary.ball_sightings, share);
    if (pictures) {
      fmt::print(stderr, "{} grid pictures written to {}\n", pictures->written(),
                 options.grid_pictures.string());
    }
  }
  return summary.lines_skipped > 0 ? 1 : 0;
}

}  // namespace csf::app
