// Name resolution across imports, ranges, types and units, and construction of the Network.
#include "checker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <set>

#include "csf/suggest.hpp"

namespace csf::dsl {

namespace {

enum class DeclKind { proposition, goal, module, resource };
const char* kind_name(DeclKind k) {
  switch (k) {
    case DeclKind::proposition: return "proposition";
    case DeclKind::goal: return "goal";
    case DeclKind::module: return "module";
    case DeclKind::resource: return "resource";
  }
  return "?";
}

struct Decl {
  DeclKind kind;
  SourceFilePtr file;
  SourceRange range;
  bool main_file = false;
  const ast::Proposition* proposition = nullptr;
  const ast::Resource* resource = nullptr;
  const ast::Goal* goal = nullptr;
  const ast::Module* module = nullptr;
  Index index = 0;  // within its kind
};

Quantity quantity_of(ast::Dimension d) {
  switch (d) {
    case ast::Dimension::none: return Quantity::scalar;
    case ast::Dimension::length: return Quantity::length;
    case ast::Dimension::angle: return Quantity::angle;
    case ast::Dimension::time: return Quantity::time;
    case ast::Dimension::speed: return Quantity::speed;
    case ast::Dimension::angular_speed: return Quantity::angular_speed;
  }
  return Quantity::scalar;
}

std::string with_article(Quantity q) {
  const std::string words = to_string(q);
  return (words[0] == 'a' ? "an " : "a ") + words;
}

const char* unit_hint(Quantity q) {
  switch (q) {
    case Quantity::length: return "m, cm or mm";
    case Quantity::angle: return "deg or rad";
    case Quantity::time: return "s or ms";
    case Quantity::speed: return "m/s";
    case Quantity::angular_speed: return "deg/s or rad/s";
    default: return "";
  }
}

struct Function {
  const char* name;
  std::size_t arity;
  OpCode op;
  bool membership;  // true: (x, breakpoints...) -> truth; false: all alike -> same type
};
constexpr Function kFunctions[] = {
    {"ramp_up", 3, OpCode::ramp_up, true},     {"ramp_down", 3, OpCode::ramp_down, true},
    {"triangle", 4, OpCode::triangle, true},   {"trapezoid", 5, OpCode::trapezoid, true},
    {"min", 2, OpCode::minimum, false},        {"max", 2, OpCode::maximum, false},
    {"abs", 1, OpCode::absolute, false},       {"clamp", 3, OpCode::clamp, false},
};

class Checker {
 public:
  Checker(const LoadedFiles& files, const CompileOptions& options, Diagnostics& diagnostics,
          Origins& origins)
      : files_(files), options_(options), diagnostics_(diagnostics), origins_(origins) {}

  std::shared_ptr<Network> run() {
    collect();
    if (network_ast_ == nullptr) {
      check_toplevel_only();
      return nullptr;
    }
    net_ = std::make_shared<Network>();
    net_->name = network_ast_->name.text;
    net_->file = main_file()->name();
    build_resources();
    build_propositions();
    build_goals();
    build_modules();
    if (diagnostics_.has_errors()) return nullptr;
    keep_only_what_is_read();
    build_links(*net_);
    return net_;
  }

 private:
  const SourceFilePtr& main_file() const { return files_.files[0].source; }

  // ---- Declarations -------------------------------------------------------------------------
  void declare(DeclKind kind, const ast::Name& name, const SourceFilePtr& file, bool main, Decl decl) {
    decl.kind = kind;
    decl.file = file;
    decl.range = name.range;
    decl.main_file = main;
    if (name.text.find('.') != std::string::npos) {
      diagnostics_.error("E001", file, name.range, fmt::format("a {} name cannot contain '.'", kind_name(kind)));
      return;
    }
    if (auto it = scope_.find(name.text); it != scope_.end()) {
      auto& d = diagnostics_.error("E003", file, name.range,
                                   fmt::format("duplicate definition of '{}' (already a {})", name.text,
                                               kind_name(it->second.kind)));
      d.notes.push_back({"first defined here", it->second.file, it->second.range});
      return;
    }
    scope_.emplace(name.text, decl);
    order_.push_back(name.text);
  }

