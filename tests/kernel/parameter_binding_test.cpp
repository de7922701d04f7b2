// ParameterBindings: declaring takes the defaults from a config object, reading fills (nested)
// members, the Parameters machinery refuses bad values, and a config's validate() message is
// translated to the parameter the user wrote.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <csf/parameter_binding.hpp>
#include <csf/plugin.hpp>
#include <csf/registry.hpp>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using csf::ComponentSpec;
using csf::ErrorCode;
using csf::Parameters;
using csf::ParameterType;
using csf::RawParameter;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

enum class Mode { fast, careful, unnamed };

// Shaped like a library's config: figures with defaults, a nested part, and a validate() that
// names its members by key.
struct KickConfig {
  double speed = 1.5;  // m/s
  std::int64_t seed = 7;
  bool strong = true;
  Mode mode = Mode::careful;
  struct Aim {
    double gain = 0.5;  // 1/s
    int retries = 4;
  } aim;
  double unbound = 9.0;

  void validate() const {
    if (aim.gain > speed)
      throw csf::Error(ErrorCode::config_invalid, "aim.gain must not exceed speed");
    if (unbound < 0) throw csf::Error(ErrorCode::config_invalid, "unbound must be >= 0");
    if (seed == 13) throw std::invalid_argument("unlucky seed");
  }
};

using Bindings = csf::ParameterBindings<KickConfig>;

const Bindings& bindings() {
  static const Bindings b =
      Bindings()
          .real("speed", &KickConfig::speed, "m/s", "kick speed", {0.1, 8}, "speed")
          .real(
              "aim_gain", [](KickConfig& c) -> double& { return c.aim.gain; }, "1/s", "aim gain",
              {0, 2}, "aim.gain")
          .integer("aim_retries", [](auto& c) -> auto& { return c.aim.retries; }, "attempts",
                   {0, 10})
          .integer("seed", &KickConfig::seed, "random numbers")
          .boolean("strong", &KickConfig::strong, "strong kicker")
          .enumeration("mode", &KickConfig::mode,
                       {{"fast", Mode::fast}, {"careful", Mode::careful}}, "how to kick");
  return b;
}

ComponentSpec declared(const KickConfig& defaults = {}) {
  ComponentSpec spec("Kicker", csf::ComponentKind::skill);
  bindings().declare(spec, defaults);
  return spec;
}

KickConfig read_config(const std::vector<RawParameter>& raw, KickConfig config = {}) {
  const Parameters p = Parameters::validate_or_throw("Kicker", declared().parameters(), raw);
  bindings().read(p, config);
  return config;
}

// An accessor must yield a non-const reference of the parameter's type: a copy, a const member
// or a member of another type does not bind.
template <class Access>
concept binds_real = requires(Bindings b, Access a) {
  b.real("x", a, "", "");
};
template <class Access>
concept binds_integer = requires(Bindings b, Access a) {
  b.integer("x", a, "");
};
static_assert(binds_real<double KickConfig::*>);
static_assert(!binds_real<std::int64_t KickConfig::*>);
static_assert(!binds_integer<double KickConfig::*>);
static_assert(!binds_integer<bool KickConfig::*>);
static_assert(!binds_integer<int KickConfig::Aim::*>);  // a member of another struct
static_assert(!binds_real<double (*)(KickConfig&)>);    // returns a copy
static_assert(!binds_real<const double& (*)(KickConfig&)>);
static_assert(binds_real<double& (*)(KickConfig&)>);

