// The shipped networks (networks/*.ebn) against hand-made situations: for every entry of
// tests/networks/expected.json ({"field_player/NAME.json": "Module", ...}) the network is
// compiled, the state's inputs and features are filled in, derived propositions evaluated, and
// one decision of a fresh engine must select exactly the expected module. Both networks must
// also compile without any diagnostic, warnings included (what `csf lint --werror` demands).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "csf/dsl/compiler.hpp"
#include "csf/dsl/engine.hpp"
#include "csf/dsl/network.hpp"

#ifndef CSF_SOURCE_DIR
#error "CSF_SOURCE_DIR must be defined as the source tree's root"
#endif

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource{CSF_SOURCE_DIR};
const fs::path kNetworks = kSource / "networks";
const fs::path kStates = kSource / "tests" / "networks";

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  return json::parse(in);
}

std::string describe(const csf::dsl::Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.items()) out += csf::dsl::render(d);
  return out;
}

// Compiled once per network file; compilation problems are reported by the tests that use it.
struct Compiled {
  csf::dsl::CompileResult result;
};

const Compiled& compiled(const std::string& network) {
  static std::map<std::string, Compiled> cache;
  auto it = cache.find(network);
  if (it == cache.end()) {
    it = cache.emplace(network, Compiled{csf::dsl::compile_file(kNetworks / (network + ".ebn"))})
             .first;
  }
  return it->second;
}

struct Case {
  std::string state;     // "field_player/no_ball_active.json"
  std::string network;   // "field_player"
  std::string expected;  // module name
};

// For readable test output (instead of a byte dump of the parameter).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.state << " -> " << c.expected;
}

// Read while the tests are being registered: a missing or broken manifest gives no cases (and
// NetworkManifest.CoversBothNetworks fails) rather than an exception before main().
std::vector<Case> manifest() {
  std::vector<Case> cases;
  json m;
  try {
    m = read_json(kStates / "expected.json");
  } catch (const std::exception&) {
    return cases;
  }
  if (!m.is_object()) return cases;
  for (const auto& [state, expected] : m.items()) {
    const auto slash = state.find('/');
    cases.push_back({state, slash == std::string::npos ? std::string{} : state.substr(0, slash),
                     expected.is_string() ? expected.get<std::string>() : std::string{}});
  }
  return cases;
}

std::string test_name(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.state;
  if (name.size() > 5 && name.ends_with(".json")) name.resize(name.size() - 5);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// --- Every state picks the skill the paper would ---------------------------------------------

class NetworkChoice : public testing::TestWithParam<Case> {};

TEST_P(NetworkChoice, SelectsExpectedModule) {
  const Case& c = GetParam();
  const Compiled& comp = compiled(c.network);
  ASSERT_TRUE(comp.result.ok()) << describe(comp.result.diagnostics);
  ASSERT_NE(comp.result.network, nullptr) << c.network << ".ebn declares no network";
  const auto& net = *comp.result.network;
  ASSERT_NE(net.find_module(c.expected), csf::dsl::kNotFound)
      << "the manifest expects '" << c.expected << "', which " << c.network << " does not have";

  const json state = read_json(kStates / c.state);
  ASSERT_TRUE(state.is_object());
  for (const auto& [key, value] : state.items()) {
    EXPECT_TRUE(key == "propositions" || key == "features") << "unknown key " << key;
  }

  // Inputs default to 0; a name the network does not have, or a derived one, is a typo.
  std::vector<double> truth(net.propositions.size(), 0.0);
  if (state.contains("propositions")) {
    for (const auto& [name, value] : state["propositions"].items()) {
      const csf::dsl::Index p = net.find_proposition(name);
      ASSERT_NE(p, csf::dsl::kNotFound) << c.state << ": no proposition '" << name << "'";
      ASSERT_TRUE(net.propositions[p].input) << c.state << ": '" << name << "' is derived";
      const double v = value.is_boolean() ? (value.get<bool>() ? 1.0 : 0.0) : value.get<double>();
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, 1.0);
      truth[p] = v;
    }
  }
  // Every feature the network reads must be given (SI units).
  std::vector<double> features(net.features.size(), std::nan(""));
  const json given = state.value("features", json::object());
  for (std::size_t f = 0; f < net.features.size(); ++f) {
    ASSERT_TRUE(given.contains(net.features[f])) << c.state << " lacks feature " << net.features[f];
    features[f] = given[net.features[f]].get<double>();
  }

  csf::dsl::evaluate_propositions(net, truth, features);
  csf::dsl::Engine engine(comp.result.network);
  const csf::dsl::Decision decision = engine.decide(truth);

  std::ostringstream why;  // on failure: every module's h, activation and executability
  for (csf::dsl::Index k = 0; k < net.modules.size(); ++k) {
    const auto& m = engine.modules()[k];
    why << "  " << net.modules[k].name << ": h=" << m.h << " a=" << m.activation
        << " e=" << m.executability << "\n";
  }
  ASSERT_EQ(decision.selected.size(), 1u)
      << c.state << ": selected " << decision.selected.size() << " modules\n"
      << why.str();
  EXPECT_EQ(net.modules[decision.selected[0]].name, c.expected) << c.state << "\n" << why.str();
}

