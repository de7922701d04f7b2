#include "csf/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "csf/error.hpp"
#include "csf/suggest.hpp"

namespace csf {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s;
}

}  // namespace

void TomlReader::wrong_type(const toml::node& node, const char* key, const std::string& where,
                            const char* type_words) {
  problem(node, fmt::format("'{}{}' must be {}", where, key, type_words));
}

void TomlReader::allow(const toml::table& t, const std::string& where,
                       const std::vector<std::string>& known) {
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    problem(at(key.source()), fmt::format("unknown key '{}{}'{}; known keys: {}", where, k,
                                          did_you_mean(k, known), join(known)));
  }
}

const toml::table* TomlReader::table(const toml::table& parent, const char* key,
                                     const std::string& where, bool required) {
  const toml::node* node = parent.get(key);
  if (node == nullptr) {
    if (required) {
      // A root table read from a string has no region; point at the file's start then.
      SourceLocation loc = at(parent);
      if (!loc.known()) loc = {source_, 1, 1};
      problem(loc, fmt::format("missing table '[{}{}]'", where, key));
    }
    return nullptr;
  }
  if (!node->is_table()) {
    problem(*node, fmt::format("'{}{}' must be a table", where, key));
    return nullptr;
  }
  return node->as_table();
}

std::optional<double> TomlReader::number(const toml::table& t, const char* key,
                                         const std::string& where, double lo, double hi) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return std::nullopt;
  std::optional<double> v;
  if (auto i = node->value_exact<std::int64_t>()) v = static_cast<double>(*i);
  if (auto d = node->value_exact<double>()) v = *d;
  if (!v || (wording_.finite_numbers && !std::isfinite(*v))) {
    wrong_type(*node, key, where, wording_.finite_numbers ? "a finite number" : "a number");
    return std::nullopt;
  }
  // Written so that nan, when it is let through as a number, is out of every range.
  if (!(*v >= lo && *v <= hi)) {
    problem(*node,
            fmt::format("'{}{}' = {} is out of range; allowed: [{}, {}]", where, key, *v, lo, hi));
    return std::nullopt;
  }
  return v;
}

std::optional<std::int64_t> TomlReader::integer(const toml::table& t, const char* key,
                                                const std::string& where, std::int64_t lo,
                                                std::int64_t hi) {
  auto v = value<std::int64_t>(t, key, where, "an integer");
  if (v && (*v < lo || *v > hi)) {
    problem(*t.get(key),
            fmt::format("'{}{}' = {} is out of range; allowed: [{}, {}]", where, key, *v, lo, hi));
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> TomlReader::string(const toml::table& t, const char* key,
                                              const std::string& where) {
  return value<std::string>(t, key, where, "a string");
}

std::optional<std::size_t> TomlReader::choice(const toml::table& t, const char* key,
                                              const std::string& where,
                                              const std::vector<std::string>& allowed) {
  const std::string set = "{" + join(allowed) + "}";
  const auto v = value<std::string>(t, key, where, ("a string, one of " + set).c_str());
  if (!v) return std::nullopt;
  const auto it = std::find(allowed.begin(), allowed.end(), *v);
  if (it == allowed.end()) {
    problem(*t.get(key),
            fmt::format("'{}{}' = \"{}\" is not allowed; allowed: {}{}{}", where, key, *v,
                        wording_.say_one_of ? "one of " : "", set, did_you_mean(*v, allowed)));
    return std::nullopt;
  }
  return static_cast<std::size_t>(it - allowed.begin());
}

std::optional<std::vector<double>> TomlReader::tuple(const toml::node& node, std::size_t n,
                                                     const std::string& what, const char* shape) {
  std::vector<double> v;
  if (const toml::array* a = node.as_array(); a != nullptr && a->size() == n) {
    for (const auto& e : *a) {
      if (auto i = e.value_exact<std::int64_t>())
        v.push_back(static_cast<double>(*i));
      else if (auto d = e.value_exact<double>(); d && std::isfinite(*d))
        v.push_back(*d);
    }
  }
  if (v.size() != n) {
    problem(node, fmt::format("'{}' must be an array of {} finite numbers {}", what, n, shape));
    return std::nullopt;
  }
  return v;
}

std::optional<std::vector<double>> TomlReader::tuple(const toml::table& t, const char* key,
                                                     const std::string& where, std::size_t n,
                                                     const char* shape) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return std::nullopt;
  return tuple(*node, n, where + key, shape);
}

std::vector<std::vector<double>> TomlReader::timed_rows(const toml::table& t, const char* key,
                                                        const std::string& where,
                                                        const char* shape) {
  std::vector<std::vector<double>> rows;
  const toml::node* node = t.get(key);
  if (node == nullptr) return rows;
  const toml::array* a = node->as_array();
  if (a == nullptr) {
    problem(*node, fmt::format("'{}{}' must be an array of {} rows", where, key, shape));
    return rows;
  }
  for (const auto& row : *a) {
    auto v = tuple(row, 3, where + key, shape);
    if (!v) continue;
    if ((*v)[0] < 0.0 || (!rows.empty() && (*v)[0] < rows.back()[0])) {
      problem(row, fmt::format("'{}{}': time {} s must be non-negative and not before the "
                               "previous row's",
                               where, key, (*v)[0]));
      continue;
    }
    rows.push_back(std::move(*v));
  }
  return rows;
}

std::optional<toml::table> parse_toml(std::string_view text, const std::string& source_name,
                                      std::vector<ConfigProblem>& problems) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    problems.push_back({{source_name, static_cast<int>(begin.line), static_cast<int>(begin.column)},
                        fmt::format("TOML syntax error: {}", e.description())});
    return std::nullopt;
  }
}

std::string read_text_file(const std::filesystem::path& file) {
  // An ifstream opens a directory on Linux and then reads nothing.
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw Error(ErrorCode::io, fmt::format("{}: cannot read: is a directory", file.string()));
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw Error(ErrorCode::io,
                fmt::format("{}: cannot read: {}", file.string(),
                            std::error_code(errno, std::generic_category()).message()));
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void sort_problems(std::vector<ConfigProblem>& problems) {
  std::stable_sort(
      problems.begin(), problems.end(), [](const ConfigProblem& a, const ConfigProblem& b) {
        return std::pair{a.where.line, a.where.column} < std::pair{b.where.line, b.where.column};
      });
}

}  // namespace csf
