// One golden test per diagnostic code of DSL.md (file, line, column, code, message), recovery
// after syntax errors, and the rendering of diagnostics.
#include <csf/dsl/compiler.hpp>
#include <csf/dsl/engine.hpp>
#include <csf/registry.hpp>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <numbers>
#include <fstream>

namespace {

using csf::dsl::CompileResult;
using csf::dsl::Diagnostic;

struct Expected {
  int line;
  int column;
  std::string code;
  std::string message;
};

CompileResult compile(const std::string& text, const std::filesystem::path& dir = std::filesystem::temp_directory_path()) {
  return csf::dsl::compile_text(text, "test.ebn", dir);
}

// Asserts that exactly these diagnostics (in order) were reported.
void expect_diagnostics(const std::string& text, const std::vector<Expected>& expected) {
  const CompileResult result = compile(text);
  const auto& items = result.diagnostics.items();
  std::string all;
  for (const auto& d : items) all += csf::dsl::render(d);
  ASSERT_EQ(items.size(), expected.size()) << all;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(items[i].file ? items[i].file->name() : "", "test.ebn");
    EXPECT_EQ(items[i].range.begin.line, expected[i].line) << all;
    EXPECT_EQ(items[i].range.begin.column, expected[i].column) << all;
    EXPECT_EQ(items[i].code, expected[i].code) << all;
    EXPECT_EQ(items[i].message, expected[i].message) << all;
  }
}

const char* kGood = R"(network n {
  proposition have_ball;
  proposition ball_close = ramp_down(ball.distance, 0.3 m, 1.5 m);
  proposition scored;
  goal score { condition: scored; importance: 0.9; }
  module GetBall { skill: GetBall; pre: ball_close and not have_ball; effect: have_ball 0.8; }
  module Shoot { skill: Shoot; pre: have_ball; effect: scored 0.6; }
}
)";

TEST(Diagnostics, AGoodNetworkCompilesWithoutDiagnostics) {
  const CompileResult result = compile(kGood);
  EXPECT_TRUE(result.diagnostics.items().empty()) << csf::dsl::render(result.diagnostics.items().front());
  ASSERT_NE(result.network, nullptr);
  EXPECT_EQ(result.network->modules.size(), 2u);
  EXPECT_EQ(result.network->features, std::vector<std::string>{"ball.distance"});
}

TEST(Diagnostics, E001SyntaxErrorSaysWhatWasExpectedAndFound) {
  expect_diagnostics("network n {\n  goal g { condition x; }\n}\n",
                     {{2, 22, "E001", "syntax error: expected ':', found 'x'"}});
  expect_diagnostics("network n {\n  proposition p\n}\n", {{2, 16, "E001", "syntax error: expected ';' before '}'"}});
}

TEST(Diagnostics, E001EverySyntaxErrorIsReportedAfterRecovery) {
  expect_diagnostics(R"(network n {
  proposition a = ;
  proposition b;
  goal g { condition b; importance 0.5; }
  module 7 { skill: S; }
  module M { skil: S; effect: b 0.5; skill: S; }
  frobnicate;
}
)",
                     {{2, 19, "E001", "syntax error: expected an expression, found ';'"},
                      {4, 22, "E001", "syntax error: expected ':', found 'b'"},
                      {4, 36, "E001", "syntax error: expected ':', found '0.5'"},
                      {5, 10, "E001", "syntax error: expected a name, found '7'"},
                      {6, 14, "E001", "syntax error: expected 'skill', 'pre', 'effect', 'uses' or 'params', found 'skil'"},
                      {7, 3, "E001",
                       "syntax error: expected 'params', 'resource', 'proposition', 'goal' or 'module', found "
                       "'frobnicate'"}});
}

TEST(Diagnostics, E001AtMostOneNetworkPerFile) {
  expect_diagnostics("network a { }\nnetwork b { }\n",
                     {{2, 9, "E001", "a file holds at most one network; 'b' is the second"}});
}

