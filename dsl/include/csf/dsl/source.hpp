#pragma once
// Source text and positions. Lines and columns count from 1; columns count bytes.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace csf::dsl {

struct SourcePos {
  int line = 1;
  int column = 1;
  std::size_t offset = 0;
};

struct SourceRange {
  SourcePos begin;
  SourcePos end;  // one past the last character
};

/// One loaded file: its name as given (for messages), its text and where its lines start.
class SourceFile {
 public:
  SourceFile(std::string name, std::string text);
  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  /// The text of line `line` (1-based) without its newline; empty past the end.
  std::string_view line(int line) const;
  int line_count() const { return static_cast<int>(line_starts_.size()); }
  /// Position of a byte offset.
  SourcePos position(std::size_t offset) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

using SourceFilePtr = std::shared_ptr<const SourceFile>;

}  // namespace csf::dsl
