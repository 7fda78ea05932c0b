#pragma once
// Tokens of the specification language.

#include <string>
#include <string_view>
#include <vector>

#include "cbfstl/stl/source_range.hpp"

namespace cbfstl::stl::internal {

enum class TokenKind {
  kNumber,      // 12, 1.5, .5, 2e-3
  kIdentifier,  // x, robot.x, always, G, ... (keywords are decided by the parser)
  kLeftParen,
  kRightParen,
  kLeftBracket,
  kRightBracket,
  kComma,
  kColon,
  kSemicolon,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kEqual,     // ==
  kNotEqual,  // !== or !=
  kAssign,    // =
  kBang,      // !
  kAnd,       // & or &&
  kOr,        // | or ||
  kArrow,     // ->
  kEnd,
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;
  double number = 0.0;  // kNumber
  SourceRange where;
};

/// A lexical error: position and message (the parser formats it).
struct LexError {
  SourceRange where;
  std::string message;
};

/// Splits `source` into tokens ending with kEnd; `#` starts a comment to the end of the
/// line. Returns false and fills `error` on a bad character or number.
bool tokenize(std::string_view source, std::vector<Token>& tokens, LexError& error);

/// Human-readable description of a token for "found ..." messages.
std::string describe(const Token& token);

}  // namespace cbfstl::stl::internal
