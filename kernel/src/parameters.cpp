#include "csf/parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "csf/error.hpp"
#include "csf/suggest.hpp"

namespace csf {

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::boolean:
      return "bool";
    case ParameterType::integer:
      return "int";
    case ParameterType::real:
      return "double";
    case ParameterType::string:
      return "string";
    case ParameterType::enumeration:
      return "enum";
  }
  return "?";
}

std::string to_string(const ParameterValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return fmt::format("{}", d); }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
  };
  return std::visit(Visitor{}, value);
}

std::string to_string(const SourceLocation& where) {
  if (where.file.empty() && !where.known()) return "";
  if (!where.known()) return where.file;
  return fmt::format("{}:{}:{}", where.file, where.line, where.column);
}

namespace {
ParameterSpec make_spec(std::string name, ParameterType type, ParameterValue default_value,
                        std::string description) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.default_value = std::move(default_value);
  s.description = std::move(description);
  return s;
}
}  // namespace

ParameterSpec ParameterSpec::boolean(std::string name, bool default_value,
                                     std::string description) {
  return make_spec(std::move(name), ParameterType::boolean, default_value, std::move(description));
}

ParameterSpec ParameterSpec::integer(std::string name, std::int64_t default_value,
                                     std::string description) {
  return make_spec(std::move(name), ParameterType::integer, default_value, std::move(description));
}

ParameterSpec ParameterSpec::real(std::string name, double default_value, std::string unit,
                                  std::string description) {
  ParameterSpec s =
      make_spec(std::move(name), ParameterType::real, default_value, std::move(description));
  s.unit = std::move(unit);
  return s;
}

ParameterSpec ParameterSpec::string(std::string name, std::string default_value,
                                    std::string description) {
  return make_spec(std::move(name), ParameterType::string, std::move(default_value),
                   std::move(description));
}

ParameterSpec ParameterSpec::enumeration(std::string name, std::string default_value,
                                         std::vector<std::string> choices,
                                         std::string description) {
  ParameterSpec s = make_spec(std::move(name), ParameterType::enumeration,
                              std::move(default_value), std::move(description));
  s.choices = std::move(choices);
  return s;
}

ParameterSpec& ParameterSpec::range(std::optional<double> lo, std::optional<double> hi) {
  min = lo;
  max = hi;
  return *this;
}

std::string ParameterSpec::allowed() const {
  switch (type) {
    case ParameterType::boolean:
      return "true or false";
    case ParameterType::string:
      return "any string";
    case ParameterType::enumeration: {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      return "one of {" + list + "}";
    }
    case ParameterType::integer:
    case ParameterType::real: {
      const std::string lo = min ? fmt::format("{}", *min) : "-inf";
      const std::string hi = max ? fmt::format("{}", *max) : "inf";
      std::string text = (min || max) ? fmt::format("[{}, {}]", lo, hi) : std::string("any");
      text += type == ParameterType::integer ? " (integer)" : "";
      if (!unit.empty()) text += " " + unit;
      return text;
    }
  }
  return "?";
}

namespace {

const char* value_type_name(const ParameterValue& v) {
  switch (v.index()) {
    case 0:
      return "bool";
    case 1:
      return "int";
    case 2:
      return "double";
    default:
      return "string";
  }
}

std::string type_words(const ParameterSpec& spec) {
  std::string words = to_string(spec.type);
  if (spec.type == ParameterType::real && !spec.unit.empty()) words += " (" + spec.unit + ")";
  return words;
}

// Converts a raw value to the declared type, or returns a problem text.
std::optional<ParameterValue> convert(const std::string& component, const ParameterSpec& spec,
                                      const ParameterValue& raw, std::string& problem,
                                      ErrorCode& code) {
  auto wrong_type = [&] {
    code = ErrorCode::parameter_type;
    problem =
        fmt::format("{}: parameter '{}' must be {}, got {} {}; allowed: {}", component, spec.name,
                    type_words(spec), value_type_name(raw), to_string(raw), spec.allowed());
    return std::nullopt;
  };
  auto out_of_range = [&](double x) -> bool {
    if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max) || std::isnan(x)) {
      problem = fmt::format("{}: parameter '{}' = {} is out of range; allowed: {}", component,
                            spec.name, to_string(raw), spec.allowed());
      return true;
    }
    return false;
  };
  switch (spec.type) {
    case ParameterType::boolean:
      if (!std::holds_alternative<bool>(raw)) return wrong_type();
      return raw;
    case ParameterType::integer: {
      if (!std::holds_alternative<std::int64_t>(raw)) return wrong_type();
      const auto i = std::get<std::int64_t>(raw);
      if (out_of_range(static_cast<double>(i))) return std::nullopt;
      return raw;
    }
    case ParameterType::real: {
      double x = 0;
      if (std::holds_alternative<double>(raw)) {
        x = std::get<double>(raw);
      } else if (std::holds_alternative<std::int64_t>(raw)) {
        x = static_cast<double>(std::get<std::int64_t>(raw));  // TOML writes 2 for 2.0
      } else {
        return wrong_type();
      }
      if (out_of_range(x)) return std::nullopt;
      return ParameterValue(x);
    }
    case ParameterType::string:
      if (!std::holds_alternative<std::string>(raw)) return wrong_type();
      return raw;
    case ParameterType::enumeration: {
      if (!std::holds_alternative<std::string>(raw)) return wrong_type();
      const auto& s = std::get<std::string>(raw);
      if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
        problem =
            fmt::format("{}: parameter '{}' = \"{}\" is not allowed{}; allowed: {}", component,
                        spec.name, s, did_you_mean(s, spec.choices), spec.allowed());
        return std::nullopt;
      }
      return raw;
    }
  }
  return std::nullopt;
}

}  // namespace

