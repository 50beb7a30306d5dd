#pragma once
// Root of a scalar function by bisection, for oracles that are defined implicitly.
namespace kiln::particles::testing {

/// x in [lo, hi] with f(x) = 0, given f(lo) and f(hi) of opposite signs (200 halvings).
template <class F>
double bisect(F f, double lo, double hi) {
  const bool rising = f(hi) > f(lo);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0) == rising ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace kiln::particles::testing
