#pragma once
// Sliding-window kernels shared by the offline monitor: window bounds over non-uniform
// sample times found by pointers that only move forward, monotone-deque min/max (Lemire)
// and a two-stack queue over the until/since monoids. Every kernel is linear in the number
// of samples and allocates nothing once its scratch has grown to the trace.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <type_traits>
#include <vector>

#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/monitor.hpp"
#include "stl/huge_pages.hpp"
#include "stl/ring.hpp"

namespace cbfstl::stl::internal {

inline constexpr double kPlusInf = std::numeric_limits<double>::infinity();
inline constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

/// A double array that grows without initialising its elements: std::vector would zero
/// them, an extra pass over memory on a trace's first evaluation. Growing loses the
/// contents (every user overwrites the array).
class SampleBuffer {
 public:
  void reserve(std::size_t n) {
    if (n <= capacity_) return;
    data_.reset(new double[n]);
    capacity_ = n;
    advise_huge_pages(data_.get(), n * sizeof(double));
  }
  [[nodiscard]] double* data() noexcept { return data_.get(); }

 private:
  std::unique_ptr<double[]> data_;
  std::size_t capacity_ = 0;
};

/// Sample j lies in the future window of sample i iff j >= i and
/// t_j - t_i in [a - e_i, b + e_i], in its past window iff j <= i and t_i - t_j in
/// [a - e_i, b + e_i], with e_i = window_tolerance(t_i). Differences, not t_i + a: at epoch
/// times t_i + 0.2 has lost the digits that tell the window's edge. The cursor gives the
/// index window [lo, hi] (empty when lo > hi) of each i in increasing order; both bounds
/// only move forward.
template <bool kPast>
class WindowCursor {
 public:
  WindowCursor(std::span<const double> t, const TimeInterval& w) noexcept
      : t_(t), n_(static_cast<long>(t.size())), a_(w.lower), b_(w.upper), hi_(kPast ? -1 : 0) {}

  void advance(long i) noexcept {
    const double ti = at(i);
    const double e = window_tolerance(ti);
    if constexpr (kPast) {
      while (lo_ < i && ti - at(lo_) > b_ + e) ++lo_;
      while (hi_ + 1 <= i && ti - at(hi_ + 1) >= a_ - e) ++hi_;
    } else {
      lo_ = std::max(lo_, i);
      while (lo_ < n_ && at(lo_) - ti < a_ - e) ++lo_;
      hi_ = std::max(hi_, i);
      while (hi_ + 1 < n_ && at(hi_ + 1) - ti <= b_ + e) ++hi_;
    }
  }
  [[nodiscard]] long lo() const noexcept { return lo_; }
  [[nodiscard]] long hi() const noexcept { return hi_; }

