#pragma once
// Typed component parameters: the declaration (ParameterSpec, with default, range, unit and
// description), raw values as they come from TOML or a network's module block (ParameterValue
// with where it was written), and the validated set a component reads (Parameters).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "csf/error.hpp"
#include "csf/export.hpp"

namespace csf {

enum class ParameterType { boolean, integer, real, string, enumeration };
CSF_API const char* to_string(ParameterType type);

/// A parameter's value. Reals are stored in the SI unit the spec names.
using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;
CSF_API std::string to_string(const ParameterValue& value);

/// Where a raw value was written, for error messages ("config.toml:12:7").
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  bool known() const { return line > 0; }
};
CSF_API std::string to_string(const SourceLocation& where);

struct CSF_API ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::real;
  ParameterValue default_value = 0.0;
  std::string unit;  // for reals: "m", "m/s", "rad", "1/s", ... ; empty = dimensionless
  std::string description;
  std::optional<double> min;  // inclusive, for integer and real
  std::optional<double> max;
  std::vector<std::string> choices;  // for enumeration

  // Builders, so a declaration reads as one expression.
  static ParameterSpec boolean(std::string name, bool default_value, std::string description);
  static ParameterSpec integer(std::string name, std::int64_t default_value,
                               std::string description);
  static ParameterSpec real(std::string name, double default_value, std::string unit,
                            std::string description);
  static ParameterSpec string(std::string name, std::string default_value, std::string description);
  static ParameterSpec enumeration(std::string name, std::string default_value,
                                   std::vector<std::string> choices, std::string description);
  ParameterSpec& range(std::optional<double> lo, std::optional<double> hi);

  /// "[0, 10] 1/s", "one of {fast, slow}", "any" — the allowed values in words.
  std::string allowed() const;
};

/// A value to be assigned to a parameter, with where it came from.
struct RawParameter {
  std::string name;
  ParameterValue value;
  SourceLocation where;
};

/// One validation problem; validate() collects all of them.
struct ParameterProblem {
  std::string message;  // names the component, the parameter and the allowed values
  SourceLocation where;
  ErrorCode code = ErrorCode::parameter_range;  // parameter_unknown / _type / _range
};

/// The validated parameters of one component instance: every declared parameter has a value.
class CSF_API Parameters {
 public:
  Parameters() = default;

  bool boolean(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  double real(const std::string& name) const;
  const std::string& string(const std::string& name) const;  // also for enumerations
  const ParameterValue& value(const std::string& name) const;
  bool contains(const std::string& name) const { return values_.count(name) != 0; }
  const std::map<std::string, ParameterValue>& values() const { return values_; }

  /// Validates raw values against the declaration of component `component`, fills defaults, and
  /// returns the set; every problem is appended to `problems` (the result is then incomplete).
  static Parameters validate(const std::string& component, const std::vector<ParameterSpec>& specs,
                             const std::vector<RawParameter>& raw,
                             std::vector<ParameterProblem>& problems);
  /// As above but throws csf::Error with every problem, one per line.
  static Parameters validate_or_throw(const std::string& component,
                                      const std::vector<ParameterSpec>& specs,
                                      const std::vector<RawParameter>& raw);

 private:
  const ParameterValue& at(const std::string& name, ParameterType wanted) const;
  std::map<std::string, ParameterValue> values_;
  std::map<std::string, ParameterType> types_;
};

}  // namespace csf