Parameters Parameters::validate(const std::string& component,
                                const std::vector<ParameterSpec>& specs,
                                const std::vector<RawParameter>& raw,
                                std::vector<ParameterProblem>& problems) {
  Parameters result;
  for (const auto& spec : specs) {
    result.values_[spec.name] = spec.default_value;
    result.types_[spec.name] = spec.type;
  }
  std::vector<std::string> names;
  for (const auto& spec : specs) names.push_back(spec.name);
  std::set<std::string> seen;
  for (const auto& r : raw) {
    auto spec = std::find_if(specs.begin(), specs.end(),
                             [&](const ParameterSpec& s) { return s.name == r.name; });
    if (spec == specs.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      problems.push_back(
          {fmt::format("{}: unknown parameter '{}'{}; parameters: {}", component, r.name,
                       did_you_mean(r.name, names), known.empty() ? "(none)" : known),
           r.where, ErrorCode::parameter_unknown});
      continue;
    }
    if (!seen.insert(r.name).second) {
      problems.push_back({fmt::format("{}: parameter '{}' is set twice", component, r.name),
                          r.where, ErrorCode::config_invalid});
      continue;
    }
    std::string problem;
    ErrorCode code = ErrorCode::parameter_range;
    if (auto v = convert(component, *spec, r.value, problem, code)) {
      result.values_[r.name] = std::move(*v);
    } else {
      problems.push_back({problem, r.where, code});
    }
  }
  return result;
}

Parameters Parameters::validate_or_throw(const std::string& component,
                                         const std::vector<ParameterSpec>& specs,
                                         const std::vector<RawParameter>& raw) {
  std::vector<ParameterProblem> problems;
  Parameters result = validate(component, specs, raw, problems);
  if (!problems.empty()) {
    std::string text;
    for (const auto& p : problems) {
      if (!text.empty()) text += '\n';
      const std::string where = to_string(p.where);
      if (!where.empty()) text.append(where).append(": ");
      text += p.message;
    }
    throw Error(problems.front().code, text);
  }
  return result;
}

const ParameterValue& Parameters::at(const std::string& name, ParameterType wanted) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    throw Error(ErrorCode::parameter_unknown,
                fmt::format("parameter '{}' is not declared by this component", name));
  }
  const ParameterType type = types_.at(name);
  const bool compatible =
      type == wanted || (wanted == ParameterType::string && type == ParameterType::enumeration);
  if (!compatible) {
    throw Error(ErrorCode::parameter_type, fmt::format("parameter '{}' is declared {}, read as {}",
                                                       name, to_string(type), to_string(wanted)));
  }
  return it->second;
}

bool Parameters::boolean(const std::string& name) const {
  return std::get<bool>(at(name, ParameterType::boolean));
}
std::int64_t Parameters::integer(const std::string& name) const {
  return std::get<std::int64_t>(at(name, ParameterType::integer));
}
double Parameters::real(const std::string& name) const {
  return std::get<double>(at(name, ParameterType::real));
}
const std::string& Parameters::string(const std::string& name) const {
  return std::get<std::string>(at(name, ParameterType::string));
}
const ParameterValue& Parameters::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    throw Error(ErrorCode::parameter_unknown,
                fmt::format("parameter '{}' is not declared by this component", name));
  }
  return it->second;
}

}  // namespace csf
