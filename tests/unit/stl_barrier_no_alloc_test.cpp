// update() and evaluate() of a compiled specification, and the cbf adapter's evaluate(), must
// not allocate: count every global operator new while they run.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "cbfstl/cbf/spec_barrier.hpp"
#include "cbfstl/stl/barrier.hpp"
#include "support/stl_barrier_fixtures.hpp"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<int> g_allocations{0};

void* counted(std::size_t size) {
  if (g_counting.load()) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* counted_aligned(std::size_t size, std::align_val_t align) {
  if (g_counting.load()) g_allocations.fetch_add(1);
  const auto a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return counted(size); }
void* operator new[](std::size_t size) { return counted(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  return counted_aligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return counted_aligned(size, align);
}
// std::stable_sort's temporary buffer uses the nothrow forms; replace them too so that
// every allocation and deallocation goes through malloc/free.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace cbfstl::stl {
namespace {

TEST(StlBarrierNoAlloc, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  std::vector<int> v(10);
  asm volatile("" : : "g"(v.data()) : "memory");
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(StlBarrierNoAlloc, UpdateAndEvaluateDoNotAllocate) {
  SpecificationBarrier b(testing::parse_barrier_spec(
      "eventually[0,12] (dist(robot, A) < 0.3) and eventually[15,30] (dist(robot, B) < 0.3) "
      "and always[0,30] (dist(robot, user) < 2.5 and in(robot, Corridor) > -5) "
      "and (robot.x < 9) until[0,40] (dist(robot, C) < 0.3)"));
  cbf::SpecBarrier adapter(b);
  cbf::User user{Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(0.2, 0.0)};
  BarrierValue v;
  cbf::BarrierSample sample;
  int rows = 0;
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 3000; ++k) {
    const double t = 0.02 * k;
    // A path past A, then B, then C, so that tasks activate and switch off on the way.
    const double s = std::min(t / 30.0, 1.0);
    const Eigen::Vector3d x(2.0 * s, 2.5 * s, 0.0);
    const BarrierInput in = testing::barrier_input(t, x.x(), x.y(), 0.0, -1.0, 0.0);
    b.update(in);
    if (b.evaluate(in, v)) ++rows;
    cbf::TermInput term;
    term.x = x;
    term.t = t;
    term.user = &user;
    if (adapter.evaluate(term, sample)) ++rows;
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(rows, 0);
}

}  // namespace
}  // namespace cbfstl::stl