  void collect() {
    for (std::size_t f : files_.order) {
      const ast::File& file = files_.files[f];
      const bool main = f == 0;
      for (const auto& item : file.items) {
        if (const auto* p = std::get_if<ast::Proposition>(&item)) {
          Decl d{};
          d.proposition = p;
          declare(DeclKind::proposition, p->name, file.source, main, d);
        } else if (const auto* r = std::get_if<ast::Resource>(&item)) {
          declare_resource(*r, file.source, main);
        } else if (const auto* n = std::get_if<ast::Network>(&item)) {
          if (!main) continue;  // reported by the loader
          if (network_ast_ != nullptr) {
            diagnostics_.error("E001", file.source, n->name.range,
                               fmt::format("a file holds at most one network; '{}' is the second",
                                           n->name.text));
            continue;
          }
          network_ast_ = n;
        }
      }
    }
    if (network_ast_ == nullptr) return;
    for (const auto& member : network_ast_->members) {
      if (const auto* p = std::get_if<ast::Proposition>(&member)) {
        Decl d{};
        d.proposition = p;
        declare(DeclKind::proposition, p->name, main_file(), true, d);
      } else if (const auto* r = std::get_if<ast::Resource>(&member)) {
        declare_resource(*r, main_file(), true);
      } else if (const auto* g = std::get_if<ast::Goal>(&member)) {
        Decl d{};
        d.goal = g;
        declare(DeclKind::goal, g->name, main_file(), true, d);
      } else if (const auto* m = std::get_if<ast::Module>(&member)) {
        Decl d{};
        d.module = m;
        declare(DeclKind::module, m->name, main_file(), true, d);
      } else if (const auto* params = std::get_if<ast::ParamsBlock>(&member)) {
        network_params_.push_back(params);
      }
    }
  }

  void declare_resource(const ast::Resource& r, const SourceFilePtr& file, bool main) {
    if (r.units < 1) {
      diagnostics_.error("E004", file, r.units_range,
                         fmt::format("resource '{}' must have at least 1 unit, not {}", r.name.text, r.units));
    }
    if (r.name.text == "body") {
      if (body_ != nullptr) {
        auto& d = diagnostics_.error("E003", file, r.name.range, "duplicate definition of resource 'body'");
        d.notes.push_back({"first defined here", body_file_, body_->name.range});
        return;
      }
      body_ = &r;
      body_file_ = file;
      return;
    }
    Decl d{};
    d.resource = &r;
    declare(DeclKind::resource, r.name, file, main, d);
  }

  std::vector<std::string> names_of(DeclKind kind) const {
    std::vector<std::string> names;
    for (const auto& [name, decl] : scope_) {
      if (decl.kind == kind) names.push_back(name);
    }
    return names;
  }

  /// A file without a network (a shared propositions file): check the derived propositions.
  void check_toplevel_only() {
    net_ = std::make_shared<Network>();
    build_propositions();
    net_.reset();
  }

  // ---- Resources --------------------------------------------------------------------------------
  void build_resources() {
    net_->resources.push_back({"body", body_ ? std::max<std::int64_t>(1, body_->units) : 1});
    for (const auto& name : order_) {
      Decl& d = scope_.at(name);
      if (d.kind != DeclKind::resource) continue;
      d.index = static_cast<Index>(net_->resources.size());
      net_->resources.push_back({name, std::max<std::int64_t>(1, d.resource->units)});
    }
  }

