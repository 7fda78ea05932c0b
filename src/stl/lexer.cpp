#include "stl/lexer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "stl/text.hpp"

namespace cbfstl::stl::internal {
namespace {

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool tokenize(std::string_view source, std::vector<Token>& tokens, LexError& error) {
  tokens.clear();
  std::size_t pos = 0;
  int line = 1;
  std::size_t line_start = 0;
  const auto range = [&](std::size_t start, std::size_t length) {
    return SourceRange{line, static_cast<int>(start - line_start) + 1, start, length};
  };
  while (pos < source.size()) {
    const char c = source[pos];
    if (c == '\n') {
      ++pos;
      ++line;
      line_start = pos;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++pos;
      continue;
    }
    if (c == '#') {
      while (pos < source.size() && source[pos] != '\n') ++pos;
      continue;
    }
    const std::size_t start = pos;
    Token token;
    if (is_digit(c) || (c == '.' && pos + 1 < source.size() && is_digit(source[pos + 1]))) {
      while (pos < source.size() && is_digit(source[pos])) ++pos;
      if (pos < source.size() && source[pos] == '.') {
        ++pos;
        while (pos < source.size() && is_digit(source[pos])) ++pos;
      }
      if (pos < source.size() && (source[pos] == 'e' || source[pos] == 'E')) {
        std::size_t exponent = pos + 1;
        if (exponent < source.size() && (source[exponent] == '+' || source[exponent] == '-')) {
          ++exponent;
        }
        if (exponent < source.size() && is_digit(source[exponent])) {
          pos = exponent;
          while (pos < source.size() && is_digit(source[pos])) ++pos;
        } else {
          error = {range(start, exponent - start),
                   "malformed number '" + std::string(source.substr(start, exponent - start)) +
                       "': expected digits after the exponent"};
          return false;
        }
      }
      if (pos < source.size() && (is_alpha(source[pos]) || source[pos] == '.')) {
        std::size_t end = pos;
        while (end < source.size() &&
               (is_alpha(source[end]) || is_digit(source[end]) || source[end] == '.')) {
          ++end;
        }
        // A unit right after a number (RTAMT's `[0:5s]`) is a separate identifier token.
        const std::string_view suffix = source.substr(pos, end - pos);
        if (!(suffix == "s" || suffix == "ms" || suffix == "us" || suffix == "ns")) {
          error = {range(start, end - start),
                   "malformed number '" + std::string(source.substr(start, end - start)) + "'"};
          return false;
        }
      }
      token.kind = TokenKind::kNumber;
      token.text = source.substr(start, pos - start);
      const auto result =
          std::from_chars(token.text.data(), token.text.data() + token.text.size(), token.number);
      if (result.ec != std::errc() || !std::isfinite(token.number)) {
        error = {range(start, pos - start),
                 "number '" + std::string(token.text) + "' is out of range"};
        return false;
      }
    } else if (is_alpha(c)) {
      while (true) {
        while (pos < source.size() && (is_alpha(source[pos]) || is_digit(source[pos]))) ++pos;
        // `robot.x`: a dot followed by a letter continues the name.
        if (pos + 1 < source.size() && source[pos] == '.' && is_alpha(source[pos + 1])) {
          ++pos;
          continue;
        }
        break;
      }
      token.kind = TokenKind::kIdentifier;
      token.text = source.substr(start, pos - start);
    } else {
      const auto next = [&](std::size_t k) {
        return pos + k < source.size() ? source[pos + k] : '\0';
      };
      std::size_t length = 1;
      switch (c) {
        case '(':
          token.kind = TokenKind::kLeftParen;
          break;
        case ')':
          token.kind = TokenKind::kRightParen;
          break;
        case '[':
          token.kind = TokenKind::kLeftBracket;
          break;
        case ']':
          token.kind = TokenKind::kRightBracket;
          break;
        case ',':
          token.kind = TokenKind::kComma;
          break;
        case ':':
          token.kind = TokenKind::kColon;
          break;
        case ';':
          token.kind = TokenKind::kSemicolon;
          break;
        case '+':
          token.kind = TokenKind::kPlus;
          break;
        case '-':
          if (next(1) == '>') {
            token.kind = TokenKind::kArrow;
            length = 2;
          } else {
            token.kind = TokenKind::kMinus;
          }
          break;
        case '*':
          token.kind = TokenKind::kStar;
          break;
        case '/':
          token.kind = TokenKind::kSlash;
          break;
        case '<':
          token.kind = next(1) == '=' ? TokenKind::kLessEqual : TokenKind::kLess;
          length = next(1) == '=' ? 2 : 1;
          break;
        case '>':
          token.kind = next(1) == '=' ? TokenKind::kGreaterEqual : TokenKind::kGreater;
          length = next(1) == '=' ? 2 : 1;
          break;
        case '=':
          token.kind = next(1) == '=' ? TokenKind::kEqual : TokenKind::kAssign;
          length = next(1) == '=' ? 2 : 1;
          break;
        case '!':
          if (next(1) == '=') {
            token.kind = TokenKind::kNotEqual;
            length = next(2) == '=' ? 3 : 2;
          } else {
            token.kind = TokenKind::kBang;
          }
          break;
        case '&':
          token.kind = TokenKind::kAnd;
          length = next(1) == '&' ? 2 : 1;
          break;
        case '|':
          token.kind = TokenKind::kOr;
          length = next(1) == '|' ? 2 : 1;
          break;
        default: {
          const auto byte = static_cast<unsigned char>(c);
          std::string shown;
          if (byte >= 0x20 && byte < 0x7f) {
            shown = std::string("'") + c + "'";
          } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", byte);
            shown = std::string("byte ") + hex;
          }
          error = {range(start, 1), "unexpected character " + shown};
          return false;
        }
      }
      pos += length;
      token.text = source.substr(start, length);
    }
    token.where = range(start, pos - start);
    tokens.push_back(token);
  }
  Token end;
  end.kind = TokenKind::kEnd;
  end.where = SourceRange{line, static_cast<int>(pos - line_start) + 1, pos, 0};
  tokens.push_back(end);
  return true;
}

std::string describe(const Token& token) {
  if (token.kind == TokenKind::kEnd) return "end of input";
  return concat({"'", token.text, "'"});
}

}  // namespace cbfstl::stl::internal
