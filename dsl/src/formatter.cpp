// csf fmt: prints a syntax tree in the canonical layout. The tree has no comments and no layout,
// so comments are placed from their source positions: each statement is printed on one line,
// own-line comments before it go before it, comments after it on its line (and comments inside
// it) go to the end of its line. Blank lines between statements are kept (at most one).
#include "csf/dsl/formatter.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <type_traits>

#include "csf/dsl/parser.hpp"

namespace csf::dsl {

namespace {

constexpr std::size_t kWidth = 100;  // a params block stays on one line if it fits

// ---- Expressions and values ---------------------------------------------------------------

std::string number_text(const ast::Number& n) {
  return n.unit.empty() ? n.text : n.text + " " + n.unit;
}

// Re-escapes what the parser's unquote() turned into characters.
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? std::string("\\n") : c == '\t' ? std::string("\\t") : std::string(1, c);
  }
  return out + "\"";
}

std::string literal_text(const ast::Literal& l) {
  return (l.negated ? "not " : "") + l.name.text;
}

// Binding strength in the grammar: or < and < not < compare < primary.
int precedence(const ast::Expr& e) {
  using K = ast::Expr::Kind;
  if (e.kind == K::disjunction) return 1;
  if (e.kind == K::conjunction) return 2;
  if (e.kind == K::negate) return 3;
  return e.kind == K::compare ? 4 : 5;
}

std::string expr_text(const ast::Expr& e, int min_precedence);

std::string expr_body(const ast::Expr& e) {
  using K = ast::Expr::Kind;
  auto join = [&](const char* separator, int operand_precedence) {
    std::string s;
    for (const auto& a : e.args)
      s += (s.empty() ? "" : separator) + expr_text(*a, operand_precedence);
    return s;
  };
  if (e.kind == K::number) return number_text(e.number);
  if (e.kind == K::name) return e.name.text;
  if (e.kind == K::call) return e.name.text + "(" + join(", ", 1) + ")";
  if (e.kind == K::negate) return "not " + expr_text(*e.args.at(0), 3);
  if (e.kind == K::conjunction) return join(" and ", 3);
  if (e.kind == K::disjunction) return join(" or ", 2);
  return expr_text(*e.args.at(0), 5) + " " + e.op + " " + expr_text(*e.args.at(1), 5);
}

// Parentheses only where the grammar needs them to rebuild the same tree: a nested `and` in an
// `and` keeps them too, because the compiled program follows the tree's shape.
std::string expr_text(const ast::Expr& e, int min_precedence) {
  const std::string s = expr_body(e);
  return precedence(e) < min_precedence ? "(" + s + ")" : s;
}

std::string value_text(const ast::Value& v) {
  using K = ast::Value::Kind;
  if (v.kind == K::number) return number_text(v.number);
  if (v.kind == K::string) return quote(v.text);
  if (v.kind == K::boolean) return v.boolean ? "true" : "false";
  return v.text;  // an identifier
}

bool is_space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

// ---- The printer ------------------------------------------------------------------------------

class Printer {
 public:
  explicit Printer(const ast::File& file)
      : file_(file), text_(file.source->text()), comments_(file.comments) {
    std::stable_sort(comments_.begin(), comments_.end(),
                     [](const ast::Comment& a, const ast::Comment& b) {
                       return a.range.begin.offset < b.range.begin.offset;
                     });
    used_.assign(comments_.size(), false);
  }

  std::string run() {
    // Imports first, in the order written; the rest keeps its order.
    std::vector<const ast::Item*> order;
    for (const auto& item : file_.items) {
      if (std::holds_alternative<ast::Import>(item)) order.push_back(&item);
    }
    for (const auto& item : file_.items) {
      if (!std::holds_alternative<ast::Import>(item)) order.push_back(&item);
    }
    int previous_group = -1;
    for (const ast::Item* item : order) {
      // Groups: imports (0), top-level declarations (1), the network (2).
      const bool network = std::holds_alternative<ast::Network>(*item);
      const int group = std::holds_alternative<ast::Import>(*item) ? 0 : network ? 2 : 1;
      if (previous_group != -1 && (group != previous_group || group == 2)) blank_requested_ = true;
      previous_group = group;
      std::visit([&](const auto& node) { print(node, 0); }, *item);
    }
    flush_before(text_.size() + 1, 0);
    std::string out;
    for (const auto& line : lines_) out += line + "\n";
    return out;
  }