  // ---- Propositions -----------------------------------------------------------------------------
  void build_propositions() {
    for (const auto& name : order_) {
      Decl& d = scope_.at(name);
      if (d.kind != DeclKind::proposition) continue;
      d.index = static_cast<Index>(net_->propositions.size());
      Proposition p;
      p.name = name;
      p.input = d.proposition->definition == nullptr;
      net_->propositions.push_back(std::move(p));
      origins_.propositions.push_back({d.file, d.range, d.main_file});
    }
    origins_.proposition_used.assign(net_->propositions.size(), false);
    std::vector<std::set<Index>> depends(net_->propositions.size());
    std::vector<bool> live(net_->propositions.size(), false);  // depends on an input or feature
    for (const auto& name : order_) {
      const Decl& d = scope_.at(name);
      if (d.kind != DeclKind::proposition) continue;
      if (d.proposition->definition == nullptr) {
        live[d.index] = true;
        continue;
      }
      current_file_ = d.file;
      current_depends_ = &depends[d.index];
      current_uses_feature_ = false;
      const auto q = check_expr(*d.proposition->definition);
      if (q && *q != Quantity::truth && *q != Quantity::scalar && !failed_) {
        diagnostics_.error("E005", d.file, d.proposition->definition->range,
                           fmt::format("proposition '{}' must be a truth value, but its definition is {}; "
                                       "compare it or use ramp_up/ramp_down",
                                       name, with_article(*q)));
      }
      failed_ = false;
      emit(*d.proposition->definition, net_->propositions[d.index].program);
      if (current_uses_feature_) live[d.index] = true;
    }
    order_propositions(depends, live);
  }

  void order_propositions(const std::vector<std::set<Index>>& depends, std::vector<bool> live) {
    enum class Mark { none, active, done };
    std::vector<Mark> mark(net_->propositions.size(), Mark::none);
    std::vector<Index> stack;
    std::function<void(Index)> visit = [&](Index i) {
      if (mark[i] == Mark::done) return;
      if (mark[i] == Mark::active) {
        auto start = std::find(stack.begin(), stack.end(), i);
        std::string chain;
        for (auto it = start; it != stack.end(); ++it) chain += net_->propositions[*it].name + " -> ";
        chain += net_->propositions[i].name;
        diagnostics_.error("E009", origins_.propositions[i].file, origins_.propositions[i].range,
                           fmt::format("derived propositions defined in terms of each other: {}", chain));
        return;
      }
      mark[i] = Mark::active;
      stack.push_back(i);
      for (Index dep : depends[i]) {
        visit(dep);
        if (live[dep]) live[i] = true;
      }
      stack.pop_back();
      mark[i] = Mark::done;
      if (!net_->propositions[i].input) net_->evaluation_order.push_back(i);
    };
    for (Index i = 0; i < net_->propositions.size(); ++i) visit(i);
    origins_.proposition_constant.assign(live.size(), false);
    for (Index i = 0; i < live.size(); ++i) origins_.proposition_constant[i] = !live[i];
  }

  // Type of an expression; reports problems (E002, E005). nullopt: unknown because a name in it
  // is unknown (already reported), compatible with anything so nothing cascades.
  std::optional<Quantity> check_expr(const ast::Expr& e) {
    using K = ast::Expr::Kind;
    switch (e.kind) {
      case K::number: return quantity_of(e.number.dimension);
      case K::name: return check_name(e.name);
      case K::negate:
      case K::conjunction:
      case K::disjunction: {
        for (const auto& a : e.args) {
          const auto q = check_expr(*a);
          if (q && *q != Quantity::truth && *q != Quantity::scalar) {
            type_error(a->range, fmt::format("'{}' needs truth values, but this is {}",
                                             e.kind == K::negate ? "not" : e.kind == K::conjunction ? "and" : "or",
                                             with_article(*q)));
          }
        }
        return Quantity::truth;
      }
      case K::compare: {
        const auto a = check_expr(*e.args[0]);
        const auto b = check_expr(*e.args[1]);
        if (a && b) compatible(*a, *b, e.args[0]->range, e.args[1]->range, "compares");
        return Quantity::truth;
      }
      case K::call: return check_call(e);
    }
    return Quantity::scalar;
  }

