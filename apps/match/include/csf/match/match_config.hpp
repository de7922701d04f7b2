#pragma once
// The match configuration file (`csf match --config FILE`, docs/match.md): a TOML table of
// MatchOptions. Command-line options override the file.
//
//   seed = 7
//   seconds = 300          # per half
//   halves = 2
//   opponent = "rushers"   # rushers | freiburg | none
//   field = "2001"         # 2001 | 2002
//   localization = "LineLocalization"
//   networks = "networks"  # relative to the file
//   rusher_speed = 1.5
//   rusher_charge = false  # true: the rushers drive through CS Freiburg's robots
//   bump_defense = true   # default: off against the rushers, on otherwise
//   opponent_heading_tactics = true   # default: off against the rushers, on otherwise
//   plan_iterations = 1000 # default: iteration-bounded path queries, repeatable; 0: 5 ms each
#include <filesystem>
#include <vector>

#include <csf/config.hpp>

#include "csf/match/match.hpp"

namespace csf::match {

/// Reads `file` over `options`. Problems (file:line:col, key, "did you mean") are returned;
/// the options are changed only if there are none. Throws csf::Error(io) if it cannot read it.
std::vector<ConfigProblem> read_match_config(const std::filesystem::path& file,
                                             MatchOptions& options);

}  // namespace csf::match
