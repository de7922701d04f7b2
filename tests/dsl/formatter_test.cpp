// csf fmt's formatter against shared/DSL.md and the fmt brief: golden layouts (comments of both
// kinds, params blocks, parentheses), idempotence, formatted files compile to the same network,
// syntax errors are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "csf/dsl/compiler.hpp"
#include "csf/dsl/formatter.hpp"
#include "csf/dsl/parser.hpp"

namespace csf::dsl {
namespace {

std::string formatted(const std::string& text) {
  Diagnostics diagnostics;
  const auto out = format_text(text, "test.ebn", diagnostics);
  EXPECT_TRUE(out.has_value()) << (diagnostics.items().empty() ? ""
                                                               : render(diagnostics.items()[0]));
  return out.value_or("");
}

// A network of the kind the team writes; every construct appears once.
const char* const kStriker = R"ebn(# networks/striker.ebn
network striker {
  params { gamma = 0.8; delta = 0.7; beta = 0.5; theta = 0.8; theta_decay = 0.1; }

  resource kicker units 1;
  proposition role_active;
  proposition have_ball;                                        # input: from the world model
  proposition ball_close = ramp_down(ball.distance, 0.3 m, 1.5 m);  # derived, fuzzy
  proposition in_shoot_range = ramp_down(goal.distance, 1.5 m, 3 m) and goal.free_angle > 5 deg;
  proposition lost = not (have_ball and ball_close) and not in_shoot_range;
  proposition ball_in_opp_goal;

  goal score {
    condition: ball_in_opp_goal;
    relevance: role_active;
    importance: 1.0;
  }
  goal keep { condition: have_ball; importance: 0.4; relevance: role_active and not lost; }

  module GetBall {
    skill: GetBall;
    pre: ball_close and not have_ball;
    effect: have_ball 0.8;
    params { approach_speed = 0.6 m/s; }
  }

  module ShootGoal {
    skill: ShootGoal;
    pre: have_ball and in_shoot_range;
    effect: ball_in_opp_goal 0.6;
    effect: not have_ball 1.0;
    uses: body 1, kicker 1;
  }
}
)ebn";

TEST(Formatter, GoldenLayoutAndComments) {
  const std::string messy = R"ebn(// header comment


import   "common.ebn" ;   // trailing on import
proposition   x;  proposition y = x; # two on one line
network   n   {  # the network
    params{gamma=0.8;
    theta = 0.5 ;}
  proposition
     p = ramp_down(ball.distance,0.3m,1.5   m)  # inside the statement
     and x;



     # about g, its own line
  goal g { condition : not x ; importance: 0.5; relevance: x and
  not y; }
  module M {skill:S; pre: x and not y; effect: x 0.5;
     uses: body 1 , kicker 1;
     params { s = "a \"q\" \\ b"; flag = true; mode = fast; n = -3; }
        # end of M
  }
  module L { skill: T;
    params { aaaaaaaaaaaaa = 1; bbbbbbbbbbbbbbbbbbb = 2; ccccccccccccccccccc = 3; dddddddddddddddddd = 4.5e3 m; }
  } # after L
  resource kicker units 1;

  # last in the network

}
# end of file)ebn";
  const std::string expected = R"ebn(// header comment

import "common.ebn";  // trailing on import

proposition x;
proposition y = x;  # two on one line

network n {  # the network
  params { gamma = 0.8; theta = 0.5; }
  proposition p = ramp_down(ball.distance, 0.3 m, 1.5 m) and x;  # inside the statement

  # about g, its own line
  goal g {
    condition: not x;
    importance: 0.5;
    relevance: x and not y;
  }

  module M {
    skill: S;
    pre: x and not y;
    effect: x 0.5;
    uses: body 1, kicker 1;
    params { s = "a \"q\" \\ b"; flag = true; mode = fast; n = -3; }
    # end of M
  }

  module L {
    skill: T;
    params {
      aaaaaaaaaaaaa = 1;
      bbbbbbbbbbbbbbbbbbb = 2;
      ccccccccccccccccccc = 3;
      dddddddddddddddddd = 4.5e3 m;
    }
  }  # after L

  resource kicker units 1;

  # last in the network
}
# end of file
)ebn";
  EXPECT_EQ(formatted(messy), expected);
}

