// Tube constriction (docs/tutorials/constriction.md): the neck_shape
// moments on exact round and elliptic cylinders, the validation of the axial band keys of
// band_pressure, and a coarse, short version of cases/tube_constriction.toml: a clamped
// tube of radius R0 = ½√(kB/γ) (kB = 2κ, Derényi et al. 2002) squeezed by an inward
// band_pressure (axis form, cosine edge) on a central band, which loses its axisymmetry at
// a located bifurcation.
#include "memshell/measures/neck_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/mesh/generators.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"
#include "support/validation_record.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;

using measures::NeckShape;
using measures::neck_shape;
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// neck_shape on the limit surface of generated cylinders (interpolating fit: the limit
// surface passes through the vertices, between them it sags inward by O((h/R)^2)).
// ---------------------------------------------------------------------------------------

TEST(NeckShape, RoundCylinderIsRoundWithItsRadius) {
  for (const double R : {2.0, 7.0}) {
    const discretisation::LoopSurface s(mesh::tube(R, 8.0 * R, 0.35 * R));
    const NeckShape n =
        neck_shape(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 4.0 * R, 0.5 * R);
    // The section has the mesh's n-fold symmetry (n = 18): its second-moment tensor is
    // isotropic, so the ratio is 1 to round-off.
    EXPECT_NEAR(n.axis_ratio, 1.0, 1e-9) << "R = " << R;
    // Radius: the sag of the limit surface between the vertices.
    EXPECT_NEAR(n.radius / R, 1.0, 0.02) << "R = " << R;
    EXPECT_NEAR(n.major / R, 1.0, 0.02) << "R = " << R;
  }
}

TEST(NeckShape, EllipticCylinderGivesItsAxisRatio) {
  // x scaled by a/R, y by b/R: an elliptic cylinder with semi-axes a, b, rotated by 30°
  // about the axis (the measure must not depend on the frame).
  const double R = 7.0, L = 56.0;
  for (const double ratio : {1.0, 1.2, 1.6}) {
    mesh::TriangleMesh m = mesh::tube(R, L, 0.35 * R);
    const double c = std::cos(0.5236), sn = std::sin(0.5236);
    for (auto& p : m.positions) {
      const double x = p.x() * ratio, y = p.y();
      p.x() = c * x - sn * y;
      p.y() = sn * x + c * y;
    }
    const discretisation::LoopSurface s(m);
    const NeckShape n =
        neck_shape(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.5 * L, 0.5 * R);
    EXPECT_NEAR(n.axis_ratio / ratio, 1.0, 2e-3) << "a/b = " << ratio;
    EXPECT_NEAR(n.major / (ratio * R), 1.0, 0.02) << "a/b = " << ratio;
    EXPECT_NEAR(n.minor / R, 1.0, 0.02) << "a/b = " << ratio;
    EXPECT_GE(n.radius, 0.98 * R) << "a/b = " << ratio;
    EXPECT_LE(n.radius, 1.02 * ratio * R) << "a/b = " << ratio;
  }
}

