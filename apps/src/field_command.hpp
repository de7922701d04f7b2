#pragma once
// csf field render: a role's potential field in a scene as a heat map (like Figs. 9–11 of the
// paper). A plain function like the other subcommands (commands.hpp); CLI11 stays in main.cpp.
#include <filesystem>
#include <string>

namespace csf::app {

struct FieldRenderOptions {
  std::filesystem::path scene;        // scene file (TOML; fields/scenes/)
  std::string role;                   // active, strategic or support
  std::filesystem::path output;       // the PNG to write
  std::filesystem::path definitions;  // directory with <role>.toml; empty: the shipped ones
  double pixels_per_metre = 80.0;
  bool quiet = false;  // no pose line on stdout
};
/// 0 ok, 1 the scene or the field definition has errors, 2 usage or I/O error.
int field_render_command(const FieldRenderOptions& options);

}  // namespace csf::app
