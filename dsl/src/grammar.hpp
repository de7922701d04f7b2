#pragma once
// The PEGTL grammar of `.ebn` files (shared/DSL.md). Rules whose names end in _n become parse-tree
// nodes (see parser.cpp); must<> points carry the "expected ..." text of error messages.
// Statements are parsed under try_catch so that a syntax error is recorded and parsing resumes
// after the next ';' or at the next '}' (balanced braces are skipped as one unit).
#include <tao/pegtl.hpp>

namespace csf::dsl::grammar {

namespace p = tao::pegtl;

// --- Lexical -------------------------------------------------------------------------------
struct line_comment : p::seq<p::sor<p::one<'#'>, p::two<'/'>>, p::until<p::eolf>> {};
struct sep : p::star<p::sor<p::space, line_comment>> {};
template <class R>
struct tok : p::seq<R, sep> {};
template <char C>
struct sym : tok<p::one<C>> {};

template <class Word>
struct keyword : p::seq<Word, p::not_at<p::identifier_other>> {};
struct kw_import : keyword<TAO_PEGTL_STRING("import")> {};
struct kw_network : keyword<TAO_PEGTL_STRING("network")> {};
struct kw_params : keyword<TAO_PEGTL_STRING("params")> {};
struct kw_resource : keyword<TAO_PEGTL_STRING("resource")> {};
struct kw_units : keyword<TAO_PEGTL_STRING("units")> {};
struct kw_proposition : keyword<TAO_PEGTL_STRING("proposition")> {};
struct kw_goal : keyword<TAO_PEGTL_STRING("goal")> {};
struct kw_condition : keyword<TAO_PEGTL_STRING("condition")> {};
struct kw_relevance : keyword<TAO_PEGTL_STRING("relevance")> {};
struct kw_importance : keyword<TAO_PEGTL_STRING("importance")> {};
struct kw_module : keyword<TAO_PEGTL_STRING("module")> {};
struct kw_skill : keyword<TAO_PEGTL_STRING("skill")> {};
struct kw_pre : keyword<TAO_PEGTL_STRING("pre")> {};
struct kw_effect : keyword<TAO_PEGTL_STRING("effect")> {};
struct kw_uses : keyword<TAO_PEGTL_STRING("uses")> {};
struct kw_and : keyword<TAO_PEGTL_STRING("and")> {};
struct kw_or : keyword<TAO_PEGTL_STRING("or")> {};
struct kw_not : keyword<TAO_PEGTL_STRING("not")> {};
struct kw_true : keyword<TAO_PEGTL_STRING("true")> {};
struct kw_false : keyword<TAO_PEGTL_STRING("false")> {};
struct reserved : p::sor<kw_and, kw_or, kw_not, kw_true, kw_false> {};

// A plain name (declarations) and a possibly dotted one (references to features).
struct ident_n : p::seq<p::not_at<reserved>, p::identifier> {};
struct dotted_n : p::seq<p::not_at<reserved>, p::identifier, p::star<p::one<'.'>, p::identifier>> {};

struct string_char : p::sor<p::seq<p::one<'\\'>, p::any>, p::not_one<'"', '\n'>> {};
struct string_n : p::seq<p::one<'"'>, p::star<string_char>, p::one<'"'>> {};

struct digits : p::plus<p::digit> {};
struct exponent : p::seq<p::one<'e', 'E'>, p::opt<p::one<'+', '-'>>, digits> {};
struct number_text_n : p::seq<p::opt<p::one<'-'>>, digits, p::opt<p::one<'.'>, digits>, p::opt<exponent>> {};
struct unit_n : p::seq<p::sor<TAO_PEGTL_STRING("m/s"), TAO_PEGTL_STRING("deg/s"), TAO_PEGTL_STRING("rad/s"),
                              TAO_PEGTL_STRING("mm"), TAO_PEGTL_STRING("cm"), TAO_PEGTL_STRING("ms"),
                              TAO_PEGTL_STRING("m"), TAO_PEGTL_STRING("deg"), TAO_PEGTL_STRING("rad"),
                              TAO_PEGTL_STRING("s")>,
                       p::not_at<p::identifier_other>> {};
struct number_n : p::seq<number_text_n, p::opt<p::star<p::blank>, unit_n>> {};
struct integer_n : p::seq<p::opt<p::one<'-'>>, digits, p::not_at<p::sor<p::one<'.'>, p::identifier_other>>> {};

struct semi : p::must<sym<';'>> {};

// --- Literals and expressions ----------------------------------------------------------------
struct not_n : tok<kw_not> {};
struct literal_n : p::seq<p::opt<not_n>, p::must<tok<ident_n>>> {};
struct conjunction_n : p::seq<literal_n, p::star<tok<kw_and>, p::must<literal_n>>> {};

struct expr;
struct paren : p::seq<sym<'('>, p::must<expr>, p::must<sym<')'>>> {};
struct call_n : p::seq<tok<ident_n>, sym<'('>, p::opt<expr, p::star<sym<','>, p::must<expr>>>, p::must<sym<')'>>> {};
// Lookahead before each alternative: a parse-tree node is only created for the one that applies
// (creating and discarding nodes for failed alternatives dominated the parse time).
template <class Lookahead, class Rule>
struct when : p::seq<p::at<Lookahead>, Rule> {};
struct primary : p::sor<paren, when<p::seq<p::identifier, sep, p::one<'('>>, call_n>,
                        when<p::sor<p::digit, p::one<'-'>>, tok<number_n>>, tok<dotted_n>> {};
struct compare_op_n : p::sor<TAO_PEGTL_STRING("<="), TAO_PEGTL_STRING(">="), p::one<'<'>, p::one<'>'>> {};
struct compare_n : p::seq<primary, p::opt<tok<compare_op_n>, p::must<primary>>> {};
struct negate_n;
struct unary : p::sor<negate_n, compare_n> {};
struct negate_n : p::seq<tok<kw_not>, p::must<unary>> {};
struct and_n : p::seq<unary, p::star<tok<kw_and>, p::must<unary>>> {};
struct or_n : p::seq<and_n, p::star<tok<kw_or>, p::must<and_n>>> {};
struct expr : p::seq<or_n> {};  // a wrapper, so that or_n itself becomes a node

// --- Statements --------------------------------------------------------------------------------
struct true_n : kw_true {};
struct false_n : kw_false {};
struct value_n : p::sor<tok<string_n>, tok<true_n>, tok<false_n>, tok<number_n>, tok<ident_n>> {};
struct assignment_n : p::seq<tok<ident_n>, p::must<sym<'='>>, p::must<value_n>, semi> {};

// Recovery after a syntax error (recorded by the control's raise()): skip to after the next ';',
// or over one balanced {...} block, or to just before an unmatched '}', never consuming nothing.
struct skip_char : p::sor<line_comment, string_n, p::not_one<';', '{', '}'>> {};
struct balanced : p::seq<p::one<'{'>, p::star<p::sor<skip_char, p::one<';'>, balanced>>, p::opt<p::one<'}'>>> {};
struct recover_statement
    : p::seq<p::not_at<p::one<'}'>>, p::not_at<p::eof>, p::star<skip_char>,
             p::sor<p::one<';'>, balanced, p::at<p::one<'}'>>, p::eof>, sep> {};
struct recover_brace : p::seq<p::one<'}'>, sep> {};  // a stray '}' at file level

template <class Statement>
struct recovering : p::sor<p::try_catch<Statement>, recover_statement> {};

struct params_n : p::seq<tok<kw_params>, p::must<sym<'{'>>,
                         p::star<p::not_at<p::one<'}'>>, recovering<assignment_n>>, p::must<sym<'}'>>> {};

struct resource_n : p::seq<tok<kw_resource>, p::must<tok<ident_n>>, p::must<tok<kw_units>>,
                           p::must<tok<integer_n>>, semi> {};
struct definition_n : p::seq<sym<'='>, p::must<expr>> {};
struct proposition_n : p::seq<tok<kw_proposition>, p::must<tok<ident_n>>, p::opt<definition_n>, semi> {};

struct condition_n : p::seq<tok<kw_condition>, p::must<sym<':'>>, p::must<literal_n>, semi> {};
struct relevance_n : p::seq<tok<kw_relevance>, p::must<sym<':'>>, p::must<conjunction_n>, semi> {};
struct importance_n : p::seq<tok<kw_importance>, p::must<sym<':'>>, p::must<tok<number_n>>, semi> {};
struct goal_field : p::sor<when<kw_condition, condition_n>, when<kw_relevance, relevance_n>,
                           when<kw_importance, importance_n>> {};
struct goal_n : p::seq<tok<kw_goal>, p::must<tok<ident_n>>, p::must<sym<'{'>>,
                       p::star<p::not_at<p::one<'}'>>, recovering<p::must<goal_field>>>, p::must<sym<'}'>>> {};

struct skill_n : p::seq<tok<kw_skill>, p::must<sym<':'>>, p::must<tok<ident_n>>, semi> {};
struct pre_n : p::seq<tok<kw_pre>, p::must<sym<':'>>, p::must<conjunction_n>, semi> {};
struct effect_n : p::seq<tok<kw_effect>, p::must<sym<':'>>, p::must<literal_n>, p::must<tok<number_n>>, semi> {};
struct use_n : p::seq<p::must<tok<ident_n>>, p::must<tok<integer_n>>> {};
struct uses_n : p::seq<tok<kw_uses>, p::must<sym<':'>>, use_n, p::star<sym<','>, use_n>, semi> {};
struct module_field : p::sor<when<kw_skill, skill_n>, when<kw_pre, pre_n>, when<kw_effect, effect_n>,
                             when<kw_uses, uses_n>, when<kw_params, params_n>> {};
struct module_n : p::seq<tok<kw_module>, p::must<tok<ident_n>>, p::must<sym<'{'>>,
                         p::star<p::not_at<p::one<'}'>>, recovering<p::must<module_field>>>, p::must<sym<'}'>>> {};

struct member : p::sor<when<kw_params, params_n>, when<kw_resource, resource_n>,
                       when<kw_proposition, proposition_n>, when<kw_goal, goal_n>, when<kw_module, module_n>> {};
struct network_n : p::seq<tok<kw_network>, p::must<tok<ident_n>>, p::must<sym<'{'>>,
                          p::star<p::not_at<p::one<'}'>>, recovering<p::must<member>>>, p::must<sym<'}'>>> {};

struct import_n : p::seq<tok<kw_import>, p::must<tok<string_n>>, semi> {};
struct item : p::sor<when<kw_import, import_n>, when<kw_proposition, proposition_n>,
                     when<kw_resource, resource_n>, when<kw_network, network_n>> {};
struct file : p::seq<sep,
                     p::star<p::not_at<p::eof>,
                             p::sor<p::try_catch<p::must<item>>, recover_statement, recover_brace>>,
                     p::eof> {};

}  // namespace csf::dsl::grammar
