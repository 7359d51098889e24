#include "memshell/measures/footprint_radius.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace memshell::measures {

Footprint footprint_radius(const HeightField& field, const Eigen::Vector2d& centre, double r_start,
                           double r_end, double z_ref, double u_rim, double fraction, int rays,
                           int samples) {
  Footprint out;
  out.min = std::numeric_limits<double>::infinity();
  out.max = -out.min;
  double sum = 0.0;
  // Compare |u| on the side of u_rim: u / u_rim falls from 1 towards 0.
  const double threshold = fraction;
  for (int k = 0; k < rays; ++k) {
    const double angle = 2 * std::numbers::pi * k / rays;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    bool have_previous = false;
    double r_prev = 0.0, f_prev = 0.0;
    for (int i = 0; i < samples; ++i) {
      const double r = r_start + (r_end - r_start) * i / (samples - 1);
      const Eigen::Vector2d p = centre + r * dir;
      const auto z = field.height(p.x(), p.y());
      if (!z) continue;  // in the hole of the rim polygon, or beyond the outer polygon
      const double f = (*z - z_ref) / u_rim;
      if (have_previous && f_prev > threshold && f <= threshold) {
        const double crossing = r_prev + (r - r_prev) * (f_prev - threshold) / (f_prev - f);
        sum += crossing;
        out.min = std::min(out.min, crossing);
        out.max = std::max(out.max, crossing);
        ++out.rays;
        break;
      }
      have_previous = true;
      r_prev = r;
      f_prev = f;
    }
  }
  if (out.rays == 0) return Footprint{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0};
  out.mean = sum / out.rays;
  return out;
}

}  // namespace memshell::measures
