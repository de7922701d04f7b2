// Whole-match throughput (issue 7): CS Freiburg with the full plugin stack against the rushers,
// on one core, as fast as it runs; prints one JSON object: simulated seconds per wall second and
// one player cycle broken down by component (mean µs per run, field players and the keeper), and
// the global integration's share.
//
//   build/release/bin/match_bench [SECONDS] [SEED]    (default 120 s, seed 1)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include <csf/match/match.hpp>

int main(int argc, char** argv) {
  csf::match::MatchOptions options;
  options.half_seconds = argc > 1 ? std::atof(argv[1]) : 120.0;
  options.seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  options.halves = 1;
  options.networks = CSF_NETWORKS_DIR;
  options.plugin_dirs = {CSF_BUILD_PLUGIN_DIR};
  csf::match::Match match(options);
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
    double cycle_ns = 0.0;
    for (int n : numbers) {
      for (const auto& t : match.timings(n)) {
        sum[t.component].first += static_cast<double>(t.total_ns);
        sum[t.component].second += t.runs;
        cycle_ns += static_cast<double>(t.total_ns);
      }
    }
    nlohmann::json j;
    for (const auto& [name, v] : sum) {
      j["mean_us_per_run"][name] = v.second ? v.first / 1e3 / static_cast<double>(v.second) : 0.0;
      j["us_per_cycle"][name] = v.first / 1e3 / static_cast<double>(match.cycle() * numbers.size());
    }
    j["cycle_us"] = cycle_ns / 1e3 / static_cast<double>(match.cycle() * numbers.size());
    return j;
  };
  out["field_player"] = breakdown({2, 3, 4});
  out["goalkeeper"] = breakdown({1});
  out["global_integration"] = breakdown({0});
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