TEST(Formatter, GoldenExpressionsWithMinimalParentheses) {
  const std::string messy = R"ebn(
proposition a = ((x)) and (not y);
proposition b = not (x and y);
proposition c = (x and y) and z;
proposition d = x and (y and z);
proposition e = not not x;
proposition f = not (x < 3 m);
proposition g = (ramp_up(ball.distance, 1 m, 2 m) < 0.5) and (goal.free_angle >= -5 deg);
proposition h = (x < y) < z;
proposition i = max( min(x,y) , abs(z) );
)ebn";
  const std::string expected = R"ebn(proposition a = x and not y;
proposition b = not (x and y);
proposition c = (x and y) and z;
proposition d = x and (y and z);
proposition e = not not x;
proposition f = not x < 3 m;
proposition g = ramp_up(ball.distance, 1 m, 2 m) < 0.5 and goal.free_angle >= -5 deg;
proposition h = (x < y) < z;
proposition i = max(min(x, y), abs(z));
)ebn";
  EXPECT_EQ(formatted(messy), expected);
}

// `or` binds weakest; a nested `or` keeps its parentheses (the compiled program follows the tree).
TEST(Formatter, GoldenDisjunctions) {
  const std::string messy = R"ebn(proposition a = x or y and not z;
proposition b = (x or y) and z;
proposition c = x or (y or z);
proposition d = (x or y) or z;
proposition e = not (x or y);
proposition f = max(x or y, z);
proposition g = (x and y) or (not z);
)ebn";
  const std::string expected = R"ebn(proposition a = x or y and not z;
proposition b = (x or y) and z;
proposition c = x or (y or z);
proposition d = (x or y) or z;
proposition e = not (x or y);
proposition f = max(x or y, z);
proposition g = x and y or not z;
)ebn";
  EXPECT_EQ(formatted(messy), expected);
}

TEST(Formatter, NumbersAndStringsAsWritten) {
  const std::string messy =
      "network n { params { a = 1.50; b = 1e-3 s; c = 0.5m/s; d = \"tab\\there\"; e = \"\\q\"; f = "
      "007; } "
      "resource r units 02; }\n";
  EXPECT_EQ(
      formatted(messy),
      "network n {\n"
      "  params { a = 1.50; b = 1e-3 s; c = 0.5 m/s; d = \"tab\\there\"; e = \"q\"; f = 007; }\n"
      "  resource r units 02;\n"
      "}\n");
}

// 100 columns is the limit for a one-line params block, indentation included.
TEST(Formatter, ParamsBlockOnOneLineOnlyIfItFits) {
  auto network = [](const std::string& value) {
    return "network n {\n  params { name = \"" + value + "\"; }\n}\n";
  };
  const std::string prefix = "  params { name = \"";
  const std::string fits(100 - prefix.size() - std::string("\"; }").size(), 'x');
  EXPECT_EQ(formatted(network(fits)), network(fits));
  const std::string too_long = fits + "x";
  EXPECT_EQ(formatted(network(too_long)),
            "network n {\n  params {\n    name = \"" + too_long + "\";\n  }\n}\n");
  // A comment inside a params block keeps it on several lines.
  EXPECT_EQ(formatted("network n { params { a = 1; # why\n } }"),
            "network n {\n  params {\n    a = 1;  # why\n  }\n}\n");
  EXPECT_EQ(formatted("network n { params { } }"), "network n {\n  params {}\n}\n");
}