  std::optional<Quantity> check_name(const ast::Name& name) {
    if (auto it = scope_.find(name.text); it != scope_.end()) {
      if (it->second.kind == DeclKind::proposition) {
        current_depends_->insert(it->second.index);
        origins_.proposition_used[it->second.index] = true;
        return Quantity::truth;
      }
      type_error(name.range, fmt::format("'{}' is a {}, not a proposition or feature", name.text,
                                         kind_name(it->second.kind)));
      return Quantity::truth;
    }
    if (const Feature* f = options_.features->find(name.text)) {
      current_uses_feature_ = true;
      return f->quantity;
    }
    std::vector<std::string> candidates = names_of(DeclKind::proposition);
    for (const auto& f : options_.features->all()) candidates.push_back(f.name);
    diagnostics_.error("E002", current_file_, name.range,
                       fmt::format("unknown proposition or feature '{}'{}", name.text,
                                   did_you_mean(name.text, candidates)));
    failed_ = true;
    return std::nullopt;
  }

  std::optional<Quantity> check_call(const ast::Expr& e) {
    const Function* fn = nullptr;
    for (const auto& f : kFunctions) {
      if (e.name.text == f.name) fn = &f;
    }
    if (fn == nullptr) {
      std::vector<std::string> names;
      for (const auto& f : kFunctions) names.emplace_back(f.name);
      diagnostics_.error("E002", current_file_, e.name.range,
                         fmt::format("unknown function '{}'{}; functions: ramp_up, ramp_down, triangle, "
                                     "trapezoid, min, max, abs, clamp",
                                     e.name.text, did_you_mean(e.name.text, names)));
      failed_ = true;
      for (const auto& a : e.args) check_expr(*a);
      return std::nullopt;
    }
    std::vector<std::optional<Quantity>> types;
    for (const auto& a : e.args) types.push_back(check_expr(*a));
    if (e.args.size() != fn->arity) {
      type_error(e.range, fmt::format("'{}' takes {} arguments, not {}", fn->name, fn->arity, e.args.size()));
      return fn->membership ? Quantity::truth : Quantity::scalar;
    }
    for (std::size_t i = 1; i < types.size(); ++i) {
      if (types[0] && types[i]) compatible(*types[0], *types[i], e.args[0]->range, e.args[i]->range, fn->name);
    }
    if (fn->membership) return Quantity::truth;
    return types[0];
  }

  // Two operands must measure the same thing; a plain number goes with truth values and plain
  // numbers only (a length needs a unit).
  void compatible(Quantity a, Quantity b, SourceRange ra, SourceRange rb, const char* what) {
    auto plainish = [](Quantity q) { return q == Quantity::scalar || q == Quantity::truth; };
    if (a == b || (plainish(a) && plainish(b))) return;
    if (plainish(b) && !plainish(a)) {
      type_error(rb, fmt::format("{} {} with a plain number; write a unit ({})", what, with_article(a), unit_hint(a)));
    } else if (plainish(a) && !plainish(b)) {
      type_error(ra, fmt::format("{} a plain number with {}; write a unit ({})", what, with_article(b), unit_hint(b)));
    } else {
      type_error(rb, fmt::format("{} {} with {}", what, with_article(a), with_article(b)));
    }
  }

  void type_error(SourceRange range, std::string message) {
    diagnostics_.error("E005", current_file_, range, std::move(message));
    failed_ = true;
  }

