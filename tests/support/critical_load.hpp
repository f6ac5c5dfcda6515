#pragma once
// The relative load f* above which a worker of fatigue resistance m (minutes) cannot hold a constant
// load for T seconds: MET < T ⇔ f > f*, where −60·m·ln f*/f* = T (the paper's eq. 3), found by
// bisection on (1e-9, 1), independently of the closed forms under test.
#include <cmath>

namespace ergopop::test_support {

inline double critical_load(double m_min, double duration_s) {
  double lo = 1e-9;
  double hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double met_s = -m_min * std::log(mid) / mid * 60.0;
    (met_s > duration_s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace ergopop::test_support
