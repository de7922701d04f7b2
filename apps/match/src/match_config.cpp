// The match configuration file (csf/match/match_config.hpp).
#include "csf/match/match_config.hpp"

#include <csf/toml_reader.hpp>

namespace csf::match {

std::vector<ConfigProblem> read_match_config(const std::filesystem::path& file,
                                             MatchOptions& options) {
  std::vector<ConfigProblem> problems;
  const std::string text = read_text_file(file);
  const std::filesystem::path base = file.parent_path();
  const MatchOptions start = options;
  const auto read = read_toml_document<MatchOptions>(
      text, file.string(), problems, [&](TomlReader& r, const toml::table& root, MatchOptions& o) {
        o = start;
        r.allow(
            root, "",
            {"seed", "seconds", "halves", "opponent", "field", "localization", "networks", "fields",
             "rusher_speed", "rusher_perception", "rusher_camera_fov_deg", "rusher_camera_range",
             "rusher_charge", "bump_defense", "opponent_heading_tactics", "plan_iterations"});
        if (auto v = r.integer(root, "seed", "", 0, 1'000'000'000'000)) {
          o.seed = static_cast<std::uint64_t>(*v);
        }
        if (auto v = r.number(root, "seconds", "", 0.1, 86400)) o.half_seconds = *v;
        if (auto v = r.integer(root, "halves", "", 1, 10)) o.halves = static_cast<int>(*v);
        const std::vector<std::string> opponents{"rushers", "freiburg", "none"};
        if (auto v = r.choice(root, "opponent", "", opponents)) o.opponent = opponents[*v];
        const std::vector<std::string> fields{"2001", "2002"};
        if (auto v = r.choice(root, "field", "", fields)) o.field = fields[*v];
        const std::vector<std::string> localizations{"LineLocalization", "MonteCarloLocalization"};
        if (auto v = r.choice(root, "localization", "", localizations)) {
          o.localization = localizations[*v];
        }
        if (auto v = r.string(root, "networks", "")) o.networks = base / *v;
        if (auto v = r.string(root, "fields", "")) o.fields = base / *v;
        if (auto v = r.number(root, "rusher_speed", "", 0.1, 3.0)) o.rusher_speed = *v;
        const std::vector<std::string> perceptions{"camera", "omniscient"};
        if (auto v = r.choice(root, "rusher_perception", "", perceptions)) {
          o.rusher_perception = perceptions[*v];
        }
        if (auto v = r.number(root, "rusher_camera_fov_deg", "", 1.0, 360.0)) {
          o.rusher_camera_fov_deg = *v;
        }
        if (auto v = r.number(root, "rusher_camera_range", "", 0.5, 20.0)) {
          o.rusher_camera_range = *v;
        }
        if (auto v = r.value<bool>(root, "rusher_charge", "", "true or false")) {
          o.rusher_charge = *v;
        }
        if (auto v = r.value<bool>(root, "bump_defense", "", "true or false")) o.bump_defense = *v;
        if (auto v = r.value<bool>(root, "opponent_heading_tactics", "", "true or false")) {
          o.opponent_heading_tactics = *v;
        }
        if (auto v = r.integer(root, "plan_iterations", "", 0, 100000)) {
          o.plan_iterations = static_cast<int>(*v);
        }
      });
  if (read) options = *read;
  return problems;
}

}  // namespace csf::match