 private:
  enum class Last { none, open, code, comment, blank };

  // ---- Source positions: statement ranges include the whitespace and comments after them.
  const ast::Comment* comment_at(std::size_t offset) const {
    for (const auto& c : comments_) {
      if (c.range.begin.offset <= offset && offset < c.range.end.offset) return &c;
    }
    return nullptr;
  }
  // Just past the last token before `end`, skipping whitespace and comments backwards.
  std::size_t real_end(std::size_t end) const {
    end = std::min(end, text_.size());
    for (;;) {
      while (end > 0 && is_space(text_[end - 1])) --end;
      const ast::Comment* c = end > 0 ? comment_at(end - 1) : nullptr;
      if (c == nullptr) return end;
      end = c->range.begin.offset;
    }
  }
  std::size_t real_end(const SourceRange& r) const { return real_end(r.end.offset); }
  // The offset of the block's closing '}' (the last token of its range).
  std::size_t closing_brace(const SourceRange& r) const { return real_end(r) - 1; }
  // Just past the next '{' at or after `from` (over whitespace and comments).
  std::size_t past_brace(std::size_t from) const {
    while (from < text_.size()) {
      if (is_space(text_[from])) {
        ++from;
      } else if (const ast::Comment* c = comment_at(from)) {
        from = c->range.end.offset;
      } else {
        break;
      }
    }
    return from < text_.size() && text_[from] == '{' ? from + 1 : from;
  }
  bool first_on_line(std::size_t offset) const {
    while (offset > 0 && text_[offset - 1] != '\n') {
      if (!is_space(text_[--offset])) return false;
    }
    return true;
  }
  bool blank_line_before(std::size_t offset) const {
    const int line = file_.source->position(offset).line;
    if (line <= 1) return false;
    const std::string_view previous = file_.source->line(line - 1);
    return std::all_of(previous.begin(), previous.end(), is_space);
  }
  bool has_comment(std::size_t begin, std::size_t end) const {
    return std::any_of(comments_.begin(), comments_.end(), [&](const ast::Comment& c) {
      return begin <= c.range.begin.offset && c.range.begin.offset < end;
    });
  }
  // The code of [begin, end) on one line, comments left out (they are printed on their own),
  // strings as written. For fields the tree does not keep (an earlier duplicate).
  std::string raw(std::size_t begin, std::size_t end) const {
    std::string out;
    bool space = false;
    for (std::size_t i = begin; i < end; ++i) {
      if (const ast::Comment* c = comment_at(i)) {
        i = c->range.end.offset - 1;
        space = true;
      } else if (is_space(text_[i])) {
        space = true;
      } else {
        if (space && !out.empty() &&
            std::string_view(";,)").find(text_[i]) == std::string_view::npos && out.back() != '(') {
          out += ' ';
        }
        space = false;
        if (text_[i] == '"') {
          std::size_t j = i + 1;  // to the closing quote, over escapes
          while (j < end && text_[j] != '"' && text_[j] != '\n') j += text_[j] == '\\' ? 2 : 1;
          j = std::min(j + 1, end);
          out.append(text_, i, j - i);
          i = j - 1;
        } else {
          out += text_[i];
        }
      }
    }
    return out;
  }