// Past 100 columns a condition or a top-level `and`/`or` chain breaks before the operator, the
// continuation aligned under the first operand; a trailing comment goes after the last line.
TEST(Formatter, LongChainsWrapBeforeTheOperator) {
  const std::string messy = R"ebn(network n {
  proposition opponent_behind_ball = ramp_down(opponent.ball_distance, 1.0 m, 2.0 m) and not opponent_owns_ball and x;
  proposition either = very_long_proposition_name_one or very_long_proposition_name_two or (short and other);
  goal g { condition: a; relevance: role_active and not opponent_owns_ball and ball_in_own_half and not very_long_name; }
  module M {
    skill: S;
    pre: ball_seen and not ball_close and not have_ball and not speed_crucial and not stalled and
      not long_in_penalty_area and not x;  # why
  }
}
)ebn";
  const std::string expected = R"ebn(network n {
  proposition opponent_behind_ball = ramp_down(opponent.ball_distance, 1.0 m, 2.0 m)
                                     and not opponent_owns_ball and x;
  proposition either = very_long_proposition_name_one or very_long_proposition_name_two
                       or short and other;

  goal g {
    condition: a;
    relevance: role_active and not opponent_owns_ball and ball_in_own_half and not very_long_name;
  }

  module M {
    skill: S;
    pre: ball_seen and not ball_close and not have_ball and not speed_crucial and not stalled
         and not long_in_penalty_area and not x;  # why
  }
}
)ebn";
  EXPECT_EQ(formatted(messy), expected);
  EXPECT_EQ(formatted(expected), expected);
}

TEST(Formatter, CommentsStayWithTheirStatements) {
  const std::string messy = R"ebn(network n {
      # before the goal, indented like it
goal g {
        # before the condition
  condition: x;     # after the condition
importance: 1;  relevance: x;  # after relevance
     # end of the goal
}
  proposition x = # after '='
    not
    # inside the expression
    y;
  proposition y;
}
)ebn";
  const std::string expected = R"ebn(network n {
  # before the goal, indented like it
  goal g {
    # before the condition
    condition: x;  # after the condition
    importance: 1;
    relevance: x;  # after relevance
    # end of the goal
  }

  # inside the expression
  proposition x = not y;  # after '='
  proposition y;
}
)ebn";
  EXPECT_EQ(formatted(messy), expected);
}

TEST(Formatter, ImportsComeFirstInTheOrderWritten) {
  const std::string messy =
      "import \"b.ebn\";\nproposition p;  # about p\n# about a\nimport \"a.ebn\";\n";
  EXPECT_EQ(formatted(messy),
            "import \"b.ebn\";\n# about a\nimport \"a.ebn\";\n\nproposition p;  # about p\n");
}

// The tree keeps only the last of a repeated field; the formatter still loses none of them.
TEST(Formatter, RepeatedFieldsAreKept) {
  const std::string messy =
      "network n { goal g { condition: a; condition:  b ; } module M { skill: S; skill: T; uses: "
      "body 1; "
      "uses: r 2, s 3; params { x = 1; } params { y = 2; } } }\n";
  EXPECT_EQ(formatted(messy),
            "network n {\n  goal g {\n    condition: a;\n    condition: b;\n  }\n\n  module M {\n"
            "    skill: S;\n    skill: T;\n    uses: body 1;\n    uses: r 2, s 3;\n    params { x "
            "= 1; }\n"
            "    params { y = 2; }\n  }\n}\n");
}

TEST(Formatter, EmptyAndCommentOnlyFiles) {
  EXPECT_EQ(formatted(""), "");
  EXPECT_EQ(formatted("\n\n  \n"), "");
  EXPECT_EQ(formatted("# one\n\n\n\n// two"), "# one\n\n// two\n");
}

TEST(Formatter, WindowsLineEndingsBecomeNewlines) {
  EXPECT_EQ(formatted("network n {\r\n  proposition a; # c\r\n\r\n  proposition b;\r\n}\r\n"),
            "network n {\n  proposition a;  # c\n\n  proposition b;\n}\n");
}

class Idempotent : public ::testing::TestWithParam<std::string> {};

TEST_P(Idempotent, FormattingTwiceChangesNothing) {
  const std::string once = formatted(GetParam());
  EXPECT_EQ(formatted(once), once);
}

