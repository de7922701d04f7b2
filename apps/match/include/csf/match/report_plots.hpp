#pragma once
// `csf report LOG --plots DIR` (docs/match.md, "Plots"): PNG pictures of a match log — the
// traces of the ball and the players on the field (like Fig. 18 of the paper), one picture per
// time window; the role timeline of the field players; the share of each module per role
// (Table II as bars). The charts' layouts are public (csf/match/plot_layout.hpp) so that tests
// and tools can find things where they are drawn.
#include <filesystem>
#include <string_view>
#include <vector>

#include <csf/sim/render.hpp>

#include "csf/match/report.hpp"

namespace csf::match {

struct PlotOptions {
  // Simulated seconds in one trace picture; windows start with each half, a window never spans
  // two halves, and a half's last window shorter than a quarter of this joins the one before.
  // 0: one picture per half. A whole 10-minute half in one picture is a dense tangle; a minute
  // shows moves one can follow.
  double trace_seconds = 60.0;  // 0 or >= 1
};

/// Writes every picture into `dir` (created with its parents if missing) and returns the files
/// in the order written: traces_h<half>_<start>s.png (start: the window's first second since the
/// half began, four digits), roles.png, skills.png. Throws csf::Error: io if the directory cannot
/// be created or a file cannot be written; config_invalid if the log has no cycles (nothing to
/// draw: no picture is written and the directory is not created), a cycle lacks something the
/// pictures need (naming the cycle), or trace_seconds is neither 0 nor at least 1.
std::vector<std::filesystem::path> write_plots(const MatchLogData& log,
                                               const std::filesystem::path& dir,
                                               const PlotOptions& options = {});

/// The fixed colours of the pictures, so that tests and people can find things by colour.
namespace plot_colours {
// The global model's ball in the traces: a band under the true ball's (orange) path.
inline constexpr sim::Colour global_ball{0.45, 0.15, 0.8};
// Opponents' traces: thin and pale, under the own team's paths.
inline constexpr sim::Colour opponent_trace{0.95, 0.72, 0.86};
inline constexpr sim::Colour own_goal{0.0, 0.6, 0.8};        // a goal by CS Freiburg
inline constexpr sim::Colour opponent_goal{0.85, 0.1, 0.5};  // a goal by the opponent
}  // namespace plot_colours

/// The colour of a role in the role timeline and the skill shares: active, strategic, support,
/// goalkeeper and none each have their own; any other name is grey.
sim::Colour role_colour(std::string_view role);

/// The colour of a referee event (its EventKind name; a goal by `team`, "own" or "opponent")
/// in the role timeline; unknown kinds are dark grey.
sim::Colour event_colour(std::string_view kind, std::string_view team = "");

}  // namespace csf::match