TEST(NeckShape, ShiftedCylinderGivesItsOffsetAndItsRadiusAboutTheCentroid) {
  // A round and an elliptic cylinder moved off the axis by (3, -1.5) nm: the centroid's
  // distance from the axis is the shift (the divergence-theorem moments are exact for any
  // closed section; the limit surface's sag is symmetric about the centre).
  const double R = 7.0, L = 56.0, dx = 3.0, dy = -1.5;
  for (const double ratio : {1.0, 1.4}) {
    mesh::TriangleMesh m = mesh::tube(R, L, 0.35 * R);
    for (auto& p : m.positions) {
      p.x() = p.x() * ratio + dx;
      p.y() += dy;
    }
    const discretisation::LoopSurface s(m);
    const NeckShape n =
        neck_shape(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.5 * L, 0.5 * R);
    EXPECT_NEAR(n.offset, std::hypot(dx, dy), 1e-6 * R) << "a/b = " << ratio;
    EXPECT_NEAR(n.axis_ratio / ratio, 1.0, 2e-3) << "a/b = " << ratio;
    // About its own centroid the moved section has the radius of the unmoved one (the same
    // points relative to the centre); about the axis it does not.
    mesh::TriangleMesh m0 = mesh::tube(R, L, 0.35 * R);
    for (auto& p : m0.positions) p.x() *= ratio;
    const NeckShape n0 = neck_shape(discretisation::LoopSurface(m0), Eigen::Vector3d::Zero(),
                                    Eigen::Vector3d::UnitZ(), 0.5 * L, 0.5 * R);
    EXPECT_NEAR(n.centred_radius, n0.radius, 1e-6 * R) << "a/b = " << ratio;
    EXPECT_GT(std::abs(n.radius - n0.radius), 1e-3 * R) << "a/b = " << ratio;
  }
  const discretisation::LoopSurface round(mesh::tube(R, L, 0.35 * R));
  const NeckShape r0 =
      neck_shape(round, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.5 * L, 0.5 * R);
  EXPECT_NEAR(r0.offset, 0.0, 1e-9 * R);
  EXPECT_NEAR(r0.centred_radius, r0.radius, 1e-9 * R);
}

// ---------------------------------------------------------------------------------------
// The axial band keys of band_pressure: contradictory or incomplete keys are InputErrors
// naming the key.
// ---------------------------------------------------------------------------------------

std::string band_case(const std::string& load_keys) {
  return "[case]\nname = \"band\"\n"
         "[mesh]\ngenerator = \"tube\"\nradius = 7.0710678\nlength = 50.0\nedge_length = 3.0\n"
         "[material]\nkB = 20.0\n[constraints]\ntension = 0.1\n"
         "[[boundary]]\nloop = \"bottom\"\ncondition = \"clamped\"\n"
         "[[boundary]]\nloop = \"top\"\ncondition = \"clamped\"\n"
         "[[load]]\ntype = \"band_pressure\"\nvalue = -0.1\n" +
         load_keys;
}

