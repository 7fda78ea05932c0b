// The umbrella header includes what its comment says it covers: every public header of the
// control core (model, qp, cbf, control) and of stl, the spec barrier adapter, and no header
// of a module that needs more than Eigen (io, report, video).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path kInclude = fs::path(CBFSTL_SOURCE_DIR) / "include";

std::string umbrella_text() {
  std::ifstream in(kInclude / "cbfstl" / "cbfstl.hpp");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool includes(const std::string& text, const std::string& header) {
  return text.find("#include \"" + header + "\"") != std::string::npos;
}

TEST(UmbrellaHeader, IncludesEveryHeaderOfTheModulesItCovers) {
  const std::string text = umbrella_text();
  ASSERT_FALSE(text.empty()) << "cannot read include/cbfstl/cbfstl.hpp";
  int checked = 0;
  for (const char* module : {"model", "qp", "cbf", "control", "stl"}) {
    for (const auto& entry : fs::directory_iterator(kInclude / "cbfstl" / module)) {
      const std::string header = fs::relative(entry.path(), kInclude).generic_string();
      EXPECT_TRUE(includes(text, header)) << "cbfstl.hpp does not include " << header;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
  EXPECT_TRUE(includes(text, "cbfstl/sim/spec_barrier.hpp"));
  EXPECT_TRUE(includes(text, "cbfstl/error.hpp"));
  EXPECT_TRUE(includes(text, "cbfstl/version.hpp"));
}

TEST(UmbrellaHeader, LeavesOutTheModulesBeyondEigen) {
  const std::string text = umbrella_text();
  for (const char* module : {"io", "report", "video"}) {
    EXPECT_EQ(text.find(std::string("#include \"cbfstl/") + module + "/"), std::string::npos)
        << module;
  }
}

}  // namespace
