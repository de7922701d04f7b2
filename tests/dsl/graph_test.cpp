// csf graph's DOT export: the nodes, edges and labels of a small network (in the style of the
// paper's Fig. 15), escaping of names, and that the output is stable.
#include <gtest/gtest.h>

#include <string>

#include "csf/dsl/compiler.hpp"
#include "csf/dsl/graph.hpp"

namespace csf::dsl {
namespace {

// Two goals with relevance conditions, like Fig. 15's "soccer goal" and "cooperate". GetBall
// feeds ShootGoal and Dribble; ShootGoal achieves score but undoes keep's condition (a
// protected-goal link) and Dribble's precondition (a conflictor); Dribble undoes ShootGoal's.
const char* const kNetwork = R"ebn(network striker {
  proposition role_active;
  proposition have_ball;
  proposition ball_close = ramp_down(ball.distance, 0.3 m, 1.5 m);
  proposition in_shoot_range;
  proposition ball_in_opp_goal;

  goal score { condition: ball_in_opp_goal; relevance: role_active; importance: 1.0; }
  goal keep { condition: have_ball; relevance: not role_active; importance: 0.4; }

  module GetBall { skill: GetBall; pre: ball_close and not have_ball; effect: have_ball 0.8; }
  module ShootGoal {
    skill: Kick;
    pre: have_ball and in_shoot_range;
    effect: ball_in_opp_goal 0.6;
    effect: not have_ball 0.9;
  }
  module Dribble { skill: Dribble; pre: have_ball; effect: not in_shoot_range 0.3; }
}
)ebn";

std::string dot_of(const std::string& text) {
  const CompileResult result = compile_text(text, "striker.ebn", ".");
  EXPECT_TRUE(result.network) << (result.diagnostics.items().empty()
                                      ? ""
                                      : render(result.diagnostics.items()[0]));
  return result.network ? to_dot(*result.network) : "";
}

bool has(const std::string& dot, const std::string& line) {
  return dot.find(line) != std::string::npos;
}

TEST(Graph, IsADirectedGraphWithGoalsOnTop) {
  const std::string dot = dot_of(kNetwork);
  EXPECT_EQ(dot.rfind("digraph \"striker\" {\n", 0), 0u) << dot;
  EXPECT_TRUE(has(dot, "  rankdir=BT;\n")) << dot;
  EXPECT_TRUE(has(dot, "rank=sink;")) << dot;
  EXPECT_EQ(dot.substr(dot.size() - 2), "}\n");
}

TEST(Graph, GoalsAreEllipsesWithConditionImportanceAndRelevance) {
  const std::string dot = dot_of(kNetwork);
  EXPECT_TRUE(has(dot,
                  "\"goal:score\" [shape=ellipse, label=\"score\\ncondition: ball_in_opp_goal\\n"
                  "importance: 1\\nrelevance: role_active\"];"))
      << dot;
  EXPECT_TRUE(has(dot,
                  "\"goal:keep\" [shape=ellipse, label=\"keep\\ncondition: have_ball\\n"
                  "importance: 0.4\\nrelevance: not role_active\"];"))
      << dot;
}

TEST(Graph, ModulesAreBoxesWithTheirPreconditions) {
  const std::string dot = dot_of(kNetwork);
  EXPECT_TRUE(
      has(dot,
          "\"module:GetBall\" [shape=box, label=\"GetBall\\npre: ball_close and not have_ball\"];"))
      << dot;
  // The skill is named when it differs from the module.
  EXPECT_TRUE(has(dot,
                  "\"module:ShootGoal\" [shape=box, label=\"ShootGoal\\nskill: Kick\\n"
                  "pre: have_ball and in_shoot_range\"];"))
      << dot;
}

TEST(Graph, LongPreconditionsSpanSeveralLabelLines) {
  const std::string dot = dot_of(
      "network n { proposition ball_seen; proposition have_ball; proposition stalled; proposition "
      "long_in_penalty_area; proposition x; goal g { condition: x; }\n"
      "module GoToBall { skill: S; pre: ball_seen and not have_ball and not stalled and not "
      "long_in_penalty_area; effect: x 0.5; } }");
  // About 40 characters a line; the module's skill is named as it differs from the module.
  EXPECT_TRUE(has(dot,
                  "label=\"GoToBall\\nskill: S\\npre: ball_seen and not have_ball\\nand not stalled"
                  "\\nand not long_in_penalty_area\"];"))
      << dot;
}

