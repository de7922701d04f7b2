// networks/goalkeeper.ebn against this plugin, as `csf lint --plugins` checks it: every module's
// skill exists and every parameter it sets is declared with a compatible unit (E007) and in
// range (E004) — and the check does look: a wrong unit is an error.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <csf/dsl/compiler.hpp>

#include "goalie_test_support.hpp"

namespace {

using csf::goalkeeper::test::plugin;

std::string errors_of(const csf::dsl::CompileResult& result) {
  std::string text;
  for (const auto& d : result.diagnostics.items()) {
    if (d.severity == csf::dsl::Severity::error) text += csf::dsl::render(d, {});
  }
  return text;
}

TEST(GoalieNetwork, TheGoalkeeperNetworkChecksCleanAgainstThePlugin) {
  csf::dsl::CompileOptions options;
  options.components = &plugin().registry();
  const auto result = csf::dsl::compile_file(CSF_NETWORKS_DIR "/goalkeeper.ebn", options);
  EXPECT_TRUE(result.ok()) << errors_of(result);
}

TEST(GoalieNetwork, AParameterWithTheWrongUnitIsAnError) {
  std::ifstream in(CSF_NETWORKS_DIR "/goalkeeper.ebn");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::string sweep = "sweep = 60 deg";
  ASSERT_NE(text.find(sweep), std::string::npos);
  text.replace(text.find(sweep), sweep.size(), "sweep = 60 m");
  csf::dsl::CompileOptions options;
  options.components = &plugin().registry();
  const auto result = csf::dsl::compile_text(text, "goalkeeper.ebn", CSF_NETWORKS_DIR, options);
  EXPECT_FALSE(result.ok());
  EXPECT_NE(errors_of(result).find("E007"), std::string::npos) << errors_of(result);
}

}  // namespace
