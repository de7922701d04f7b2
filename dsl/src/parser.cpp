#include "csf/dsl/parser.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <tao/pegtl/contrib/parse_tree.hpp>

#include "grammar.hpp"

namespace csf::dsl {

namespace p = tao::pegtl;
namespace g = grammar;

namespace {

// ---- Error messages: what each must<> point expected ---------------------------------------
template <class Rule>
struct expected {
  static constexpr const char* text = nullptr;
};
#define CSF_EXPECTED(Rule, Text)                 \
  template <>                                    \
  struct expected<Rule> {                        \
    static constexpr const char* text = Text;    \
  }
CSF_EXPECTED(g::sym<';'>, "';'");
CSF_EXPECTED(g::sym<'{'>, "'{'");
CSF_EXPECTED(g::sym<'}'>, "'}'");
CSF_EXPECTED(g::sym<'='>, "'='");
CSF_EXPECTED(g::sym<':'>, "':'");
CSF_EXPECTED(g::sym<')'>, "')'");
CSF_EXPECTED(g::tok<g::ident_n>, "a name");
CSF_EXPECTED(g::tok<g::kw_units>, "'units'");
CSF_EXPECTED(g::tok<g::integer_n>, "an integer");
CSF_EXPECTED(g::tok<g::number_n>, "a number");
CSF_EXPECTED(g::tok<g::string_n>, "a string in double quotes");
CSF_EXPECTED(g::literal_n, "a literal (a name, or 'not' and a name)");
CSF_EXPECTED(g::conjunction_n, "literals joined by 'and'");
CSF_EXPECTED(g::value_n, "a value (number, string, true, false or name)");
CSF_EXPECTED(g::expr, "an expression");
CSF_EXPECTED(g::unary, "an expression");
CSF_EXPECTED(g::and_n, "an expression");
CSF_EXPECTED(g::primary, "an expression");
CSF_EXPECTED(g::member, "'params', 'resource', 'proposition', 'goal' or 'module'");
CSF_EXPECTED(g::item, "'import', 'proposition', 'resource' or 'network'");
CSF_EXPECTED(g::goal_field, "'condition', 'relevance' or 'importance'");
CSF_EXPECTED(g::module_field, "'skill', 'pre', 'effect', 'uses' or 'params'");
#undef CSF_EXPECTED

struct ParseState {
  SourceFilePtr source;
  Diagnostics* diagnostics;
  std::size_t last_error_offset = static_cast<std::size_t>(-1);
};

// What stands at the error position, for "found ...".
std::string found_at(std::string_view rest) {
  if (rest.empty()) return "end of file";
  std::size_t n = 0;
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  if (word(rest[0])) {
    while (n < rest.size() && n < 40 && word(rest[n])) ++n;
  } else {
    n = 1;
  }
  if (rest[0] == '\n') return "end of line";
  return "'" + std::string(rest.substr(0, n)) + "'";
}

template <class Rule>
struct control : p::normal<Rule> {
  template <class Input, class... States>
  [[noreturn]] static void raise(const Input& in, States&&... states) {
    (record(in, states), ...);
    throw p::parse_error("syntax error", in);
  }

  template <class Input, class State>
  static void record(const Input& in, State& state) {
    if constexpr (std::is_same_v<std::decay_t<State>, ParseState>) {
      std::size_t offset = in.byte();
      if constexpr (std::is_same_v<Rule, g::sym<';'>>) {
        // A missing ';' belongs at the end of the statement, not at the start of the next line.
        const std::string& text = state.source->text();
        while (offset > 0 && std::isspace(static_cast<unsigned char>(text[offset - 1]))) --offset;
      }
      if (offset == state.last_error_offset) return;  // one error per position
      state.last_error_offset = offset;
      const char* what = expected<Rule>::text ? expected<Rule>::text : "something else";
      const SourcePos at = state.source->position(offset);
      SourcePos end = at;
      const std::string found = found_at(std::string_view(in.current(), in.size(in.size())));
      if (offset != in.byte()) {
        state.diagnostics->error("E001", state.source, {at, at},
                                 fmt::format("syntax error: expected {} before {}", what, found));
        return;
      }
      if (found.front() == '\'') {
        end.column += static_cast<int>(found.size()) - 2;
        end.offset += found.size() - 2;
      }
      state.diagnostics->error("E001", state.source, {at, end},
                               fmt::format("syntax error: expected {}, found {}", what, found));
    }
  }
};

template <class Rule>
using selector = p::parse_tree::selector<
    Rule,
    p::parse_tree::store_content::on<
        g::ident_n, g::dotted_n, g::string_n, g::number_n, g::number_text_n, g::unit_n, g::integer_n,
        g::not_n, g::literal_n, g::conjunction_n, g::call_n, g::compare_op_n, g::compare_n,
        g::negate_n, g::and_n, g::or_n, g::true_n, g::false_n, g::value_n, g::assignment_n,
        g::params_n, g::resource_n, g::definition_n, g::proposition_n, g::condition_n,
        g::relevance_n, g::importance_n, g::goal_n, g::skill_n, g::pre_n, g::effect_n, g::use_n,
        g::uses_n, g::module_n, g::network_n, g::import_n>>;

// Parse-tree nodes are created for every attempt of a selected rule and most are thrown away on
// backtracking; recycling their memory through a free list halves the cost of a parse.
struct Node : p::parse_tree::basic_node<Node> {
  static void* operator new(std::size_t size) {
    auto& pool = free_list();
    if (size == sizeof(Node) && !pool.empty()) {
      void* block = pool.back();
      pool.pop_back();
      return block;
    }
    return ::operator new(size);
  }
  static void operator delete(void* block, std::size_t size) noexcept {
    auto& pool = free_list();
    if (size == sizeof(Node) && pool.size() < 4096) {
      try {
        pool.push_back(block);
        return;
      } catch (...) {
      }
    }
    ::operator delete(block);
  }

