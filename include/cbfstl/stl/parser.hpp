#pragma once
/// \file
/// The specification language parser (grammar, precedence and names in
/// docs/specification.md). Accepts RTAMT's discrete-time STL text plus the navigation
/// vocabulary, `let` definitions and `#` comments.

#include <string>
#include <string_view>

#include "cbfstl/error.hpp"
#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/vocabulary.hpp"

namespace cbfstl::stl {

/// A parse error. what() is `NAME:LINE:COL: message`, then the offending source line with
/// the offending text underlined.
class SpecError : public Error {
 public:
  SpecError(const std::string& full_message, int line, int column)
      : Error(full_message), line_(line), column_(column) {}
  [[nodiscard]] int line() const noexcept { return line_; }
  [[nodiscard]] int column() const noexcept { return column_; }

 private:
  int line_;
  int column_;
};

/// Where a specification's text sits inside a larger file, so that messages name that
/// file's lines and columns: a scenario's `specification.text` block, for one. Line k of the
/// text is line `line + k - 1` of the file and starts at its column `column` (a YAML block
/// scalar strips the same indentation from every line).
struct SourceOrigin {
  std::string name = "spec";  ///< used in messages, e.g. `spec` or a file name
  int line = 1;               ///< the file line of the text's first line
  int column = 1;             ///< the file column where each line of the text starts
};

/// A parsed specification: the formula (let definitions substituted) and its source.
struct Specification {
  Formula formula;
  std::string source;       ///< the text that was parsed
  std::string source_name;  ///< used in messages, e.g. `spec` or a file name
  int first_line = 1;       ///< SourceOrigin::line: file line of the text's first line
  int first_column = 1;     ///< SourceOrigin::column: file column each text line starts at

  /// `NAME:LINE:COL: message` at `where` (in the file the text came from) with the source
  /// line and the range underlined: the form of every positioned specification error.
  [[nodiscard]] std::string message_at(const SourceRange& where, std::string_view message) const;

  /// The source text of a node's range (empty for synthesised nodes).
  [[nodiscard]] std::string_view text_of(const SourceRange& where) const noexcept;
};

/// Limits that keep hostile input from exhausting the stack or memory.
/// Recursion levels of the parser (each level of parentheses uses about four).
inline constexpr int kMaxNestingDepth = 400;
/// Height of the syntax tree after expanding `let` definitions.
inline constexpr int kMaxTreeHeight = 1000;
/// Nodes of the syntax tree after expanding `let` definitions.
inline constexpr std::size_t kMaxFormulaNodes = 200000;

/// Parses `text`. Throws SpecError (never anything else for any input).
[[nodiscard]] Specification parse_specification(std::string_view text,
                                                const Vocabulary& vocabulary = Vocabulary(),
                                                std::string_view source_name = "spec");

/// The same for a text found at `origin` in a larger file: every message, the parser's and
/// later ones (binding to a trace, compiling a barrier), names the file's line and column,
/// and SpecError::line()/column() are the file's.
[[nodiscard]] Specification parse_specification(std::string_view text, const Vocabulary& vocabulary,
                                                const SourceOrigin& origin);

/// Shorthand for parse_specification(text, vocabulary).formula.
[[nodiscard]] Formula parse_formula(std::string_view text,
                                    const Vocabulary& vocabulary = Vocabulary());

/// Formats a positioned message the way SpecError does (also used when binding to a trace);
/// `first_line` and `first_column` place the source in its file (SourceOrigin).
[[nodiscard]] std::string format_source_message(std::string_view source,
                                                std::string_view source_name,
                                                const SourceRange& where, std::string_view message,
                                                int first_line = 1, int first_column = 1);

}  // namespace cbfstl::stl
