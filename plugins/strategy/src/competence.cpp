// Competence areas and their file (csf/strategy/competence.hpp).
#include "csf/strategy/competence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include <csf/config.hpp>
#include <csf/error.hpp>
#include <csf/toml_reader.hpp>

namespace csf::strategy {

namespace {

// Every problem of the file in file order, one per line, gcc-style.
[[noreturn]] void refuse(ErrorCode code, std::vector<ConfigProblem>& problems) {
  sort_problems(problems);
  std::string message;
  for (const auto& p : problems) message += (message.empty() ? "" : "\n") + format_problem(p);
  throw Error(code, message);
}

bool overlap(const CompetenceArea& a, const CompetenceArea& b) {
  return a.x_min < b.x_max && b.x_min < a.x_max && a.y_min < b.y_max && b.y_min < a.y_max;
}

}  // namespace

Eigen::Vector2d CompetenceArea::clamp(const Eigen::Vector2d& p, double margin) const {
  auto one = [&](double v, double lo, double hi) {
    if (hi - lo < 2.0 * margin) return 0.5 * (lo + hi);
    return std::clamp(v, lo + margin, hi - margin);
  };
  return {one(p.x(), x_min, x_max), one(p.y(), y_min, y_max)};
}

model::Pose2D CompetenceArea::clamp(const model::Pose2D& pose, double margin) const {
  const Eigen::Vector2d p = clamp(Eigen::Vector2d(pose.x, pose.y), margin);
  return {p.x(), p.y(), pose.theta};
}

const CompetenceArea* CompetenceAreas::of(model::PlayerId player) const {
  for (const auto& a : areas) {
    if (a.player == player) return &a;
  }
  return nullptr;
}

CompetenceAreas parse_competence_areas(const std::string& text, const std::string& source) {
  std::vector<ConfigProblem> problems;
  const auto root = parse_toml(text, source, problems);
  if (!root) refuse(ErrorCode::config_syntax, problems);
  TomlReader reader(problems, source);
  reader.allow(*root, "", {"area"});
  CompetenceAreas out;
  out.source = source;
  const auto* list = (*root)["area"].as_array();
  if (list == nullptr || list->empty()) {
    reader.problem(*root, "expected at least one [[area]] table");
    refuse(ErrorCode::config_invalid, problems);
  }
  static const std::vector<std::string> kRoles{"active", "strategic", "support", "goalkeeper"};
  std::vector<int> lines;  // of each accepted area, for the overlap message
  for (const auto& node : *list) {
    const auto* t = node.as_table();
    if (t == nullptr) {
      reader.problem(node, "'area' must be an array of tables ([[area]])");
      continue;
    }
    reader.allow(*t, "", {"player", "role", "x", "y"});
    for (const char* key : {"player", "role", "x", "y"}) {
      if (!t->contains(key)) reader.problem(*t, fmt::format("[[area]] needs '{}'", key));
    }
    const auto player = reader.integer(*t, "player", "", 1, 255);
    const auto role = reader.choice(*t, "role", "", kRoles);
    const auto x = reader.tuple(*t, "x", "", 2, "[min, max] in metres");
    const auto y = reader.tuple(*t, "y", "", 2, "[min, max] in metres");
    bool ok = player && role && x && y;
    for (const auto& [key, range] : {std::pair{"x", x}, std::pair{"y", y}}) {
      if (range && !((*range)[0] < (*range)[1])) {
        reader.problem(*t->get(key), fmt::format("'{}' must have min < max", key));
        ok = false;
      }
    }
    if (!ok) continue;
    CompetenceArea a;
    a.player = static_cast<model::PlayerId>(*player);
    a.role = std::array{model::Role::active, model::Role::strategic, model::Role::support,
                        model::Role::goalkeeper}[*role];
    a.x_min = (*x)[0], a.x_max = (*x)[1], a.y_min = (*y)[0], a.y_max = (*y)[1];
    bool clash = false;
    for (std::size_t i = 0; i < out.areas.size() && !clash; ++i) {
      if (out.areas[i].player == a.player) {
        reader.problem(*t, fmt::format("player {} has two areas", int{a.player}));
        clash = true;
      } else if (overlap(out.areas[i], a)) {
        reader.problem(*t, fmt::format("the area of player {} overlaps the one of player {} "
                                       "(line {})",
                                       int{a.player}, int{out.areas[i].player}, lines[i]));
        clash = true;
      }
    }
    if (clash) continue;
    out.areas.push_back(a);
    lines.push_back(static_cast<int>(t->source().begin.line));
  }
  if (!reader.clean()) refuse(ErrorCode::config_invalid, problems);
  return out;
}

CompetenceAreas load_competence_areas(const std::filesystem::path& file) {
  return parse_competence_areas(read_text_file(file), file.string());
}

}  // namespace csf::strategy
