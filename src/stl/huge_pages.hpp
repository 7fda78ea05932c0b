#pragma once
// Advising the kernel to back a large array with transparent huge pages. A trace column or
// monitor buffer of 10^6+ samples is megabytes touched once, and with 4 KB pages each first
// touch is a fault (about 10 us each on the development VM: 32 000 faults were a third of
// `cbfstl monitor` on a 4x10^6-row trace). Advice only: where it is unavailable or refused
// the pages are ordinary ones and nothing else changes.

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cbfstl::stl::internal {

/// Arrays smaller than this [bytes] are left alone: they fit in a few 4 KB pages.
inline constexpr std::size_t kHugePageAdviceMin = std::size_t{4} << 20;

/// Advises huge pages for the 2 MB-aligned pages inside [data, data + bytes).
inline void advise_huge_pages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (data == nullptr || bytes < kHugePageAdviceMin) return;
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (first + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (first + bytes) & ~(kHugePage - 1);
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace cbfstl::stl::internal