TEST(Diagnostics, E002UnknownNamesWithSuggestions) {
  expect_diagnostics(R"(network n {
  proposition have_ball;
  proposition far = ball.distanse > 2 m;
  goal g { condition: hav_ball; }
  module M { skill: S; pre: far; effect: have_ball 0.5; uses: kicker 1; }
}
)",
                     {{3, 21, "E002", "unknown proposition or feature 'ball.distanse'; did you mean 'ball.distance'?"},
                      {4, 23, "E002", "unknown proposition 'hav_ball'; did you mean 'have_ball'?"},
                      {5, 63, "E002", "unknown resource 'kicker'"}});
}

TEST(Diagnostics, E002UnknownFunctionAndNetworkParameter) {
  expect_diagnostics(R"(network n {
  params { gama = 0.8; }
  proposition p = ramp(ball.distance, 1 m, 2 m);
  goal g { condition: p; }
  module M { skill: S; effect: p 0.5; }
}
)",
                     {{2, 12, "E002",
                       "unknown network parameter 'gama'; did you mean 'gamma'?; parameters: transfer, gamma, "
                       "delta, beta, theta, theta_decay, max_iterations, sigmoid_gain, sigmoid_offset"},
                      {3, 19, "E002",
                       "unknown function 'ramp'; functions: ramp_up, ramp_down, triangle, trapezoid, min, max, abs, "
                       "clamp"}});
}

TEST(Diagnostics, E003DuplicateDefinitionWithNoteOnTheFirst) {
  const CompileResult result = compile(R"(network n {
  proposition p;
  goal p { condition: p; }
  module M { skill: S; skill: T; effect: p 0.5; }
}
)");
  const auto& items = result.diagnostics.items();
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].code, "E003");
  EXPECT_EQ(items[0].range.begin.line, 3);
  EXPECT_EQ(items[0].range.begin.column, 8);
  EXPECT_EQ(items[0].message, "duplicate definition of 'p' (already a proposition)");
  ASSERT_EQ(items[0].notes.size(), 1u);
  EXPECT_EQ(items[0].notes[0].message, "first defined here");
  EXPECT_EQ(items[0].notes[0].range.begin.line, 2);
  EXPECT_EQ(items[0].notes[0].range.begin.column, 15);
  EXPECT_EQ(items[1].code, "E003");
  EXPECT_EQ(items[1].message, "'skill' is given twice in 'M'");
  EXPECT_EQ(items[1].range.begin.column, 24);
}

TEST(Diagnostics, E004ValuesOutOfRange) {
  expect_diagnostics(R"(network n {
  params { beta = 1.5; }
  resource kicker units 0;
  proposition p;
  goal g { condition: p; importance: 1.2; }
  module M { skill: S; effect: p 1.5; uses: body 2; }
}
)",
                     {{2, 19, "E004", "'beta' = 1.5 is out of range; allowed: [0, 0.999]"},
                      {3, 25, "E004", "resource 'kicker' must have at least 1 unit, not 0"},
                      {5, 38, "E004", "importance of 'g' must be in [0, 1], not 1.2"},
                      {6, 34, "E004", "effect expectation of 'M' must be in [0, 1], not 1.5"},
                      {6, 50, "E004", "module 'M' uses 2 units of 'body', which has 1"}});
}

TEST(Diagnostics, E005LengthWhereAnAngleIsExpectedAndOtherTypeErrors) {
  expect_diagnostics(R"(network n {
  proposition wide = goal.free_angle > 5 m;
  proposition near = ball.distance < 2;
  proposition dist = ball.distance;
  proposition mix = ramp_up(ball.angle, 10 deg, 1 m);
  goal g { condition: wide; importance: 0.5 m; }
  module M { skill: S; pre: near and dist and mix; effect: wide 0.5; }
}
)",
                     {{2, 40, "E005", "compares an angle with a length"},
                      {3, 38, "E005", "compares a length with a plain number; write a unit (m, cm or mm)"},
                      {4, 22, "E005",
                       "proposition 'dist' must be a truth value, but its definition is a length; compare it or "
                       "use ramp_up/ramp_down"},
                      {5, 49, "E005", "ramp_up an angle with a length"},
                      {6, 41, "E005", "importance of 'g' is a plain number in [0, 1], not a length"}});
}

