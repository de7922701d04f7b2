#pragma once
// Trivial components for the cycle and scheduler benchmarks.
//
//  - Stage<N> / StageComponent<N>: a chain; component N requires Stage<N-1> (none for N = 0)
//    and provides Stage<N>, adding 1 to the value it reads.
//  - Flat<N> / FlatComponent<N>: one flat layer; component N provides Flat<N>, requires nothing.
#include <array>
#include <string>
#include <string_view>
#include <utility>

#include <csf/component.hpp>
#include <csf/plugin.hpp>
#include <csf/registry.hpp>

namespace bench {

inline constexpr int kStages = 50;

template <int N>
struct Stage {
  long value = 0;
};
template <int N>
struct Flat {
  long value = 0;
};

namespace detail {
// "<prefix>NN" as a constant with static storage, for representation names and component names.
template <std::size_t L, int N>
struct NumberedName {
  static_assert(N >= 0 && N < 100, "two digits");
  constexpr explicit NumberedName(const char (&prefix)[L]) {
    for (std::size_t i = 0; i + 1 < L; ++i) text[i] = prefix[i];
    text[L - 1] = static_cast<char>('0' + N / 10);
    text[L] = static_cast<char>('0' + N % 10);
    text[L + 1] = '\0';
  }
  std::array<char, L + 2> text{};
  constexpr std::string_view view() const { return {text.data(), L + 1}; }
};

template <int N>
inline constexpr NumberedName<sizeof("bench.Stage"), N> kStageRep{"bench.Stage"};
template <int N>
inline constexpr NumberedName<sizeof("bench.Flat"), N> kFlatRep{"bench.Flat"};
template <int N>
inline constexpr NumberedName<sizeof("Stage"), N> kStageName{"Stage"};
template <int N>
inline constexpr NumberedName<sizeof("Flat"), N> kFlatName{"Flat"};
}  // namespace detail

}  // namespace bench

template <int N>
struct csf::RepresentationTraits<bench::Stage<N>> {
  static constexpr std::string_view name = bench::detail::kStageRep<N>.view();
};
template <int N>
struct csf::RepresentationTraits<bench::Flat<N>> {
  static constexpr std::string_view name = bench::detail::kFlatRep<N>.view();
};

namespace bench {

template <int N>
class StageComponent final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec(std::string(detail::kStageName<N>.view()), csf::ComponentKind::filter);
    spec.summary("bench: chain stage");
    if constexpr (N > 0) spec.requires_<Stage<N - 1>>();
    spec.provides<Stage<N>>();
    return spec;
  }
  void tick(csf::Context& ctx) override {
    if constexpr (N > 0) {
      ctx.write<Stage<N>>().value = ctx.read<Stage<N - 1>>().value + 1;
    } else {
      ctx.write<Stage<N>>().value += 1;
    }
  }
};

template <int N>
class FlatComponent final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec(std::string(detail::kFlatName<N>.view()), csf::ComponentKind::filter)
        .summary("bench: flat layer")
        .provides<Flat<N>>();
  }
  void tick(csf::Context& ctx) override { ctx.write<Flat<N>>().value += 1; }
};

template <template <int> class C, int... I>
void register_all(csf::ComponentRegistry& registry, std::integer_sequence<int, I...>) {
  (registry.add_builtin<C<I>>("bench"), ...);
}

/// Registers StageComponent<0..49> and FlatComponent<0..49>.
inline void register_bench_components(csf::ComponentRegistry& registry) {
  register_all<StageComponent>(registry, std::make_integer_sequence<int, kStages>{});
  register_all<FlatComponent>(registry, std::make_integer_sequence<int, kStages>{});
}

template <template <int> class Rep, int... I>
std::array<csf::RepresentationId, sizeof...(I)> ids_of(std::integer_sequence<int, I...>) {
  return {csf::representation_id<Rep<I>>()...};
}

}  // namespace bench
