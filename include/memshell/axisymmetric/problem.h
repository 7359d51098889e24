#pragma once
// The input of the axisymmetric solver: an axisymmetric Helfrich membrane, one meridian
// from an inner end (arc length s = 0) to an outer end (s = L), each end a pole on the axis
// or a rim circle. Units nm, pN, pN nm; energy density per unit area
//   w = kB (H - H0)^2 + kG K     (kB = 2 kappa, the paper's form),
// plus the tension reservoir gamma A and the pressure work -p V. The meridian is
// (r(s), z(s)) with tangent (cos psi, sin psi); H = (psi' + sin psi / r) / 2, so a sphere run
// from its lower pole (psi = 0) to its upper pole (psi = pi) has H = 1/R with the outward
// normal, as everywhere in memshell.
//
// Shaped as a plain struct so that a case file (or a test) fills it field by field; every
// field name below is also the key that validate_problem names in its errors.

#include <optional>
#include <string>

namespace memshell::axisymmetric {

/// H0 as a function of the area coordinate a (the membrane area between the inner end and
/// the point, nm^2): a coat of spontaneous curvature coat_H0 covering the first coat_area nm^2,
/// the rest at H0, blended by a tanh so that Newton sees a smooth field. Profile::area blends
/// over coat_width nm^2 of area:
///   H0(a) = H0 + (coat_H0 - H0) (1 - tanh((a - coat_area) / coat_width)) / 2;
/// Profile::radius over coat_width nm of rho = sqrt(a / pi), the radius of the flat disk of the
/// same area (the 3D cases' disk_tanh field, whose coordinate is the flat reference radius):
///   H0(a) = H0 + (coat_H0 - H0) (1 - tanh((rho - sqrt(coat_area / pi)) / coat_width)) / 2.
/// Because the coat is tied to area and the area coordinate travels with the membrane, the
/// coat keeps its area when the shape changes (local incompressibility of the coated region).
struct SpontaneousCurvature {
  enum class Profile { area, radius };
  double H0 = 0.0;          ///< background spontaneous curvature (1/nm)
  double coat_H0 = 0.0;     ///< the coat's spontaneous curvature (1/nm)
  double coat_area = 0.0;   ///< coat area from the inner end (nm^2); 0: no coat
  double coat_width = 1.0;  ///< blending width, > 0 (nm^2 for Profile::area, nm for radius)
  Profile profile = Profile::area;
};

/// One end of the meridian. A pole sits on the axis (r = 0) and is regular: psi = 0 or pi,
/// no point force there (a point force makes the curvature diverge as ln s; a tether is
/// pulled by a rim instead, the edge of a rigid patch of radius r, as in the 3D cases).
/// A rim is a circle; each of r, z, psi is either prescribed or free, and a free one obeys
/// its natural condition: free r -> radial force, free z -> axial force, free psi -> zero
/// bending moment (with the kG boundary term).
struct End {
  enum class Kind { pole, rim };
  Kind kind = Kind::rim;
  std::optional<double> r;    ///< rim radius (nm), prescribed when set; poles: r = 0
  std::optional<double> z;    ///< height (nm), prescribed when set
  std::optional<double> psi;  ///< tangent angle (rad), prescribed when set; poles: 0 or pi
  double radial_force = 0.0;  ///< total force along +r on a free-r rim (pN)
  double guess_r = 0.0;       ///< initial-guess radius of a rim whose r is free (nm)
  double axial_force = 0.0;   ///< total force along +z on a free-z rim (pN)
  /// A membrane reservoir pulling a free-r rim outwards with tension frame_tension (pN/nm):
  /// the work -frame_tension pi r^2 of the area the rim encloses, a radial force
  /// 2 pi r frame_tension on top of radial_force (the 3D cases' sliding rim under tension).
  double frame_tension = 0.0;
};

/// Everything that defines one equilibrium problem.
struct Problem {
  double kB = 0.0;        ///< bending modulus kB = 2 kappa (pN nm), > 0
  double kG = 0.0;        ///< Gaussian modulus (pN nm)
  double tension = 0.0;   ///< reservoir tension gamma (pN/nm), >= 0
  double pressure = 0.0;  ///< pressure difference p (pN/nm^2), inflating for p > 0
  SpontaneousCurvature H0;
  End inner;  ///< s = 0
  End outer;  ///< s = L
  /// Initial-guess radius for a closed (pole-pole) surface (nm); 0: 2 gamma / p.
  double guess_radius = 0.0;
  /// Total membrane area held fixed (nm^2), when set: a global area constraint whose
  /// multiplier adds to the tension (Solution::tension). With a frame-tension rim this is the
  /// 3D cases' locally incompressible disk, whose area is the reference disk's.
  std::optional<double> area;
};

/// The load parameter that continuation ramps (and that a plain solve may set).
/// coat_H0 and coat_area ramp the coat (SpontaneousCurvature) at fixed profile and width.
enum class Load {
  inner_height,
  inner_force,
  inner_angle,
  outer_height,
  outer_angle,
  pressure,
  coat_H0,
  coat_area
};

/// The name of a load as a case file would write it ("inner.z", "inner.axial_force", ...).
std::string load_name(Load load);

/// Throws memshell::InputError naming the field (e.g. "outer.psi") when the problem is not
/// a well-posed axisymmetric problem: non-finite or negative moduli, a pole with r set or
/// with psi not 0 / pi, a rim without a radius where one is needed, both ends' heights
/// prescribed through a pole (which needs a point force), two poles without a finite guess.
void validate_problem(const Problem& problem);

/// Throws InputError when `load` cannot drive `problem` (e.g. inner_height on a free-z end).
void validate_load(const Problem& problem, Load load);

}  // namespace memshell::axisymmetric
