// The version constant matches the CMake project version (single source of truth check).
#include "cbfstl/version.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

TEST(Version, MatchesTheCMakeProjectVersion) {
  std::ifstream in(std::string(CBFSTL_SOURCE_DIR) + "/CMakeLists.txt");
  ASSERT_TRUE(in) << "cannot read CMakeLists.txt";
  std::stringstream text;
  text << in.rdbuf();
  std::smatch match;
  const std::string s = text.str();
  ASSERT_TRUE(
      std::regex_search(s, match, std::regex(R"(project\(cbfstl VERSION (\d+)\.(\d+)\.(\d+))")));
  EXPECT_EQ(std::stoi(match[1]), cbfstl::kVersionMajor);
  EXPECT_EQ(std::stoi(match[2]), cbfstl::kVersionMinor);
  EXPECT_EQ(std::stoi(match[3]), cbfstl::kVersionPatch);
  EXPECT_EQ(cbfstl::kVersion,
            std::string(match[1]) + "." + std::string(match[2]) + "." + std::string(match[3]));
}
