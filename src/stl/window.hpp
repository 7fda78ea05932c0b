#pragma once
// Sliding-window kernels shared by the offline monitor: window bounds over non-uniform
// sample times, monotone-deque min/max (Lemire) and a two-stack queue over the until/since
// monoids. Every kernel is linear in the number of samples.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace cbfstl::stl::internal {

inline constexpr double kPlusInf = std::numeric_limits<double>::infinity();
inline constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

/// Index windows [lo[i], hi[i]] (empty when lo > hi) of the samples j whose time lies in
/// [t_i + a, t_i + b] (future, j >= i) or [t_i - b, t_i - a] (past, j <= i), with the time
/// tolerance. Both bounds are non-decreasing in i.
struct IndexWindows {
  std::vector<long> lo;
  std::vector<long> hi;
};
IndexWindows future_windows(std::span<const double> t, double a, double b, double tolerance);
IndexWindows past_windows(std::span<const double> t, double a, double b, double tolerance);

/// out[i] = min (kMax = false) or max of v over [lo[i], hi[i]], `empty` for an empty window.
template <bool kMax>
void sliding_extreme(std::span<const double> v, const IndexWindows& w, double empty,
                     std::span<double> out) {
  const long n = static_cast<long>(v.size());
  std::vector<long> queue(v.size() + 1);
  long head = 0;
  long tail = 0;
  long next = 0;
  for (long i = 0; i < n; ++i) {
    const long lo = w.lo[static_cast<std::size_t>(i)];
    const long hi = w.hi[static_cast<std::size_t>(i)];
    for (; next <= hi; ++next) {
      const double x = v[static_cast<std::size_t>(next)];
      while (tail > head) {
        const double back = v[static_cast<std::size_t>(queue[static_cast<std::size_t>(tail - 1)])];
        if (kMax ? back > x : back < x) break;
        --tail;
      }
      queue[static_cast<std::size_t>(tail++)] = next;
    }
    while (tail > head && queue[static_cast<std::size_t>(head)] < lo) ++head;
    out[static_cast<std::size_t>(i)] =
        tail > head ? v[static_cast<std::size_t>(queue[static_cast<std::size_t>(head)])] : empty;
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

/// out[i] = the monoid's value over the window [lo[i], hi[i]] of elements (psi_j, phi_j);
/// -inf for an empty window. Two-stack queue: amortised O(1) per sample.
template <class Monoid>
void sliding_monoid(std::span<const double> psi, std::span<const double> phi, const IndexWindows& w,
                    std::span<double> out) {
  const long n = static_cast<long>(psi.size());
  std::vector<double> suffix_v(psi.size());
  std::vector<double> suffix_p(psi.size());
  long f0 = 0;  // front stack holds [f0, f1) with suffix aggregates
  long f1 = 0;
  long next = 0;  // back holds [f1, next) with one running aggregate
  double back_v = kMinusInf;
  double back_p = kPlusInf;
  for (long i = 0; i < n; ++i) {
    const long lo = w.lo[static_cast<std::size_t>(i)];
    const long hi = w.hi[static_cast<std::size_t>(i)];
    if (lo > hi) {
      out[static_cast<std::size_t>(i)] = kMinusInf;
      continue;
    }
    if (lo > next) {  // everything held is before the window: start afresh at lo
      f0 = f1 = next = lo;
      back_v = kMinusInf;
      back_p = kPlusInf;
    }
    for (; next <= hi; ++next) {
      const auto j = static_cast<std::size_t>(next);
      Monoid::combine(back_v, back_p, psi[j], phi[j], back_v, back_p);
    }
    while (f0 < lo) {
      if (f0 == f1) {  // front empty: move the back into it, building suffix aggregates
        double v = kMinusInf;
        double p = kPlusInf;
        for (long j = next - 1; j >= f1; --j) {
          const auto k = static_cast<std::size_t>(j);
          Monoid::combine(psi[k], phi[k], v, p, v, p);
          suffix_v[k] = v;
          suffix_p[k] = p;
        }
        f1 = next;
        back_v = kMinusInf;
        back_p = kPlusInf;
      }
      ++f0;
    }
    double v = back_v;
    double p = back_p;
    if (f0 < f1) {
      const auto k = static_cast<std::size_t>(f0);
      Monoid::combine(suffix_v[k], suffix_p[k], back_v, back_p, v, p);
    }
    out[static_cast<std::size_t>(i)] = v;
  }
}

}  // namespace cbfstl::stl::internal
