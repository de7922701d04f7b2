// csf match --seeds LIST [--jobs N] [--log-dir DIR]: a series of seeded matches, each one
// `csf match --seed N --log DIR/seed-N.log` in a process of its own (a crash or an error in one
// match cannot take the others with it, and N processes use N cores), then the series report of
// their logs (csf report LOG...; docs/match.md).
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include <csf/error.hpp>

#include "commands.hpp"

extern char** environ;

namespace csf::app {

namespace fs = std::filesystem;

namespace {

bool parse_seed(std::string_view text, std::uint64_t& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

// The arguments a match of the series gets, besides its seed and log: the series' own options.
std::vector<std::string> shared_arguments(const MatchCommandOptions& o) {
  std::vector<std::string> a;
  if (!o.config.empty()) a.insert(a.end(), {"--config", o.config.string()});
  if (o.seconds) a.insert(a.end(), {"--seconds", fmt::format("{}", *o.seconds)});
  if (o.halves) a.insert(a.end(), {"--halves", fmt::format("{}", *o.halves)});
  if (o.opponent) a.insert(a.end(), {"--opponent", *o.opponent});
  if (o.field) a.insert(a.end(), {"--field", *o.field});
  if (o.plan_iterations)
    a.insert(a.end(), {"--plan-iterations", fmt::format("{}", *o.plan_iterations)});
  for (const auto& d : o.plugin_dirs) a.insert(a.end(), {"--plugins", d.string()});
  a.push_back("--quiet");
  return a;
}

// Starts `exe match --seed S --log LOG ...`, its stdout and stderr into OUT. Returns the pid, or
// -1 with `error` set.
pid_t spawn_match(const fs::path& exe, std::uint64_t seed, const fs::path& log, const fs::path& out,
                  const std::vector<std::string>& shared, std::string& error) {
  std::vector<std::string> args{exe.string(), "match",     "--seed", fmt::format("{}", seed),
                                "--log",      log.string()};
  args.insert(args.end(), shared.begin(), shared.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = std::error_code(rc, std::generic_category()).message();
    return -1;
  }
  return pid;
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) return fmt::format("exit {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return "stopped";
}

}  // namespace

std::optional<std::vector<std::uint64_t>> parse_seed_list(std::string_view text,
                                                          std::string& error) {
  std::vector<std::uint64_t> seeds;
  if (!text.empty() && text.back() == ',') {
    error = fmt::format("'{}' ends with a comma: a seed or a range must follow it", text);
    return std::nullopt;
  }
  while (!text.empty()) {
    const auto comma = text.find(',');
    const std::string_view part = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
    const auto dash = part.find('-');
    std::uint64_t first = 0, last = 0;
    bool ok = false;
    if (dash == std::string_view::npos) {
      ok = parse_seed(part, first);
      last = first;
    } else {
      ok = parse_seed(part.substr(0, dash), first) && parse_seed(part.substr(dash + 1), last);
    }
    if (!ok || last < first || last - first >= 100000) {
      error = fmt::format(
          "'{}' is not a seed or a range of seeds (a number, or FIRST-LAST with FIRST <= LAST)",
          part);
      return std::nullopt;
    }
    for (std::uint64_t s = first; s <= last; ++s) {
      // Two matches of one seed would write the same log at once.
      if (std::find(seeds.begin(), seeds.end(), s) != seeds.end()) {
        error = fmt::format("seed {} is listed twice", s);
        return std::nullopt;
      }
      seeds.push_back(s);
    }
  }
  if (seeds.empty()) {
    error = "no seeds given";
    return std::nullopt;
  }
  return seeds;
}

int match_series_command(const MatchCommandOptions& options, const MatchSeriesOptions& series) {
  std::error_code ec;
  fs::create_directories(series.log_dir, ec);
  if (ec || !fs::is_directory(series.log_dir)) {
    fmt::print(stderr, "csf match: cannot create the log directory {}{}\n", series.log_dir.string(),
               ec ? fmt::format(" ({})", ec.message()) : "");
    return 2;
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    fmt::print(stderr, "csf match: cannot find the csf executable itself ({})\n", ec.message());
    return 2;
  }
  const std::vector<std::string> shared = shared_arguments(options);
  const auto log_of = [&](std::uint64_t s) {
    return series.log_dir / fmt::format("seed-{}.log", s);
  };
  const auto out_of = [&](std::uint64_t s) {
    return series.log_dir / fmt::format("seed-{}.out", s);
  };
  std::map<pid_t, std::uint64_t> running;  // pid → seed
  std::vector<std::uint64_t> played;
  std::vector<MissingMatch> failed;
  std::size_t next = 0, done = 0;
  const std::size_t total = series.seeds.size();
  while (next < total || !running.empty()) {
    while (next < total && running.size() < static_cast<std::size_t>(series.jobs)) {
      const std::uint64_t seed = series.seeds[next++];
      std::string error;
      const pid_t pid = spawn_match(exe, seed, log_of(seed), out_of(seed), shared, error);
      if (pid < 0) {
        failed.push_back(
            {log_of(seed), fmt::format("seed {} could not be started: {}", seed, error)});
        ++done;
        continue;
      }
      running[pid] = seed;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;  // a signal came in: keep waiting for the matches
      break;  // no children left (cannot happen while `running` is not empty)
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::uint64_t seed = it->second;
    running.erase(it);
    ++done;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      played.push_back(seed);
      if (!options.quiet) fmt::print(stderr, "[{}/{}] seed {} played\n", done, total, seed);
    } else {
      const std::string why = fmt::format("seed {}: the match failed ({}); its output is in {}",
                                          seed, exit_text(status), out_of(seed).string());
      failed.push_back({log_of(seed), why});
      fmt::print(stderr, "[{}/{}] {}\n", done, total, why);
    }
  }
  if (played.empty()) {
    fmt::print(stderr, "csf match: none of the {} matches could be played\n", total);
    return 1;
  }
  // The logs in the order of the seeds given, reported as csf report LOG... reports them.
  ReportOptions report;
  for (const std::uint64_t seed : series.seeds) {
    if (std::find(played.begin(), played.end(), seed) != played.end()) {
      report.logs.push_back(log_of(seed));
    }
  }
  return series_report(report, failed);
}

}  // namespace csf::app
