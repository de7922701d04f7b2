// Whole-match throughput (issue 7): CS Freiburg with the full plugin stack against the rushers,
// on one core, as fast as it runs; prints one JSON object: simulated seconds per wall second and
// one player cycle broken down by stage (sensors, filters, strategy, action selection, skill:
// csf::cycle_stages) and by component (mean µs per run and per cycle), for the field players,
// the keeper and the global integration. docs/match.md describes the fields.
//
//   build/release/bin/match_bench [SECONDS] [SEED]    (default 120 s, seed 1)
#include <array>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <csf/cycle_stages.hpp>
#include <csf/match/match.hpp>

namespace {

constexpr const char* kUsage =
    "usage: match_bench [SECONDS] [SEED]\n"
    "  plays one half of SECONDS simulated seconds (default 120) with SEED (default 1) and\n"
    "  prints the throughput and the cycle broken down by stage and component as JSON\n";

// A whole argument as a number, or nothing (std::atof would read "--help" as 0).
template <class T>
std::optional<T> number(const char* text) {
  T value{};
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 3 ||
      (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0))) {
    std::fputs(kUsage, argc > 3 ? stderr : stdout);
    return argc > 3 ? 2 : 0;
  }
  csf::match::MatchOptions options;
  const auto seconds = argc > 1 ? number<double>(argv[1]) : std::optional<double>(120.0);
  const auto seed = argc > 2 ? number<std::uint64_t>(argv[2]) : std::optional<std::uint64_t>(1);
  if (!seconds || !(*seconds > 0.0) || !seed) {
    std::fprintf(stderr, "match_bench: SECONDS must be a positive number and SEED a whole one\n%s",
                 kUsage);
    return 2;
  }
  options.half_seconds = *seconds;
  options.seed = *seed;
  options.halves = 1;
  options.networks = CSF_NETWORKS_DIR;
  options.plugin_dirs = {CSF_BUILD_PLUGIN_DIR};
  std::optional<csf::match::Match> built;
  try {
    built.emplace(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "match_bench: %s\n", e.what());
    return 1;
  }
  csf::match::Match& match = *built;
  const auto start = std::chrono::steady_clock::now();
  while (match.step()) {
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  nlohmann::json out;
  out["simulated_s"] = match.time();
  out["wall_s"] = wall;
  out["realtime_factor"] = match.time() / wall;
  out["cycles"] = match.cycle();
  out["score"] = {match.score().own, match.score().opponent};
  auto breakdown = [&](const std::vector<int>& numbers) {
    std::map<std::string, std::pair<double, std::uint64_t>> sum;  // ns, runs
    std::map<std::string, csf::CycleStage> stage_of;
    std::array<double, csf::kCycleStageCount> stage_ns{};
    double cycle_ns = 0.0;
    for (int n : numbers) {
      for (const auto& t : match.timings(n)) {
        sum[t.component].first += static_cast<double>(t.total_ns);
        sum[t.component].second += t.runs;
        stage_of[t.component] = t.stage;
        stage_ns[static_cast<std::size_t>(t.stage)] += static_cast<double>(t.total_ns);
        cycle_ns += static_cast<double>(t.total_ns);
      }
    }
    // Mean over every cycle of every player of this kind: a skill that ran in a tenth of the
    // cycles counts a tenth of its time per run, so the stages add up to cycle_us.
    const double cycles = static_cast<double>(match.cycle() * numbers.size());
    nlohmann::json j;
    for (const auto& [name, v] : sum) {
      j["mean_us_per_run"][name] = v.second ? v.first / 1e3 / static_cast<double>(v.second) : 0.0;
      j["us_per_cycle"][name] = v.first / 1e3 / cycles;
      j["stage"][name] = csf::to_string(stage_of[name]);
    }
    for (const auto stage : csf::kCycleStages) {
      j["stages_us_per_cycle"][csf::to_string(stage)] =
          stage_ns[static_cast<std::size_t>(stage)] / 1e3 / cycles;
    }
    j["cycle_us"] = cycle_ns / 1e3 / cycles;
    return j;
  };
  out["field_player"] = breakdown({2, 3, 4});
  out["goalkeeper"] = breakdown({1});
  out["global_integration"] = breakdown({0});
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
