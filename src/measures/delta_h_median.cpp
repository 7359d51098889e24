#include "memshell/measures/delta_h_median.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "memshell/core/error.h"

namespace memshell::measures {

DeltaHMedian delta_h_median(const mesh::TriangleMesh& mesh, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& H, int levels) {
  MEMSHELL_ASSERT(levels >= 1, "delta_h_median: levels must be >= 1");
  MEMSHELL_ASSERT(u.size() == H.size(), "delta_h_median: one displacement and one H per vertex");
  DeltaHMedian out;
  if (u.size() == 0) return out;
  const double lo = u.minCoeff(), hi = u.maxCoeff();
  if (!(hi > lo)) return out;  // flat: no cut
  std::vector<double> dh;
  for (int k = 1; k <= levels; ++k) {
    const double z = lo + (hi - lo) * k / (levels + 1.0);
    double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      const auto& face = mesh.faces[mesh::FaceId(static_cast<int>(f))];
      for (int e = 0; e < 3; ++e) {
        const int i = face[e].value, j = face[(e + 1) % 3].value;
        const double a = u[i] - z, b = u[j] - z;
        if (!((a < 0.0 && b >= 0.0) || (a >= 0.0 && b < 0.0))) continue;
        const double t = a / (a - b);
        const double h = H[i] + t * (H[j] - H[i]);
        hmin = std::min(hmin, h);
        hmax = std::max(hmax, h);
      }
    }
    if (!(hmin > 0.0) || !std::isfinite(hmax)) continue;
    dh.push_back(2.0 * (hmax - hmin) / (std::abs(hmax) + std::abs(hmin)));
  }
  out.heights = static_cast<int>(dh.size());
  if (dh.empty()) return out;
  std::sort(dh.begin(), dh.end());
  const std::size_t n = dh.size();
  out.value = n % 2 ? dh[n / 2] : 0.5 * (dh[n / 2 - 1] + dh[n / 2]);
  return out;
}

}  // namespace memshell::measures
