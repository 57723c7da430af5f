#include "argus/tracker/chi_square.hpp"

#include "argus/core/types.hpp"

#include <cmath>

namespace argus {

double chi_square_cdf(double x, int dof) {
  if (x <= 0.0) return 0.0;
  switch (dof) {
    case 1: return std::erf(std::sqrt(x / 2.0));
    case 2: return 1.0 - std::exp(-x / 2.0);
    case 3: return std::erf(std::sqrt(x / 2.0)) - std::sqrt(2.0 * x / kPi) * std::exp(-x / 2.0);
    default: throw ArgusError("chi_square_cdf: dof must be 1, 2 or 3");
  }
}

double chi_square_quantile(double probability, int dof) {
  if (!(probability > 0.0 && probability < 1.0)) throw ArgusError("chi_square_quantile: probability must be in (0, 1)");
  double lo = 0.0, hi = 1.0;
  while (chi_square_cdf(hi, dof) < probability) hi *= 2.0;
  // The CDF is increasing: bisect to well below any tolerance we use.
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace argus
