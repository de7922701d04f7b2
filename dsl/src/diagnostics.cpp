#include "csf/dsl/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace csf::dsl {

Diagnostic& Diagnostics::error(std::string code, const SourceFilePtr& file, SourceRange range,
                               std::string message) {
  items_.push_back({Severity::error, std::move(code), std::move(message), file, range, {}});
  return items_.back();
}

Diagnostic& Diagnostics::warning(std::string code, const SourceFilePtr& file, SourceRange range,
                                 std::string message) {
  items_.push_back({Severity::warning, std::move(code), std::move(message), file, range, {}});
  return items_.back();
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

std::size_t Diagnostics::warning_count() const {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::warning; }));
}

void Diagnostics::sort() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    const std::string fa = a.file ? a.file->name() : "";
    const std::string fb = b.file ? b.file->name() : "";
    if (fa != fb) return fa < fb;
    return std::pair(a.range.begin.line, a.range.begin.column) <
           std::pair(b.range.begin.line, b.range.begin.column);
  });
}

void Diagnostics::promote_warnings() {
  for (auto& d : items_) {
    if (d.severity == Severity::warning) d.severity = Severity::error;
  }
}

namespace {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
  }
  return "?";
}

std::string location(const SourceFilePtr& file, const SourceRange& range) {
  if (!file) return "csf";
  return fmt::format("{}:{}:{}", file->name(), range.begin.line, range.begin.column);
}

// The source line and a caret line under the range (one line only).
std::string excerpt(const SourceFilePtr& file, const SourceRange& range, bool color) {
  if (!file) return {};
  const std::string_view line = file->line(range.begin.line);
  if (line.empty() && range.begin.line > file->line_count()) return {};
  std::string caret(static_cast<std::size_t>(std::max(0, range.begin.column - 1)), ' ');
  for (std::size_t i = 0; i < caret.size() && i < line.size(); ++i) {
    if (line[i] == '\t') caret[i] = '\t';  // keep alignment under tabs
  }
  int width = range.end.line == range.begin.line ? range.end.column - range.begin.column : 1;
  width = std::max(1, std::min(width, static_cast<int>(line.size()) - range.begin.column + 2));
  std::string marks = "^" + std::string(static_cast<std::size_t>(width - 1), '~');
  if (color) marks = "\x1b[1;32m" + marks + "\x1b[0m";
  return fmt::format("{:>5} | {}\n      | {}{}\n", range.begin.line, line, caret, marks);
}

}  // namespace

std::string render(const Diagnostic& d, const RenderOptions& options) {
  std::string severity = severity_name(d.severity);
  if (options.color) {
    severity = (d.severity == Severity::error ? "\x1b[1;31m" : "\x1b[1;35m") + severity + "\x1b[0m";
  }
  std::string out = fmt::format("{}: {}[{}]: {}\n", location(d.file, d.range), severity, d.code, d.message);
  if (options.caret) out += excerpt(d.file, d.range, options.color);
  for (const auto& note : d.notes) {
    out += fmt::format("{}: note: {}\n", location(note.file, note.range), note.message);
    if (options.caret) out += excerpt(note.file, note.range, options.color);
  }
  return out;
}

std::string to_json(const std::vector<Diagnostic>& diagnostics) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : diagnostics) {
    nlohmann::json j{{"file", d.file ? d.file->name() : ""},
                     {"line", d.range.begin.line},
                     {"column", d.range.begin.column},
                     {"end_line", d.range.end.line},
                     {"end_column", d.range.end.column},
                     {"severity", severity_name(d.severity)},
                     {"code", d.code},
                     {"message", d.message}};
    if (!d.notes.empty()) {
      j["notes"] = nlohmann::json::array();
      for (const auto& n : d.notes) {
        j["notes"].push_back({{"file", n.file ? n.file->name() : ""},
                              {"line", n.range.begin.line},
                              {"column", n.range.begin.column},
                              {"message", n.message}});
      }
    }
    out.push_back(std::move(j));
  }
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace csf::dsl