  void emit(const ast::Expr& e, std::vector<Instruction>& code) {
    using K = ast::Expr::Kind;
    switch (e.kind) {
      case K::number: code.push_back({OpCode::constant, 0, e.number.value}); return;
      case K::name: {
        if (auto it = scope_.find(e.name.text); it != scope_.end()) {
          code.push_back({OpCode::proposition, it->second.index, 0});
        } else {
          code.push_back({OpCode::feature, feature_index(e.name.text), 0});
        }
        return;
      }
      case K::negate:
        emit(*e.args[0], code);
        code.push_back({OpCode::negate, 0, 0});
        return;
      case K::conjunction:
      case K::disjunction:
        emit(*e.args[0], code);
        for (std::size_t i = 1; i < e.args.size(); ++i) {
          emit(*e.args[i], code);
          code.push_back({e.kind == K::conjunction ? OpCode::product : OpCode::sum, 0, 0});
        }
        return;
      case K::compare: {
        emit(*e.args[0], code);
        emit(*e.args[1], code);
        const OpCode op = e.op == "<" ? OpCode::less : e.op == "<=" ? OpCode::less_equal
                          : e.op == ">" ? OpCode::greater : OpCode::greater_equal;
        code.push_back({op, 0, 0});
        return;
      }
      case K::call:
        for (const auto& a : e.args) emit(*a, code);
        for (const auto& f : kFunctions) {
          if (e.name.text == f.name) code.push_back({f.op, 0, 0});
        }
        return;
    }
  }

  Index feature_index(const std::string& name) {
    auto it = std::find(net_->features.begin(), net_->features.end(), name);
    if (it != net_->features.end()) return static_cast<Index>(it - net_->features.begin());
    net_->features.push_back(name);
    return static_cast<Index>(net_->features.size() - 1);
  }

  // A shared file may define derived propositions this network never reads: do not evaluate
  // them each cycle, and do not require their features from the world model.
  void keep_only_what_is_read() {
    std::vector<bool> needed(net_->propositions.size(), false);
    std::function<void(Index)> need = [&](Index p) {
      if (needed[p]) return;
      needed[p] = true;
      for (const auto& ins : net_->propositions[p].program) {
        if (ins.op == OpCode::proposition) need(ins.operand);
      }
    };
    for (const auto& g : net_->goals) {
      need(g.condition.proposition);
      for (const auto& l : g.relevance) need(l.proposition);
    }
    for (const auto& m : net_->modules) {
      for (const auto& l : m.preconditions) need(l.proposition);
      for (const auto& e : m.effects) need(e.literal.proposition);
    }
    std::vector<Index> order;
    for (Index p : net_->evaluation_order) {
      if (needed[p]) order.push_back(p);
    }
    std::vector<Index> remap(net_->features.size(), kNotFound);
    std::vector<std::string> features;
    for (Index p = 0; p < net_->propositions.size(); ++p) {
      auto& program = net_->propositions[p].program;
      if (!needed[p]) {
        program.clear();  // never evaluated: stays 0
        continue;
      }
      for (auto& ins : program) {
        if (ins.op != OpCode::feature) continue;
        if (remap[ins.operand] == kNotFound) {
          remap[ins.operand] = static_cast<Index>(features.size());
          features.push_back(net_->features[ins.operand]);
        }
        ins.operand = remap[ins.operand];
      }
    }
    net_->evaluation_order = std::move(order);
    net_->features = std::move(features);
  }

  // ---- Literals ----------------------------------------------------------------------------------
  std::optional<Literal> literal(const ast::Literal& l, const SourceFilePtr& file) {
    auto it = scope_.find(l.name.text);
    if (it != scope_.end() && it->second.kind == DeclKind::proposition) {
      origins_.proposition_used[it->second.index] = true;
      return Literal{it->second.index, l.negated};
    }
    if (it != scope_.end()) {
      diagnostics_.error("E005", file, l.name.range,
                         fmt::format("'{}' is a {}, not a proposition", l.name.text, kind_name(it->second.kind)));
      return std::nullopt;
    }
    const std::string feature_note =
        options_.features->find(l.name.text) ? fmt::format(" ('{}' is a feature: declare a proposition "
                                                           "from it)", l.name.text)
                                             : "";
    diagnostics_.error("E002", file, l.name.range,
                       fmt::format("unknown proposition '{}'{}{}", l.name.text,
                                   did_you_mean(l.name.text, names_of(DeclKind::proposition)), feature_note));
    return std::nullopt;
  }

