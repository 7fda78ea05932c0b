#include "cbfstl/stl/parser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "common/number_format.hpp"
#include "stl/lexer.hpp"
#include "stl/suggest.hpp"

namespace cbfstl::stl {

std::string_view Specification::text_of(const SourceRange& where) const noexcept {
  if (where.line == 0 || where.offset > source.size()) return {};
  return std::string_view(source).substr(where.offset, where.length);
}

std::string Specification::message_at(const SourceRange& where, std::string_view message) const {
  return format_source_message(source, source_name, where, message, first_line, first_column);
}

std::string format_source_message(std::string_view source, std::string_view source_name,
                                  const SourceRange& where, std::string_view message,
                                  int first_line, int first_column) {
  // A synthesised node (line 0) has no place in the file either.
  const int file_line = where.line == 0 ? 0 : where.line + first_line - 1;
  const int file_column = where.line == 0 ? where.column : where.column + first_column - 1;
  std::string out = std::string(source_name) + ":" + std::to_string(file_line) + ":" +
                    std::to_string(file_column) + ": " + std::string(message);
  if (where.line == 0 || where.offset > source.size()) return out;
  const std::size_t line_begin = where.offset - static_cast<std::size_t>(where.column - 1);
  std::size_t line_end = source.find('\n', line_begin);
  if (line_end == std::string_view::npos) line_end = source.size();
  std::string line(source.substr(line_begin, line_end - line_begin));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::string marker;
  for (std::size_t i = line_begin; i < where.offset; ++i) marker += source[i] == '\t' ? '\t' : ' ';
  const std::size_t available = line_end > where.offset ? line_end - where.offset : 0;
  const std::size_t underline = std::max<std::size_t>(1, std::min(where.length, available));
  marker += '^';
  marker += std::string(underline - 1, '~');
  return out + "\n  " + line + "\n  " + marker;
}

namespace {

using internal::Token;
using internal::TokenKind;

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<std::string> kFunctions = {"abs", "sqrt", "min", "max", "norm", "dist", "in"};
const std::vector<std::string> kOperatorWords = {
    "always", "eventually", "until",   "historically", "once",  "since", "not",
    "and",    "or",         "implies", "true",         "false", "let"};
const std::vector<std::string> kUnsupportedRtamt = {"next", "prev", "rise",  "fall",
                                                    "xor",  "iff",  "unless"};

bool is_keyword(std::string_view w) {
  static const std::vector<std::string> words = {
      "always",  "eventually", "until", "historically", "once", "since", "not", "and", "or",
      "implies", "true",       "false", "let",          "inf",  "G",     "F",   "U",   "H",
      "O",       "S"};
  return std::find(words.begin(), words.end(), w) != words.end();
}

// Node count and height of a subtree: both are bounded so that hostile input cannot
// exhaust memory or the stack of the recursive passes over the tree.
struct Size {
  std::size_t nodes = 1;
  int height = 1;
};

// A parsed piece: numeric expression or formula (the grammar is one, as in RTAMT; the
// types are checked as the pieces are combined).
struct Term {
  bool is_formula = false;
  Expression expression;
  Formula formula;
  Size size;
  SourceRange where;
};

struct Definition {
  Term term;
  SourceRange where;
};

class Parser {
 public:
  Parser(std::string_view source, const Vocabulary& vocabulary, std::string_view name,
         int first_line, int first_column)
      : source_(source),
        vocabulary_(vocabulary),
        name_(name),
        first_line_(first_line),
        first_column_(first_column) {}

  Formula run() {
    internal::LexError lex_error;
    if (!internal::tokenize(source_, tokens_, lex_error)) fail(lex_error.where, lex_error.message);
    while (is_word("let")) parse_let();
    if (peek().kind == TokenKind::kEnd) {
      fail(peek().where, definitions_.empty() ? "specification is empty: expected a formula"
                                              : "expected a formula after the 'let' definitions");
    }
    Term term = parse_implies();
    if (peek().kind == TokenKind::kSemicolon) advance();
    if (peek().kind != TokenKind::kEnd) {
      check_misspelled_operator();
      std::string hint;
      if (starts_term(peek())) hint = " (missing an operator such as 'and' before it?)";
      if (peek().kind == TokenKind::kRightParen) hint = " (unbalanced parentheses)";
      fail(peek().where,
           "expected end of specification after the formula, found " + describe(peek()) + hint);
    }
    return to_formula(std::move(term));
  }

