#pragma once
// [[load]]: forces, pressures and displacements; the schema and the parser.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "memshell/model/key_schema.h"
#include "memshell/model/region_selector.h"

namespace memshell::model {

/// [[load]]
struct Load {
  enum class Type { point_force, patch_force, band_pressure, pressure, displacement };
  Type type = Type::point_force;
  RegionSelector where;
  /// Magnitude: pN (point_force, patch_force total), pN/nm² (pressures), nm (displacement).
  double value = 0.0;
  /// ramp = [start, stop]: the magnitude goes linearly over the continuation steps.
  std::optional<std::pair<double, double>> ramp;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit; forces and displacement
  /// band_pressure with `half_width`: the band |(X - center) . axis| <= half_width on the
  /// reference surface, the axis form of the pressure (band_pressure.h) and an optional
  /// smooth edge of width edge_width inside the band (where is then Kind::all).
  struct AxisBand {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< nm, on the axis
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit
    double half_width = 0.0;                           ///< nm
    double edge_width = 0.0;                           ///< nm, 0 = sharp edge
    enum class Profile { step, cosine, tanh };
    Profile profile = Profile::step;
  };
  std::optional<AxisBand> band;
};

struct Case;

SectionSchema load_schema();
/// Parse every [[load]] entry (their keys' lines are recorded in c).
std::vector<Load> parse_loads(const std::vector<Section>& entries, Case& c);
/// Load magnitude at load factor t in [0, 1] (ramp start + t (stop - start), or value).
double load_magnitude(const Load& load, double t);
std::string to_string(Load::Type t);

}  // namespace memshell::model