  // ---- Output lines and comment placement.
  void begin_line(std::size_t offset) {
    const bool blank = blank_requested_ || (first_on_line(offset) && blank_line_before(offset));
    blank_requested_ = false;
    if (blank && last_ != Last::none && last_ != Last::open && last_ != Last::blank) {
      lines_.emplace_back();
      last_ = Last::blank;
    }
  }
  // `text` may hold several lines (a wrapped statement); each gets the indentation.
  void push(int indent, const std::string& text, Last kind) {
    const std::string prefix(static_cast<std::size_t>(indent) * 2, ' ');
    for (std::size_t begin = 0;;) {
      const std::size_t end = text.find('\n', begin);
      lines_.push_back(prefix + text.substr(begin, end == std::string::npos ? end : end - begin));
      if (end == std::string::npos) break;
      begin = end + 1;
    }
    last_ = kind;
  }
  // A chain `a op b op c` after `head`: on one line if it fits, else broken before `op` with
  // the continuation lines aligned under the first operand (how the team wraps long conditions).
  static std::string wrapped(int indent, const std::string& head,
                             const std::vector<std::string>& operands, const std::string& op,
                             const std::string& tail) {
    const std::size_t margin = static_cast<std::size_t>(indent) * 2;
    std::string one_line = head;
    for (std::size_t i = 0; i < operands.size(); ++i)
      one_line += (i == 0 ? "" : " " + op + " ") + operands[i];
    if (margin + one_line.size() + tail.size() <= kWidth || operands.size() < 2)
      return one_line + tail;
    std::string out = head + operands[0];
    std::size_t column = margin + out.size();
    for (std::size_t i = 1; i < operands.size(); ++i) {
      const std::string piece = op + " " + operands[i];
      const std::size_t end = (i + 1 == operands.size() ? tail.size() : 0);
      if (column + 1 + piece.size() + end <= kWidth) {
        out += " " + piece;
        column += 1 + piece.size();
      } else {
        out += "\n" + std::string(head.size(), ' ') + piece;
        column = margin + head.size() + piece.size();
      }
    }
    return out + tail;
  }
  static std::string wrapped(int indent, const std::string& head,
                             const std::vector<ast::Literal>& literals) {
    std::vector<std::string> operands;
    for (const auto& l : literals) operands.push_back(literal_text(l));
    return wrapped(indent, head, operands, "and", ";");
  }
  void append(const ast::Comment& c) { lines_.back() += "  " + c.text; }
  bool trails_code(const ast::Comment& c) const { return !first_on_line(c.range.begin.offset); }

  // Unprinted comments that begin in [from, offset): own-line ones on their own lines, ones
  // that followed code on the end of the last printed line.
  void flush_before(std::size_t offset, int indent, std::size_t from = 0) {
    for (std::size_t i = 0; i < comments_.size(); ++i) {
      const ast::Comment& c = comments_[i];
      if (used_[i] || c.range.begin.offset < from) continue;
      if (c.range.begin.offset >= offset) break;
      used_[i] = true;
      if (trails_code(c) && (last_ == Last::code || last_ == Last::open)) {
        append(c);
      } else {
        begin_line(c.range.begin.offset);
        push(indent, c.text, Last::comment);
      }
    }
  }
  // A comment after `end` on the same source line, with only blanks between.
  void trailing_after(std::size_t end) {
    for (std::size_t i = 0; i < comments_.size(); ++i) {
      const ast::Comment& c = comments_[i];
      if (used_[i] || c.range.begin.offset < end) continue;
      const std::string_view gap(text_.data() + end, c.range.begin.offset - end);
      if (gap.find('\n') == std::string_view::npos &&
          std::all_of(gap.begin(), gap.end(), is_space)) {
        used_[i] = true;
        append(c);
      }
      return;
    }
  }
  // One output line for the source [begin, end): comments inside it move before it (own-line
  // ones) or to its end (the others), like the comment after it.
  void statement(std::size_t begin, std::size_t end, int indent, const std::string& text,
                 Last kind = Last::code, std::size_t from = 0) {
    flush_before(begin, indent, from);
    begin_line(begin);
    std::vector<const ast::Comment*> inside;
    for (std::size_t i = 0; i < comments_.size(); ++i) {
      const ast::Comment& c = comments_[i];
      if (used_[i] || c.range.begin.offset < begin || c.range.begin.offset >= end) continue;
      used_[i] = true;
      if (trails_code(c))
        inside.push_back(&c);
      else
        push(indent, c.text, Last::comment);
    }
    push(indent, text, kind);
    for (const ast::Comment* c : inside) append(*c);
    trailing_after(end);
  }
  // Comments at the end of a block stay inside it, before its '}'.
  void close_block(std::size_t brace, int indent) {
    flush_before(brace, indent + 1);
    blank_requested_ = false;
    push(indent, "}", Last::code);
    trailing_after(brace + 1);
  }
  void open_block(const SourceRange& range, const ast::Name& name, const char* keyword,
                  int indent) {
    statement(range.begin.offset, past_brace(name.range.end.offset), indent,
              std::string(keyword) + " " + name.text + " {", Last::open);
  }

