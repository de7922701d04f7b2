#pragma once
// Component parameters bound to members of a library's config struct. A component whose
// algorithm lives in a library (a Kalman filter, a skill's controller) has its figures in a
// config struct with defaults; binding each parameter to its member once gives the declaration
// (name, unit, description, range, default taken from the config) and the reading from one
// table, so the two cannot drift apart and the library stays the one source of the defaults.
//
//   struct KickConfig {                 // in the library
//     double speed = 2.0;               // m/s
//     struct { int retries = 3; } aim;
//     void validate() const;            // throws csf::Error("aim.retries must be ...")
//   };
//
//   const csf::ParameterBindings<KickConfig>& bindings() {
//     static const auto b = csf::ParameterBindings<KickConfig>()
//         .real("speed", &KickConfig::speed, "m/s", "kick speed", {0.1, 8})
//         .integer("retries", [](KickConfig& c) -> int& { return c.aim.retries; },
//                  "attempts", {0, 10}, "aim.retries");
//     return b;
//   }
//   static csf::ComponentSpec describe() {       // in the component
//     csf::ComponentSpec spec("Kick", csf::ComponentKind::skill);
//     bindings().declare(spec, KickConfig{});
//     return spec...;
//   }
//   void configure(const csf::Parameters& p) override {
//     bindings().read(p, config_);
//     bindings().validate("Kick", [&] { config_.validate(); });  // names 'retries', not the key
//   }
//
// A member is reached by an accessor: a pointer to member (`&Config::x`) or a callable returning
// a reference to it, for nested members (`[](Config& c) -> double& { return c.a.b; }`, or
// generically `[](auto& c) -> auto& { return c.a.b; }`). The binding checks at compile time that
// the accessor yields a non-const reference of the parameter's type, so an accessor returning a
// copy, or an int bound as a real, does not compile.
#include <concepts>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "csf/component.hpp"
#include "csf/error.hpp"
#include "csf/parameters.hpp"

namespace csf {

namespace detail {

/// The type an accessor yields for a Config: `double&` for `&Config::x` with `double x`.
template <class Access, class Config>
using accessed_t = std::invoke_result_t<const Access&, Config&>;

/// `access(config)` is a non-const lvalue reference to a member whose type satisfies `Check`
/// (used as `template <accessor_to<Config, is_real> Access>`).
template <class Access, class Config, template <class> class Check>
concept accessor_to = std::invocable<const Access&, Config&> &&
                      std::is_lvalue_reference_v<accessed_t<Access, Config>> &&
                      !std::is_const_v<std::remove_reference_t<accessed_t<Access, Config>>> &&
                      Check<std::remove_cvref_t<accessed_t<Access, Config>>>::value;

template <class T>
using is_real = std::is_same<T, double>;
template <class T>
using is_boolean = std::is_same<T, bool>;
// Any signed integer but bool and char-like types; the values are std::int64_t.
template <class T>
using is_integer =
    std::bool_constant<std::signed_integral<T> && !std::is_same_v<T, char> &&
                       !std::is_same_v<T, signed char> && sizeof(T) <= sizeof(std::int64_t)>;
template <class T>
using is_enumeration = std::is_enum<T>;

}  // namespace detail

/// The parameters of one component bound to members of `Config` (copyable). Build it once with
/// the chained builders, then declare() in describe() and read() in configure().
template <class Config>
class ParameterBindings {
 public:
  /// Inclusive bounds, as ParameterSpec::range(); `{}` is unbounded, `{0, std::nullopt}` open
  /// above.
  struct Range {
    std::optional<double> min;
    std::optional<double> max;
  };

  /// A real in the SI unit `unit` ("" = dimensionless) bound to a `double` member. `key` is how
  /// the config's validate() names the member, for translate(); empty: none.
  template <detail::accessor_to<Config, detail::is_real> Access>
  ParameterBindings& real(std::string name, Access access, std::string unit,
                          std::string description, Range range = {}, std::string key = {}) {
    add(
        std::move(name), std::move(key),
        [=, unit = std::move(unit), description = std::move(description)](
            const std::string& parameter, Config& defaults) {
          return ParameterSpec::real(parameter, std::invoke(access, defaults), unit, description)
              .range(range.min, range.max);
        },
        [access](const Parameters& p, const std::string& parameter, Config& config) {
          std::invoke(access, config) = p.real(parameter);
        });
    return *this;
  }

  /// An integer bound to an `int`, `std::int64_t` (or other signed integer) member. For a
  /// member narrower than std::int64_t the range is narrowed to what the member holds, so a value
  /// it cannot hold is refused like any out-of-range value instead of being truncated.
  template <detail::accessor_to<Config, detail::is_integer> Access>
  ParameterBindings& integer(std::string name, Access access, std::string description,
                             Range range = {}, std::string key = {}) {
    using T = std::remove_cvref_t<detail::accessed_t<Access, Config>>;
    if constexpr (sizeof(T) < sizeof(std::int64_t)) {
      constexpr auto lo = static_cast<double>(std::numeric_limits<T>::min());
      constexpr auto hi = static_cast<double>(std::numeric_limits<T>::max());
      range.min = range.min && *range.min > lo ? *range.min : lo;
      range.max = range.max && *range.max < hi ? *range.max : hi;
    }
    add(
        std::move(name), std::move(key),
        [=, description = std::move(description)](const std::string& parameter, Config& defaults) {
          return ParameterSpec::integer(parameter,
                                        static_cast<std::int64_t>(std::invoke(access, defaults)),
                                        description)
              .range(range.min, range.max);
        },
        [access](const Parameters& p, const std::string& parameter, Config& config) {
          std::invoke(access, config) = static_cast<T>(p.integer(parameter));
        });
    return *this;
  }

