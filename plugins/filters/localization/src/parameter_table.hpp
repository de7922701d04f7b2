#pragma once
// Component parameters bound to members of a library config struct: one table per component
// gives each parameter its name, unit, description and range, and the member it sets, so the
// defaults come from the library (one source of the figures) and declaring and reading cannot
// drift apart.
#include <cstdint>
#include <string>
#include <vector>

#include <csf/component.hpp>
#include <csf/parameters.hpp>

namespace csf::localization {

template <class Config>
struct RealParameter {
  const char* name;
  const char* unit;
  const char* description;
  double lo, hi;
  double Config::*member;
};

template <class Config>
struct IntegerParameter {
  const char* name;
  const char* description;
  double lo, hi;
  int Config::*member;
};

template <class Config>
void declare(ComponentSpec& spec, const Config& defaults,
             const std::vector<RealParameter<Config>>& reals,
             const std::vector<IntegerParameter<Config>>& integers = {}) {
  for (const auto& p : reals) {
    spec.parameter(
        ParameterSpec::real(p.name, defaults.*p.member, p.unit, p.description).range(p.lo, p.hi));
  }
  for (const auto& p : integers) {
    spec.parameter(
        ParameterSpec::integer(p.name, defaults.*p.member, p.description).range(p.lo, p.hi));
  }
}

template <class Config>
void read(const Parameters& parameters, Config& config,
          const std::vector<RealParameter<Config>>& reals,
          const std::vector<IntegerParameter<Config>>& integers = {}) {
  for (const auto& p : reals) config.*p.member = parameters.real(p.name);
  for (const auto& p : integers) {
    config.*p.member = static_cast<int>(parameters.integer(p.name));
  }
}

}  // namespace csf::localization
