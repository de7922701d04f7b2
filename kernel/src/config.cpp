#include "csf/config.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "csf/log.hpp"
#include "csf/suggest.hpp"

namespace csf {

namespace {

class Parser {
 public:
  Parser(ParsedConfig& out, std::string source, std::filesystem::path base)
      : out_(out), source_(std::move(source)), base_(std::move(base)) {}

  void parse(const toml::table& root) {
    allow(root, "", {"kernel", "plugins", "logging", "transport", "players"});
    if (auto* t = table(root, "kernel")) kernel(*t);
    if (auto* t = table(root, "plugins")) plugins(*t);
    if (auto* t = table(root, "logging")) logging(*t);
    if (auto* t = table(root, "transport")) transport(*t);
    if (auto* t = table(root, "players")) players(*t);
  }

 private:
  SourceLocation at(const toml::node& node) const {
    const auto& region = node.source();
    return {source_, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
  }
  void problem(const toml::node& node, std::string message) {
    out_.problems.push_back({at(node), std::move(message)});
  }
  void problem(const toml::key& key, std::string message) {
    const auto& region = key.source();
    out_.problems.push_back(
        {{source_, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)},
         std::move(message)});
  }

  // Every key of `t` must be one of `known`; `where` prefixes the key in messages.
  void allow(const toml::table& t, const std::string& where,
             const std::vector<std::string>& known) {
    for (const auto& [key, node] : t) {
      const std::string k(key.str());
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      problem(key, fmt::format("unknown key '{}{}'{}; known keys: {}", where, k,
                               did_you_mean(k, known), list));
    }
  }

  const toml::table* table(const toml::table& parent, const char* key,
                           const std::string& where = "") {
    const toml::node* node = parent.get(key);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) {
      problem(*node, fmt::format("'{}{}' must be a table", where, key));
      return nullptr;
    }
    return node->as_table();
  }

  template <class T>
  std::optional<T> value(const toml::table& t, const char* key, const std::string& where,
                         const char* type_words) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    if constexpr (std::is_same_v<T, double>) {
      if (auto i = node->value_exact<std::int64_t>()) return static_cast<double>(*i);
    }
    if (auto v = node->value_exact<T>()) return *v;
    problem(*node, fmt::format("'{}{}' must be {}", where, key, type_words));
    return std::nullopt;
  }

  std::optional<double> number_in(const toml::table& t, const char* key, const std::string& where,
                                  double lo, double hi) {
    auto v = value<double>(t, key, where, "a number");
    if (v && (*v < lo || *v > hi)) {
      problem(*t.get(key), fmt::format("'{}{}' = {} is out of range; allowed: [{}, {}]", where, key,
                                       *v, lo, hi));
      return std::nullopt;
    }
    return v;
  }

