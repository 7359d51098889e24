// The rim frame of the footprint measures (rim_frame.h).
#include "memshell/measures/rim_frame.h"

#include "memshell/core/error.h"

namespace memshell::measures {

namespace {

// Limit-surface subdivisions per face for the height field: 4 gives 16 flat pieces per
// face, far below the interpolation error of the profile at the case's mesh sizes.
constexpr int kSplits = 4;

}  // namespace

RimFrame rim_frame(const MeasureInput& in, const MeasureRequest& r) {
  const int rim = r.loop;
  const auto& loops = in.loops();
  const Eigen::MatrixX3d& x = in.limit_positions();
  const Eigen::MatrixX3d& X = in.reference_positions();
  RimFrame f;
  for (auto v : loops[rim]) f.centre += X.row(v.value).head<2>().transpose();
  f.centre /= static_cast<double>(loops[rim].size());
  auto mean_radius = [&](const std::vector<mesh::VertexId>& loop, const Eigen::MatrixX3d& P) {
    double s = 0.0;
    for (auto v : loop) s += (P.row(v.value).head<2>().transpose() - f.centre).norm();
    return s / static_cast<double>(loop.size());
  };
  int outer = -1;
  double best = -1.0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (static_cast<int>(l) == rim) continue;
    const double radius = mean_radius(loops[l], X);
    if (radius > best) best = radius, outer = static_cast<int>(l);
  }
  if (outer < 0)
    throw Error("measure '" + r.name + "' needs a second boundary loop (the outer rim) to " +
                "measure the displacement from");
  f.a = mean_radius(loops[rim], x);
  f.R = mean_radius(loops[outer], x);
  for (auto v : loops[rim]) f.z_rim += x(v.value, 2);
  f.z_rim /= static_cast<double>(loops[rim].size());
  for (auto v : loops[outer]) f.z_ref += x(v.value, 2);
  f.z_ref /= static_cast<double>(loops[outer].size());
  return f;
}

HeightField rim_height_field(const MeasureInput& in) {
  return HeightField(in.surface().limit_mesh(kSplits).mesh);
}

}  // namespace memshell::measures
