// csf graph: a compiled network as Graphviz DOT, in the style of the paper's Fig. 15. Links come
// from the network's link tables (built by build_links), so the picture shows exactly what the
// engine spreads activation along. Arrows point from an effect to what it achieves: the goal
// whose condition it is, or the module whose precondition it is; rankdir=BT puts goals on top.
#include "csf/dsl/graph.hpp"

#include <fmt/format.h>

#include <vector>

namespace csf::dsl {

namespace {

// The inside of a DOT double-quoted string: quotes and backslashes escaped, newlines as \n.
std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

std::string quoted(const std::string& s) {
  return "\"" + escape(s) + "\"";
}

// Label lines, each escaped, joined by DOT's centred line break.
std::string label(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) out += (out.empty() ? "" : "\\n") + escape(line);
  return "\"" + out + "\"";
}

// Shortest text that reads back as the same double (0.8, not 0.80000000000000004).
std::string number(double value) {
  return fmt::format("{}", value);
}

std::string literal(const Network& net, const Literal& l) {
  const std::string name = l.proposition < net.propositions.size()
                               ? net.propositions[l.proposition].name
                               : fmt::format("#{}", l.proposition);
  return (l.negated ? "not " : "") + name;
}

// A long conjunction as several label lines of about `width` characters, so boxes stay narrow.
void add_conjunction(std::vector<std::string>& lines, const Network& net, const std::string& head,
                     const std::vector<Literal>& literals, std::size_t width = 40) {
  std::string line = head;
  for (std::size_t i = 0; i < literals.size(); ++i) {
    const std::string piece = (i == 0 ? "" : "and ") + literal(net, literals[i]);
    if (i > 0 && line.size() + 1 + piece.size() > width) {
      lines.push_back(line);
      line = piece;
    } else {
      line += (i == 0 ? "" : " ") + piece;
    }
  }
  lines.push_back(line);
}

// Node ids carry their kind, so a goal and a module can never be mixed up in an edge list.
std::string goal_id(const Network& net, Index g) {
  return quoted("goal:" + net.goals.at(g).name);
}
std::string module_id(const Network& net, Index k) {
  return quoted("module:" + net.modules.at(k).name);
}

}  // namespace

std::string to_dot(const Network& net) {
  std::string out = fmt::format("digraph {} {{\n", quoted(net.name.empty() ? "network" : net.name));
  out += "  rankdir=BT;\n";
  out += "  node [fontname=\"Helvetica\", fontsize=11];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=10];\n";

  out += "\n  // Goals, all on the top rank.\n  {\n    rank=sink;\n";
  for (Index g = 0; g < net.goals.size(); ++g) {
    const Goal& goal = net.goals[g];
    std::vector<std::string> lines{goal.name, "condition: " + literal(net, goal.condition),
                                   "importance: " + number(goal.importance)};
    if (!goal.relevance.empty()) add_conjunction(lines, net, "relevance: ", goal.relevance);
    out += fmt::format("    {} [shape=ellipse, label={}];\n", goal_id(net, g), label(lines));
  }
  out += "  }\n";

  out += "\n  // Competence modules.\n";
  for (Index k = 0; k < net.modules.size(); ++k) {
    const Module& m = net.modules[k];
    std::vector<std::string> lines{m.name};
    if (!m.skill.empty() && m.skill != m.name) lines.push_back("skill: " + m.skill);
    if (!m.preconditions.empty()) add_conjunction(lines, net, "pre: ", m.preconditions);
    out += fmt::format("  {} [shape=box, label={}];\n", module_id(net, k), label(lines));
  }

  // The link tables are by target module k (CSR); a network built without build_links has none.
  const bool goal_links = net.goal_link_begin.size() == net.modules.size() + 1;
  const bool module_links = net.module_link_begin.size() == net.modules.size() + 1;

  out += "\n  // Effects on goal conditions (dashed red: the effect undoes the goal condition).\n";
  for (Index k = 0; goal_links && k < net.modules.size(); ++k) {
    for (Index i = net.goal_link_begin[k]; i < net.goal_link_begin[k + 1]; ++i) {
      const GoalLink& link = net.goal_links.at(i);
      out += fmt::format("  {} -> {} [label={}{}];\n", module_id(net, k), goal_id(net, link.goal),
                         quoted(number(link.expectation)),
                         link.protected_goal ? ", style=dashed, color=red, fontcolor=red" : "");
    }
  }

  out +=
      "\n  // Module links: successor (solid grey, the effect is the other's precondition) and\n"
      "  // conflictor (dashed, the effect undoes it); the tooltip names the precondition.\n";
  for (Index k = 0; module_links && k < net.modules.size(); ++k) {
    for (Index i = net.module_link_begin[k]; i < net.module_link_begin[k + 1]; ++i) {
      const ModuleLink& link = net.module_links.at(i);
      out += fmt::format("  {} -> {} [label={}, tooltip={}, {}];\n", module_id(net, k),
                         module_id(net, link.source), quoted(number(link.expectation)),
                         quoted(literal(net, link.precondition)),
                         link.conflictor
                             ? "style=dashed, color=gray30, fontcolor=gray30, arrowhead=tee"
                             : "color=gray50, fontcolor=gray50");
    }
  }
  out += "}\n";
  return out;
}

}  // namespace csf::dsl
