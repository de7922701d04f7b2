#pragma once
// Semantic checks of a loaded network and construction of the compiled Network.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "csf/dsl/compiler.hpp"
#include "loader.hpp"

namespace csf::dsl {

/// Where each compiled element came from, for warnings and E007 checks after compilation.
struct Origins {
  struct Where {
    SourceFilePtr file;
    SourceRange range;
    bool main_file = false;
  };
  std::vector<Where> propositions;  // by proposition index (the name's range)
  std::vector<Where> goals;
  std::vector<Where> modules;
  std::vector<std::vector<Where>> preconditions;  // per module, per precondition
  std::vector<Where> skill;                        // per module: the skill name
  std::vector<std::vector<Where>> parameters;      // per module, per parameter: the value
  std::vector<std::vector<Where>> parameter_names;  // per module, per parameter: its name
  std::vector<std::vector<const ast::Value*>> parameter_values;
  std::vector<bool> proposition_used;
  std::vector<bool> proposition_constant;  // derived without any input or feature below it
};

/// Checks everything that needs no plugins; returns the network (null when it has errors or
/// the main file has none).
std::shared_ptr<Network> check_and_build(const LoadedFiles& files, const CompileOptions& options,
                                         Diagnostics& diagnostics, Origins& origins);

/// E007 and E004 for module params against the plugins' skill declarations; converts values to
/// the units the skills declare.
void check_skills(Network& network, const Origins& origins, const ComponentRegistry& components,
                  Diagnostics& diagnostics);

/// W101–W104.
void analyse_links(const Network& network, const Origins& origins, Diagnostics& diagnostics);

}  // namespace csf::dsl
