#pragma once

#include <cstdlib>  // with glibc, defines __GLIBC__

// CBFSTL_HUGE_PAGE_HEAP: this build can tune the heap, i.e. glibc's malloc on Linux, not
// replaced by a sanitizer's allocator.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CBFSTL_SANITIZED_HEAP 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CBFSTL_SANITIZED_HEAP 1
#endif
#if defined(__GLIBC__) && defined(__linux__) && !defined(CBFSTL_SANITIZED_HEAP)
#define CBFSTL_HUGE_PAGE_HEAP 1
#endif

namespace cbfstl::app {

#if defined(CBFSTL_HUGE_PAGE_HEAP)
inline constexpr bool kCanTuneHeap = true;
#else
inline constexpr bool kCanTuneHeap = false;
#endif

/// Lets this process's heap use transparent huge pages, so that the few megabytes a run
/// touches once (trace, monitor columns, report text) cost a handful of page faults instead
/// of thousands. On the reference machine a first-touch fault costs about 10 us, and a run
/// touches about 11 MB: 2,800 faults were a third of `cbfstl run`'s wall time.
///
/// Call it first thing in main, before any large allocation. It only tunes glibc's malloc
/// and advises the kernel; where that is unavailable (another C library, a sanitizer's
/// allocator, THP disabled) it does nothing, and the program behaves exactly as before.
void use_huge_page_heap() noexcept;

}  // namespace cbfstl::app