TEST(Diagnostics, E006MissingImportAndImportCycle) {
  const auto dir = std::filesystem::temp_directory_path() / ("csf_e006_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.ebn") << "import \"b.ebn\";\nproposition a;\n";
  std::ofstream(dir / "b.ebn") << "import \"a.ebn\";\nproposition b;\n";
  {
    const CompileResult result = csf::dsl::compile_file(dir / "a.ebn");
    ASSERT_EQ(result.diagnostics.items().size(), 1u);
    const Diagnostic& d = result.diagnostics.items()[0];
    EXPECT_EQ(d.code, "E006");
    EXPECT_EQ(d.message, "import cycle: a.ebn -> b.ebn -> a.ebn");
    EXPECT_EQ(d.range.begin.line, 1);
    EXPECT_EQ(d.range.begin.column, 1);
  }
  expect_diagnostics("import \"no_such_file.ebn\";\n",
                     {{1, 1, "E006", "cannot read imported file 'no_such_file.ebn' (no such file)"}});
  const CompileResult missing = csf::dsl::compile_file(dir / "nope.ebn");
  ASSERT_EQ(missing.diagnostics.items().size(), 1u);
  EXPECT_EQ(missing.diagnostics.items()[0].code, "E006");
  EXPECT_EQ(missing.diagnostics.items()[0].file, nullptr);
  std::filesystem::remove_all(dir);
}

TEST(Diagnostics, E006ImportedFileMayNotDefineANetwork) {
  const auto dir = std::filesystem::temp_directory_path() / ("csf_e006n_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "other.ebn") << "network other { }\n";
  const CompileResult result = compile("import \"other.ebn\";\n", dir);
  ASSERT_EQ(result.diagnostics.items().size(), 1u);
  EXPECT_EQ(result.diagnostics.items()[0].code, "E006");
  EXPECT_EQ(result.diagnostics.items()[0].message,
            "imported file 'other.ebn' defines a network; an imported file may only declare propositions and "
            "resources");
  std::filesystem::remove_all(dir);
}

TEST(Diagnostics, ImportsShareOneNamespace) {
  const auto dir = std::filesystem::temp_directory_path() / ("csf_imp_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "lib");
  std::ofstream(dir / "lib" / "common.ebn") << "proposition have_ball;\nresource kicker units 1;\n";
  const CompileResult ok = compile(R"(import "lib/common.ebn";
network n {
  goal g { condition: have_ball; }
  module M { skill: S; effect: have_ball 0.5; uses: body 1, kicker 1; }
}
)",
                                   dir);
  EXPECT_TRUE(ok.ok());
  ASSERT_NE(ok.network, nullptr);
  EXPECT_EQ(ok.network->resources.size(), 2u);
  EXPECT_EQ(ok.network->modules[0].uses.size(), 2u);
  const CompileResult dup = compile("import \"lib/common.ebn\";\nnetwork n { proposition have_ball; }\n", dir);
  ASSERT_EQ(dup.diagnostics.items().size(), 1u);
  EXPECT_EQ(dup.diagnostics.items()[0].code, "E003");
  EXPECT_EQ(dup.diagnostics.items()[0].notes.at(0).file->name(), (dir / "lib" / "common.ebn").string());
  std::filesystem::remove_all(dir);
}

TEST(Compiler, DerivedPropositionsNobodyReadsAreNotEvaluatedAndNeedNoFeatures) {
  const auto dir = std::filesystem::temp_directory_path() / ("csf_prune_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "shared.ebn") << "proposition near = ball.distance < 1 m;\n"
                                       "proposition wide = goal.free_angle > 10 deg;\n"
                                       "proposition open = wide and not near;\n";
  const CompileResult result = compile(R"(import "shared.ebn";
network n {
  goal g { condition: near; }
  module M { skill: S; effect: near 0.5; }
}
)",
                                       dir);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.network->features, std::vector<std::string>{"ball.distance"});
  ASSERT_EQ(result.network->evaluation_order.size(), 1u);
  EXPECT_EQ(result.network->propositions[result.network->evaluation_order[0]].name, "near");
  std::filesystem::remove_all(dir);
}

