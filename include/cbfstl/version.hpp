#pragma once
/// \file
/// The library version, kept equal to the CMake project version (checked by a test).

#include <string_view>

namespace cbfstl {

inline constexpr int kVersionMajor = 0;
inline constexpr int kVersionMinor = 1;
inline constexpr int kVersionPatch = 0;
inline constexpr std::string_view kVersion = "0.1.0";

}  // namespace cbfstl
