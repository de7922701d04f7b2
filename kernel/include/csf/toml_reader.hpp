#pragma once
// Reading TOML tables into plain data while collecting every problem, each at the file, line and
// column of the key it is about and naming the dotted key: unknown keys with "did you mean",
// wrong types, numbers out of range, missing tables, tuples of the wrong shape, strings outside a
// set of choices. Used by the file formats outside the kernel (scenarios, field definitions,
// scenes); a static library of its own (csf::toml_reader) so that the kernel's public API stays
// free of toml++, which only code reading TOML should see.
#include <toml++/toml.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "csf/config.hpp"

namespace csf {

/// How a TomlReader words its problems. The file formats grew their own wording before they shared
/// this reader; each keeps its own so that the messages people (and tests, and docs) already know
/// stay as they are.
struct TomlWording {
  /// inf and nan are not numbers: "'k' must be a finite number". When false they are numbers
  /// outside every range ("'k' = inf is out of range") and a wrong type reads "must be a number".
  bool finite_numbers = true;
  /// A string outside the choices reads "allowed: one of {a, b}" rather than "allowed: {a, b}".
  bool say_one_of = false;
};

class TomlReader {
 public:
  TomlReader(std::vector<ConfigProblem>& problems, std::string source, TomlWording wording = {})
      : problems_(problems), source_(std::move(source)), wording_(wording) {}

  /// The file name that every location carries.
  const std::string& source() const { return source_; }
  bool clean() const { return problems_.empty(); }
  /// For "did this part add problems?": compare before and after.
  std::size_t problem_count() const { return problems_.size(); }

  SourceLocation at(const toml::source_region& r) const {
    return {source_, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
  }
  SourceLocation at(const toml::node& node) const { return at(node.source()); }
  void problem(const SourceLocation& where, std::string message) {
    problems_.push_back({where, std::move(message)});
  }
  void problem(const toml::node& node, std::string message) {
    problem(at(node), std::move(message));
  }

  /// Every key of `t` must be one of `known`; `where` is the dotted prefix, e.g. "ball.".
  void allow(const toml::table& t, const std::string& where, const std::vector<std::string>& known);

  /// The sub-table at `key`: null if absent (a problem "missing table" when `required`, at the
  /// location of `parent`), or if it is not a table (a problem).
  const toml::table* table(const toml::table& parent, const char* key,
                           const std::string& where = "", bool required = false);

  /// The value at `key` if it has type T (an integer counts as a double), else nullopt and, if the
  /// key is there with another type, the problem "'<where><key>' must be <type_words>".
  template <class T>
  std::optional<T> value(const toml::table& t, const char* key, const std::string& where,
                         const char* type_words);

  /// A number (integers count) in [lo, hi]; non-finite ones as the TomlWording says.
  std::optional<double> number(const toml::table& t, const char* key, const std::string& where,
                               double lo, double hi);
  /// An integer in [lo, hi].
  std::optional<std::int64_t> integer(const toml::table& t, const char* key,
                                      const std::string& where, std::int64_t lo, std::int64_t hi);
  std::optional<std::string> string(const toml::table& t, const char* key,
                                    const std::string& where);
  /// One of `allowed`, as its index; a problem (with "did you mean") otherwise.
  std::optional<std::size_t> choice(const toml::table& t, const char* key, const std::string& where,
                                    const std::vector<std::string>& allowed);

  /// An array of exactly n finite numbers, e.g. pose = [x, y, theta_deg]; `what` is the whole
  /// dotted key and `shape` shows the elements ("[x, y, theta_deg]").
  std::optional<std::vector<double>> tuple(const toml::node& node, std::size_t n,
                                           const std::string& what, const char* shape);
  std::optional<std::vector<double>> tuple(const toml::table& t, const char* key,
                                           const std::string& where, std::size_t n,
                                           const char* shape);

  /// An array of rows [t_s, a, b], times non-negative and non-decreasing; bad rows are skipped.
  std::vector<std::vector<double>> timed_rows(const toml::table& t, const char* key,
                                              const std::string& where, const char* shape);

 private:
  void wrong_type(const toml::node& node, const char* key, const std::string& where,
                  const char* type_words);

  std::vector<ConfigProblem>& problems_;
  std::string source_;
  TomlWording wording_;
};

template <class T>
std::optional<T> TomlReader::value(const toml::table& t, const char* key, const std::string& where,
                                   const char* type_words) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return std::nullopt;
  if constexpr (std::is_same_v<T, double>) {
    if (auto i = node->value_exact<std::int64_t>()) return static_cast<double>(*i);
  }
  if (auto v = node->value_exact<T>()) return *v;
  wrong_type(*node, key, where, type_words);
  return std::nullopt;
}

/// Parses `text` as TOML; a syntax error becomes a problem at its place and the result is empty.
std::optional<toml::table> parse_toml(std::string_view text, const std::string& source_name,
                                      std::vector<ConfigProblem>& problems);
/// The file's text; throws csf::Error(io) "<file>: cannot read: <reason>".
std::string read_text_file(const std::filesystem::path& file);
/// Problems in file order, as people read them (parsers visit tables in their own order).
void sort_problems(std::vector<ConfigProblem>& problems);

/// A whole document into a T: parses `text`, calls read(reader, root, value) on a default T, and
/// sorts the problems; the value only if there were none.
template <class T, class Read>
std::optional<T> read_toml_document(std::string_view text, const std::string& source_name,
                                    std::vector<ConfigProblem>& problems, Read&& read) {
  const auto root = parse_toml(text, source_name, problems);
  if (!root) return std::nullopt;
  T value{};
  TomlReader reader(problems, source_name);
  read(reader, *root, value);
  sort_problems(problems);
  if (!problems.empty()) return std::nullopt;
  return value;
}

}  // namespace csf
