#include "huge_page_heap.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#if defined(CBFSTL_HUGE_PAGE_HEAP)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace cbfstl::app {

#if defined(CBFSTL_HUGE_PAGE_HEAP)
namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
// glibc's largest allowed mmap threshold on 64-bit systems; below it, big buffers come from
// the (advised) heap instead of fresh mappings of their own.
constexpr int kMmapThreshold = 32 << 20;
// How far the heap grows at once, and how much free top it may keep: one growth covers a
// reference run, and freed buffers are reused instead of returned and faulted in again.
constexpr int kTopPad = 64 << 20;
constexpr int kTrimThreshold = 256 << 20;

}  // namespace

void use_huge_page_heap() noexcept {
  // One arena: the CSV writer thread would otherwise allocate from a separate, unadvised
  // mapping.
  if (mallopt(M_ARENA_MAX, 1) == 0 || mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 0 ||
      mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 0 || mallopt(M_TOP_PAD, kTopPad) == 0) {
    return;
  }
  // Grow the heap now by one top pad, then advise it from the huge page the old top is in:
  // the next allocations start there, but not below the heap's own start (mallinfo2's arena
  // is what the heap has taken from sbrk so far).
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t heap_start = before - mallinfo2().arena;
  void* probe = std::malloc(std::size_t{1} << 20);
  if (probe == nullptr) return;
  std::free(probe);  // stays in the heap: below the trim threshold
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t begin =
      std::max(before & ~(kHugePage - 1), (heap_start + kHugePage - 1) & ~(kHugePage - 1));
  const std::uintptr_t end = after & ~(kHugePage - 1);
  if (end <= begin) return;
  // Advice only: if the kernel refuses, the pages are ordinary ones.
  (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}
#else
void use_huge_page_heap() noexcept {}
#endif

}  // namespace cbfstl::app
