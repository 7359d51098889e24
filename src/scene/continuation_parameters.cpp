// The continuation parameters, one entry each (continuation_parameters.h).
#include "memshell/scene/continuation_parameters.h"

#include <cmath>
#include <numbers>

#include "memshell/physics/bending.h"
#include "memshell/physics/frame_tension.h"
#include "memshell/physics/gaussian.h"
#include "memshell/physics/pressure.h"
#include "memshell/physics/slope_penalty.h"
#include "memshell/physics/surface_force.h"
#include "memshell/physics/band_pressure.h"
#include "memshell/physics/tension.h"

namespace memshell::scene {

namespace {

constexpr double kPi = std::numbers::pi;

// material.kB: the bending modulus on every quadrature point.
ContinuationParameter bending_modulus() {
  return {.name = "kB",
          .read = [](const Case& c, const ParameterSources&) {
            return std::vector<double>{c.material.kB};
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            t.membrane.bending->modulus() = physics::QuadratureField(v[0]);
          }};
}

// material.kG: the Gaussian modulus (its term is built when kG != 0 in some step). A list of
// its own for the linearity check, so that the other scalars are compared as before it.
ContinuationParameter gaussian_modulus() {
  return {.name = "kG",
          .scalar = false,
          .read = [](const Case& c, const ParameterSources&) {
            return std::vector<double>{c.material.kG};
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            if (t.membrane.gaussian) t.membrane.gaussian->set_modulus(v[0]);
          }};
}

// material.H0 / material.H0_field: the spontaneous curvature at every quadrature point,
// one number for the bending term when it is constant.
ContinuationParameter spontaneous_curvature() {
  return {.name = "H0",
          .scalar = false,
          .read = [](const Case&, const ParameterSources& s) { return s.H0; },
          .apply = [](const std::vector<double>& H0, ParameterTargets& t) {
            bool constant = true;
            for (double v : H0) constant &= v == (H0.empty() ? 0.0 : H0.front());
            if (constant) {
              t.membrane.bending->spontaneous_curvature() =
                  physics::QuadratureField(H0.empty() ? 0.0 : H0[0]);
              return;
            }
            std::vector<std::vector<double>> v(t.qp.counts.size());
            std::size_t off = 0;
            for (std::size_t e = 0; e < t.qp.counts.size(); ++e) {
              v[e].assign(H0.begin() + off, H0.begin() + off + t.qp.counts[e]);
              off += t.qp.counts[e];
            }
            t.membrane.bending->spontaneous_curvature() = physics::QuadratureField::from_values(v);
          }};
}

// constraints.tension: the reservoir's tension.
ContinuationParameter tension() {
  return {.name = "tension",
          .read = [](const Case& c, const ParameterSources&) {
            return std::vector<double>{c.constraints.tension};
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            if (t.membrane.tension) t.membrane.tension->set_tension(v[0]);
          }};
}

// constraints.pressure plus the pressure loads: the pressure on a closed surface.
ContinuationParameter pressure() {
  return {.name = "pressure",
          .read = [](const Case& c, const ParameterSources&) {
            return std::vector<double>{total_pressure(c)};
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            if (t.membrane.pressure) t.membrane.pressure->set_pressure(v[0]);
          }};
}

// load.N.value: forces, band pressures and imposed displacements, one per [[load]].
ContinuationParameter load_values() {
  return {.name = "load_values",
          .scalar = false,
          .read = [](const Case& c, const ParameterSources&) {
            std::vector<double> v;
            for (const auto& l : c.loads) v.push_back(l.value);
            return v;
          },
          .apply = [](const std::vector<double>& values, ParameterTargets& t) {
            for (const auto& lh : t.loads.loads) {
              const Load& l = t.built.loads[lh.load];
              const double value = values[lh.load];
              if (lh.force) lh.force->set_force(value * l.direction.normalized());
              if (lh.band) {
                physics::QuadratureField& f = lh.band->pressure();
                for (int e : lh.band_elements)
                  for (int q = 0; q < t.qp.counts[e]; ++q)
                    f.at(e, q) = lh.band_profile.empty() ? value : value * lh.band_profile[e][q];
              }
              for (int fi : lh.fixed) {
                const auto& fd = t.fixed[fi];
                const double target = t.X0(fd.control.value, fd.component) +
                                      value * l.direction.normalized()[fd.component];
                t.assembler.set_fixed_value(fd.control, fd.component, target);
              }
            }
          }};
}

// The global area constraint's target: the initial area (a load-step ramp starts there).
ContinuationParameter area_target() {
  return {.name = "area_target",
          .read = [](const Case&, const ParameterSources& s) {
            return std::vector<double>{s.initial_area};
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            if (t.area_constraint >= 0) t.assembler.set_constraint_target(t.area_constraint, v[0]);
          }};
}

// constraints.reduced_volume / volume_value: the volume constraint's target (nm^3), or the
// initial volume.
ContinuationParameter volume_target() {
  return {.name = "volume_target",
          .read = [](const Case& c, const ParameterSources& s) {
            if (c.constraints.reduced_volume) {
              const double RA = std::sqrt(s.initial_area / (4.0 * kPi));
              return std::vector<double>{*c.constraints.reduced_volume * 4.0 * kPi / 3.0 * RA *
                                         RA * RA};
            }
            if (c.constraints.volume == Constraints::Volume::value)
              return std::vector<double>{c.constraints.volume_value};
            return std::vector<double>{s.initial_volume};
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            if (t.volume_constraint >= 0)
              t.assembler.set_constraint_target(t.volume_constraint, v[0]);
          }};
}

// boundary.N.angle_deg: the slope of each rim (rad), one per [[boundary]].
ContinuationParameter slope_angles() {
  return {.name = "slope_angles",
          .scalar = false,
          .read = [](const Case& c, const ParameterSources&) {
            std::vector<double> v;
            for (const auto& b : c.boundaries) v.push_back(b.angle_deg * kPi / 180.0);
            return v;
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            for (auto& [bi, term] : t.rims.slopes) term->set_angle(v[bi]);
          }};
}

// boundary.N.tension: the frame tension of each rim (pN/nm), one per [[boundary]].
ContinuationParameter rim_tensions() {
  return {.name = "rim_tensions",
          .scalar = false,
          .read = [](const Case& c, const ParameterSources&) {
            std::vector<double> v;
            for (const auto& b : c.boundaries) v.push_back(b.tension);
            return v;
          },
          .apply = [](const std::vector<double>& v, ParameterTargets& t) {
            if (t.frame_tension.term)
              t.frame_tension.term->set_tension(
                  v[static_cast<std::size_t>(t.frame_tension.boundary)]);
          }};
}

}  // namespace

std::vector<ContinuationParameter> continuation_parameters() {
  return {bending_modulus(), gaussian_modulus(),   spontaneous_curvature(), tension(),
          pressure(),        load_values(),        area_target(),           volume_target(),
          slope_angles(),    rim_tensions()};
}

}  // namespace memshell::scene
