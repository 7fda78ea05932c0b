#pragma once
/// \file
/// Counts global `operator new` calls, for the tests that prove a hot path allocates nothing.
/// Linking this library replaces the global allocation functions of the test executable with
/// counting wrappers around malloc/free; tests/CMakeLists.txt links it into every test whose
/// name contains `alloc` (and only those).

namespace cbfstl::testing {

/// Counts the operator new calls made while it lives (by any thread). Not nestable: one at a
/// time.
class AllocationCounter {
 public:
  AllocationCounter() noexcept;
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Calls counted so far.
  [[nodiscard]] long count() const noexcept;
};

/// A probe that must show up in a counter: proves the replacement is linked in (a counter that
/// always says 0 would make every no-allocation test pass).
void allocate_and_free_probe();

}  // namespace cbfstl::testing
