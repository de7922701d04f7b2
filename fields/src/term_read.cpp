// The keys of each term kind, their ranges and defaults (the defaults are the member
// initialisers in terms.hpp; docs/fields.md lists them all).
#include "term_read.hpp"

#include <fmt/format.h>

#include <numbers>

#include "csf/suggest.hpp"

namespace csf::fields::detail {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kFar = 100.0;  // m; nothing on a 9 × 5 m field is farther
constexpr double kThin = 1e-3;  // m; the narrowest width that makes sense on a 0.1 m grid

struct Number {
  const char* key;
  double* target;
  double lo, hi;
  double scale = 1.0;  // file unit → internal unit (degrees → radians)
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s;
}

class TermReader {
 public:
  TermReader(TomlReader& r, const toml::table& t, std::string where)
      : r_(r), t_(t), where_(std::move(where)) {}

  // Reads the numbers and checks that the table holds nothing but them, `extra` keys and the
  // keys every term has.
  void numbers(const std::vector<Number>& numbers, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> known{"kind", "weight", "when"};
    for (const auto& n : numbers) known.emplace_back(n.key);
    known.insert(known.end(), extra.begin(), extra.end());
    r_.allow(t_, where_, known);
    for (const auto& n : numbers) {
      if (auto v = r_.number(t_, n.key, where_, n.lo, n.hi)) *n.target = *v * n.scale;
    }
  }

  // `of = ["teammates", "opponents", "ball"]`: which players (and the ball) a term looks at.
  void players(PlayerSet& set, bool ball_allowed) {
    const toml::node* node = t_.get("of");
    if (node == nullptr) return;
    std::vector<std::string> allowed{"teammates", "opponents"};
    if (ball_allowed) allowed.emplace_back("ball");
    const toml::array* a = node->as_array();
    if (a == nullptr || a->empty()) {
      r_.problem(*node, fmt::format("'{}of' must be a non-empty array of strings from {{{}}}",
                                    where_, join(allowed)));
      return;
    }
    set = PlayerSet{false, false, false};
    for (const auto& e : *a) {
      const auto s = e.value_exact<std::string>();
      if (s == "teammates") {
        set.teammates = true;
      } else if (s == "opponents") {
        set.opponents = true;
      } else if (s == "ball" && ball_allowed) {
        set.ball = true;
      } else {
        r_.problem(e, fmt::format("'{}of': {} is not allowed; allowed: {{{}}}{}", where_,
                                  s ? "\"" + *s + "\"" : std::string("a non-string"), join(allowed),
                                  s ? did_you_mean(*s, allowed) : ""));
      }
    }
  }

 private:
  TomlReader& r_;
  const toml::table& t_;
  std::string where_;
};

struct ReadShape {
  TermReader& in;

  void operator()(BallDistance& s) const {
    in.numbers({{"distance", &s.distance, 0.0, kFar}, {"width", &s.width, kThin, kFar}});
  }
  void operator()(BallPoint& s) const {
    in.numbers({{"distance", &s.distance, 0.0, kFar},
                {"width", &s.width, kThin, kFar},
                {"angle_width_deg", &s.angle_width, 0.1, 360.0, kDegree}});
  }
  void operator()(RepelPlayers& s) const {
    in.numbers({{"distance", &s.distance, 0.0, kFar}}, {"of"});
    in.players(s.of, true);
  }
  void operator()(Behind& s) const {
    in.numbers({{"margin", &s.margin, 0.0, kFar},
                {"ahead_width", &s.ahead_width, kThin, kFar},
                {"behind_width", &s.behind_width, kThin, kFar}},
               {"of"});
    in.players(s.of, true);
  }
  void operator()(OwnHalf& s) const { in.numbers({{"softness", &s.softness, 0.0, kFar}}); }
  void operator()(Central& s) const {
    in.numbers({{"width", &s.width, kThin, kFar}, {"follow_ball", &s.follow_ball, 0.0, 1.0}});
  }
  void operator()(ActivePath& s) const {
    in.numbers({{"width", &s.width, kThin, kFar}, {"beyond_ball", &s.beyond_ball, 0.0, kFar}});
  }
  void operator()(BehindAsideActive& s) const {
    in.numbers({{"back", &s.back, 0.0, kFar},
                {"aside", &s.aside, 0.0, kFar},
                {"width", &s.width, kThin, kFar}});
  }
  void operator()(PassOffer& s) const {
    in.numbers({{"from_goal", &s.from_goal, 0.0, kFar},
                {"aside", &s.aside, 0.0, kFar},
                {"width", &s.width, kThin, kFar}});
  }
  void operator()(OwnPenaltyArea& s) const { in.numbers({{"margin", &s.margin, 0.0, kFar}}); }
};

// The default-constructed shape of kind index i (term_kinds() order = TermShape order).
template <std::size_t... I>
TermShape shape_at(std::size_t i, std::index_sequence<I...>) {
  TermShape shape;
  ((i == I ? (shape = std::variant_alternative_t<I, TermShape>{}, 0) : 0), ...);
  return shape;
}

}  // namespace

std::optional<Term> read_term(TomlReader& reader, const std::string& name,
                              const toml::table& table) {
  const std::size_t before = reader.problem_count();
  const std::string where = "term." + name + ".";
  Term term;
  term.name = name;
  term.where = reader.at(table);
  const auto kind = reader.choice(table, "kind", where, term_kinds());
  if (!kind) {
    if (table.get("kind") == nullptr) {
      reader.problem(term.where,
                     fmt::format("'{}kind' is missing; one of {{{}}}", where, join(term_kinds())));
    }
    return std::nullopt;
  }
  term.shape = shape_at(*kind, std::make_index_sequence<std::variant_size_v<TermShape>>{});
  if (auto w = reader.number(table, "weight", where, 0.0, 1000.0)) term.weight = *w;
  if (auto g = reader.choice(table, "when", where, {"always", "defence", "offence"}))
    term.gate = static_cast<Gate>(*g);
  TermReader in(reader, table, where);
  std::visit(ReadShape{in}, term.shape);
  if (reader.problem_count() != before) return std::nullopt;
  return term;
}

}  // namespace csf::fields::detail