/// The key of the InputError that loading the text throws ("" and a failure if none).
std::string error_key(const std::string& text) {
  try {
    load_case_from_string(text, "band.toml");
  } catch (const InputError& e) {
    return e.key();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

TEST(TubeConstriction, AxisBandKeysAreValidated) {
  const std::string ok = "center = [0.0, 0.0, 25.0]\naxis = [0.0, 0.0, 1.0]\nhalf_width = 5.0\n";
  {
    const LoadedCase lc = load_case_from_string(band_case(ok + "edge_width = 2.0\n"), "band.toml");
    ASSERT_TRUE(lc.model.loads[0].band.has_value());
    const auto& b = *lc.model.loads[0].band;
    EXPECT_EQ(b.half_width, 5.0);
    EXPECT_EQ(b.edge_width, 2.0);
    EXPECT_EQ(b.profile, Load::AxisBand::Profile::cosine);
    EXPECT_EQ(b.center, Eigen::Vector3d(0, 0, 25));
  }
  {
    const LoadedCase lc = load_case_from_string(
        band_case("center = [0.0, 0.0, 25.0]\naxis = [0.0, 0.0, 2.0]\nhalf_width = 5.0\n"
                  "edge_width = 5.0\nprofile = \"tanh\"\n"),
        "band.toml");
    EXPECT_EQ(lc.model.loads[0].band->profile, Load::AxisBand::Profile::tanh);
    EXPECT_EQ(lc.model.loads[0].band->axis, Eigen::Vector3d::UnitZ());  // normalised
  }
  // The sphere selector keeps the old meaning (no band).
  EXPECT_FALSE(load_case_from_string(band_case("center = [0.0, 0.0, 25.0]\nradius = 7.9\n"),
                                     "band.toml")
                   .model.loads[0]
                   .band.has_value());
  EXPECT_EQ(error_key(band_case(ok + "edge_width = 6.0\n")), "load[0].edge_width");
  EXPECT_EQ(error_key(band_case(ok + "radius = 3.0\n")), "load[0].radius");
  EXPECT_EQ(error_key(band_case(ok + "profile = \"tanh\"\n")), "load[0].profile");
  EXPECT_EQ(error_key(band_case(ok + "edge_width = 2.0\nprofile = \"gauss\"\n")),
            "load[0].profile");
  EXPECT_EQ(error_key(band_case("center = [0.0, 0.0, 25.0]\nhalf_width = 5.0\n")),
            "load[0].axis");
  EXPECT_EQ(error_key(band_case("axis = [0.0, 0.0, 0.0]\ncenter = [0.0, 0.0, 25.0]\n"
                                "half_width = 5.0\n")),
            "load[0].axis");
  EXPECT_EQ(error_key(band_case("center = [0.0, 0.0, 25.0]\nradius = 7.9\nedge_width = 1.0\n")),
            "load[0].edge_width");
  EXPECT_EQ(error_key(band_case("center = [0.0, 0.0, 25.0]\naxis = [0.0, 0.0, 1.0]\n"
                                "half_width = -1.0\n")),
            "load[0].half_width");
  EXPECT_EQ(error_key("[case]\nname = \"f\"\n[mesh]\ngenerator = \"tube\"\nradius = 7.0\n"
                      "length = 50.0\nedge_length = 3.0\n[material]\nkB = 20.0\n"
                      "[[load]]\ntype = \"patch_force\"\nvalue = 1.0\ncenter = [0.0, 0.0, 25.0]\n"
                      "axis = [0.0, 0.0, 1.0]\nhalf_width = 5.0\n"),
            "load[0].half_width");
}

// ---------------------------------------------------------------------------------------
// Fast variant of cases/tube_constriction.toml: the same tube (R0 = 7.071 nm, L = 50 nm,
// clamped ends, mu = 2γ against the initial cylinder, band |z - 25| <= 0.75 R0 with a
// cosine edge of R0/2, axis form) on a coarser mesh (edge 3 nm: 15 vertices around).
// ---------------------------------------------------------------------------------------

constexpr double kR0 = 7.0710678;  // ½√(kB/γ), kB = 20 pN nm = 2κ, γ = 0.1 pN/nm

std::string constriction_case(const std::string& values, const std::string& extra = "") {
  return "[case]\nname = \"tube_constriction_fast\"\n"
         "[mesh]\ngenerator = \"tube\"\nradius = 7.0710678\nlength = 50.0\nedge_length = 3.0\n"
         "[material]\nkB = 20.0\n"
         "[material.stabilisation]\nmu = 0.2\nreference = \"initial\"\n"
         "[constraints]\ntension = 0.1\n"
         "[[boundary]]\nloop = \"bottom\"\ncondition = \"clamped\"\n"
         "[[boundary]]\nloop = \"top\"\ncondition = \"clamped\"\n"
         "[[load]]\ntype = \"band_pressure\"\ncenter = [0.0, 0.0, 25.0]\naxis = [0.0, 0.0, 1.0]\n"
         "half_width = 5.3033009\nedge_width = 3.5355339\nvalue = 0.0\n"
         "[continuation]\nparameter = \"load.0.value\"\nvalues = [" +
         values +
         "]\nadaptive = true\n" + extra +
         "[output]\nformats = []\nmodes = true\n"
         "[[measure]]\nname = \"radius_mid\"\ntype = \"tube_radius\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 12.5\nbelow_tip = 12.5\n"
         "[[measure]]\nname = \"neck_radius\"\ntype = \"tube_radius\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 24.5\nbelow_tip = 24.5\n"
         "[[measure]]\nname = \"neck_axes\"\ntype = \"neck_axis_ratio\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 21.4644661\nbelow_tip = 21.4644661\n"
         "[[measure]]\nname = \"neck_offset\"\ntype = \"neck_offset\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 21.4644661\nbelow_tip = 21.4644661\n"
         "[[measure]]\nname = \"neck_ring\"\ntype = \"neck_ring_radius\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 21.4644661\nbelow_tip = 21.4644661\n";
}

double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

/// The numbers of a VTP DataArray (ascii) by name.
std::vector<double> vtp_array(const std::string& text, const std::string& name) {
  const auto at = text.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const auto begin = text.find('>', at) + 1, end = text.find("</DataArray>", begin);
  std::istringstream in(text.substr(begin, end - begin));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

/// Fractions of the squared norm of a mode (point data on the limit surface of a tube along
/// z) in the azimuthal orders m = 0..4: per z ring (bins of 1 nm), the Fourier sums of its
/// radial, azimuthal and axial components over the ring's points (Parseval; the rings are
/// the tube generator's equally spaced vertices).
std::vector<double> azimuthal_content(const std::string& vtp, const std::string& mode) {
  const std::vector<double> X = vtp_array(vtp, "Points"), U = vtp_array(vtp, mode);
  EXPECT_EQ(X.size(), U.size()) << mode;
  std::map<long, std::vector<std::size_t>> rings;
  for (std::size_t i = 0; i < X.size() / 3; ++i) rings[std::lround(std::floor(X[3 * i + 2]))].push_back(i);
  std::vector<double> power(5, 0.0);
  double total = 0.0;
  for (const auto& [z, pts] : rings) {
    for (int m = 0; m <= 4; ++m) {
      std::complex<double> sr = 0, st = 0, sz = 0;
      for (auto i : pts) {
        const double th = std::atan2(X[3 * i + 1], X[3 * i]);
        const double ur = U[3 * i] * std::cos(th) + U[3 * i + 1] * std::sin(th);
        const double ut = -U[3 * i] * std::sin(th) + U[3 * i + 1] * std::cos(th);
        const std::complex<double> e = std::polar(1.0, -m * th);
        sr += ur * e;
        st += ut * e;
        sz += U[3 * i + 2] * e;
      }
      power[m] += (m == 0 ? 1.0 : 2.0) / pts.size() * (std::norm(sr) + std::norm(st) + std::norm(sz));
    }
    for (auto i : pts) total += U[3 * i] * U[3 * i] + U[3 * i + 1] * U[3 * i + 1] + U[3 * i + 2] * U[3 * i + 2];
  }
  for (auto& p : power) p /= total;
  return power;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RunResult run_fast(const std::string& name, const std::string& values, const std::string& extra = "") {
  const LoadedCase lc = load_case_from_string(constriction_case(values, extra), "constriction.toml");
  RunSettings rs;
  rs.out_dir = fs::temp_directory_path() / name;
  fs::remove_all(rs.out_dir);
  fs::create_directories(rs.out_dir);
  rs.threads = 1;
  rs.quiet = true;
  return run_case(lc, rs, Log());
}

TEST(TubeConstriction, CoarseTubeNeckStaysRoundThenLosesAxisymmetryAtALocatedBifurcation) {
  // inertia_control = false: plain Newton also follows the symmetric branch past the
  // bifurcation (docs/stability.md), so the step after it is the unstable symmetric state.
  const RunResult r = run_fast("memshell_tube_constriction_test", "0.0, -1.0, -2.0, -2.6, -3.0",
                               "[solver]\ninertia_control = false\n");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 5u);
  // Zero pressure: the clamped cylinder of radius R0 is the equilibrium at tension γ.
  // Measured on this mesh: radius_mid 1.0022 R0, neck_radius 0.9984 R0 (case mesh, 2.5 nm:
  // 1.0019 / 0.9987): the limit surface of a 15-gon control polygon against the exact
  // cylinder. Bound 0.5 %: about twice that.
  EXPECT_NEAR(measure(steps[0], "radius_mid") / kR0, 1.0, 0.005);
  record_validation("unloaded tube radius / R0", 1.0, "Derényi ½√(kB/γ)",
                    measure(steps[0], "radius_mid") / kR0, "tube, 3 nm edges, 345 control points");
  EXPECT_NEAR(measure(steps[0], "neck_radius") / kR0, 1.0, 0.005);
  // The neck narrows monotonically (measured 7.060, 2.384, 1.869, 1.706, 1.618 nm) and
  // stays round on the symmetric branch (ratio 1 to 1e-15).
  for (std::size_t k = 1; k < steps.size(); ++k)
    EXPECT_LT(measure(steps[k], "neck_radius"), measure(steps[k - 1], "neck_radius") - 0.05)
        << "step " << k;
  EXPECT_NEAR(measure(steps[1], "neck_radius"), 2.384, 0.01);
  for (const auto& s : steps) EXPECT_NEAR(measure(s, "neck_axes"), 1.0, 1e-6) << s.step;
  // Stable up to -2.6; at -3.0 two negative eigenvalues: a degenerate pair (the cos / sin
  // copies of one non-axisymmetric mode) crossed zero. Measured -1.036e-4 pN/nm twice.
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(steps[k].negative_eigenvalues.value_or(-1), 0);
  EXPECT_EQ(steps[4].negative_eigenvalues.value_or(-1), 2);
  ASSERT_GE(steps[4].smallest_eigenvalues.size(), 2u);
  EXPECT_LT(steps[4].smallest_eigenvalues[0], 0.0);
  EXPECT_NEAR(steps[4].smallest_eigenvalues[1], steps[4].smallest_eigenvalues[0],
              1e-3 * std::abs(steps[4].smallest_eigenvalues[0]));
  // One located bifurcation inside the bracket (-2.6, -3.0): measured -2.94976 (case mesh
  // 2.5 nm: -2.8091, 1.8 nm: -2.7842). Regula falsi stops at 1e-3 of the step: 4e-4 here.
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  const auto& cp = r.summary.critical_points[0];
  EXPECT_EQ(cp.step, 4);
  EXPECT_EQ(cp.type, "bifurcation");
  EXPECT_TRUE(cp.located);
  EXPECT_LT(cp.cosine, 1e-6);
  EXPECT_GT(cp.parameter, -3.0);
  EXPECT_LT(cp.parameter, -2.6);
  EXPECT_NEAR(cp.parameter, -2.9498, 2e-3);
  // The crossing modes: pure azimuthal order m = 1 (a lateral shift of the neck, bowing the
  // tube between the clamps), no axisymmetric (m = 0) and no ovalisation (m = 2) content.
  const std::string vtp = read_text(fs::temp_directory_path() / "memshell_tube_constriction_test" /
                                    "steps" / "step_0004.vtp");
  for (const char* mode : {"mode_0", "mode_1"}) {
    const auto m = azimuthal_content(vtp, mode);
    EXPECT_GT(m[1], 0.99) << mode;
    EXPECT_LT(m[0], 0.01) << mode;
    EXPECT_LT(m[2], 0.01) << mode;
  }
  // Before the crossing the smallest mode is the axisymmetric axial one (in-plane, held by
  // the stabilisation): m = 0.
  const std::string vtp3 = read_text(fs::temp_directory_path() /
                                     "memshell_tube_constriction_test" / "steps" / "step_0003.vtp");
  EXPECT_GT(azimuthal_content(vtp3, "mode_0")[0], 0.99);
}

/// Mean lateral distance from the axis of the limit-surface points within 0.3 nm of the band
/// plane z = 25 (the neck centre's shift; written step VTP).
double neck_shift(const fs::path& vtp) {
  const std::vector<double> X = vtp_array(read_text(vtp), "Points");
  double x = 0.0, y = 0.0;
  int n = 0;
  for (std::size_t i = 0; i + 2 < X.size(); i += 3)
    if (std::abs(X[i + 2] - 25.0) < 0.3) {
      x += X[i];
      y += X[i + 1];
      ++n;
    }
  EXPECT_GT(n, 0);
  return n > 0 ? std::hypot(x, y) / n : 0.0;
}

/// The coarse constriction case with its [continuation] and [solver] sections replaced by
/// `sections` and `modes = true` by `output` (the lines after [output]), run with one thread
/// into <tmp>/memshell_<dir> (also returned in out_dir).
RunResult run_constriction(const std::string& sections, const std::string& output,
                           const std::string& dir, fs::path& out_dir) {
  std::string text = constriction_case("0.0", "");
  const auto c0 = text.find("[continuation]"), c1 = text.find("[output]");
  text.replace(c0, c1 - c0, sections);
  text.replace(text.find("modes = true\n"), 13, output);
  const LoadedCase lc = load_case_from_string(text, dir + ".toml");
  RunSettings rs;
  rs.out_dir = out_dir = fs::temp_directory_path() / ("memshell_" + dir);
  fs::remove_all(rs.out_dir);
  fs::create_directories(rs.out_dir);
  rs.threads = 1;
  rs.quiet = true;
  return run_case(lc, rs, Log());
}

TEST(TubeConstriction, ImperfectTubeFoldsBeforeTheBifurcationOntoAnUnstableBrokenBranch) {
  // The same coarse tube with a small lateral force on the band (0.01 pN along x, on the
  // vertices within 8 nm of the band centre: an imperfection of the m = 1 mode), followed by
  // pseudo-arc-length continuation. A supercritical pitchfork would give a smooth stable path
  // past the perfect tube's p_c = -2.9498; the subcritical one gives a fold at |p| < |p_c|,
  // after which the path returns along the broken-symmetry branch towards smaller |p|, with
  // one negative eigenvalue (a saddle: the barrier between the round and the buckled neck)
  // and a growing lateral shift of the neck.
  fs::path out_dir;
  const RunResult r = run_constriction(
      "[[load]]\ntype = \"patch_force\"\ncenter = [0.0, 0.0, 25.0]\nradius = 8.0\n"
      "direction = [1.0, 0.0, 0.0]\nvalue = 0.01\n"
      "[continuation]\nparameter = \"load.0.value\"\nstart = 0.0\nstop = -3.2\n"
      "steps = 24\nmethod = \"arc_length\"\n"
      "[continuation.arc_length]\nmax_step = 0.15\nmin_step = 1e-5\nmax_steps = 45\n"
      "[solver]\ninertia_control = false\nline_search = false\neigenvalues = 2\n",
      "modes = false\nevery = 5\n", "tube_constriction_imperfect_test", out_dir);
  ASSERT_TRUE(r.converged) << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 46u);  // max_steps after the start
  // One limit point (measured p = -2.84763, 3.5 % below |p_c| = 2.9498 of the perfect tube).
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  const auto& fold = r.summary.critical_points[0];
  EXPECT_EQ(fold.type, "limit_point");
  EXPECT_NEAR(fold.parameter, -2.8476, 2e-3);
  EXPECT_GT(fold.parameter, -2.9498);  // subcritical: before the perfect bifurcation
  const std::size_t kf = static_cast<std::size_t>(fold.step);
  ASSERT_LT(kf + 5, steps.size());
  // Stable up to the fold, one negative eigenvalue on the way back.
  for (std::size_t k = 0; k + 1 < kf; ++k)
    EXPECT_EQ(steps[k].negative_eigenvalues.value_or(-1), 0) << "step " << k;
  for (std::size_t k = kf + 1; k < steps.size(); ++k)
    EXPECT_EQ(steps[k].negative_eigenvalues.value_or(-1), 1) << "step " << k;
  // On the broken branch |p| decreases while the neck moves off the axis (steps/*.vtp every
  // 5 steps): measured shifts 0.011 nm at step 10 (p = -0.85), 0.41 at step 30 (just past
  // the fold), 1.02 nm at the last step (p = -2.711).
  const auto shift = [&](std::size_t k) {
    return neck_shift(out_dir / "steps" / ("step_" + std::string(4 - std::to_string(k).size(), '0') +
                                              std::to_string(k) + ".vtp"));
  };
  EXPECT_GT(steps.back().parameter, fold.parameter + 0.1);  // back to |p| < |p_fold| - 0.1
  const std::size_t k5 = (kf + 5) / 5 * 5;  // the first written step after the fold
  EXPECT_LT(shift(10), 0.05);
  EXPECT_GT(shift(k5), 10.0 * shift(10));
  EXPECT_GT(shift(steps.size() - 1), 2.0 * shift(k5));
}


TEST(TubeConstriction, PerfectTubeLeavesTheBifurcationOntoTheBrokenBranchByArcLength) {
  // The perfect coarse tube (no imperfection) by arc length with branch_switch: the m = 1
  // pair crosses at p_c (count 0 -> 2: a double eigenvalue, the cos/sin pair of the lateral
  // buckling), located by re-solves and classified as a bifurcation; the next point leaves
  // along one mode of the pair and the path follows the broken branch, which runs back to
  // smaller |p| (subcritical), the neck moving off the axis. neck_radius (the mean distance
  // of the band ring from the fixed axis) grows on it, while on the round branch it shrinks
  // with |p|.
  fs::path out_dir;
  const RunResult r = run_constriction(
      "[continuation]\nparameter = \"load.0.value\"\nstart = 0.0\nstop = -3.2\n"
      "steps = 24\nmethod = \"arc_length\"\nbranch_switch = true\n"
      "[continuation.arc_length]\nmax_step = 0.2\nmin_step = 1e-5\nmax_steps = 30\n"
      "[solver]\ntolerance = 1e-9\ninertia_control = false\nline_search = false\n"
      "eigenvalues = 3\n",
      "modes = false\n", "tube_constriction_branch_test", out_dir);
  ASSERT_TRUE(r.converged) << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_FALSE(r.summary.critical_points.empty());
  const auto& cp = r.summary.critical_points.front();
  EXPECT_EQ(cp.type, "bifurcation");
  EXPECT_TRUE(cp.located);
  EXPECT_NEAR(cp.parameter, -2.9498, 0.01 * 2.9498);  // p_c of this mesh (load stepping)
  std::size_t first = steps.size();
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (measure(steps[k], "branch") > 0.5) {
      first = k;
      break;
    }
  ASSERT_EQ(first, static_cast<std::size_t>(cp.step) + 1);  // left at the next point
  ASSERT_LT(first + 8, steps.size());
  const double round_neck = measure(steps[first - 2], "neck_radius");
  // The neck's centroid (neck_offset): on the axis to round-off on the round branch
  // (measured <= 7e-13 nm), off it and moving away on the broken one (measured 0.28 nm at
  // the first point, 1.27 nm at p = -2.598, the last).
  for (std::size_t k = 0; k < first; ++k)
    EXPECT_LT(measure(steps[k], "neck_offset"), 1e-9) << "step " << k;
  EXPECT_GT(measure(steps[first], "neck_offset"), 0.05);
  for (std::size_t k = first + 1; k < steps.size(); ++k) {
    EXPECT_GT(steps[k].parameter, steps[k - 1].parameter) << "step " << k;  // |p| decreasing
    EXPECT_GT(measure(steps[k], "neck_radius"), measure(steps[k - 1], "neck_radius")) << "step " << k;
    EXPECT_GT(measure(steps[k], "neck_offset"), measure(steps[k - 1], "neck_offset")) << "step " << k;
    EXPECT_GE(steps[k].negative_eigenvalues.value_or(1), 1) << "step " << k;  // unstable
  }
  EXPECT_GT(steps.back().parameter, cp.parameter + 0.2);
  EXPECT_GT(measure(steps.back(), "neck_radius"), round_neck + 0.1);
  EXPECT_GT(measure(steps.back(), "neck_offset"), 1.0);
  // Most of the growth of neck_radius (from the fixed axis) is the shift: the ring about the
  // neck's own centre (neck_ring, over the wider band) grows by less than half as much
  // (measured 2.615 -> 2.720 nm against 1.647 -> 2.020).
  EXPECT_LT(measure(steps.back(), "neck_ring") - measure(steps[first], "neck_ring"),
            0.5 * (measure(steps.back(), "neck_radius") - measure(steps[first], "neck_radius")));
}

}  // namespace
}  // namespace memshell::scene