 private:
  // ---- tokens -----------------------------------------------------------------------
  const Token& peek(std::size_t k = 0) const {
    return tokens_[std::min(pos_ + k, tokens_.size() - 1)];
  }
  const Token& advance() {
    const Token& t = tokens_[pos_];
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool is_word(std::string_view w, std::size_t k = 0) const {
    return peek(k).kind == TokenKind::kIdentifier && peek(k).text == w;
  }
  bool is_any_word(std::initializer_list<std::string_view> words) const {
    for (auto w : words) {
      if (is_word(w)) return true;
    }
    return false;
  }
  bool starts_term(const Token& t) const {
    return t.kind == TokenKind::kNumber || t.kind == TokenKind::kIdentifier ||
           t.kind == TokenKind::kLeftParen;
  }
  const Token& expect(TokenKind kind, const std::string& what) {
    if (peek().kind != kind) fail(peek().where, "expected " + what + ", found " + describe(peek()));
    return advance();
  }

  // The range from token `first` to the last consumed token.
  SourceRange span_from(std::size_t first) const {
    const SourceRange& a = tokens_[first].where;
    const SourceRange& b = tokens_[pos_ > first ? pos_ - 1 : first].where;
    SourceRange r = a;
    r.length = b.offset + b.length > a.offset ? b.offset + b.length - a.offset : a.length;
    return r;
  }

  // `alwys x > 0` reads as the signal `alwys` followed by a stray term: when a term
  // follows a name that is close to an operator word, blame the name.
  void check_misspelled_operator() const {
    if (pos_ == 0 || !starts_term(peek())) return;
    const Token& previous = tokens_[pos_ - 1];
    if (previous.kind != TokenKind::kIdentifier) return;
    const std::string hint = internal::did_you_mean(previous.text, kOperatorWords);
    if (!hint.empty()) {
      fail(previous.where, "unknown operator '" + std::string(previous.text) + "'" + hint);
    }
  }

  // LINE:COL of `where` in the file the text came from.
  [[nodiscard]] std::string position(const SourceRange& where) const {
    return std::to_string(where.line + first_line_ - 1) + ":" +
           std::to_string(where.column + first_column_ - 1);
  }

  [[noreturn]] void fail(const SourceRange& where, const std::string& message) const {
    throw SpecError(
        format_source_message(source_, name_, where, message, first_line_, first_column_),
        where.line + first_line_ - 1, where.column + first_column_ - 1);
  }

  // ---- guards -------------------------------------------------------------------------
  struct DepthGuard {
    explicit DepthGuard(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxNestingDepth) {
        parser.fail(parser.peek().where, "specification nested too deeply (more than " +
                                             std::to_string(kMaxNestingDepth) + " levels)");
      }
    }
    ~DepthGuard() { --parser.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    Parser& parser;
  };

  Size checked(Size size, const SourceRange& where) const {
    if (size.nodes > kMaxFormulaNodes) {
      fail(where, "specification too large: more than " + std::to_string(kMaxFormulaNodes) +
                      " nodes after expanding 'let' definitions");
    }
    if (size.height > kMaxTreeHeight) {
      fail(where,
           "specification nested too deeply: tree height above " + std::to_string(kMaxTreeHeight));
    }
    return size;
  }
  // The size of a node over the given operand sizes.
  Size grow(std::initializer_list<Size> parts, const SourceRange& where) const {
    Size size{1, 1};
    for (const Size& part : parts) {
      size.nodes += part.nodes;
      size.height = std::max(size.height, part.height + 1);
    }
    return checked(size, where);
  }

  // ---- term conversions ---------------------------------------------------------------
  static Formula to_formula(Term t) {
    if (t.is_formula) return std::move(t.formula);
    Formula f;
    f.op = FormulaOp::kValue;
    f.where = t.where;
    f.operands.push_back(std::move(t.expression));
    return f;
  }

  Expression to_expression(Term t, const std::string& role) const {
    if (t.is_formula) {
      fail(t.where, role + " must be a numeric expression, but this is a formula");
    }
    return std::move(t.expression);
  }

  static Term expression_term(Expression e, Size size) {
    Term t;
    t.where = e.where;
    t.expression = std::move(e);
    t.size = size;
    return t;
  }

  static Term formula_term(Formula f, Size size) {
    Term t;
    t.is_formula = true;
    t.where = f.where;
    t.formula = std::move(f);
    t.size = size;
    return t;
  }

  // ---- definitions --------------------------------------------------------------------
  void parse_let() {
    const Token& let = advance();
    const Token& name = peek();
    if (name.kind != TokenKind::kIdentifier) {
      fail(name.where, "expected a name after 'let', found " + describe(name));
    }
    const std::string id(name.text);
    if (id.find('.') != std::string::npos) {
      fail(name.where, "'let' name '" + id + "' must not contain '.'");
    }
    if (is_keyword(id)) fail(name.where, "'" + id + "' is a keyword and cannot be defined");
    if (vocabulary_.find_place(id) || vocabulary_.find_region(id) || vocabulary_.is_entity(id)) {
      fail(name.where, "'" + id + "' is already a name of the scenario vocabulary");
    }
    if (const auto it = definitions_.find(id); it != definitions_.end()) {
      fail(name.where, "'" + id + "' is already defined at " + position(it->second.where));
    }
    advance();
    expect(TokenKind::kAssign, "'=' after 'let " + id + "'");
    if (peek().kind == TokenKind::kEnd || peek().kind == TokenKind::kSemicolon) {
      fail(peek().where,
           "expected an expression or formula after 'let " + id + " =', found " + describe(peek()));
    }
    Term value = parse_implies();
    if (peek().kind != TokenKind::kSemicolon) {
      fail(peek().where, "expected ';' to end the definition of '" + id + "' (started at " +
                             position(let.where) + "), found " + describe(peek()));
    }
    advance();
    definitions_.emplace(id, Definition{std::move(value), name.where});
  }

  // ---- formulas -----------------------------------------------------------------------
  // `a -> b -> c` is `(a -> b) -> c`: left-associative, as in RTAMT's grammar (a
  // left-recursive ANTLR rule without a right-associativity option).
  Term parse_implies() {
    DepthGuard guard(*this);
    const std::size_t first = pos_;
    Term lhs = parse_or();
    while (peek().kind == TokenKind::kArrow || is_word("implies")) {
      const Token op = advance();
      require_operand(op);
      Term rhs = parse_or();
      Formula f;
      f.op = FormulaOp::kImplies;
      const Size size = grow({lhs.size, rhs.size}, op.where);
      f.children.push_back(to_formula(std::move(lhs)));
      f.children.push_back(to_formula(std::move(rhs)));
      f.where = span_from(first);
      lhs = formula_term(std::move(f), size);
    }
    check_unsupported_binary();
    return lhs;
  }

  // RTAMT's binary operators that cbfstl leaves out, met where a binary operator may
  // follow a formula: say what to write instead.
  void check_unsupported_binary() const {
    if (peek().kind != TokenKind::kIdentifier) return;
    const std::string_view w = peek().text;
    std::string instead;
    if (w == "xor") instead = "(a and not b) or (not a and b)";
    if (w == "iff") instead = "(a -> b) and (b -> a)";
    if (w == "unless") instead = "(a until b) or always a";
    if (instead.empty()) return;
    fail(peek().where, "the RTAMT operator 'a " + std::string(w) + " b' is not supported; write " +
                           instead + " instead");
  }

  Term parse_or() { return parse_nary(FormulaOp::kOr); }
  Term parse_and() { return parse_nary(FormulaOp::kAnd); }

  bool at_nary_operator(FormulaOp op) const {
    return op == FormulaOp::kOr ? (peek().kind == TokenKind::kOr || is_word("or"))
                                : (peek().kind == TokenKind::kAnd || is_word("and"));
  }

  Term parse_nary(FormulaOp op) {
    const std::size_t first = pos_;
    const auto next_level = [&] { return op == FormulaOp::kOr ? parse_and() : parse_until(); };
    Term lhs = next_level();
    if (!at_nary_operator(op)) return lhs;
    Formula f;
    f.op = op;
    Size size = grow({lhs.size}, lhs.where);
    f.children.push_back(to_formula(std::move(lhs)));
    while (at_nary_operator(op)) {
      const Token o = advance();
      require_operand(o);
      Term rhs = next_level();
      size = checked({size.nodes + rhs.size.nodes, std::max(size.height, rhs.size.height + 1)},
                     o.where);
      f.children.push_back(to_formula(std::move(rhs)));
    }
    f.where = span_from(first);
    return formula_term(std::move(f), size);
  }

  // `a until b until c` is `(a until b) until c` (likewise since, and the two mixed):
  // left-associative, as in RTAMT.
  Term parse_until() {
    DepthGuard guard(*this);
    const std::size_t first = pos_;
    Term lhs = parse_unary();
    while (true) {
      const bool until = is_word("until") || is_word("U");
      const bool since = is_word("since") || is_word("S");
      if (!until && !since) return lhs;
      const Token op = advance();
      Formula f;
      f.op = until ? FormulaOp::kUntil : FormulaOp::kSince;
      f.interval = parse_optional_interval(op);
      require_operand(op);
      Term rhs = parse_unary();
      const Size size = grow({lhs.size, rhs.size}, op.where);
      f.children.push_back(to_formula(std::move(lhs)));
      f.children.push_back(to_formula(std::move(rhs)));
      f.where = span_from(first);
      lhs = formula_term(std::move(f), size);
    }
  }

  std::optional<FormulaOp> unary_temporal() const {
    if (is_any_word({"always", "G"})) return FormulaOp::kAlways;
    if (is_any_word({"eventually", "F"})) return FormulaOp::kEventually;
    if (is_any_word({"historically", "H"})) return FormulaOp::kHistorically;
    if (is_any_word({"once", "O"})) return FormulaOp::kOnce;
    return std::nullopt;
  }

  Term parse_unary() {
    DepthGuard guard(*this);
    const std::size_t first = pos_;
    if (peek().kind == TokenKind::kBang || is_word("not")) {
      const Token op = advance();
      require_operand(op);
      Term operand = parse_unary();
      Formula f;
      f.op = FormulaOp::kNot;
      const Size size = grow({operand.size}, op.where);
      f.children.push_back(to_formula(std::move(operand)));
      f.where = span_from(first);
      return formula_term(std::move(f), size);
    }
    if (const auto temporal = unary_temporal()) {
      const Token op = advance();
      Formula f;
      f.op = *temporal;
      f.interval = parse_optional_interval(op);
      require_operand(op);
      Term operand = parse_unary();
      const Size size = grow({operand.size}, op.where);
      f.children.push_back(to_formula(std::move(operand)));
      f.where = span_from(first);
      return formula_term(std::move(f), size);
    }
    return parse_comparison();
  }

  void require_operand(const Token& op) const {
    const Token& t = peek();
    const bool missing = t.kind == TokenKind::kEnd || t.kind == TokenKind::kRightParen ||
                         t.kind == TokenKind::kSemicolon || t.kind == TokenKind::kComma ||
                         t.kind == TokenKind::kRightBracket || is_word("and") || is_word("or") ||
                         is_word("implies") || t.kind == TokenKind::kAnd ||
                         t.kind == TokenKind::kOr || t.kind == TokenKind::kArrow;
    if (missing) {
      fail(t.where, "expected an operand after " + describe(op) + ", found " + describe(t));
    }
  }

  // ---- time intervals -----------------------------------------------------------------
  TimeInterval parse_optional_interval(const Token& op) {
    TimeInterval interval;
    if (peek().kind != TokenKind::kLeftBracket) return interval;
    const std::size_t first = pos_;
    advance();
    interval.lower = parse_time_bound(op, false, "'['");
    if (peek().kind != TokenKind::kComma && peek().kind != TokenKind::kColon) {
      fail(peek().where, "expected ',' or ':' between the time bounds of " + describe(op) +
                             ", found " + describe(peek()));
    }
    const Token separator = advance();
    interval.upper = parse_time_bound(op, true, describe(separator));
    if (peek().kind != TokenKind::kRightBracket) {
      fail(peek().where, "expected ']' after the time bound, found " + describe(peek()));
    }
    advance();
    if (interval.lower > interval.upper) {
      fail(span_from(first), "time interval of " + describe(op) + " is empty: lower bound " +
                                 cbfstl::internal::format_value(interval.lower) +
                                 " > upper bound " +
                                 cbfstl::internal::format_value(interval.upper));
    }
    return interval;
  }

  double parse_time_bound(const Token& op, bool upper, const std::string& after) {
    if (upper && is_word("inf")) {
      advance();
      return kInf;
    }
    if (peek().kind != TokenKind::kNumber) {
      std::string hint;
      if (peek().kind == TokenKind::kMinus) hint = "; time bounds must be >= 0";
      fail(peek().where, "expected a time bound (seconds, a number >= 0" +
                             std::string(upper ? ", or inf" : "") + ") after " + after +
                             " in the interval of " + describe(op) + ", found " + describe(peek()) +
                             hint);
    }
    double value = advance().number;
    if (peek().kind == TokenKind::kIdentifier) {
      const std::string_view unit = peek().text;
      double scale = 0.0;
      if (unit == "s") scale = 1.0;
      if (unit == "ms") scale = 1e-3;
      if (unit == "us") scale = 1e-6;
      if (unit == "ns") scale = 1e-9;
      if (scale != 0.0) {
        advance();
        value *= scale;
      }
    }
    return value;
  }

  // ---- numeric expressions ------------------------------------------------------------
  std::optional<Comparison> comparison_operator() const {
    switch (peek().kind) {
      case TokenKind::kLess:
        return Comparison::kLess;
      case TokenKind::kLessEqual:
        return Comparison::kLessEqual;
      case TokenKind::kGreater:
        return Comparison::kGreater;
      case TokenKind::kGreaterEqual:
        return Comparison::kGreaterEqual;
      case TokenKind::kEqual:
        return Comparison::kEqual;
      case TokenKind::kNotEqual:
        return Comparison::kNotEqual;
      default:
        return std::nullopt;
    }
  }

  Term parse_comparison() {
    const std::size_t first = pos_;
    Term lhs = parse_additive();
    const auto cmp = comparison_operator();
    if (!cmp) return lhs;
    const Token op = advance();
    const Size lhs_size = lhs.size;
    Expression a = to_expression(std::move(lhs), "the left operand of " + describe(op));
    Term rhs_term = parse_additive();
    const Size size = grow({lhs_size, rhs_term.size}, op.where);
    Expression b = to_expression(std::move(rhs_term), "the right operand of " + describe(op));
    if (comparison_operator()) {
      fail(peek().where, "comparisons cannot be chained; combine them with 'and'");
    }
    Formula f;
    f.op = FormulaOp::kCompare;
    f.comparison = *cmp;
    f.operands.push_back(std::move(a));
    f.operands.push_back(std::move(b));
    f.where = span_from(first);
    return formula_term(std::move(f), size);
  }

  Term parse_additive() {
    const std::size_t first = pos_;
    Term lhs = parse_multiplicative();
    while (peek().kind == TokenKind::kPlus || peek().kind == TokenKind::kMinus) {
      const Token op = advance();
      const ExprOp kind = op.kind == TokenKind::kPlus ? ExprOp::kAdd : ExprOp::kSubtract;
      lhs = combine(kind, op, std::move(lhs), parse_multiplicative(), first);
    }
    return lhs;
  }

  Term parse_multiplicative() {
    const std::size_t first = pos_;
    Term lhs = parse_sign();
    while (peek().kind == TokenKind::kStar || peek().kind == TokenKind::kSlash) {
      const Token op = advance();
      const ExprOp kind = op.kind == TokenKind::kStar ? ExprOp::kMultiply : ExprOp::kDivide;
      lhs = combine(kind, op, std::move(lhs), parse_sign(), first);
    }
    return lhs;
  }

  Term combine(ExprOp kind, const Token& op, Term lhs, Term rhs, std::size_t first) {
    const Size size = grow({lhs.size, rhs.size}, op.where);
    Expression a = to_expression(std::move(lhs), "the left operand of " + describe(op));
    Expression b = to_expression(std::move(rhs), "the right operand of " + describe(op));
    return expression_term(Expression::binary(kind, std::move(a), std::move(b), span_from(first)),
                           size);
  }

  Term parse_sign() {
    DepthGuard guard(*this);
    const std::size_t first = pos_;
    if (peek().kind == TokenKind::kMinus || peek().kind == TokenKind::kPlus) {
      const Token op = advance();
      // Only a literal right after the sign folds into a negative constant, so that
      // `-(2)` stays a negation and to_string() round-trips.
      const bool literal = peek().kind == TokenKind::kNumber || is_word("inf");
      Term operand = parse_sign();
      const Size operand_size = operand.size;
      Expression e = to_expression(std::move(operand), "the operand of unary " + describe(op));
      if (op.kind == TokenKind::kPlus) return expression_term(std::move(e), operand_size);
      if (literal && e.op == ExprOp::kConstant) {
        // A negative literal is one constant, so `-2` and a constant -2 print alike.
        e.value = -e.value;
        e.where = span_from(first);
        return expression_term(std::move(e), operand_size);
      }
      return expression_term(Expression::unary(ExprOp::kNegate, std::move(e), span_from(first)),
                             grow({operand_size}, op.where));
    }
    return parse_primary();
  }

  Term parse_primary() {
    const std::size_t first = pos_;
    const Token& t = peek();
    switch (t.kind) {
      case TokenKind::kNumber:
        advance();
        return expression_term(Expression::constant(t.number, t.where), Size{});
      case TokenKind::kLeftParen: {
        advance();
        if (peek().kind == TokenKind::kRightParen) {
          fail(peek().where, "expected an expression or formula inside '()', found ')'");
        }
        Term inner = parse_implies();
        if (peek().kind != TokenKind::kRightParen) {
          check_misspelled_operator();
          fail(peek().where, "expected ')' to close the '(' at " + position(t.where) + ", found " +
                                 describe(peek()));
        }
        advance();
        return inner;
      }
      case TokenKind::kIdentifier:
        return parse_name(first);
      default:
        fail(t.where, "expected an expression or formula, found " + describe(t));
    }
  }

  Term parse_name(std::size_t first) {
    const Token t = advance();
    const std::string id(t.text);
    if (id == "true" || id == "false") {
      Formula f;
      f.op = id == "true" ? FormulaOp::kTrue : FormulaOp::kFalse;
      f.where = t.where;
      return formula_term(std::move(f), Size{});
    }
    if (id == "inf") return expression_term(Expression::constant(kInf, t.where), Size{});
    if (std::find(kUnsupportedRtamt.begin(), kUnsupportedRtamt.end(), id) !=
        kUnsupportedRtamt.end()) {
      fail(t.where, "the RTAMT operator '" + id + "' is not supported (see docs/specification.md)");
    }
    if (is_keyword(id)) fail(t.where, "expected an expression or formula, found '" + id + "'");
    if (peek().kind == TokenKind::kLeftParen) return parse_call(t, first);
    if (peek().kind == TokenKind::kLeftBracket) {
      fail(t.where,
           "unknown temporal operator '" + id + "'" + internal::did_you_mean(id, kOperatorWords));
    }
    if (const auto it = definitions_.find(id); it != definitions_.end()) {
      Term copy = it->second.term;
      checked(copy.size, t.where);
      return copy;
    }
    const std::size_t dot = id.find('.');
    const std::string head = id.substr(0, dot);
    if (const Place* place = vocabulary_.find_place(head)) {
      if (dot == std::string::npos) {
        fail(t.where, "'" + id + "' is a place (a point); use " + id + ".x, " + id +
                          ".y or dist(robot, " + id + ")");
      }
      const std::string field = id.substr(dot + 1);
      if (field == "x")
        return expression_term(Expression::constant(place->position.x(), t.where), Size{});
      if (field == "y")
        return expression_term(Expression::constant(place->position.y(), t.where), Size{});
      if (field == "heading" && place->heading) {
        return expression_term(Expression::constant(*place->heading, t.where), Size{});
      }
      fail(t.where, "place '" + head + "' has no field '" + field + "'; its fields are x, y" +
                        std::string(place->heading ? ", heading" : ""));
    }
    if (vocabulary_.find_region(head)) {
      fail(t.where,
           "'" + head + "' is a region; use in(robot, " + head + ") for the signed distance to it");
    }
    if (vocabulary_.is_entity(id)) {
      fail(t.where, "'" + id + "' is an entity (a point); use " + id + ".x, " + id + ".y or dist(" +
                        id + ", ...)");
    }
    if (!vocabulary_.accepts_signal(id)) {
      std::vector<std::string> candidates = vocabulary_.known_names();
      for (const auto& [name, definition] : definitions_) candidates.push_back(name);
      fail(t.where, "unknown signal '" + id + "'" + internal::did_you_mean(id, candidates));
    }
    return expression_term(Expression::signal(id, t.where), Size{});
  }

  // A point argument of dist()/in(): a place (constants) or an entity (its x/y columns).
  std::pair<Expression, Expression> parse_point(const Token& function, int index) {
    const Token& t = peek();
    const std::string what =
        "argument " + std::to_string(index) + " of " + std::string(function.text) + "()";
    if (t.kind != TokenKind::kIdentifier) {
      fail(t.where, "expected a place or an entity as " + what + ", found " + describe(t));
    }
    const std::string id(t.text);
    advance();
    if (const Place* place = vocabulary_.find_place(id)) {
      return {Expression::constant(place->position.x(), t.where),
              Expression::constant(place->position.y(), t.where)};
    }
    if (vocabulary_.is_entity(id)) {
      return {Expression::signal(id + ".x", t.where), Expression::signal(id + ".y", t.where)};
    }
    std::string message = "'" + id + "' is not a place or an entity (" + what + ")";
    if (vocabulary_.find_region(id)) message += "; for a region use in(point, " + id + ")";
    fail(t.where, message + internal::did_you_mean(id, vocabulary_.point_names()));
  }

  Term parse_call(const Token& function, std::size_t first) {
    const std::string id(function.text);
    if (std::find(kFunctions.begin(), kFunctions.end(), id) == kFunctions.end()) {
      fail(function.where, "unknown function '" + id + "'" +
                               internal::did_you_mean(id, kFunctions) +
                               " (functions: abs, sqrt, min, max, norm, dist, in)");
    }
    const Token open = advance();
    std::size_t nodes = 1;
    int height = 1;
    Expression e;
    if (id == "dist") {
      auto [ax, ay] = parse_point(function, 1);
      expect(TokenKind::kComma, "',' after the first argument of dist()");
      auto [bx, by] = parse_point(function, 2);
      e.op = ExprOp::kNorm;
      e.args.push_back(Expression::binary(ExprOp::kSubtract, std::move(ax), std::move(bx)));
      e.args.push_back(Expression::binary(ExprOp::kSubtract, std::move(ay), std::move(by)));
      nodes = 7;
      height = 3;
    } else if (id == "in") {
      e.op = ExprOp::kRegion;
      const bool point_form = peek().kind == TokenKind::kIdentifier &&
                              peek(1).kind == TokenKind::kComma &&
                              (vocabulary_.find_place(std::string(peek().text)) ||
                               vocabulary_.is_entity(std::string(peek().text)));
      if (point_form) {
        auto [x, y] = parse_point(function, 1);
        e.args.push_back(std::move(x));
        e.args.push_back(std::move(y));
        expect(TokenKind::kComma, "',' after the point argument of in()");
      } else {
        for (int k = 0; k < 2; ++k) {
          Term arg = parse_implies();
          nodes += arg.size.nodes;
          height = std::max(height, arg.size.height + 1);
          checked({nodes, height}, function.where);
          e.args.push_back(
              to_expression(std::move(arg), "argument " + std::to_string(k + 1) + " of in()"));
          expect(TokenKind::kComma, "',' after argument " + std::to_string(k + 1) + " of in()");
        }
      }
      const Token& region = peek();
      if (region.kind != TokenKind::kIdentifier) {
        fail(region.where,
             "expected a region name as the last argument of in(), found " + describe(region));
      }
      const std::string name(region.text);
      const Region* r = vocabulary_.find_region(name);
      if (!r) {
        const auto regions = vocabulary_.region_names();
        fail(region.where, "unknown region '" + name + "'" +
                               (regions.empty() ? std::string("; the vocabulary defines no regions")
                                                : internal::did_you_mean(name, regions)));
      }
      advance();
      e.name = name;
      e.region = std::make_shared<const Region>(*r);
      nodes += 1;
    } else {
      e.op = id == "abs"    ? ExprOp::kAbs
             : id == "sqrt" ? ExprOp::kSqrt
             : id == "min"  ? ExprOp::kMin
             : id == "max"  ? ExprOp::kMax
                            : ExprOp::kNorm;
      if (peek().kind == TokenKind::kRightParen) {
        fail(peek().where, id + "() needs at least one argument");
      }
      while (true) {
        Term arg = parse_implies();
        nodes += arg.size.nodes;
        height = std::max(height, arg.size.height + 1);
        checked({nodes, height}, function.where);
        e.args.push_back(to_expression(
            std::move(arg), "argument " + std::to_string(e.args.size() + 1) + " of " + id + "()"));
        if (peek().kind != TokenKind::kComma) break;
        advance();
      }
      const bool single = e.op == ExprOp::kAbs || e.op == ExprOp::kSqrt;
      if (single && e.args.size() != 1) {
        fail(span_from(first),
             id + "() takes exactly one argument, got " + std::to_string(e.args.size()));
      }
    }
    if (peek().kind != TokenKind::kRightParen) {
      fail(peek().where, "expected ')' to close " + id + "( at " + position(open.where) +
                             ", found " + describe(peek()));
    }
    advance();
    e.where = span_from(first);
    return expression_term(std::move(e), checked({nodes, height}, function.where));
  }

  std::string_view source_;
  const Vocabulary& vocabulary_;
  std::string_view name_;
  int first_line_;
  int first_column_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::map<std::string, Definition> definitions_;
};

}  // namespace

Specification parse_specification(std::string_view text, const Vocabulary& vocabulary,
                                  const SourceOrigin& origin) {
  Specification spec;
  spec.source = std::string(text);
  spec.source_name = origin.name;
  spec.first_line = origin.line;
  spec.first_column = origin.column;
  Parser parser(spec.source, vocabulary, spec.source_name, spec.first_line, spec.first_column);
  spec.formula = parser.run();
  return spec;
}

Specification parse_specification(std::string_view text, const Vocabulary& vocabulary,
                                  std::string_view source_name) {
  return parse_specification(text, vocabulary, SourceOrigin{std::string(source_name), 1, 1});
}

Formula parse_formula(std::string_view text, const Vocabulary& vocabulary) {
  return parse_specification(text, vocabulary).formula;
}

}  // namespace cbfstl::stl
