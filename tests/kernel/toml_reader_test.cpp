// The shared TOML reader (csf/toml_reader.hpp): every problem at file:line:col with its dotted
// key, in each of the wordings the file formats use.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <csf/error.hpp>
#include <csf/toml_reader.hpp>

namespace {

using testing::ElementsAre;
using testing::HasSubstr;

// The scenario format's wording (sim/src/scenario_parse.cpp).
constexpr csf::TomlWording kScenarioWording{.finite_numbers = false, .say_one_of = true};

struct Read {
  std::vector<csf::ConfigProblem> problems;
  toml::table root;
  csf::TomlReader reader;

  explicit Read(std::string_view text, csf::TomlWording wording = {})
      : root(*csf::parse_toml(text, "t.toml", problems)), reader(problems, "t.toml", wording) {}

  std::vector<std::string> messages() const {
    std::vector<std::string> out;
    for (const auto& p : problems) out.push_back(csf::format_problem(p));
    return out;
  }
};

TEST(TomlReader, UnknownKeyWithSuggestionAtTheKey) {
  Read r("[ball]\nposition = [1, 2]\n  velocty = [0, 0]\n");
  const toml::table* ball = r.reader.table(r.root, "ball");
  ASSERT_NE(ball, nullptr);
  r.reader.allow(*ball, "ball.", {"position", "velocity"});
  EXPECT_THAT(r.messages(), ElementsAre("t.toml:3:3: error: unknown key 'ball.velocty'; did you "
                                        "mean 'velocity'?; known keys: position, velocity"));
}

TEST(TomlReader, UnknownKeyFarFromAllGetsNoSuggestion) {
  Read r("colour = 1\n");
  r.reader.allow(r.root, "", {"length", "width"});
  EXPECT_THAT(r.messages(),
              ElementsAre("t.toml:1:1: error: unknown key 'colour'; known keys: length, width"));
}

TEST(TomlReader, WrongTypesNameTheKeyAndWhatItMustBe) {
  Read r("speed = \"fast\"\nball = 3\nname = 7\nflag = 1\ncount = 1.5\n");
  EXPECT_EQ(r.reader.number(r.root, "speed", "", 0.0, 10.0), std::nullopt);
  EXPECT_EQ(r.reader.table(r.root, "ball"), nullptr);
  EXPECT_EQ(r.reader.string(r.root, "name", "robot."), std::nullopt);
  EXPECT_EQ(r.reader.value<bool>(r.root, "flag", "", "true or false"), std::nullopt);
  EXPECT_EQ(r.reader.integer(r.root, "count", "", 0, 10), std::nullopt);
  EXPECT_THAT(r.messages(), ElementsAre("t.toml:1:9: error: 'speed' must be a finite number",
                                        "t.toml:2:8: error: 'ball' must be a table",
                                        "t.toml:3:8: error: 'robot.name' must be a string",
                                        "t.toml:4:8: error: 'flag' must be true or false",
                                        "t.toml:5:9: error: 'count' must be an integer"));
}

TEST(TomlReader, ScenarioWordingSaysANumber) {
  Read r("speed = \"fast\"\n", kScenarioWording);
  EXPECT_EQ(r.reader.number(r.root, "speed", "", 0.0, 10.0), std::nullopt);
  EXPECT_THAT(r.messages(), ElementsAre("t.toml:1:9: error: 'speed' must be a number"));
}

TEST(TomlReader, NumbersInRangeAreReadIntegersCounting) {
  Read r("a = 2\nb = 0.5\nn = 10\n");
  EXPECT_EQ(r.reader.number(r.root, "a", "", 0.0, 2.0), 2.0);
  EXPECT_EQ(r.reader.number(r.root, "b", "", 0.5, 1.0), 0.5);
  EXPECT_EQ(r.reader.integer(r.root, "n", "", 10, 10), 10);
  EXPECT_EQ(r.reader.number(r.root, "absent", "", 0.0, 1.0), std::nullopt);
  EXPECT_TRUE(r.reader.clean());
}

TEST(TomlReader, OutOfRangeShowsTheValueAndTheRange) {
  Read r("[search]\nresolution = 5\nsteps = -1\n");
  const toml::table& search = *r.root["search"].as_table();
  EXPECT_EQ(r.reader.number(search, "resolution", "search.", 0.01, 2.0), std::nullopt);
  EXPECT_EQ(r.reader.integer(search, "steps", "search.", 0, 100), std::nullopt);
  EXPECT_THAT(
      r.messages(),
      ElementsAre("t.toml:2:14: error: 'search.resolution' = 5 is out of range; allowed: [0.01, 2]",
                  "t.toml:3:9: error: 'search.steps' = -1 is out of range; allowed: [0, 100]"));
  EXPECT_EQ(r.reader.problem_count(), 2u);
}

TEST(TomlReader, NonFiniteNumbersFollowTheWording) {
  Read fields("x = inf\ny = nan\n");
  EXPECT_EQ(fields.reader.number(fields.root, "x", "", 0.0, 1.0), std::nullopt);
  EXPECT_EQ(fields.reader.number(fields.root, "y", "", 0.0, 1.0), std::nullopt);
  EXPECT_THAT(fields.messages(), ElementsAre("t.toml:1:5: error: 'x' must be a finite number",
                                             "t.toml:2:5: error: 'y' must be a finite number"));

  Read scenario("x = inf\ny = nan\n", kScenarioWording);
  EXPECT_EQ(scenario.reader.number(scenario.root, "x", "", 0.0, 1.0), std::nullopt);
  EXPECT_EQ(scenario.reader.number(scenario.root, "y", "", 0.0, 1.0), std::nullopt);
  EXPECT_THAT(scenario.messages(),
              ElementsAre("t.toml:1:5: error: 'x' = inf is out of range; allowed: [0, 1]",
                          "t.toml:2:5: error: 'y' = nan is out of range; allowed: [0, 1]"));
}

TEST(TomlReader, MissingRequiredTable) {
  Read r("[outer]\nx = 1\n");
  EXPECT_EQ(r.reader.table(r.root, "term", "", true), nullptr);
  const toml::table* outer = r.reader.table(r.root, "outer", "", true);
  ASSERT_NE(outer, nullptr);
  EXPECT_EQ(r.reader.table(*outer, "inner", "outer.", true), nullptr);
  // Not required: absent is no problem.
  EXPECT_EQ(r.reader.table(*outer, "optional", "outer."), nullptr);
  EXPECT_THAT(r.messages(), ElementsAre("t.toml:1:1: error: missing table '[term]'",
                                        "t.toml:1:1: error: missing table '[outer.inner]'"));
}

TEST(TomlReader, MissingRequiredTableIsAtItsParent) {
  Read r("a = 1\n\n[outer]\nx = 1\n");
  const toml::table* outer = r.reader.table(r.root, "outer", "", true);
  ASSERT_NE(outer, nullptr);
  EXPECT_EQ(r.reader.table(*outer, "inner", "outer.", true), nullptr);
  EXPECT_THAT(r.messages(), ElementsAre("t.toml:3:1: error: missing table '[outer.inner]'"));
}

TEST(TomlReader, TupleOfExactlyNFiniteNumbers) {
  Read r("pose = [1, 2.5, -90]\nshort = [1, 2]\nbad = [1, nan]\nword = \"x\"\n");
  EXPECT_EQ(r.reader.tuple(r.root, "pose", "", 3, "[x, y, theta_deg]"),
            (std::vector<double>{1.0, 2.5, -90.0}));
  EXPECT_EQ(r.reader.tuple(r.root, "short", "robot.", 3, "[x, y, theta_deg]"), std::nullopt);
  EXPECT_EQ(r.reader.tuple(r.root, "bad", "", 2, "[x, y]"), std::nullopt);
  EXPECT_EQ(r.reader.tuple(*r.root.get("word"), 2, "ball.position", "[x, y]"), std::nullopt);
  EXPECT_THAT(
      r.messages(),
      ElementsAre(
          "t.toml:2:9: error: 'robot.short' must be an array of 3 finite numbers [x, y, theta_deg]",
          "t.toml:3:7: error: 'bad' must be an array of 2 finite numbers [x, y]",
          "t.toml:4:8: error: 'ball.position' must be an array of 2 finite numbers [x, y]"));
}

TEST(TomlReader, ChoiceWithSuggestion) {
  Read r("role = \"suport\"\nfacing = \"ball\"\nkind = 3\n");
  const std::vector<std::string> roles{"active", "strategic", "support"};
  EXPECT_EQ(r.reader.choice(r.root, "role", "", roles), std::nullopt);
  EXPECT_EQ(r.reader.choice(r.root, "facing", "", {"opponent_goal", "ball"}), 1u);
  EXPECT_EQ(r.reader.choice(r.root, "kind", "term.a.", {"x", "y"}), std::nullopt);
  EXPECT_THAT(r.messages(),
              ElementsAre("t.toml:1:8: error: 'role' = \"suport\" is not allowed; allowed: "
                          "{active, strategic, support}; did you mean 'support'?",
                          "t.toml:3:8: error: 'term.a.kind' must be a string, one of {x, y}"));
}

TEST(TomlReader, ChoiceInScenarioWordingSaysOneOf) {
  Read r("start = \"kickoff_own\"\n", kScenarioWording);
  EXPECT_EQ(r.reader.choice(r.root, "start", "referee.", {"in_place", "kick_off_own"}),
            std::nullopt);
  EXPECT_THAT(r.messages(),
              ElementsAre("t.toml:1:9: error: 'referee.start' = \"kickoff_own\" is not allowed; "
                          "allowed: one of {in_place, kick_off_own}; did you mean "
                          "'kick_off_own'?"));
}

TEST(TomlReader, TimedRowsSkipBadAndEarlierRows) {
  Read r("rows = [[0, 1, 2], [2, 3, 4], [1, 5, 6], [3, 7]]\nflat = 1\n");
  const auto rows = r.reader.timed_rows(r.root, "rows", "robot.", "[t_s, x, y]");
  EXPECT_EQ(rows, (std::vector<std::vector<double>>{{0, 1, 2}, {2, 3, 4}}));
  EXPECT_TRUE(r.reader.timed_rows(r.root, "flat", "robot.", "[t_s, x, y]").empty());
  EXPECT_THAT(r.messages(),
              ElementsAre("t.toml:1:31: error: 'robot.rows': time 1 s must be non-negative and "
                          "not before the previous row's",
                          "t.toml:1:42: error: 'robot.rows' must be an array of 3 finite numbers "
                          "[t_s, x, y]",
                          "t.toml:2:8: error: 'robot.flat' must be an array of [t_s, x, y] rows"));
}

TEST(TomlReader, SyntaxErrorIsAProblemAndProblemsSortInFileOrder) {
  std::vector<csf::ConfigProblem> problems;
  EXPECT_EQ(csf::parse_toml("a = 1\nb = = 2\n", "t.toml", problems), std::nullopt);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].where.line, 2);
  EXPECT_THAT(problems[0].message, HasSubstr("TOML syntax error: "));

  problems = {{{"t.toml", 3, 1}, "c"},
              {{"t.toml", 1, 5}, "b"},
              {{"t.toml", 1, 2}, "a"},
              {{"t.toml", 3, 1}, "d"}};
  csf::sort_problems(problems);
  std::vector<std::string> order;
  for (const auto& p : problems) order.push_back(p.message);
  EXPECT_THAT(order, ElementsAre("a", "b", "c", "d"));  // stable: c before d
}

TEST(TomlReader, ReadTextFileSaysWhyItCannot) {
  try {
    (void)csf::read_text_file("/nonexistent/t.toml");
    FAIL() << "no exception";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::io);
    EXPECT_STREQ(e.what(), "/nonexistent/t.toml: cannot read: No such file or directory");
  }
  EXPECT_THROW((void)csf::read_text_file("/"), csf::Error);
}

}  // namespace