INSTANTIATE_TEST_SUITE_P(
    Formatter, Idempotent,
    ::testing::Values(
        std::string(kStriker),
        "proposition a;proposition b;network n{goal g{condition:a;}module m{skill:s;effect:a 1;}}",
        "# c\n\n\n\nnetwork n { # x\n\n\n  # y\n\n  proposition a; # z\n\n\n}\n\n\n# end\n",
        "network n { proposition p = not (a and b) and (c < 1 m) and f(x, (y < z)); }",
        "network n { proposition p = a or (b or c) and not (d or e); }",
        "network n { params { a = 1; # why\n b = \"s\"; } module m { params { x = 1; } # after\n } "
        "}",
        "network n { goal g # header comment\n { condition: # inside\n a; } }",
        "proposition a; # ta\n# before import\nimport \"x.ebn\"; # after import\nresource r units "
        "2;\n"));

// ---- Formatting changes layout only: the formatted file compiles to the same network.

void expect_same_network(const Network& a, const Network& b) {
  ASSERT_EQ(a.propositions.size(), b.propositions.size());
  for (std::size_t i = 0; i < a.propositions.size(); ++i) {
    EXPECT_EQ(a.propositions[i].name, b.propositions[i].name);
    EXPECT_EQ(a.propositions[i].input, b.propositions[i].input);
    ASSERT_EQ(a.propositions[i].program.size(), b.propositions[i].program.size())
        << a.propositions[i].name;
    for (std::size_t k = 0; k < a.propositions[i].program.size(); ++k) {
      EXPECT_EQ(a.propositions[i].program[k].op, b.propositions[i].program[k].op);
      EXPECT_EQ(a.propositions[i].program[k].operand, b.propositions[i].program[k].operand);
      EXPECT_EQ(a.propositions[i].program[k].value, b.propositions[i].program[k].value);
    }
  }
  EXPECT_EQ(a.evaluation_order, b.evaluation_order);
  EXPECT_EQ(a.features, b.features);
  ASSERT_EQ(a.goals.size(), b.goals.size());
  for (std::size_t g = 0; g < a.goals.size(); ++g) {
    EXPECT_EQ(a.goals[g].name, b.goals[g].name);
    EXPECT_EQ(a.goals[g].condition, b.goals[g].condition);
    EXPECT_EQ(a.goals[g].importance, b.goals[g].importance);
    EXPECT_EQ(a.goals[g].relevance, b.goals[g].relevance);
  }
  ASSERT_EQ(a.modules.size(), b.modules.size());
  for (std::size_t k = 0; k < a.modules.size(); ++k) {
    const Module& m = a.modules[k];
    const Module& n = b.modules[k];
    EXPECT_EQ(m.name, n.name);
    EXPECT_EQ(m.skill, n.skill);
    EXPECT_EQ(m.preconditions, n.preconditions);
    ASSERT_EQ(m.effects.size(), n.effects.size());
    for (std::size_t e = 0; e < m.effects.size(); ++e) {
      EXPECT_EQ(m.effects[e].literal, n.effects[e].literal);
      EXPECT_EQ(m.effects[e].expectation, n.effects[e].expectation);
    }
    ASSERT_EQ(m.uses.size(), n.uses.size());
    for (std::size_t u = 0; u < m.uses.size(); ++u) {
      EXPECT_EQ(m.uses[u].resource, n.uses[u].resource);
      EXPECT_EQ(m.uses[u].units, n.uses[u].units);
    }
    EXPECT_EQ(m.parameters.size(), n.parameters.size());
  }
  ASSERT_EQ(a.resources.size(), b.resources.size());
  for (std::size_t r = 0; r < a.resources.size(); ++r) {
    EXPECT_EQ(a.resources[r].name, b.resources[r].name);
    EXPECT_EQ(a.resources[r].units, b.resources[r].units);
  }
  EXPECT_EQ(a.parameters.gamma, b.parameters.gamma);
  EXPECT_EQ(a.parameters.delta, b.parameters.delta);
  EXPECT_EQ(a.parameters.beta, b.parameters.beta);
  EXPECT_EQ(a.parameters.theta, b.parameters.theta);
  EXPECT_EQ(a.parameters.theta_decay, b.parameters.theta_decay);
  ASSERT_EQ(a.goal_links.size(), b.goal_links.size());
  for (std::size_t i = 0; i < a.goal_links.size(); ++i) {
    EXPECT_EQ(a.goal_links[i].goal, b.goal_links[i].goal);
    EXPECT_EQ(a.goal_links[i].expectation, b.goal_links[i].expectation);
    EXPECT_EQ(a.goal_links[i].protected_goal, b.goal_links[i].protected_goal);
  }
  EXPECT_EQ(a.goal_link_begin, b.goal_link_begin);
  ASSERT_EQ(a.module_links.size(), b.module_links.size());
  for (std::size_t i = 0; i < a.module_links.size(); ++i) {
    EXPECT_EQ(a.module_links[i].source, b.module_links[i].source);
    EXPECT_EQ(a.module_links[i].precondition, b.module_links[i].precondition);
    EXPECT_EQ(a.module_links[i].expectation, b.module_links[i].expectation);
    EXPECT_EQ(a.module_links[i].conflictor, b.module_links[i].conflictor);
  }
  EXPECT_EQ(a.module_link_begin, b.module_link_begin);
}