 private:
  [[nodiscard]] double at(long j) const noexcept { return t_[static_cast<std::size_t>(j)]; }
  std::span<const double> t_;
  long n_;
  double a_;
  double b_;
  long lo_ = 0;
  long hi_;
};

/// Monotone deque of sample indices for a sliding min (kMax = false) or max of v.
template <bool kMax>
void push_monotone(Ring<long>& deque, const double* v, long j) {
  const double x = v[j];
  while (!deque.empty()) {
    const double back = v[deque.back()];
    if (kMax ? back > x : back < x) break;
    deque.pop_back();
  }
  deque.push_back(j);
}

/// out[i] = min (kMax = false) or max of v over the window of sample i (future or past),
/// +inf / -inf for an empty window. For a future window out may be v: step i drops the
/// indices before lo_i before it reads a value, and reads only samples j >= lo_i >= i.
template <bool kMax, bool kPast>
void sliding_extreme(std::span<const double> t, const double* v, const TimeInterval& w, double* out,
                     Ring<long>& deque) {
  const long n = static_cast<long>(t.size());
  const double empty = kMax ? kMinusInf : kPlusInf;
  WindowCursor<kPast> window(t, w);
  deque.restart(0);
  long next = 0;  // next sample to enter the deque
  for (long i = 0; i < n; ++i) {
    window.advance(i);
    while (!deque.empty() && deque.front() < window.lo()) deque.pop_front();
    next = std::max(next, window.lo());
    for (; next <= window.hi(); ++next) push_monotone<kMax>(deque, v, next);
    out[i] = deque.empty() ? empty : v[deque.front()];
  }
}

/// The until monoid over a segment [l, h] of samples: value = max over j in [l, h] of
/// min(psi_j, min over l <= k < j of phi_k), all = min of phi over [l, h].
struct UntilMonoid {
  static void combine(double lv, double lp, double rv, double rp, double& v, double& p) {
    v = std::max(lv, std::min(lp, rv));
    p = std::min(lp, rp);
  }
};

/// The since monoid: value = max over j in [l, h] of min(psi_j, min over j < k <= h of
/// phi_k), all = min of phi over [l, h].
struct SinceMonoid {
  static void combine(double lv, double lp, double rv, double rp, double& v, double& p) {
    v = std::max(std::min(lv, rp), rv);
    p = std::min(lp, rp);
  }
};

/// Scratch of until_since(): grown to the longest trace seen, then reused.
struct UntilSinceScratch {
  SampleBuffer suffix_v;
  SampleBuffer suffix_p;
  Ring<long> side;  // monotone deque for the min of phi beside the window
};

/// rho(phi U[a,b] psi) (kPast = false) or rho(phi S[a,b] psi) at every sample, in one pass:
/// the monoid over the window [lo_i, hi_i] as a two-stack queue, then the min with phi over
/// [i, lo_i - 1] (until) or [hi_i + 1, i] (since). Amortised O(1) per sample.
template <bool kPast>
void until_since(std::span<const double> t, const double* psi, const double* phi,
                 const TimeInterval& w, double* out, UntilSinceScratch& scratch) {
  using Monoid = std::conditional_t<kPast, SinceMonoid, UntilMonoid>;
  const long n = static_cast<long>(t.size());
  scratch.suffix_v.reserve(t.size());
  scratch.suffix_p.reserve(t.size());
  double* suffix_v = scratch.suffix_v.data();
  double* suffix_p = scratch.suffix_p.data();
  Ring<long>& side = scratch.side;
  side.restart(0);
  WindowCursor<kPast> window(t, w);
  long f0 = 0;  // front stack holds [f0, f1) with suffix aggregates
  long f1 = 0;
  long next = 0;  // back holds [f1, next) with one running aggregate
  double back_v = kMinusInf;
  double back_p = kPlusInf;
  long side_next = 0;  // next sample to enter the side deque
  for (long i = 0; i < n; ++i) {
    window.advance(i);
    const long lo = window.lo();
    const long hi = window.hi();
    // The side segment: [i, lo - 1] for until, [hi + 1, i] for since.
    const long side_lo = kPast ? hi + 1 : i;
    const long side_hi = kPast ? i : lo - 1;
    side_next = std::max(side_next, side_lo);
    for (; side_next <= side_hi; ++side_next) push_monotone<false>(side, phi, side_next);
    while (!side.empty() && side.front() < side_lo) side.pop_front();
    const double side_min = side.empty() ? kPlusInf : phi[side.front()];
    if (lo > hi) {
      out[i] = kMinusInf;
      continue;
    }
    if (lo > next) {  // everything held is before the window: start afresh at lo
      f0 = f1 = next = lo;
      back_v = kMinusInf;
      back_p = kPlusInf;
    }
    for (; next <= hi; ++next)
      Monoid::combine(back_v, back_p, psi[next], phi[next], back_v, back_p);
    while (f0 < lo) {
      if (f0 == f1) {  // front empty: move the back into it, building suffix aggregates
        double v = kMinusInf;
        double p = kPlusInf;
        for (long j = next - 1; j >= f1; --j) {
          Monoid::combine(psi[j], phi[j], v, p, v, p);
          suffix_v[j] = v;
          suffix_p[j] = p;
        }
        f1 = next;
        back_v = kMinusInf;
        back_p = kPlusInf;
      }
      ++f0;
    }
    double v = back_v;
    double p = back_p;
    if (f0 < f1) Monoid::combine(suffix_v[f0], suffix_p[f0], back_v, back_p, v, p);
    out[i] = std::min(v, side_min);
  }
}

}  // namespace cbfstl::stl::internal