  // ---- Items.
  void print(const ast::Import& import, int indent) {
    // An import written after other items moves up, with the own-line comments just before it.
    std::size_t from = 0;
    for (const auto& other : file_.items) {
      if (std::get_if<ast::Import>(&other) == &import) break;
      if (!std::holds_alternative<ast::Import>(other)) {
        const std::size_t end = real_end(std::visit([](const auto& n) { return n.range; }, other));
        const std::size_t newline = text_.find('\n', end);
        from = newline == std::string::npos ? text_.size() : newline + 1;
      }
    }
    statement(import.range.begin.offset, real_end(import.range), indent,
              "import " + quote(import.path) + ";", Last::code, from);
  }
  void print(const ast::Network& n, int indent) {
    open_block(n.range, n.name, "network", indent);
    bool previous_block = false;
    bool first = true;
    for (const auto& member : n.members) {
      const bool block =
          std::holds_alternative<ast::Goal>(member) || std::holds_alternative<ast::Module>(member);
      if (!first && (block || previous_block)) blank_requested_ = true;
      first = false;
      previous_block = block;
      std::visit([&](const auto& m) { print(m, indent + 1); }, member);
    }
    close_block(closing_brace(n.range), indent);
  }

  void print(const ast::Proposition& p, int indent) {
    std::string text = "proposition " + p.name.text + ";";
    if (const ast::Expr* e = p.definition.get()) {
      // A top-level `and` or `or` chain may wrap; anything else stays on one line.
      const bool chain =
          e->kind == ast::Expr::Kind::conjunction || e->kind == ast::Expr::Kind::disjunction;
      std::vector<std::string> operands;
      if (chain) {
        for (const auto& a : e->args) operands.push_back(expr_text(*a, precedence(*e) + 1));
      } else {
        operands.push_back(expr_text(*e, 1));
      }
      text = wrapped(indent, "proposition " + p.name.text + " = ", operands,
                     e->kind == ast::Expr::Kind::disjunction ? "or" : "and", ";");
    }
    statement(p.range.begin.offset, real_end(p.range), indent, text);
  }
  void print(const ast::Resource& r, int indent) {
    statement(r.range.begin.offset, real_end(r.range), indent,
              "resource " + r.name.text + " units " + source_text(r.units_range) + ";");
  }
  std::string source_text(const SourceRange& r) const {
    return text_.substr(r.begin.offset, r.end.offset - r.begin.offset);
  }

  void print(const ast::ParamsBlock& p, int indent) {
    const std::size_t begin = p.range.begin.offset;
    const std::size_t open = past_brace(begin + std::string_view("params").size());
    const std::size_t close = closing_brace(p.range);
    std::string one_line = "params {";
    for (const auto& a : p.assignments)
      one_line += " " + a.name.text + " = " + value_text(a.value) + ";";
    one_line += p.assignments.empty() ? "}" : " }";
    // A comment inside the braces needs a line of its own; one before '{' goes before the block.
    if (static_cast<std::size_t>(indent) * 2 + one_line.size() <= kWidth &&
        !has_comment(open, close)) {
      statement(begin, close + 1, indent, one_line);
      return;
    }
    statement(begin, open, indent, "params {", Last::open);
    for (const auto& a : p.assignments) {
      statement(a.range.begin.offset, real_end(a.range), indent + 1,
                a.name.text + " = " + value_text(a.value) + ";");
    }
    close_block(close, indent);
  }