  std::vector<std::string> strings(const toml::table& t, const char* key,
                                   const std::string& where) {
    std::vector<std::string> result;
    const toml::node* node = t.get(key);
    if (node == nullptr) return result;
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      problem(*node, fmt::format("'{}{}' must be an array of strings", where, key));
      return result;
    }
    for (const auto& element : *array) {
      if (auto s = element.value_exact<std::string>()) {
        result.push_back(*s);
      } else {
        problem(element, fmt::format("'{}{}' must hold only strings", where, key));
      }
    }
    return result;
  }

  void kernel(const toml::table& t) {
    allow(t, "kernel.", {"cycle_period_ms", "clock", "seed"});
    if (auto ms = number_in(t, "cycle_period_ms", "kernel.", 1, 10000)) {
      out_.config.cycle_period =
          std::chrono::duration_cast<Duration>(std::chrono::duration<double, std::milli>(*ms));
    }
    if (auto clock = value<std::string>(t, "clock", "kernel.", "a string")) {
      if (*clock == "simulated" || *clock == "wall") {
        out_.config.wall_clock = *clock == "wall";
      } else {
        problem(*t.get("clock"), fmt::format("'kernel.clock' = \"{}\" is not allowed; allowed: "
                                             "one of {{simulated, wall}}",
                                             *clock));
      }
    }
    if (auto seed = value<std::int64_t>(t, "seed", "kernel.", "an integer")) {
      if (*seed < 0)
        problem(*t.get("seed"), "'kernel.seed' must not be negative");
      else
        out_.config.seed = static_cast<std::uint64_t>(*seed);
    }
  }

  void plugins(const toml::table& t) {
    allow(t, "plugins.", {"path"});
    for (const auto& p : strings(t, "path", "plugins.")) {
      std::filesystem::path dir(p);
      out_.config.plugin_path.push_back(dir.is_absolute() || base_.empty() ? dir : base_ / dir);
    }
  }

  void logging(const toml::table& t) {
    allow(t, "logging.", {"level"});
    if (auto level = value<std::string>(t, "level", "logging.", "a string")) {
      try {
        log::parse_level(*level);
        out_.config.log_level = *level;
      } catch (const Error& e) {
        problem(*t.get("level"), e.what());
      }
    }
  }

  void link_model(const toml::table& t, const std::string& where, LinkModel& model) {
    auto ms = [](double v) {
      return std::chrono::duration_cast<Duration>(std::chrono::duration<double, std::milli>(v));
    };
    if (auto v = number_in(t, "latency_ms", where, 0, 60000)) model.latency = ms(*v);
    if (auto v = number_in(t, "jitter_ms", where, 0, 60000)) model.jitter = ms(*v);
    if (auto v = number_in(t, "loss", where, 0, 1)) model.loss = *v;
  }

  void transport(const toml::table& t) {
    allow(t, "transport.", {"latency_ms", "jitter_ms", "loss", "link"});
    link_model(t, "transport.", out_.config.default_link);
    const toml::node* links = t.get("link");
    if (links == nullptr) return;
    const toml::array* array = links->as_array();
    if (array == nullptr || !array->is_array_of_tables()) {
      problem(*links, "'transport.link' must be an array of tables ([[transport.link]])");
      return;
    }
    for (const auto& element : *array) {
      const toml::table& l = *element.as_table();
      allow(l, "transport.link.", {"team", "from", "to", "latency_ms", "jitter_ms", "loss"});
      LinkOverride link;
      link.model = out_.config.default_link;
      link.where = at(l);
      const auto team = number_in(l, "team", "transport.link.", 0, 255).value_or(0);
      const auto from = number_in(l, "from", "transport.link.", 0, 255);
      const auto to = number_in(l, "to", "transport.link.", 0, 255);
      if (!from || !to) {
        if (!l.get("from") || !l.get("to"))
          problem(l, "a [[transport.link]] needs 'from' and 'to'");
        continue;
      }
      const auto team_id = static_cast<model::TeamId>(team);
      link.from = {team_id, static_cast<model::PlayerId>(*from)};
      link.to = {team_id, static_cast<model::PlayerId>(*to)};
      link_model(l, "transport.link.", link.model);
      out_.config.links.push_back(link);
    }
  }

  void players(const toml::table& t) {
    std::set<int> numbers;
    int index = 0;
    for (const auto& [key, node] : t) {
      ++index;
      const std::string name(key.str());
      const std::string where = "players." + name + ".";
      if (!node.is_table()) {
        problem(node, fmt::format("'players.{}' must be a table", name));
        continue;
      }
      const toml::table& p = *node.as_table();
      allow(p, where, {"team", "number", "components", "skills", "inputs", "params"});
      PlayerConfig player;
      player.setup.name = name;
      player.where = at(p);
      player.team = static_cast<model::TeamId>(number_in(p, "team", where, 0, 255).value_or(0));
      player.number =
          static_cast<model::PlayerId>(number_in(p, "number", where, 1, 255).value_or(index));
      if (!numbers.insert(player.team * 256 + player.number).second) {
        problem(p.get("number") ? *p.get("number") : static_cast<const toml::node&>(p),
                fmt::format("player '{}' has the same team and number as another player", name));
      }
      for (const auto& c : strings(p, "components", where))
        player.setup.components.push_back({c, {}});
      for (const auto& s : strings(p, "skills", where)) player.setup.skills.push_back({s, {}});
      player.setup.inputs = strings(p, "inputs", where);
      if (auto* params = table(p, "params", where)) {
        for (const auto& [component, values] : *params) {
          const std::string cname(component.str());
          if (!values.is_table()) {
            problem(values,
                    fmt::format("'{}params.{}' must be a table of parameter values", where, cname));
            continue;
          }
          ComponentConfig* target = nullptr;
          for (auto* list : {&player.setup.components, &player.setup.skills}) {
            for (auto& c : *list) {
              if (c.type == cname) target = &c;
            }
          }
          if (target == nullptr) {
            std::vector<std::string> listed;
            for (const auto& c : player.setup.components) listed.push_back(c.type);
            for (const auto& c : player.setup.skills) listed.push_back(c.type);
            problem(values, fmt::format("'{}params.{}': '{}' is not in this player's components or "
                                        "skills{}",
                                        where, cname, cname, did_you_mean(cname, listed)));
            continue;
          }
          for (const auto& [pkey, pnode] : *values.as_table()) {
            RawParameter raw;
            raw.name = std::string(pkey.str());
            raw.where = at(pnode);
            if (auto b = pnode.value_exact<bool>())
              raw.value = *b;
            else if (auto i = pnode.value_exact<std::int64_t>())
              raw.value = *i;
            else if (auto d = pnode.value_exact<double>())
              raw.value = *d;
            else if (auto s = pnode.value_exact<std::string>())
              raw.value = *s;
            else {
              problem(pnode, fmt::format("{}: parameter '{}' must be a boolean, number or string",
                                         cname, raw.name));
              continue;
            }
            target->parameters.push_back(std::move(raw));
          }
          // TOML tables iterate by key; report problems in the order they were written.
          std::sort(target->parameters.begin(), target->parameters.end(),
                    [](const RawParameter& a, const RawParameter& b) {
                      return std::pair(a.where.line, a.where.column) <
                             std::pair(b.where.line, b.where.column);
                    });
        }
      }
      out_.config.players.push_back(std::move(player));
    }
  }

  ParsedConfig& out_;
  std::string source_;
  std::filesystem::path base_;
};

}  // namespace

