// E007: the modules' skills and their parameters against what the plugins declare.
#include <fmt/format.h>

#include "checker.hpp"
#include "csf/dsl/parser.hpp"
#include "csf/registry.hpp"
#include "csf/suggest.hpp"

namespace csf::dsl {

namespace {

const char* value_words(const ast::Value& v) {
  switch (v.kind) {
    case ast::Value::Kind::number: return v.number.unit.empty() ? "a plain number" : "a number with a unit";
    case ast::Value::Kind::string: return "a string";
    case ast::Value::Kind::boolean: return "a boolean";
    case ast::Value::Kind::identifier: return "a name";
  }
  return "?";
}

}  // namespace

void check_skills(Network& network, const Origins& origins, const ComponentRegistry& components,
                  Diagnostics& diagnostics) {
  std::vector<std::string> skills;
  for (const auto* type : components.types()) {
    if (type->spec.kind() == ComponentKind::skill) skills.push_back(type->spec.name());
  }
  for (std::size_t k = 0; k < network.modules.size(); ++k) {
    Module& module = network.modules[k];
    const auto& where = origins.skill[k];
    const ComponentType* type = components.find(module.skill);
    if (type == nullptr || type->spec.kind() != ComponentKind::skill) {
      diagnostics.error("E007", where.file, where.range,
                        fmt::format("unknown skill '{}'{}", module.skill,
                                    type ? fmt::format(" ('{}' is a {} component)", module.skill,
                                                       to_string(type->spec.kind()))
                                         : did_you_mean(module.skill, skills)));
      continue;
    }
    for (std::size_t i = 0; i < module.parameters.size(); ++i) {
      RawParameter& raw = module.parameters[i];
      const ast::Value& value = *origins.parameter_values[k][i];
      const auto& at = origins.parameters[k][i];
      const ParameterSpec* spec = type->spec.find_parameter(raw.name);
      if (spec == nullptr) {
        std::vector<std::string> names;
        for (const auto& p : type->spec.parameters()) names.push_back(p.name);
        const auto& name_at = origins.parameter_names[k][i];
        diagnostics.error("E007", name_at.file, name_at.range,
                          fmt::format("skill '{}' has no parameter '{}'{}", module.skill, raw.name,
                                      did_you_mean(raw.name, names)));
        continue;
      }
      auto wrong = [&](const std::string& expected) {
        diagnostics.error("E007", at.file, at.range,
                          fmt::format("parameter '{}' of skill '{}' is {}, not {}", raw.name, module.skill,
                                      expected, value_words(value)));
      };
      switch (spec->type) {
        case ParameterType::boolean:
          if (value.kind != ast::Value::Kind::boolean) wrong("a boolean");
          break;
        case ParameterType::string:
          if (value.kind != ast::Value::Kind::string) wrong("a string");
          break;
        case ParameterType::enumeration:
          if (value.kind != ast::Value::Kind::string && value.kind != ast::Value::Kind::identifier) {
            wrong("one of " + spec->allowed().substr(7));
          }
          break;
        case ParameterType::integer:
          if (value.kind != ast::Value::Kind::number || !value.number.integer || !value.number.unit.empty()) {
            wrong("an integer");
          }
          break;
        case ParameterType::real: {
          if (value.kind != ast::Value::Kind::number) {
            wrong(spec->unit.empty() ? "a number" : "a number in " + spec->unit);
            break;
          }
          double factor = 1.0;
          ast::Dimension wanted = ast::Dimension::none;
          const bool known_unit = spec->unit.empty() || unit_info(spec->unit, factor, wanted);
          if (known_unit && value.number.dimension != wanted) {
            wrong(spec->unit.empty() ? "a plain number" : fmt::format("a {} ({})", to_string(wanted), spec->unit));
            break;
          }
          // Values are SI; a skill declaring e.g. "cm" gets centimetres.
          raw.value = value.number.value / factor;
          break;
        }
      }
    }
    std::vector<ParameterProblem> problems;
    Parameters::validate(module.skill, type->spec.parameters(), module.parameters, problems);
    for (const auto& p : problems) {
      if (p.code != ErrorCode::parameter_range) continue;  // the others are reported above
      for (std::size_t i = 0; i < module.parameters.size(); ++i) {
        if (p.message.find("'" + module.parameters[i].name + "'") != std::string::npos) {
          diagnostics.error("E004", origins.parameters[k][i].file, origins.parameters[k][i].range, p.message);
          break;
        }
      }
    }
  }
}

}  // namespace csf::dsl
