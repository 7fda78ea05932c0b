// use_huge_page_heap (apps/cbfstl/huge_page_heap.hpp): after it, the heap has a region advised
// for transparent huge pages, and a run-sized buffer is carved from that region instead of a
// fresh mapping of its own.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "huge_page_heap.hpp"

namespace {

struct Mapping {
  std::uintptr_t begin = 0;
  std::uintptr_t end = 0;
  bool huge_page_advised = false;  // VmFlags has "hg" (MADV_HUGEPAGE)
};

std::vector<Mapping> mappings() {
  std::ifstream smaps("/proc/self/smaps");
  std::vector<Mapping> result;
  std::string line;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0;
    std::uintptr_t end = 0;
    char dash = 0;
    std::istringstream fields(line);
    if (fields >> std::hex >> begin >> dash >> end && dash == '-') {
      result.push_back({begin, end, false});
    } else if (line.rfind("VmFlags:", 0) == 0 && !result.empty()) {
      result.back().huge_page_advised = (line + " ").find(" hg ") != std::string::npos;
    }
  }
  return result;
}

bool transparent_huge_pages_available() {
  std::ifstream file("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(file, modes);
  return !modes.empty() && modes.find("[never]") == std::string::npos;
}

TEST(HugePageHeap, BigBuffersComeFromTheAdvisedHeap) {
  if (!cbfstl::app::kCanTuneHeap) {
    GTEST_SKIP() << "no glibc malloc to tune (a sanitizer's allocator or another C library)";
  }
  if (!transparent_huge_pages_available()) GTEST_SKIP() << "transparent huge pages are off";
  cbfstl::app::use_huge_page_heap();

  std::vector<Mapping> advised;
  for (const Mapping& m : mappings()) {
    if (m.huge_page_advised) advised.push_back(m);
  }
  ASSERT_FALSE(advised.empty()) << "no mapping is advised for huge pages";
  std::uintptr_t advised_bytes = 0;
  for (const Mapping& m : advised) advised_bytes += m.end - m.begin;
  EXPECT_GE(advised_bytes, std::uintptr_t{32} << 20);

  // An 8 MB buffer (a reference run's trace is about 5 MB) lies inside an advised mapping,
  // but for its first 2 MB at most (the advice starts at a huge-page boundary at or above the
  // heap's old top): without the tuning, glibc would give it a mapping of ordinary pages.
  std::vector<char> buffer(std::size_t{8} << 20, 1);
  const auto begin = reinterpret_cast<std::uintptr_t>(buffer.data()) + (std::uintptr_t{2} << 20);
  const auto end = begin + buffer.size();
  bool inside = false;
  for (const Mapping& m : advised) inside = inside || (m.begin <= begin && end <= m.end);
  EXPECT_TRUE(inside) << "the buffer's part at " << std::hex << begin << ".." << end
                      << " is not in an advised mapping";
}

}  // namespace
