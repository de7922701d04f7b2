// Field definition files: the shipped ones load; files with errors get one message each, with
// the file, line:col and the key.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "csf/error.hpp"
#include "csf/fields/role_fields.hpp"

namespace {

using csf::fields::parse_definition_string;

const std::string kDefinitions = std::string(CSF_FIELDS_DATA_DIR) + "/definitions";

// A valid definition to break one thing at a time.
const std::string kValid = R"(role = "support"
[area]
length = 9.0
[term.clear]
kind = "repel_players"
of = ["teammates", "opponents"]
distance = 1.0
[term.ball]
kind = "ball_distance"
distance = 2.0
)";

// The one message of a broken file, formatted as the command prints it.
std::string only_problem(const std::string& text) {
  const auto parsed = parse_definition_string(text, "support.toml");
  EXPECT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.problems.size(), 1u);
  return parsed.problems.empty() ? "" : csf::format_problem(parsed.problems.front());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(FieldDefinition, ValidTextGivesTermsWithTheirKeysAndDefaults) {
  const auto parsed = parse_definition_string(kValid, "support.toml");
  ASSERT_TRUE(parsed.ok()) << csf::format_problem(parsed.problems.front());
  const auto& d = *parsed.definition;
  EXPECT_EQ(d.role, csf::model::Role::support);
  EXPECT_EQ(d.facing, csf::fields::Facing::ball);
  ASSERT_EQ(d.terms.size(), 2u);
  const auto* ball = std::get_if<csf::fields::BallDistance>(&d.terms[0].shape);
  ASSERT_NE(ball, nullptr);  // tables in key order: "ball" before "clear"
  EXPECT_DOUBLE_EQ(ball->distance, 2.0);
  EXPECT_DOUBLE_EQ(ball->width, 0.5);  // the default
  EXPECT_EQ(d.terms[0].where.line, 8);
  EXPECT_DOUBLE_EQ(d.search.resolution, 0.1);
}

TEST(FieldDefinition, WrongTypeNamesFileLineAndKey) {
  const auto m = only_problem(replaced(kValid, "distance = 2.0", "distance = \"far\""));
  EXPECT_EQ(m, "support.toml:10:12: error: 'term.ball.distance' must be a finite number");
}

TEST(FieldDefinition, UnknownKeySuggestsTheClosestOne) {
  const auto m = only_problem(replaced(kValid, "distance = 2.0", "distanse = 2.0"));
  EXPECT_NE(m.find("support.toml:10:1: error: unknown key 'term.ball.distanse'; did you mean "
                   "'distance'?"),
            std::string::npos)
      << m;
}

TEST(FieldDefinition, MissingTermTableIsNamed) {
  const auto m = only_problem("role = \"active\"\n[area]\nlength = 9.0\n");
  EXPECT_NE(m.find("support.toml:1:1: error: missing table '[term]'"), std::string::npos) << m;
}

TEST(FieldDefinition, NegativeDistanceIsOutOfRange) {
  const auto m = only_problem(replaced(kValid, "distance = 1.0", "distance = -1.0"));
  EXPECT_EQ(m,
            "support.toml:7:12: error: 'term.clear.distance' = -1 is out of range; allowed: "
            "[0, 100]");
}

TEST(FieldDefinition, UnknownKindAndPlayerSetAreSpelledOut) {
  auto m = only_problem(replaced(kValid, "\"ball_distance\"", "\"ball_distanse\""));
  EXPECT_NE(m.find("support.toml:9:8: error: 'term.ball.kind' = \"ball_distanse\" is not "
                   "allowed"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("did you mean 'ball_distance'?"), std::string::npos) << m;
  m = only_problem(replaced(kValid, "\"opponents\"]", "\"oponents\"]"));
  EXPECT_NE(m.find("support.toml:6:20: error: 'term.clear.of': \"oponents\" is not allowed"),
            std::string::npos)
      << m;
}

TEST(FieldDefinition, ProblemsComeInFileOrderAndSyntaxErrorsHaveAPlace) {
  const auto parsed = parse_definition_string(
      replaced(replaced(kValid, "distance = 2.0", "distance = -2.0"), "length = 9.0", "lenght = 9"),
      "support.toml");
  ASSERT_EQ(parsed.problems.size(), 2u);
  EXPECT_EQ(parsed.problems[0].where.line, 3);
  EXPECT_EQ(parsed.problems[1].where.line, 10);
  const auto syntax = parse_definition_string("role = \n", "x.toml");
  ASSERT_EQ(syntax.problems.size(), 1u);
  EXPECT_EQ(syntax.problems[0].where.line, 1);
  EXPECT_NE(syntax.problems[0].message.find("TOML syntax error"), std::string::npos);
}

TEST(FieldDefinition, ToleranceMaximaBelowMinimaAreRefused) {
  const auto m = only_problem(kValid + "[tolerance]\nposition_min = 0.5\nposition_max = 0.2\n");
  EXPECT_NE(m.find("'tolerance': the maxima"), std::string::npos) << m;
}

TEST(FieldDefinition, ShippedRoleFieldsLoad) {
  const auto loaded = csf::fields::load_role_fields(kDefinitions);
  ASSERT_TRUE(loaded.ok()) << csf::format_problem(loaded.problems.front());
  EXPECT_EQ(loaded.fields->active.facing, csf::fields::Facing::opponent_goal);
  EXPECT_EQ(loaded.fields->strategic.facing, csf::fields::Facing::ball);
  EXPECT_GE(loaded.fields->support.terms.size(), 4u);
}

TEST(FieldDefinition, MissingFileAndWrongRoleAreProblemsWithThePath) {
  const auto missing = csf::fields::load_role_fields("/nonexistent/fields");
  ASSERT_EQ(missing.problems.size(), 3u);
  EXPECT_NE(csf::format_problem(missing.problems[0]).find("/nonexistent/fields/active.toml"),
            std::string::npos);
  EXPECT_THROW(csf::fields::parse_definition_file("/nonexistent/active.toml"), csf::Error);
}

}  // namespace
