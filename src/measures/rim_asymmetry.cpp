#include "memshell/measures/rim_asymmetry.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace memshell::measures {

RimAsymmetry rim_asymmetry(const HeightField& field, const Eigen::Vector2d& centre, double radius,
                           double z_ref, int samples, int max_mode) {
  RimAsymmetry out;
  std::vector<double> theta, u;
  for (int k = 0; k < samples; ++k) {
    const double t = 2 * std::numbers::pi * k / samples;
    const auto z = field.height(centre.x() + radius * std::cos(t), centre.y() + radius * std::sin(t));
    if (!z) continue;
    theta.push_back(t);
    u.push_back(*z - z_ref);
  }
  out.samples = static_cast<int>(u.size());
  if (u.size() < 8) {
    out.mean = out.range = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  double sum = 0.0, lo = u[0], hi = u[0];
  for (double v : u) sum += v, lo = std::min(lo, v), hi = std::max(hi, v);
  out.mean = sum / u.size();
  out.range = (hi - lo) / std::abs(out.mean);
  // Discrete Fourier coefficients; a real cos(m theta) of amplitude A has |c_m| = A/2.
  for (int m = 0; m <= max_mode; ++m) {
    std::complex<double> c = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k) c += u[k] * std::polar(1.0, -m * theta[k]);
    c /= static_cast<double>(u.size());
    out.modes.push_back((m == 0 ? 1.0 : 2.0) * std::abs(c) / std::abs(out.mean));
  }
  return out;
}

}  // namespace memshell::measures