ParsedConfig parse_config_string(std::string_view text, const std::string& source_name,
                                 const std::filesystem::path& base_dir) {
  ParsedConfig result;
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    result.problems.push_back(
        {{source_name, static_cast<int>(begin.line), static_cast<int>(begin.column)},
         fmt::format("TOML syntax error: {}", e.description())});
    return result;
  }
  Parser(result, source_name, base_dir).parse(root);
  return result;
}

ParsedConfig parse_config_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw Error(ErrorCode::io, fmt::format("{}: cannot open configuration file", file.string()));
  }
  std::stringstream text;
  text << in.rdbuf();
  ParsedConfig result = parse_config_string(text.str(), file.string(), file.parent_path());
  result.config.file = file;
  return result;
}

std::vector<ConfigProblem> check_config(const KernelConfig& config,
                                        const ComponentRegistry& registry) {
  std::vector<ConfigProblem> problems;
  for (const auto& player : config.players) {
    bool components_ok = true;
    for (const auto* list : {&player.setup.components, &player.setup.skills}) {
      for (const auto& c : *list) {
        const ComponentType* type = registry.find(c.type);
        if (type == nullptr) {
          try {
            registry.get(c.type);
          } catch (const Error& e) {
            problems.push_back(
                {player.where, fmt::format("player '{}': {}", player.setup.name, e.what())});
          }
          components_ok = false;
          continue;
        }
        std::vector<ParameterProblem> found;
        Parameters::validate(c.type, type->spec.parameters(), c.parameters, found);
        for (auto& f : found)
          problems.push_back({f.where.known() ? f.where : player.where, f.message});
        if (!found.empty()) components_ok = false;
      }
    }
    if (!components_ok) continue;  // the schedule would only repeat these problems
    try {
      Player built(registry, player.setup);
    } catch (const Error& e) {
      std::stringstream lines(e.what());
      for (std::string line; std::getline(lines, line);) problems.push_back({player.where, line});
    }
  }
  return problems;
}

void apply_logging(const KernelConfig& config) { log::set_level(log::parse_level(config.log_level)); }

std::string format_problem(const ConfigProblem& problem) {
  const std::string where = to_string(problem.where);
  return fmt::format("{}{}error: {}", where, where.empty() ? "" : ": ", problem.message);
}

}  // namespace csf