TEST(Graph, EffectLinksToGoalsCarryTheirStrength) {
  const std::string dot = dot_of(kNetwork);
  EXPECT_TRUE(has(dot, "  \"module:ShootGoal\" -> \"goal:score\" [label=\"0.6\"];\n")) << dot;
  EXPECT_TRUE(has(dot, "  \"module:GetBall\" -> \"goal:keep\" [label=\"0.8\"];\n")) << dot;
  // ShootGoal's `not have_ball` works against keep's condition: a protected-goal link.
  EXPECT_TRUE(
      has(dot,
          "  \"module:ShootGoal\" -> \"goal:keep\" [label=\"0.9\", style=dashed, color=red, "
          "fontcolor=red];\n"))
      << dot;
  EXPECT_FALSE(has(dot, "\"module:Dribble\" -> \"goal:")) << dot;
}

TEST(Graph, SuccessorAndConflictorLinksBetweenModules) {
  const std::string dot = dot_of(kNetwork);
  // GetBall achieves have_ball, a precondition of ShootGoal and of Dribble.
  EXPECT_TRUE(
      has(dot,
          "  \"module:GetBall\" -> \"module:ShootGoal\" [label=\"0.8\", tooltip=\"have_ball\", "
          "color=gray50, fontcolor=gray50];\n"))
      << dot;
  EXPECT_TRUE(
      has(dot,
          "  \"module:GetBall\" -> \"module:Dribble\" [label=\"0.8\", tooltip=\"have_ball\", "
          "color=gray50, fontcolor=gray50];\n"))
      << dot;
  // ShootGoal's `not have_ball` is GetBall's precondition: a successor link too.
  EXPECT_TRUE(
      has(dot,
          "  \"module:ShootGoal\" -> \"module:GetBall\" [label=\"0.9\", tooltip=\"not have_ball\", "
          "color=gray50"))
      << dot;
  // ...and it undoes Dribble's precondition have_ball: a conflictor.
  EXPECT_TRUE(
      has(dot,
          "  \"module:ShootGoal\" -> \"module:Dribble\" [label=\"0.9\", tooltip=\"have_ball\", "
          "style=dashed"))
      << dot;
  EXPECT_TRUE(has(
      dot,
      "  \"module:Dribble\" -> \"module:ShootGoal\" [label=\"0.3\", tooltip=\"in_shoot_range\", "
      "style=dashed"))
      << dot;
  EXPECT_FALSE(has(dot, "\"module:GetBall\" -> \"module:GetBall\"")) << dot;  // no self-links
}

TEST(Graph, NamesAreEscaped) {
  Network net;
  net.name = "a \"quoted\" \\ net";
  net.propositions.push_back({"p\"q", true, {}});
  net.goals.push_back({"g\\1", Literal{0, false}, 0.5, {}});
  Module m;
  m.name = "M\"x";
  m.skill = "M\"x";
  m.effects.push_back({Literal{0, false}, 0.25});
  m.uses.push_back({0, 1});
  net.modules.push_back(m);
  net.resources.push_back({"body", 1});
  build_links(net);
  const std::string dot = to_dot(net);
  EXPECT_EQ(dot.rfind("digraph \"a \\\"quoted\\\" \\\\ net\" {\n", 0), 0u) << dot;
  EXPECT_TRUE(has(
      dot,
      "\"goal:g\\\\1\" [shape=ellipse, label=\"g\\\\1\\ncondition: p\\\"q\\nimportance: 0.5\"];"))
      << dot;
  EXPECT_TRUE(has(dot, "\"module:M\\\"x\" [shape=box, label=\"M\\\"x\"];")) << dot;
  EXPECT_TRUE(has(dot, "\"module:M\\\"x\" -> \"goal:g\\\\1\" [label=\"0.25\"];")) << dot;
}

TEST(Graph, OutputIsStable) {
  const std::string first = dot_of(kNetwork);
  EXPECT_EQ(dot_of(kNetwork), first);
  // The whole text of a minimal network, so that any change of layout is deliberate.
  EXPECT_EQ(dot_of("network n { proposition a; proposition b; goal g { condition: b; }\n"
                   "module m { skill: m; pre: a; effect: b 0.5; } }"),
            R"dot(digraph "n" {
  rankdir=BT;
  node [fontname="Helvetica", fontsize=11];
  edge [fontname="Helvetica", fontsize=10];

  // Goals, all on the top rank.
  {
    rank=sink;
    "goal:g" [shape=ellipse, label="g\ncondition: b\nimportance: 1"];
  }

  // Competence modules.
  "module:m" [shape=box, label="m\npre: a"];

  // Effects on goal conditions (dashed red: the effect undoes the goal condition).
  "module:m" -> "goal:g" [label="0.5"];

  // Module links: successor (solid grey, the effect is the other's precondition) and
  // conflictor (dashed, the effect undoes it); the tooltip names the precondition.
}
)dot");
}

}  // namespace
}  // namespace csf::dsl