  // Whether field i is the last one of its name: the tree keeps only the last value of a
  // repeated field (the checker reports the repetition).
  static bool last_of_its_name(const std::vector<std::string>& names, std::size_t i) {
    return std::find(names.begin() + static_cast<std::ptrdiff_t>(i) + 1, names.end(), names[i]) ==
           names.end();
  }
  void field(const SourceRange& range, int indent, const std::string& text) {
    statement(range.begin.offset, real_end(range), indent, text);
  }
  void raw_field(const SourceRange& range, int indent) {
    field(range, indent, raw(range.begin.offset, real_end(range)));
  }

  void print(const ast::Goal& g, int indent) {
    open_block(g.range, g.name, "goal", indent);
    for (std::size_t i = 0; i < g.field_names.size(); ++i) {
      const std::string& name = g.field_names[i];
      const SourceRange& range = g.field_ranges[i];
      if (!last_of_its_name(g.field_names, i))
        raw_field(range, indent + 1);
      else if (name == "condition" && g.condition)
        field(range, indent + 1, "condition: " + literal_text(*g.condition) + ";");
      else if (name == "relevance")
        field(range, indent + 1, wrapped(indent + 1, "relevance: ", g.relevance));
      else if (name == "importance" && g.importance)
        field(range, indent + 1, "importance: " + number_text(*g.importance) + ";");
      else
        raw_field(range, indent + 1);
    }
    close_block(closing_brace(g.range), indent);
  }

  void print(const ast::Module& m, int indent) {
    open_block(m.range, m.name, "module", indent);
    std::size_t effect = 0;
    for (std::size_t i = 0; i < m.field_names.size(); ++i) {
      const std::string& name = m.field_names[i];
      const SourceRange& range = m.field_ranges[i];
      const bool last = last_of_its_name(m.field_names, i);
      if (name == "effect" && effect < m.effects.size()) {
        const ast::Effect& e = m.effects[effect++];
        field(range, indent + 1,
              "effect: " + literal_text(e.literal) + " " + number_text(e.expectation) + ";");
      } else if (name == "uses") {
        // Every `uses` field adds to one list; a field's uses are those inside its range.
        std::string list;
        for (const auto& u : m.uses) {
          if (u.resource.range.begin.offset < range.begin.offset ||
              u.resource.range.begin.offset >= range.end.offset)
            continue;
          list += (list.empty() ? "" : ", ") + u.resource.text + " " + source_text(u.units_range);
        }
        field(range, indent + 1, "uses: " + list + ";");
      } else if (!last) {
        raw_field(range, indent + 1);
      } else if (name == "skill" && m.skill) {
        field(range, indent + 1, "skill: " + m.skill->text + ";");
      } else if (name == "pre") {
        field(range, indent + 1, wrapped(indent + 1, "pre: ", m.pre));
      } else if (name == "params" && m.params) {
        print(*m.params, indent + 1);
      } else {
        raw_field(range, indent + 1);
      }
    }
    close_block(closing_brace(m.range), indent);
  }

  const ast::File& file_;
  const std::string& text_;
  std::vector<ast::Comment> comments_;  // by position
  std::vector<bool> used_;              // printed already
  std::vector<std::string> lines_;
  Last last_ = Last::none;
  bool blank_requested_ = false;  // a blank line before the next line (between groups, blocks)
};

}  // namespace

std::string format(const ast::File& file) {
  if (!file.source) throw std::invalid_argument("format: the syntax tree has no source");
  if (!file.complete) throw std::invalid_argument("format: the file has syntax errors");
  return Printer(file).run();
}

std::optional<std::string> format_text(const std::string& text, const std::string& name,
                                       Diagnostics& diagnostics) {
  ast::File file = parse(std::make_shared<SourceFile>(name, text), diagnostics);
  if (!file.complete) return std::nullopt;
  return format(file);
}

}  // namespace csf::dsl
