#pragma once

namespace cbfstl::app {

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
