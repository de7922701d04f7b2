#pragma once
// Reading a TOML table into plain data while collecting every problem, each at the file, line
// and column of the key it is about: unknown keys with "did you mean", wrong types, numbers out
// of range, tuples of the wrong shape. Shared by the sections of the scenario parser
// (scenario_parse.cpp, scenario_sections.cpp). Internal to csf_sim.
#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <csf/config.hpp>
#include <csf/suggest.hpp>

namespace csf::sim::detail {

using Numbers = std::vector<double>;

class TomlReader {
 public:
  TomlReader(std::vector<ConfigProblem>& problems, std::string source)
      : problems_(problems), source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  bool clean() const { return problems_.empty(); }

  SourceLocation at(const toml::node& node) const {
    const auto& r = node.source();
    return {source_, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
  }
  void problem(const toml::node& node, std::string message) {
    problems_.push_back({at(node), std::move(message)});
  }
  void problem(const SourceLocation& where, std::string message) {
    problems_.push_back({where, std::move(message)});
  }

  /// Every key of `t` must be one of `known`; `where` is the dotted prefix, e.g. "ball.".
  void allow(const toml::table& t, const std::string& where,
             const std::vector<std::string>& known) {
    for (const auto& [key, node] : t) {
      const std::string k(key.str());
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      const auto& r = key.source();
      problem(
          SourceLocation{source_, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)},
          fmt::format("unknown key '{}{}'{}; known keys: {}", where, k, did_you_mean(k, known),
                      list));
    }
  }

  /// The sub-table at `key`, or null if absent (a problem if it is not a table).
  const toml::table* table(const toml::table& parent, const char* key,
                           const std::string& where = "") {
    const toml::node* node = parent.get(key);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) {
      problem(*node, fmt::format("'{}{}' must be a table", where, key));
      return nullptr;
    }
    return node->as_table();
  }

  /// The value at `key` if it has type T (an integer counts as a double), else nullopt (and a
  /// problem if the key is there with another type).
  template <class T>
  std::optional<T> value(const toml::table& t, const char* key, const std::string& where,
                         const char* type_words) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    if constexpr (std::is_same_v<T, double>) {
      if (auto i = node->value_exact<std::int64_t>()) return static_cast<double>(*i);
    }
    if (auto v = node->value_exact<T>()) return *v;
    problem(*node, fmt::format("'{}{}' must be {}", where, key, type_words));
    return std::nullopt;
  }

  std::optional<double> number_in(const toml::table& t, const char* key, const std::string& where,
                                  double lo, double hi) {
    auto v = value<double>(t, key, where, "a number");
    if (v && !(*v >= lo && *v <= hi)) {
      problem(*t.get(key), fmt::format("'{}{}' = {} is out of range; allowed: [{}, {}]", where, key,
                                       *v, lo, hi));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::int64_t> integer_in(const toml::table& t, const char* key,
                                         const std::string& where, std::int64_t lo,
                                         std::int64_t hi) {
    auto v = value<std::int64_t>(t, key, where, "an integer");
    if (v && !(*v >= lo && *v <= hi)) {
      problem(*t.get(key), fmt::format("'{}{}' = {} is out of range; allowed: [{}, {}]", where, key,
                                       *v, lo, hi));
      return std::nullopt;
    }
    return v;
  }

  /// One of `allowed` strings, as its index.
  std::optional<std::size_t> choice(const toml::table& t, const char* key, const std::string& where,
                                    const std::vector<std::string>& allowed) {
    std::string words = "one of {";
    for (std::size_t i = 0; i < allowed.size(); ++i) words += (i ? ", " : "") + allowed[i];
    words += "}";
    auto v = value<std::string>(t, key, where, ("a string, " + words).c_str());
    if (!v) return std::nullopt;
    const auto it = std::find(allowed.begin(), allowed.end(), *v);
    if (it == allowed.end()) {
      problem(*t.get(key), fmt::format("'{}{}' = \"{}\" is not allowed; allowed: {}{}", where, key,
                                       *v, words, did_you_mean(*v, allowed)));
      return std::nullopt;
    }
    return static_cast<std::size_t>(it - allowed.begin());
  }

  // An array of exactly n finite numbers, e.g. pose = [x, y, theta_deg].
  std::optional<Numbers> tuple(const toml::node& node, std::size_t n, const std::string& what,
                               const char* shape) {
    const toml::array* a = node.as_array();
    Numbers v;
    if (a != nullptr && a->size() == n) {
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
  std::optional<Numbers> tuple(const toml::table& t, const char* key, const std::string& where,
                               std::size_t n, const char* shape) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    return tuple(*node, n, where + key, shape);
  }

  // An array of rows [t_s, a, b], times non-negative and non-decreasing.
  std::vector<Numbers> timed_rows(const toml::table& t, const char* key, const std::string& where,
                                  const char* shape) {
    std::vector<Numbers> rows;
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
      rows.push_back(*v);
    }
    return rows;
  }

 private:
  std::vector<ConfigProblem>& problems_;
  std::string source_;
};

}  // namespace csf::sim::detail