  std::vector<Literal> conjunction(const std::vector<ast::Literal>& list, const SourceFilePtr& file) {
    std::vector<Literal> out;
    for (const auto& l : list) {
      if (auto lit = literal(l, file)) out.push_back(*lit);
    }
    return out;
  }

  void check_fraction(const ast::Number& n, const char* what, const std::string& owner) {
    if (!n.unit.empty()) {
      diagnostics_.error("E005", main_file(), n.range,
                         fmt::format("{} of '{}' is a plain number in [0, 1], not {}", what, owner,
                                     with_article(quantity_of(n.dimension))));
    } else if (n.value < 0.0 || n.value > 1.0) {
      diagnostics_.error("E004", main_file(), n.range,
                         fmt::format("{} of '{}' must be in [0, 1], not {}", what, owner, n.text));
    }
  }

  // A field given twice.
  void duplicate_fields(const std::vector<std::string>& names, const std::vector<SourceRange>& ranges,
                        const std::string& owner, std::initializer_list<const char*> single) {
    for (const char* field : single) {
      std::optional<SourceRange> first;
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] != field) continue;
        if (!first) {
          first = ranges[i];
          continue;
        }
        auto& d = diagnostics_.error("E003", main_file(), ranges[i],
                                     fmt::format("'{}' is given twice in '{}'", field, owner));
        d.notes.push_back({"first given here", main_file(), *first});
      }
    }
  }

  // ---- Goals and modules ------------------------------------------------------------------------
  void build_goals() {
    for (const auto& name : order_) {
      Decl& d = scope_.at(name);
      if (d.kind != DeclKind::goal) continue;
      const ast::Goal& g = *d.goal;
      duplicate_fields(g.field_names, g.field_ranges, name, {"condition", "relevance", "importance"});
      Goal goal;
      goal.name = name;
      if (!g.condition && files_.files[0].complete) {  // after a syntax error the field may be lost
        diagnostics_.error("E008", main_file(), g.name.range, fmt::format("goal '{}' has no condition", name));
      } else if (g.condition) {
        if (auto lit = literal(*g.condition, main_file())) goal.condition = *lit;
      }
      goal.relevance = conjunction(g.relevance, main_file());
      if (g.importance) {
        check_fraction(*g.importance, "importance", name);
        goal.importance = g.importance->value;
      }
      d.index = static_cast<Index>(net_->goals.size());
      net_->goals.push_back(std::move(goal));
      origins_.goals.push_back({main_file(), g.name.range, true});
    }
  }

  void build_modules() {
    for (const auto& name : order_) {
      Decl& d = scope_.at(name);
      if (d.kind != DeclKind::module) continue;
      const ast::Module& m = *d.module;
      duplicate_fields(m.field_names, m.field_ranges, name, {"skill", "pre", "uses", "params"});
      Module module;
      module.name = name;
      Origins::Where skill_where{main_file(), m.name.range, true};
      if (!m.skill && files_.files[0].complete) {
        diagnostics_.error("E008", main_file(), m.name.range, fmt::format("module '{}' has no skill", name));
      } else if (m.skill) {
        module.skill = m.skill->text;
        skill_where.range = m.skill->range;
      }
      std::vector<Origins::Where> pre_where;
      for (const auto& l : m.pre) {
        if (auto lit = literal(l, main_file())) {
          module.preconditions.push_back(*lit);
          pre_where.push_back({main_file(), l.range, true});
        }
      }
      for (const auto& e : m.effects) {
        check_fraction(e.expectation, "effect expectation", name);
        if (auto lit = literal(e.literal, main_file())) module.effects.push_back({*lit, e.expectation.value});
      }
      uses(m, module);
      std::vector<Origins::Where> param_where;
      std::vector<Origins::Where> param_names;
      std::vector<const ast::Value*> param_values;
      if (m.params) {
        std::set<std::string> seen;
        for (const auto& a : m.params->assignments) {
          if (!seen.insert(a.name.text).second) {
            diagnostics_.error("E003", main_file(), a.name.range,
                               fmt::format("parameter '{}' is set twice in module '{}'", a.name.text, name));
            continue;
          }
          module.parameters.push_back(raw_parameter(a));
          param_where.push_back({main_file(), a.value.range, true});
          param_names.push_back({main_file(), a.name.range, true});
          param_values.push_back(&a.value);
        }
      }
      d.index = static_cast<Index>(net_->modules.size());
      net_->modules.push_back(std::move(module));
      origins_.modules.push_back({main_file(), m.name.range, true});
      origins_.preconditions.push_back(std::move(pre_where));
      origins_.skill.push_back(skill_where);
      origins_.parameters.push_back(std::move(param_where));
      origins_.parameter_names.push_back(std::move(param_names));
      origins_.parameter_values.push_back(std::move(param_values));
    }
  }

  void uses(const ast::Module& m, Module& module) {
    if (!m.has_uses) {
      module.uses.push_back({0, 1});
      return;
    }
    for (const auto& u : m.uses) {
      Index resource = kNotFound;
      if (u.resource.text == "body") {
        resource = 0;
      } else if (auto it = scope_.find(u.resource.text); it != scope_.end() && it->second.kind == DeclKind::resource) {
        resource = it->second.index;
      }
      if (resource == kNotFound) {
        std::vector<std::string> names = names_of(DeclKind::resource);
        names.push_back("body");
        diagnostics_.error("E002", main_file(), u.resource.range,
                           fmt::format("unknown resource '{}'{}", u.resource.text, did_you_mean(u.resource.text, names)));
        continue;
      }
      const std::int64_t available = net_->resources[resource].units;
      if (u.units < 1 || u.units > available) {
        diagnostics_.error("E004", main_file(), u.units_range,
                           fmt::format("module '{}' uses {} units of '{}', which has {}", m.name.text, u.units,
                                       u.resource.text, available));
        continue;
      }
      module.uses.push_back({resource, u.units});
    }
  }

  static RawParameter raw_parameter(const ast::Assignment& a) {
    RawParameter raw;
    raw.name = a.name.text;
    raw.where = {"", a.value.range.begin.line, a.value.range.begin.column};
    switch (a.value.kind) {
      case ast::Value::Kind::number:
        if (a.value.number.integer && a.value.number.unit.empty()) {
          raw.value = static_cast<std::int64_t>(a.value.number.value);
        } else {
          raw.value = a.value.number.value;
        }
        break;
      case ast::Value::Kind::boolean: raw.value = a.value.boolean; break;
      default: raw.value = a.value.text; break;
    }
    return raw;
  }

  const LoadedFiles& files_;
  const CompileOptions& options_;
  Diagnostics& diagnostics_;
  Origins& origins_;
  std::map<std::string, Decl> scope_;
  std::vector<std::string> order_;  // declaration order
  const ast::Network* network_ast_ = nullptr;
  std::vector<const ast::ParamsBlock*> network_params_;
  const ast::Resource* body_ = nullptr;
  SourceFilePtr body_file_;
  std::shared_ptr<Network> net_;
  SourceFilePtr current_file_;
  std::set<Index>* current_depends_ = nullptr;
  bool current_uses_feature_ = false;
  bool failed_ = false;

 public:
  const std::vector<const ast::ParamsBlock*>& network_params() const { return network_params_; }
};

}  // namespace

void apply_network_parameters(const std::vector<const ast::ParamsBlock*>& blocks, const SourceFilePtr& file,
                              EngineParameters& out, Diagnostics& diagnostics);

std::shared_ptr<Network> check_and_build(const LoadedFiles& files, const CompileOptions& options,
                                         Diagnostics& diagnostics, Origins& origins) {
  Checker checker(files, options, diagnostics, origins);
  EngineParameters parameters;
  auto network = checker.run();
  apply_network_parameters(checker.network_params(), files.files[0].source, parameters, diagnostics);
  if (network == nullptr || diagnostics.has_errors()) return nullptr;
  network->parameters = parameters;
  return network;
}

}  // namespace csf::dsl
