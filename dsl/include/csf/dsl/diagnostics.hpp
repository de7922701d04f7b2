#pragma once
// Diagnostics of the network language (codes and wording: shared/DSL.md). All problems of a run
// are collected; they are printed gcc-style (with a caret excerpt on a terminal) or as JSON.
#include <string>
#include <vector>

#include "csf/dsl/source.hpp"

namespace csf::dsl {

enum class Severity { error, warning, note };

struct DiagnosticNote {
  std::string message;
  SourceFilePtr file;
  SourceRange range;
};

struct Diagnostic {
  Severity severity = Severity::error;
  std::string code;  // "E002", "W101"
  std::string message;
  SourceFilePtr file;  // may be null for problems without a file position
  SourceRange range;
  std::vector<DiagnosticNote> notes;
};

class Diagnostics {
 public:
  Diagnostic& error(std::string code, const SourceFilePtr& file, SourceRange range, std::string message);
  Diagnostic& warning(std::string code, const SourceFilePtr& file, SourceRange range,
                      std::string message);
  void add(Diagnostic d) { items_.push_back(std::move(d)); }

  const std::vector<Diagnostic>& items() const { return items_; }
  bool has_errors() const;
  std::size_t error_count() const;
  std::size_t warning_count() const;
  /// Sorts by file, then position, keeping the order of equal positions.
  void sort();
  /// Turns warnings into errors (--werror).
  void promote_warnings();

 private:
  std::vector<Diagnostic> items_;
};

struct RenderOptions {
  bool caret = false;  // source line with ^~~~ under the range (on a terminal)
  bool color = false;
};

/// "file:line:col: error[E002]: message" (+ excerpt, + notes as "file:line:col: note: ...").
std::string render(const Diagnostic& d, const RenderOptions& options = {});
/// The JSON array of DSL.md: file, line, column, end_line, end_column, severity, code, message
/// (notes are an extension: "notes": [{file, line, column, message}]).
std::string to_json(const std::vector<Diagnostic>& diagnostics);

}  // namespace csf::dsl
