#include "stl/window.hpp"

namespace cbfstl::stl::internal {

IndexWindows future_windows(std::span<const double> t, double a, double b, double tolerance) {
  const long n = static_cast<long>(t.size());
  IndexWindows w;
  w.lo.resize(t.size());
  w.hi.resize(t.size());
  long lo = 0;
  long hi = 0;
  for (long i = 0; i < n; ++i) {
    const double ti = t[static_cast<std::size_t>(i)];
    lo = std::max(lo, i);
    while (lo < n && t[static_cast<std::size_t>(lo)] < ti + a - tolerance) ++lo;
    hi = std::max(hi, i);
    while (hi + 1 < n && t[static_cast<std::size_t>(hi + 1)] <= ti + b + tolerance) ++hi;
    w.lo[static_cast<std::size_t>(i)] = lo;
    w.hi[static_cast<std::size_t>(i)] = hi;
  }
  return w;
}

IndexWindows past_windows(std::span<const double> t, double a, double b, double tolerance) {
  const long n = static_cast<long>(t.size());
  IndexWindows w;
  w.lo.resize(t.size());
  w.hi.resize(t.size());
  long lo = 0;
  long hi = -1;
  for (long i = 0; i < n; ++i) {
    const double ti = t[static_cast<std::size_t>(i)];
    while (lo < i && t[static_cast<std::size_t>(lo)] < ti - b - tolerance) ++lo;
    while (hi + 1 <= i && t[static_cast<std::size_t>(hi + 1)] <= ti - a + tolerance) ++hi;
    w.lo[static_cast<std::size_t>(i)] = lo;
    w.hi[static_cast<std::size_t>(i)] = hi;
  }
  return w;
}

}  // namespace cbfstl::stl::internal