// A skill as a plugin would declare it, registered in-process.
class Approach final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("Approach", csf::ComponentKind::skill)
        .parameter(csf::ParameterSpec::real("speed", 0.5, "m/s", "approach speed").range(0.1, 2.0))
        .parameter(csf::ParameterSpec::real("distance", 30.0, "cm", "where to stop").range(0, 100))
        .parameter(csf::ParameterSpec::integer("tries", 3, "attempts").range(1, 5))
        .parameter(csf::ParameterSpec::enumeration("side", "left", {"left", "right"}, "side"));
  }
  void tick(csf::Context&) override {}
};
class Localizer final : public csf::Component {
 public:
  static csf::ComponentSpec describe() { return csf::ComponentSpec("Localizer", csf::ComponentKind::filter); }
  void tick(csf::Context&) override {}
};

TEST(Diagnostics, E007SkillsAndParametersAgainstThePluginsDeclarations) {
  csf::ComponentRegistry components;
  components.add_builtin<Approach>("test");
  components.add_builtin<Localizer>("test");
  csf::dsl::CompileOptions options;
  options.components = &components;
  const CompileResult result = csf::dsl::compile_text(R"(network n {
  proposition p;
  goal g { condition: p; }
  module A { skill: Aproach; effect: p 0.5; }
  module B { skill: Localizer; effect: p 0.5; }
  module C { skill: Approach; effect: p 0.5; params { sped = 1.0 m/s; speed = 1 m; tries = 2.5; side = up; } }
  module D { skill: Approach; effect: p 0.5; params { speed = 5 m/s; distance = 2 m; side = right; } }
}
)", "test.ebn", std::filesystem::temp_directory_path(), options);
  std::vector<Expected> expected{
      {4, 21, "E007", "unknown skill 'Aproach'; did you mean 'Approach'?"},
      {5, 21, "E007", "unknown skill 'Localizer' ('Localizer' is a filter component)"},
      {6, 55, "E007", "skill 'Approach' has no parameter 'sped'; did you mean 'speed'?"},
      {6, 79, "E007", "parameter 'speed' of skill 'Approach' is a speed (m/s), not a number with a unit"},
      {6, 92, "E007", "parameter 'tries' of skill 'Approach' is an integer, not a plain number"},
      {6, 104, "E004", "Approach: parameter 'side' = \"up\" is not allowed; allowed: one of {left, right}"},
      {7, 63, "E004", "Approach: parameter 'speed' = 5 is out of range; allowed: [0.1, 2] m/s"},
      {7, 81, "E004", "Approach: parameter 'distance' = 200 is out of range; allowed: [0, 100] cm"}};
  const auto& items = result.diagnostics.items();
  std::string all;
  for (const auto& d : items) all += csf::dsl::render(d);
  ASSERT_EQ(items.size(), expected.size()) << all;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(items[i].range.begin.line, expected[i].line) << all;
    EXPECT_EQ(items[i].range.begin.column, expected[i].column) << all;
    EXPECT_EQ(items[i].code, expected[i].code) << all;
    EXPECT_EQ(items[i].message, expected[i].message) << all;
  }
}

TEST(Diagnostics, E008ModuleWithoutSkillGoalWithoutCondition) {
  expect_diagnostics(R"(network n {
  proposition p;
  goal g { importance: 1.0; }
  module M { effect: p 0.5; }
}
)",
                     {{3, 8, "E008", "goal 'g' has no condition"}, {4, 10, "E008", "module 'M' has no skill"}});
}