 private:
  struct Pool {
    std::vector<void*> blocks;
    ~Pool() {
      for (void* b : blocks) ::operator delete(b);
    }
  };
  static std::vector<void*>& free_list() {
    thread_local Pool pool;
    return pool.blocks;
  }
};

// ---- Parse tree -> syntax tree ------------------------------------------------------------
class Builder {
 public:
  Builder(const SourceFilePtr& source, Diagnostics& diagnostics)
      : source_(source), diagnostics_(diagnostics) {}

  // PEGTL tracks lines and columns eagerly; no need to search the line table per node.
  static SourcePos pos(const p::internal::iterator& it) {
    return {static_cast<int>(it.line), static_cast<int>(it.column), it.byte};
  }
  SourceRange range(const Node& n) const { return {pos(n.m_begin), pos(n.m_end)}; }
  ast::Name name(const Node& n) const { return {n.string(), range(n)}; }

  ast::Number number(const Node& n) {
    ast::Number num;
    num.range = range(n);
    const Node& digits = *n.children.at(0);
    num.text = digits.string();
    num.integer = num.text.find_first_of(".eE") == std::string::npos;
    double value = 0;
    const auto* begin = num.text.data();
    auto [ptr, ec] = std::from_chars(begin, begin + num.text.size(), value);
    if (ec != std::errc()) {
      diagnostics_.error("E004", source_, num.range, fmt::format("number '{}' is out of range", num.text));
      value = 0;
    }
    if (n.children.size() > 1) {
      num.unit = n.children[1]->string();
      double factor = 1;
      unit_info(num.unit, factor, num.dimension);
      value *= factor;
    }
    num.value = value;
    return num;
  }

  std::int64_t integer(const Node& n, SourceRange& where) {
    where = range(n);
    std::int64_t value = 0;
    const std::string text = n.string();
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc()) {
      diagnostics_.error("E004", source_, where, fmt::format("integer '{}' is out of range", text));
    }
    return value;
  }

  ast::Literal literal(const Node& n) const {
    ast::Literal lit;
    lit.range = range(n);
    for (const auto& c : n.children) {
      if (c->is_type<g::not_n>()) lit.negated = true;
      if (c->is_type<g::ident_n>()) lit.name = name(*c);
    }
    return lit;
  }

  std::vector<ast::Literal> conjunction(const Node& n) const {
    std::vector<ast::Literal> list;
    for (const auto& c : n.children) list.push_back(literal(*c));
    return list;
  }

  ast::ExprPtr expression(const Node& n) {
    auto e = std::make_unique<ast::Expr>();
    e->range = range(n);
    if (n.is_type<g::or_n>() || n.is_type<g::and_n>()) {
      if (n.children.size() == 1) return expression(*n.children[0]);
      e->kind = n.is_type<g::or_n>() ? ast::Expr::Kind::disjunction : ast::Expr::Kind::conjunction;
      for (const auto& c : n.children) e->args.push_back(expression(*c));
    } else if (n.is_type<g::compare_n>()) {
      if (n.children.size() == 1) return expression(*n.children[0]);
      e->kind = ast::Expr::Kind::compare;
      e->op = n.children.at(1)->string();
      e->args.push_back(expression(*n.children[0]));
      e->args.push_back(expression(*n.children.at(2)));
    } else if (n.is_type<g::negate_n>()) {
      e->kind = ast::Expr::Kind::negate;
      e->args.push_back(expression(*n.children.at(0)));
    } else if (n.is_type<g::call_n>()) {
      e->kind = ast::Expr::Kind::call;
      e->name = name(*n.children.at(0));
      for (std::size_t i = 1; i < n.children.size(); ++i) e->args.push_back(expression(*n.children[i]));
    } else if (n.is_type<g::number_n>()) {
      e->kind = ast::Expr::Kind::number;
      e->number = number(n);
    } else {
      e->kind = ast::Expr::Kind::name;
      e->name = name(n);
    }
    return e;
  }