TEST(ParameterBinding, DeclarePutsTheConfigsDefaultsUnitsAndRangesIntoTheSpecInBindingOrder) {
  KickConfig defaults;
  defaults.aim.gain = 0.25;  // the given object is the source, not KickConfig{}
  defaults.mode = Mode::fast;
  const ComponentSpec spec = declared(defaults);
  std::vector<std::string> names;
  for (const auto& p : spec.parameters()) names.push_back(p.name);
  EXPECT_THAT(names, ElementsAre("speed", "aim_gain", "aim_retries", "seed", "strong", "mode"));
  EXPECT_EQ(names, bindings().names());

  const auto& speed = *spec.find_parameter("speed");
  EXPECT_EQ(speed.type, ParameterType::real);
  EXPECT_EQ(std::get<double>(speed.default_value), 1.5);
  EXPECT_EQ(speed.unit, "m/s");
  EXPECT_EQ(speed.description, "kick speed");
  EXPECT_EQ(speed.allowed(), "[0.1, 8] m/s");

  const auto& gain = *spec.find_parameter("aim_gain");
  EXPECT_EQ(std::get<double>(gain.default_value), 0.25);
  EXPECT_EQ(gain.allowed(), "[0, 2] 1/s");

  const auto& retries = *spec.find_parameter("aim_retries");
  EXPECT_EQ(retries.type, ParameterType::integer);
  EXPECT_EQ(std::get<std::int64_t>(retries.default_value), 4);
  EXPECT_EQ(retries.description, "attempts");
  EXPECT_EQ(retries.allowed(), "[0, 10] (integer)");

  const auto& strong = *spec.find_parameter("strong");
  EXPECT_EQ(strong.type, ParameterType::boolean);
  EXPECT_EQ(std::get<bool>(strong.default_value), true);

  const auto& mode = *spec.find_parameter("mode");
  EXPECT_EQ(mode.type, ParameterType::enumeration);
  EXPECT_EQ(std::get<std::string>(mode.default_value), "fast");
  EXPECT_THAT(mode.choices, ElementsAre("fast", "careful"));
}

TEST(ParameterBinding, AnIntMemberIsRangedToWhatItHoldsAnInt64OneIsLeftOpen) {
  const ComponentSpec spec = declared();
  // seed is std::int64_t: no range given, none added.
  EXPECT_FALSE(spec.find_parameter("seed")->min.has_value());
  EXPECT_FALSE(spec.find_parameter("seed")->max.has_value());
  // An int without a range would truncate 3e9; it is refused instead.
  const auto unranged = Bindings().integer(
      "retries", [](KickConfig& c) -> int& { return c.aim.retries; }, "attempts");
  ComponentSpec narrow("Kicker", csf::ComponentKind::skill);
  unranged.declare(narrow, {});
  EXPECT_EQ(*narrow.find_parameter("retries")->min, std::numeric_limits<int>::min());
  EXPECT_EQ(*narrow.find_parameter("retries")->max, std::numeric_limits<int>::max());
  try {
    Parameters::validate_or_throw("Kicker", narrow.parameters(),
                                  {{"retries", std::int64_t{3'000'000'000}, {}}});
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::parameter_range);
    EXPECT_THAT(e.what(), HasSubstr("parameter 'retries' = 3000000000 is out of range"));
  }
}

TEST(ParameterBinding, ReadFillsNestedMembersAndLeavesUnboundOnes) {
  KickConfig start;
  start.unbound = 42.0;
  const KickConfig c = read_config({{"speed", 2.0, {}},
                                    {"aim_gain", 1.25, {}},
                                    {"aim_retries", std::int64_t{9}, {}},
                                    {"seed", std::int64_t{1} << 40, {}},
                                    {"strong", false, {}},
                                    {"mode", std::string("fast"), {}}},
                                   start);
  EXPECT_EQ(c.speed, 2.0);
  EXPECT_EQ(c.aim.gain, 1.25);
  EXPECT_EQ(c.aim.retries, 9);
  EXPECT_EQ(c.seed, std::int64_t{1} << 40);
  EXPECT_FALSE(c.strong);
  EXPECT_EQ(c.mode, Mode::fast);
  EXPECT_EQ(c.unbound, 42.0);
}

TEST(ParameterBinding, ReadWithoutValuesGivesTheDeclaredDefaults) {
  KickConfig scrambled;
  scrambled.speed = 3.0;
  scrambled.aim = {1.0, 1};
  scrambled.mode = Mode::fast;
  const KickConfig c = read_config({}, scrambled);
  EXPECT_EQ(c.speed, 1.5);
  EXPECT_EQ(c.aim.gain, 0.5);
  EXPECT_EQ(c.aim.retries, 4);
  EXPECT_EQ(c.mode, Mode::careful);
}

TEST(ParameterBinding, OutOfRangeValuesAreRefusedByTheParameterMachinery) {
  try {
    read_config({{"aim_gain", 5.0, {}}});
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::parameter_range);
    EXPECT_EQ(std::string(e.what()),
              "Kicker: parameter 'aim_gain' = 5 is out of range; allowed: [0, 2] 1/s");
  }
  try {
    read_config({{"mode", std::string("gentle"), {}}});
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::parameter_range);
    EXPECT_THAT(e.what(), HasSubstr("allowed: one of {fast, careful}"));
  }
}

TEST(ParameterBinding, AnEnumDefaultWithoutANameIsADescriptorError) {
  KickConfig defaults;
  defaults.mode = Mode::unnamed;
  try {
    declared(defaults);
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::plugin_bad_descriptor);
    EXPECT_EQ(std::string(e.what()),
              "parameter 'mode': the config's default value is none of the choices");
  }
}