TEST(Diagnostics, E009DerivedPropositionsInACycle) {
  expect_diagnostics(R"(network n {
  proposition a = b and ball.distance < 1 m;
  proposition b = a;
  goal g { condition: a; }
  module M { skill: S; pre: b; effect: a 0.5; }
}
)",
                     {{2, 15, "E009", "derived propositions defined in terms of each other: a -> b -> a"}});
}

TEST(Diagnostics, W101UnusedProposition) {
  expect_diagnostics(R"(network n {
  proposition p;
  proposition unused;
  goal g { condition: p; }
  module M { skill: S; effect: p 0.5; }
}
)",
                     {{3, 15, "W101", "proposition 'unused' is never used"}});
}

TEST(Diagnostics, W102ModuleThatNoGoalReaches) {
  expect_diagnostics(R"(network n {
  proposition p;
  proposition q;
  goal g { condition: p; }
  module M { skill: S; effect: p 0.5; }
  module Idle { skill: S; pre: p; effect: q 0.5; }
}
)",
                     {{6, 10, "W102",
                       "module 'Idle' can receive no activation from any goal (no chain of effects leads to a goal "
                       "condition)"}});
}

TEST(Diagnostics, W103GoalNoModuleAchieves) {
  expect_diagnostics(R"(network n {
  proposition p;
  proposition q;
  goal g { condition: p; }
  goal h { condition: q; }
  module M { skill: S; effect: p 0.5; }
}
)",
                     {{5, 8, "W103", "no module has goal 'h''s condition as an effect"}});
}

TEST(Diagnostics, W104PreconditionThatCanNeverChange) {
  expect_diagnostics(R"(network n {
  proposition p;
  proposition always = 1 > 0;
  goal g { condition: p; }
  module M { skill: S; pre: always; effect: p 0.5; }
}
)",
                     {{5, 29, "W104",
                       "precondition 'always' of module 'M' can never change: it depends on no input or feature "
                       "and is no module's effect"}});
}

TEST(Diagnostics, GccRenderingWithCaretAndNote) {
  const CompileResult result = compile("network n {\n  proposition p;\n  proposition p;\n}\n");
  ASSERT_FALSE(result.diagnostics.items().empty());
  EXPECT_EQ(csf::dsl::render(result.diagnostics.items()[0], {true, false}),
            "test.ebn:3:15: error[E003]: duplicate definition of 'p' (already a proposition)\n"
            "    3 |   proposition p;\n"
            "      |               ^\n"
            "test.ebn:2:15: note: first defined here\n"
            "    2 |   proposition p;\n"
            "      |               ^\n");
}

TEST(Diagnostics, JsonHasTheFieldsOfDslMd) {
  const CompileResult result = compile("network n {\n  goal g { condition: nope; }\n}\n");
  const std::string json = csf::dsl::to_json(result.diagnostics.items());
  for (const char* field : {"\"file\": \"test.ebn\"", "\"line\": 2", "\"column\": 23", "\"end_line\": 2",
                            "\"end_column\": 27", "\"severity\": \"error\"", "\"code\": \"E002\"",
                            "\"message\": \"unknown proposition 'nope'\""}) {
    EXPECT_NE(json.find(field), std::string::npos) << field << "\n" << json;
  }
}

TEST(Diagnostics, InvalidUtf8InTheInputStillGivesValidJson) {
  const CompileResult result = compile("network n {\n  goal g { condition \xff\xfe; }\n}\n");
  ASSERT_FALSE(result.diagnostics.items().empty());
  std::string json;
  EXPECT_NO_THROW(json = csf::dsl::to_json(result.diagnostics.items()));
  EXPECT_NE(json.find("E001"), std::string::npos);
}