INSTANTIATE_TEST_SUITE_P(States, NetworkChoice, testing::ValuesIn(manifest()), test_name);

// --- The manifest covers enough situations ------------------------------------------------

TEST(NetworkManifest, CoversBothNetworks) {
  int field = 0, goalie = 0;
  for (const Case& c : manifest()) {
    field += c.network == "field_player";
    goalie += c.network == "goalkeeper";
    EXPECT_TRUE(fs::exists(kStates / c.state)) << c.state;
  }
  EXPECT_GE(field, 12);
  EXPECT_GE(goalie, 4);
}

// Every field-player skill of the paper (section V-B, Table II) has its module, running the skill
// of the same name; likewise the goalkeeper's tactics (Fig. 13).
TEST(NetworkModules, OneModulePerSkill) {
  const std::map<std::string, std::vector<std::string>> skills{
      {"field_player",
       {"GoToBall", "GetBall", "TurnBall", "ShootGoal", "MoveShootFeint", "DribbleBall",
        "ShootToPos", "TurnAwayBall", "FreeFromStall", "WaitAndBlock", "BumpShootOffense",
        "BumpShootDefense", "GoToPos", "SearchBall", "ObserveBall", "WaitForPass", "PassBall",
        "LeavePenaltyArea"}},
      {"goalkeeper",
       {"GoalieSearchBall", "GoalieBlock", "GoalieIntercept", "GoalieTurnToCorner",
        "GoalieInterceptOpponentHeading", "GoalieOpponentBallHeading"}}};
  for (const auto& [network, names] : skills) {
    const Compiled& comp = compiled(network);
    ASSERT_NE(comp.result.network, nullptr) << describe(comp.result.diagnostics);
    for (const auto& name : names) {
      const csf::dsl::Index k = comp.result.network->find_module(name);
      ASSERT_NE(k, csf::dsl::kNotFound) << network << " has no module " << name;
      EXPECT_EQ(comp.result.network->modules[k].skill, name);
    }
  }
}

// --- Lint clean -----------------------------------------------------------------------------

TEST(NetworkDiagnostics, BothNetworksCompileWithoutAnyDiagnostic) {
  for (const char* network : {"field_player", "goalkeeper"}) {
    const Compiled& comp = compiled(network);
    EXPECT_TRUE(comp.result.diagnostics.items().empty()) << network << ".ebn:\n"
                                                         << describe(comp.result.diagnostics);
    EXPECT_NE(comp.result.network, nullptr) << network;
  }
}

TEST(NetworkDiagnostics, CommonFileHasNoDiagnosticAndNoNetwork) {
  const auto result = csf::dsl::compile_file(kNetworks / "common.ebn");
  EXPECT_TRUE(result.diagnostics.items().empty()) << describe(result.diagnostics);
  EXPECT_EQ(result.network, nullptr);
}

}  // namespace
