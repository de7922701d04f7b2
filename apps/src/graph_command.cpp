// csf graph: compile a network file and print it as Graphviz DOT (to stdout or -o FILE), e.g.
//   csf graph networks/striker.ebn | dot -Tsvg > striker.svg
// Exit 0 ok, 1 the file has errors, 2 it cannot be read or the output cannot be written.
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "csf/dsl/graph.hpp"
#include "network_tools.hpp"

namespace csf::app {

int graph_command(const GraphOptions& options) {
  int status = 0;
  const auto network = compile_for_tool(options.file, status);
  if (!network) return status;
  const std::string dot = dsl::to_dot(*network);
  if (options.output.empty()) {
    std::cout << dot << std::flush;
    return std::cout ? 0 : 2;
  }
  std::ofstream out(options.output, std::ios::binary | std::ios::trunc);
  out << dot;
  out.close();
  if (!out) {
    fmt::print(stderr, "error: cannot write '{}'\n", options.output.string());
    return 2;
  }
  return 0;
}

}  // namespace csf::app