TEST(Compiler, NumbersAreStoredInSI) {
  const CompileResult result = compile(R"(network n {
  proposition wide = goal.free_angle > 90 deg;
  proposition near = ball.distance < 30 cm;
  goal g { condition: wide; }
  module M { skill: S; pre: near; effect: wide 0.5; params { speed = 0.5 m/s; turn = 180 deg/s; n = 3; name = "x"; fast = true; mode = quick; } }
}
)");
  ASSERT_TRUE(result.ok()) << csf::dsl::render(result.diagnostics.items().front());
  const auto& wide = result.network->propositions[static_cast<std::size_t>(result.network->find_proposition("wide"))];
  ASSERT_EQ(wide.program.size(), 3u);
  EXPECT_NEAR(wide.program[1].value, std::numbers::pi / 2, 1e-12);
  const auto& params = result.network->modules[0].parameters;
  ASSERT_EQ(params.size(), 6u);
  EXPECT_DOUBLE_EQ(std::get<double>(params[0].value), 0.5);
  EXPECT_NEAR(std::get<double>(params[1].value), std::numbers::pi, 1e-12);
  EXPECT_EQ(std::get<std::int64_t>(params[2].value), 3);
  EXPECT_EQ(std::get<std::string>(params[3].value), "x");
  EXPECT_EQ(std::get<bool>(params[4].value), true);
  EXPECT_EQ(std::get<std::string>(params[5].value), "quick");
}

TEST(Compiler, ParenthesesAndPrecedence) {
  const CompileResult result = compile(R"(network n {
  proposition a;
  proposition b;
  proposition c;
  proposition grouped = not a and (b or c);
  proposition plain = not a and b or c;
  proposition nested = ((b));
  goal g { condition: a; }
  module M { skill: S; pre: grouped and plain and nested; effect: a 0.5; }
}
)");
  ASSERT_TRUE(result.ok()) << csf::dsl::render(result.diagnostics.items().front());
  const auto& net = *result.network;
  std::vector<double> truth(net.propositions.size(), 0.0);
  truth[net.find_proposition("a")] = 0.2;
  truth[net.find_proposition("b")] = 0.5;
  truth[net.find_proposition("c")] = 0.4;
  csf::dsl::evaluate_propositions(net, truth, {});
  const double b_or_c = 0.5 + 0.4 - 0.5 * 0.4;
  EXPECT_NEAR(truth[net.find_proposition("grouped")], 0.8 * b_or_c, 1e-12);
  const double not_a_and_b = 0.8 * 0.5;
  EXPECT_NEAR(truth[net.find_proposition("plain")], not_a_and_b + 0.4 - not_a_and_b * 0.4, 1e-12);
  EXPECT_NEAR(truth[net.find_proposition("nested")], 0.5, 1e-12);
}

TEST(Compiler, NetworkParametersAndImplicitBody) {
  const CompileResult result = compile(R"(network n {
  params { gamma = 0.9; delta = 0.6; beta = 0.4; theta = 0.7; theta_decay = 0.05; max_iterations = 20; transfer = sigmoid; sigmoid_gain = 4; sigmoid_offset = 0.5; }
  proposition p;
  goal g { condition: p; }
  module M { skill: S; effect: p 0.5; }
}
)");
  ASSERT_TRUE(result.ok());
  const auto& e = result.network->parameters;
  EXPECT_DOUBLE_EQ(e.gamma, 0.9);
  EXPECT_DOUBLE_EQ(e.delta, 0.6);
  EXPECT_DOUBLE_EQ(e.beta, 0.4);
  EXPECT_DOUBLE_EQ(e.theta, 0.7);
  EXPECT_DOUBLE_EQ(e.theta_decay, 0.05);
  EXPECT_EQ(e.max_iterations, 20);
  EXPECT_EQ(e.transfer, csf::dsl::Transfer::sigmoid);
  EXPECT_DOUBLE_EQ(e.sigmoid_gain, 4.0);
  ASSERT_EQ(result.network->resources.size(), 1u);
  EXPECT_EQ(result.network->resources[0].name, "body");
  ASSERT_EQ(result.network->modules[0].uses.size(), 1u);
  EXPECT_EQ(result.network->modules[0].uses[0].units, 1);
}

}  // namespace
