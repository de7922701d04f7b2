// Parameter validation: unknown names, wrong types and out-of-range values are errors that name
// the component, the parameter and the allowed values.
#include <gtest/gtest.h>
#include <csf/parameters.hpp>

#include <string>

namespace {

using csf::Parameters;
using csf::ParameterSpec;
using csf::RawParameter;

std::vector<ParameterSpec> specs() {
  return {ParameterSpec::real("speed", 0.5, "m/s", "forward speed").range(0.0, 2.0),
          ParameterSpec::integer("retries", 3, "attempts").range(0, 10),
          ParameterSpec::boolean("strong", false, "strong kicker"),
          ParameterSpec::string("label", "none", "free text"),
          ParameterSpec::enumeration("side", "left", {"left", "right"}, "which side")};
}

std::string error_of(const std::vector<RawParameter>& raw, csf::ErrorCode* code = nullptr) {
  try {
    Parameters::validate_or_throw("Kicker", specs(), raw);
  } catch (const csf::Error& e) {
    if (code) *code = e.code();
    return e.what();
  }
  return "";
}

TEST(Parameters, DefaultsFillEveryDeclaredParameter) {
  const Parameters p = Parameters::validate_or_throw("Kicker", specs(), {});
  EXPECT_DOUBLE_EQ(p.real("speed"), 0.5);
  EXPECT_EQ(p.integer("retries"), 3);
  EXPECT_FALSE(p.boolean("strong"));
  EXPECT_EQ(p.string("label"), "none");
  EXPECT_EQ(p.string("side"), "left");
}

TEST(Parameters, ValuesOverrideDefaultsAndIntegersAreAcceptedForReals) {
  const Parameters p = Parameters::validate_or_throw(
      "Kicker", specs(),
      {{"speed", std::int64_t{2}, {}}, {"side", std::string("right"), {}}, {"strong", true, {}}});
  EXPECT_DOUBLE_EQ(p.real("speed"), 2.0);
  EXPECT_EQ(p.string("side"), "right");
  EXPECT_TRUE(p.boolean("strong"));
}

TEST(Parameters, UnknownNameIsAnErrorWithSuggestionAndTheKnownNames) {
  csf::ErrorCode code{};
  const std::string message = error_of({{"sped", 1.0, {}}}, &code);
  EXPECT_EQ(code, csf::ErrorCode::parameter_unknown);
  EXPECT_EQ(message,
            "Kicker: unknown parameter 'sped'; did you mean 'speed'?; parameters: speed, retries, "
            "strong, label, side");
}

TEST(Parameters, WrongTypeNamesTheExpectedTypeAndUnit) {
  csf::ErrorCode code{};
  const std::string message = error_of({{"speed", std::string("fast"), {}}}, &code);
  EXPECT_EQ(code, csf::ErrorCode::parameter_type);
  EXPECT_EQ(message,
            "Kicker: parameter 'speed' must be double (m/s), got string \"fast\"; allowed: "
            "[0, 2] m/s");
  EXPECT_NE(error_of({{"retries", 1.5, {}}}).find("must be int, got double 1.5"),
            std::string::npos);
  EXPECT_NE(error_of({{"strong", std::int64_t{1}, {}}}).find("must be bool"), std::string::npos);
}

TEST(Parameters, OutOfRangeNamesTheRange) {
  csf::ErrorCode code{};
  EXPECT_EQ(error_of({{"speed", 2.5, {}}}, &code),
            "Kicker: parameter 'speed' = 2.5 is out of range; allowed: [0, 2] m/s");
  EXPECT_EQ(code, csf::ErrorCode::parameter_range);
  EXPECT_EQ(error_of({{"retries", std::int64_t{-1}, {}}}),
            "Kicker: parameter 'retries' = -1 is out of range; allowed: [0, 10] (integer)");
  EXPECT_EQ(error_of({{"side", std::string("lft"), {}}}),
            "Kicker: parameter 'side' = \"lft\" is not allowed; did you mean 'left'?; allowed: one "
            "of {left, right}");
  // Range boundaries are inclusive.
  EXPECT_EQ(error_of({{"speed", 2.0, {}}, {"retries", std::int64_t{0}, {}}}), "");
}

TEST(Parameters, EveryProblemIsReportedWithItsLocation) {
  std::vector<csf::ParameterProblem> problems;
  Parameters::validate("Kicker", specs(),
                       {{"speed", 9.0, {"robot.toml", 4, 9}},
                        {"nope", true, {"robot.toml", 5, 1}},
                        {"speed", 1.0, {"robot.toml", 6, 1}}},
                       problems);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].where.line, 4);
  EXPECT_EQ(problems[1].code, csf::ErrorCode::parameter_unknown);
  EXPECT_NE(problems[2].message.find("set twice"), std::string::npos);
  EXPECT_NE(error_of({{"speed", 9.0, {"robot.toml", 4, 9}}}).find("robot.toml:4:9: Kicker"),
            std::string::npos);
}

TEST(Parameters, ReadingUndeclaredOrAsTheWrongTypeThrows) {
  const Parameters p = Parameters::validate_or_throw("Kicker", specs(), {});
  EXPECT_THROW(p.real("missing"), csf::Error);
  EXPECT_THROW(p.integer("speed"), csf::Error);
  EXPECT_NO_THROW(p.string("side"));  // enumerations read as strings
}

TEST(Parameters, AllowedDescribesTheRangeInWords) {
  EXPECT_EQ(ParameterSpec::real("x", 0, "m", "").allowed(), "any m");
  EXPECT_EQ(ParameterSpec::real("x", 0, "m", "").range(0, std::nullopt).allowed(), "[0, inf] m");
  EXPECT_EQ(ParameterSpec::boolean("b", true, "").allowed(), "true or false");
}

}  // namespace
