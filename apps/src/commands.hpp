#pragma once
// The subcommands of `csf`, as plain functions (CLI11 stays in main.cpp). Each returns the
// process exit status: 0 ok, 1 the input has errors, 2 usage or I/O error.
#include <filesystem>
#include <string>
#include <vector>

namespace csf::app {

enum class OutputFormat { text, json };

struct PluginsOptions {
  std::vector<std::filesystem::path> paths;  // --path, searched before CSF_PLUGIN_PATH
  bool defaults = true;                      // also the build tree and the installed directory
  OutputFormat format = OutputFormat::text;
};
int plugins_command(const PluginsOptions& options);

struct ConfigCheckOptions {
  std::filesystem::path file;
  std::vector<std::filesystem::path> plugin_paths;  // --plugins, in addition to the file's
  OutputFormat format = OutputFormat::text;
};
int config_check_command(const ConfigCheckOptions& options);

struct LintOptions {
  std::vector<std::filesystem::path> files;
  std::vector<std::filesystem::path> plugin_dirs;  // --plugins: check skills against these
  bool werror = false;
  OutputFormat format = OutputFormat::text;
};
int lint_command(const LintOptions& options);

struct EbnEvalOptions {
  std::filesystem::path file;
  std::filesystem::path state;
  bool trace = false;
  int decisions = 1;
};
int ebn_eval_command(const EbnEvalOptions& options);

struct FmtOptions {
  std::vector<std::filesystem::path> files;
  bool check = false;  // report files that are not formatted, change nothing
};
int fmt_command(const FmtOptions& options);

struct GraphOptions {
  std::filesystem::path file;
  std::filesystem::path output;  // empty: stdout
};
int graph_command(const GraphOptions& options);

}  // namespace csf::app