  ast::Value value(const Node& n) {
    ast::Value v;
    v.range = range(n);
    const Node& c = *n.children.at(0);
    if (c.is_type<g::string_n>()) {
      v.kind = ast::Value::Kind::string;
      v.text = unquote(c.string());
    } else if (c.is_type<g::true_n>() || c.is_type<g::false_n>()) {
      v.kind = ast::Value::Kind::boolean;
      v.boolean = c.is_type<g::true_n>();
    } else if (c.is_type<g::number_n>()) {
      v.kind = ast::Value::Kind::number;
      v.number = number(c);
    } else {
      v.kind = ast::Value::Kind::identifier;
      v.text = c.string();
    }
    return v;
  }

  static std::string unquote(const std::string& quoted) {
    std::string out;
    for (std::size_t i = 1; i + 1 < quoted.size(); ++i) {
      if (quoted[i] == '\\' && i + 2 < quoted.size()) {
        const char e = quoted[++i];
        out += e == 'n' ? '\n' : e == 't' ? '\t' : e;
      } else {
        out += quoted[i];
      }
    }
    return out;
  }

  ast::ParamsBlock params(const Node& n) {
    ast::ParamsBlock block;
    block.range = range(n);
    for (const auto& a : n.children) {
      ast::Assignment assignment;
      assignment.range = range(*a);
      assignment.name = name(*a->children.at(0));
      assignment.value = value(*a->children.at(1));
      block.assignments.push_back(std::move(assignment));
    }
    return block;
  }

  ast::Proposition proposition(const Node& n) {
    ast::Proposition prop;
    prop.range = range(n);
    prop.name = name(*n.children.at(0));
    if (n.children.size() > 1) prop.definition = expression(*n.children[1]->children.at(0));
    return prop;
  }

  ast::Resource resource(const Node& n) {
    ast::Resource r;
    r.range = range(n);
    r.name = name(*n.children.at(0));
    r.units = integer(*n.children.at(1), r.units_range);
    return r;
  }

  ast::Goal goal(const Node& n) {
    ast::Goal goal;
    goal.range = range(n);
    goal.name = name(*n.children.at(0));
    for (std::size_t i = 1; i < n.children.size(); ++i) {
      const Node& f = *n.children[i];
      goal.field_ranges.push_back(range(f));
      if (f.is_type<g::condition_n>()) {
        goal.field_names.push_back("condition");
        goal.condition = literal(*f.children.at(0));
      } else if (f.is_type<g::relevance_n>()) {
        goal.field_names.push_back("relevance");
        goal.has_relevance = true;
        goal.relevance = conjunction(*f.children.at(0));
      } else if (f.is_type<g::importance_n>()) {
        goal.field_names.push_back("importance");
        goal.importance = number(*f.children.at(0));
      }
    }
    return goal;
  }

  ast::Module module(const Node& n) {
    ast::Module m;
    m.range = range(n);
    m.name = name(*n.children.at(0));
    for (std::size_t i = 1; i < n.children.size(); ++i) {
      const Node& f = *n.children[i];
      m.field_ranges.push_back(range(f));
      if (f.is_type<g::skill_n>()) {
        m.field_names.push_back("skill");
        m.skill = name(*f.children.at(0));
      } else if (f.is_type<g::pre_n>()) {
        m.field_names.push_back("pre");
        m.has_pre = true;
        m.pre = conjunction(*f.children.at(0));
      } else if (f.is_type<g::effect_n>()) {
        m.field_names.push_back("effect");
        ast::Effect effect;
        effect.range = range(f);
        effect.literal = literal(*f.children.at(0));
        effect.expectation = number(*f.children.at(1));
        m.effects.push_back(std::move(effect));
      } else if (f.is_type<g::uses_n>()) {
        m.field_names.push_back("uses");
        m.has_uses = true;
        for (const auto& u : f.children) {
          ast::Use use;
          use.resource = name(*u->children.at(0));
          use.units = integer(*u->children.at(1), use.units_range);
          m.uses.push_back(std::move(use));
        }
      } else if (f.is_type<g::params_n>()) {
        m.field_names.push_back("params");
        m.params = params(f);
      }
    }
    return m;
  }