TEST(Formatter, FormattedFileCompilesToTheSameNetwork) {
  const std::vector<std::string> sources = {
      kStriker,
      // Squeezed onto few lines, with derived propositions whose programs depend on the tree's
      // shape.
      "network n{proposition a;proposition b;proposition c=ramp_up(ball.distance,1m,2m) and (a and "
      "b);"
      "proposition d=not(a and c) and (b and not a);goal g{condition:c;importance:0.5;relevance:a;}"
      "module m{skill:s;pre:a and not b;effect:c 0.7;effect:not a 0.2;}"
      "module k{skill:t;pre:not a;effect:b 0.3;effect:d 0.9;}}",
  };
  for (const auto& source : sources) {
    const CompileResult original = compile_text(source, "original.ebn", ".");
    ASSERT_TRUE(original.network) << (original.diagnostics.items().empty()
                                          ? ""
                                          : render(original.diagnostics.items()[0]));
    const CompileResult again = compile_text(formatted(source), "formatted.ebn", ".");
    ASSERT_TRUE(again.network) << (again.diagnostics.items().empty()
                                       ? ""
                                       : render(again.diagnostics.items()[0]));
    EXPECT_EQ(original.diagnostics.warning_count(), again.diagnostics.warning_count());
    expect_same_network(*original.network, *again.network);
  }
}

// The networks the team ships (needs CSF_SOURCE_DIR, the source tree's root, from the build).
TEST(Formatter, ShippedNetworksAreIdempotentAndCompileTheSame) {
#ifndef CSF_SOURCE_DIR
  GTEST_SKIP() << "CSF_SOURCE_DIR is not defined";
#else
  const std::filesystem::path directory = std::filesystem::path(CSF_SOURCE_DIR) / "networks";
  int count = 0;
  for (const char* name : {"field_player.ebn", "goalkeeper.ebn"}) {
    std::ifstream in(directory / name);
    if (!in) continue;
    std::ostringstream text;
    text << in.rdbuf();
    ++count;
    const std::string once = formatted(text.str());
    EXPECT_EQ(formatted(once), once) << name;
    const CompileResult original = compile_text(text.str(), name, directory);
    const CompileResult again = compile_text(once, name, directory);
    ASSERT_TRUE(original.network && again.network) << name;
    expect_same_network(*original.network, *again.network);
  }
  EXPECT_GT(count, 0) << "no network found in " << directory;
#endif
}

TEST(Formatter, RefusesFilesWithSyntaxErrors) {
  Diagnostics diagnostics;
  EXPECT_FALSE(format_text("network n { proposition a = ; goal g { condition: x; } }", "bad.ebn",
                           diagnostics));
  ASSERT_FALSE(diagnostics.items().empty());
  EXPECT_EQ(diagnostics.items()[0].code, "E001");

  // The tree recovered from the error is refused too: formatting it would delete text.
  Diagnostics more;
  const ast::File file =
      parse(std::make_shared<SourceFile>("bad.ebn", "network n { module m { skill } }"), more);
  EXPECT_FALSE(file.complete);
  EXPECT_THROW(format(file), std::invalid_argument);
}

}  // namespace
}  // namespace csf::dsl