  /// A boolean bound to a `bool` member.
  template <detail::accessor_to<Config, detail::is_boolean> Access>
  ParameterBindings& boolean(std::string name, Access access, std::string description,
                             std::string key = {}) {
    add(
        std::move(name), std::move(key),
        [=, description = std::move(description)](const std::string& parameter, Config& defaults) {
          return ParameterSpec::boolean(parameter, std::invoke(access, defaults), description);
        },
        [access](const Parameters& p, const std::string& parameter, Config& config) {
          std::invoke(access, config) = p.boolean(parameter);
        });
    return *this;
  }

  /// An enumeration parameter bound to an enum member: the user writes one of the choices' names
  /// and the member gets its value. The default is the name of the config's value; declare()
  /// throws csf::Error(plugin_bad_descriptor) if that value has no name here.
  template <detail::accessor_to<Config, detail::is_enumeration> Access>
  ParameterBindings& enumeration(
      std::string name, Access access,
      std::vector<std::pair<std::string, std::remove_cvref_t<detail::accessed_t<Access, Config>>>>
          choices,
      std::string description, std::string key = {}) {
    std::vector<std::string> labels;
    for (const auto& choice : choices) labels.push_back(choice.first);
    add(
        std::move(name), std::move(key),
        [=, description = std::move(description)](const std::string& parameter, Config& defaults) {
          const auto value = std::invoke(access, defaults);
          for (const auto& [choice, v] : choices) {
            if (v == value) {
              return ParameterSpec::enumeration(parameter, choice, labels, description);
            }
          }
          throw Error(
              ErrorCode::plugin_bad_descriptor,
              "parameter '" + parameter + "': the config's default value is none of the choices");
        },
        [access, choices](const Parameters& p, const std::string& parameter, Config& config) {
          const std::string& written = p.string(parameter);
          for (const auto& [choice, v] : choices) {
            if (choice == written) {
              std::invoke(access, config) = v;
              return;
            }
          }
          // Unreachable for Parameters validated against declare()'s spec; say so if given others.
          throw Error(ErrorCode::parameter_range, "parameter '" + parameter + "' = \"" + written +
                                                      "\" is none of the bound choices");
        });
    return *this;
  }

  /// Adds every bound parameter to `spec`, in the order bound, with its default read from
  /// `defaults` (usually a default-constructed Config: the library's figures). Returns `spec`.
  ComponentSpec& declare(ComponentSpec& spec, const Config& defaults) const {
    Config config = defaults;  // the accessors take Config&; they only read here
    for (const auto& b : bindings_) spec.parameter(b.declare(b.name, config));
    return spec;
  }

  /// Sets every bound member of `config` from validated `parameters` (of a spec declare() made);
  /// members not bound keep their values.
  void read(const Parameters& parameters, Config& config) const {
    for (const auto& b : bindings_) b.read(parameters, b.name, config);
  }

  /// The parameter error for a config's validate() refusal: if the message starts with a bound
  /// key followed by a space ("ball_filter.kalman.sigma_x must be ..."), it names that key's
  /// parameter, otherwise '?'. Returns csf::Error(parameter_range)
  /// "<component>: parameter '<name>' is invalid: <message>".
  Error translate(std::string_view component, const Error& error) const {
    const std::string message = error.what();
    std::string name = "?";
    for (const auto& b : bindings_) {
      if (!b.key.empty() && message.starts_with(b.key + ' ')) {
        name = b.name;
        break;
      }
    }
    return Error(ErrorCode::parameter_range,
                 std::string(component) + ": parameter '" + name + "' is invalid: " + message);
  }

  /// Runs `check` (typically `[&] { config.validate(); }`) and rethrows a csf::Error from it as
  /// translate(component, error). Other exceptions pass unchanged.
  template <std::invocable Check>
  void validate(std::string_view component, Check&& check) const {
    try {
      std::invoke(std::forward<Check>(check));
    } catch (const Error& e) {
      throw translate(component, e);
    }
  }

  /// The parameter names, in the order bound.
  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const auto& b : bindings_) result.push_back(b.name);
    return result;
  }

 private:
  struct Binding {
    std::string name;
    std::string key;
    // Both get the name as an argument, so a binding holds it once.
    std::function<ParameterSpec(const std::string& parameter, Config& defaults)> declare;
    std::function<void(const Parameters&, const std::string& parameter, Config&)> read;
  };

  template <class Declare, class Read>
  void add(std::string name, std::string key, Declare declaration, Read reading) {
    bindings_.push_back(
        {std::move(name), std::move(key), std::move(declaration), std::move(reading)});
  }

  std::vector<Binding> bindings_;
};

}  // namespace csf