  ast::Network network(const Node& n) {
    ast::Network net;
    net.range = range(n);
    net.name = name(*n.children.at(0));
    for (std::size_t i = 1; i < n.children.size(); ++i) {
      const Node& c = *n.children[i];
      if (c.is_type<g::params_n>()) net.members.emplace_back(params(c));
      else if (c.is_type<g::resource_n>()) net.members.emplace_back(resource(c));
      else if (c.is_type<g::proposition_n>()) net.members.emplace_back(proposition(c));
      else if (c.is_type<g::goal_n>()) net.members.emplace_back(goal(c));
      else if (c.is_type<g::module_n>()) net.members.emplace_back(module(c));
    }
    return net;
  }

  void file(const Node& root, ast::File& out) {
    for (const auto& c : root.children) {
      if (c->is_type<g::import_n>()) {
        out.items.emplace_back(ast::Import{unquote(c->children.at(0)->string()), range(*c)});
      } else if (c->is_type<g::proposition_n>()) {
        out.items.emplace_back(proposition(*c));
      } else if (c->is_type<g::resource_n>()) {
        out.items.emplace_back(resource(*c));
      } else if (c->is_type<g::network_n>()) {
        out.items.emplace_back(network(*c));
      }
    }
  }

 private:
  SourceFilePtr source_;
  Diagnostics& diagnostics_;
};

// Comments, found by a scan that skips string literals.
std::vector<ast::Comment> scan_comments(const SourceFile& source) {
  std::vector<ast::Comment> comments;
  const std::string& text = source.text();
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"' || c == '\n') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '#' || (c == '/' && i + 1 < text.size() && text[i + 1] == '/')) {
      std::size_t end = text.find('\n', i);
      if (end == std::string::npos) end = text.size();
      std::size_t trimmed = end;
      while (trimmed > i && (text[trimmed - 1] == '\r' || text[trimmed - 1] == ' ')) --trimmed;
      comments.push_back({text.substr(i, trimmed - i), {source.position(i), source.position(trimmed)}});
      i = end;
    }
  }
  return comments;
}

}  // namespace

bool unit_info(const std::string& unit, double& factor, ast::Dimension& dimension) {
  using D = ast::Dimension;
  constexpr double deg = std::numbers::pi / 180.0;
  struct Row {
    const char* name;
    double factor;
    D dimension;
  };
  static constexpr Row rows[] = {{"m", 1, D::length},         {"cm", 0.01, D::length},
                                 {"mm", 0.001, D::length},    {"deg", deg, D::angle},
                                 {"rad", 1, D::angle},        {"s", 1, D::time},
                                 {"ms", 0.001, D::time},      {"m/s", 1, D::speed},
                                 {"deg/s", deg, D::angular_speed}, {"rad/s", 1, D::angular_speed}};
  for (const auto& r : rows) {
    if (unit == r.name) {
      factor = r.factor;
      dimension = r.dimension;
      return true;
    }
  }
  return false;
}

ast::File parse(const SourceFilePtr& source, Diagnostics& diagnostics) {
  ast::File file;
  file.source = source;
  file.comments = scan_comments(*source);
  const std::size_t errors_before = diagnostics.error_count();
  ParseState state{source, &diagnostics};
  p::memory_input in(source->text(), source->name());
  std::unique_ptr<Node> root;
  try {
    root = p::parse_tree::parse<g::file, Node, selector, p::nothing, control>(in, state);
  } catch (const p::parse_error& e) {
    // Only reachable if recovery itself failed; the position is already recorded.
    if (diagnostics.error_count() == errors_before) {
      diagnostics.error("E001", source, {}, std::string("syntax error: ") + e.what());
    }
  }
  if (root) {
    try {
      Builder(source, diagnostics).file(*root, file);
    } catch (const std::exception& e) {
      // A tree shape the builder does not expect is a bug in csf, not in the file; say so rather
      // than crash, and keep what was built.
      diagnostics.error("E001", source, {}, std::string("internal error while reading the syntax tree: ") + e.what());
    }
  }
  file.complete = diagnostics.error_count() == errors_before;
  return file;
}

}  // namespace csf::dsl

namespace csf::dsl::ast {

const char* to_string(Dimension d) {
  switch (d) {
    case Dimension::none: return "plain number";
    case Dimension::length: return "length";
    case Dimension::angle: return "angle";
    case Dimension::time: return "time";
    case Dimension::speed: return "speed";
    case Dimension::angular_speed: return "angular speed";
  }
  return "?";
}

}  // namespace csf::dsl::ast