TEST(ParameterBinding, TranslateNamesTheParameterOfTheKeyTheMessageStartsWith) {
  const csf::Error translated = bindings().translate(
      "Kicker", csf::Error(ErrorCode::config_invalid, "aim.gain must not exceed speed"));
  EXPECT_EQ(translated.code(), ErrorCode::parameter_range);
  EXPECT_EQ(std::string(translated.what()),
            "Kicker: parameter 'aim_gain' is invalid: aim.gain must not exceed speed");
  EXPECT_EQ(std::string(bindings()
                            .translate("Kicker", csf::Error(ErrorCode::config_invalid,
                                                            "speed must be positive"))
                            .what()),
            "Kicker: parameter 'speed' is invalid: speed must be positive");
}

TEST(ParameterBinding, AMessageOfNoBoundKeyNamesParameterQuestionMark) {
  auto name_in = [](const std::string& message) {
    return std::string(
        bindings().translate("Kicker", csf::Error(ErrorCode::config_invalid, message)).what());
  };
  EXPECT_EQ(name_in("unbound must be >= 0"),
            "Kicker: parameter '?' is invalid: unbound must be >= 0");
  // A key matches as a whole word only: "aim.gain_limit" is not "aim.gain".
  EXPECT_EQ(name_in("aim.gain_limit must be set"),
            "Kicker: parameter '?' is invalid: aim.gain_limit must be set");
  // aim_retries has no key, so its name is no key either.
  EXPECT_EQ(name_in("aim_retries must be small"),
            "Kicker: parameter '?' is invalid: aim_retries must be small");
}

TEST(ParameterBinding, ValidateRethrowsConfigErrorsTranslatedAndOthersUnchanged) {
  KickConfig c = read_config({{"speed", 0.2, {}}, {"aim_gain", 1.0, {}}});
  try {
    bindings().validate("Kicker", [&] { c.validate(); });
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::parameter_range);
    EXPECT_EQ(std::string(e.what()),
              "Kicker: parameter 'aim_gain' is invalid: aim.gain must not exceed speed");
  }
  c = read_config({{"seed", std::int64_t{13}, {}}});
  EXPECT_THROW(bindings().validate("Kicker", [&] { c.validate(); }), std::invalid_argument);
  c = read_config({});
  EXPECT_NO_THROW(bindings().validate("Kicker", [&] { c.validate(); }));
}

// A component as a plugin writes it, run through the registry: the loader checks the declared
// defaults, instantiate() validates the values and configure() reads and validates the config.
class BoundKicker final : public csf::Component {
 public:
  static ComponentSpec describe() {
    ComponentSpec spec("BoundKicker", csf::ComponentKind::filter);
    bindings().declare(spec, KickConfig{});
    return spec;
  }
  void configure(const Parameters& p) override {
    bindings().read(p, config_);
    bindings().validate("BoundKicker", [&] { config_.validate(); });
    configured = config_;
  }
  void tick(csf::Context&) override {}

  static inline KickConfig configured;

 private:
  KickConfig config_;
};

TEST(ParameterBinding, AComponentDeclaresAndReadsThroughTheRegistry) {
  csf::ComponentRegistry registry;
  registry.add_builtin<BoundKicker>("test");
  registry.instantiate("BoundKicker", {{"aim_retries", std::int64_t{2}, {}}});
  EXPECT_EQ(BoundKicker::configured.aim.retries, 2);
  EXPECT_EQ(BoundKicker::configured.speed, 1.5);
  try {
    registry.instantiate("BoundKicker", {{"speed", 0.2, {}}});
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "BoundKicker: configure() failed: BoundKicker: parameter 'aim_gain' is invalid: "
              "aim.gain must not exceed speed");
  }
}

}  // namespace
