#pragma once
/// \file
/// Where a node of a specification came from, kept on every AST node so that later passes
/// (binding to a trace, compiling into a barrier) can point at the offending text.

#include <cstddef>

namespace cbfstl::stl {

/// A span of specification text. Lines and columns are 1-based; columns count bytes.
struct SourceRange {
  int line = 0;            ///< 1-based line of the first character (0 = synthesised node)
  int column = 0;          ///< 1-based byte column of the first character
  std::size_t offset = 0;  ///< byte offset of the first character in the source
  std::size_t length = 0;  ///< length in bytes
};

}  // namespace cbfstl::stl
