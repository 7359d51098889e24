#include "memshell/scene/rim_measures.h"

#include <cmath>

#include "memshell/core/error.h"
#include "memshell/measures/footprint_radius.h"
#include "memshell/measures/height_field.h"
#include "memshell/scene/region_selector.h"
#include "memshell/measures/rim_asymmetry.h"

namespace memshell::scene {
namespace {

// Limit-surface subdivisions per face for the height field: 4 gives 16 flat pieces per
// face, far below the interpolation error of the profile at the case's mesh sizes.
constexpr int kSplits = 4;

struct RimFrame {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double a = 0.0;      // mean projected rim radius, current (nm)
  double R = 0.0;      // mean projected outer radius, current (nm)
  double z_rim = 0.0;  // mean rim height (nm)
  double z_ref = 0.0;  // mean outer-loop height (nm)
};

RimFrame rim_frame(const Scene& scene, const Measure& m) {
  const int rim = select_loop(scene.mesh(), scene.loops(), m.where);
  const Eigen::MatrixX3d x = scene.surface().limit_positions();
  const Eigen::MatrixX3d& X = scene.reference_limit_positions();
  RimFrame f;
  for (auto v : scene.loops()[rim]) f.centre += X.row(v.value).head<2>().transpose();
  f.centre /= static_cast<double>(scene.loops()[rim].size());
  auto mean_radius = [&](const std::vector<mesh::VertexId>& loop, const Eigen::MatrixX3d& P) {
    double s = 0.0;
    for (auto v : loop) s += (P.row(v.value).head<2>().transpose() - f.centre).norm();
    return s / static_cast<double>(loop.size());
  };
  int outer = -1;
  double best = -1.0;
  for (std::size_t l = 0; l < scene.loops().size(); ++l) {
    if (static_cast<int>(l) == rim) continue;
    const double r = mean_radius(scene.loops()[l], X);
    if (r > best) best = r, outer = static_cast<int>(l);
  }
  if (outer < 0)
    throw Error("measure '" + m.name + "' needs a second boundary loop (the outer rim) to " +
                "measure the displacement from");
  f.a = mean_radius(scene.loops()[rim], x);
  f.R = mean_radius(scene.loops()[outer], x);
  for (auto v : scene.loops()[rim]) f.z_rim += x(v.value, 2);
  f.z_rim /= static_cast<double>(scene.loops()[rim].size());
  for (auto v : scene.loops()[outer]) f.z_ref += x(v.value, 2);
  f.z_ref /= static_cast<double>(scene.loops()[outer].size());
  return f;
}

}  // namespace

double footprint_radius_measure(const Scene& scene, const Measure& m) {
  const RimFrame f = rim_frame(scene, m);
  const double u_rim = f.z_rim - f.z_ref;
  // An undeformed patch has no footprint: report the rim radius.
  if (std::abs(u_rim) < 1e-12 * f.R) return f.a;
  const measures::HeightField field(scene.surface().limit_mesh(kSplits).mesh);
  const measures::Footprint fp =
      measures::footprint_radius(field, f.centre, f.a, f.R, f.z_ref, u_rim, m.fraction, 64, 2000);
  return fp.rays > 0 ? fp.mean : f.R;
}

double rim_asymmetry_measure(const Scene& scene, const Measure& m) {
  const RimFrame f = rim_frame(scene, m);
  if (std::abs(f.z_rim - f.z_ref) < 1e-12 * f.R) return 0.0;
  const measures::HeightField field(scene.surface().limit_mesh(kSplits).mesh);
  const measures::RimAsymmetry r = measures::rim_asymmetry(field, f.centre, f.a + m.offset, f.z_ref, 360,
                                       std::max(6, m.mode));
  return m.mode == 0 ? r.range : r.modes[m.mode];
}

}  // namespace memshell::scene
