#include "memshell/output/energy_report.h"

namespace memshell::output {

nlohmann::json energy_report(const EnergyReportInput& in, const discretisation::LoopSurface& s,
                             const discretisation::SurfaceIntegrals& r,
                             const discretisation::HelfrichModuli& moduli) {
  const discretisation::ControlMesh& cm = s.control_mesh();
  nlohmann::json j;
  j["mesh"] = {{"source", in.source}, {"vertices", in.vertices}, {"faces", in.faces},
               {"closed", cm.closed}};
  j["area"] = r.area;
  j["volume"] = r.volume ? nlohmann::json(*r.volume) : nlohmann::json(nullptr);
  j["willmore"] = r.willmore;
  j["gaussian"] = r.gaussian;
  j["bending"] = r.bending;
  j["total"] = r.total;
  j["quadrature_points"] = r.quadrature_points;
  j["quadrature_rule"] = s.rule().size();
  j["wall_time_s"] = in.setup_s + r.wall_time_s;
  j["setup_time_s"] = in.setup_s;
  j["integration_time_s"] = r.wall_time_s;
  j["control_points"] = s.control_count();
  j["dofs"] = 3 * s.control_count();
  j["ghost_control_points"] = cm.ghost_count;
  j["global_subdivisions"] = cm.subdivision_steps;
  j["multi_extraordinary_faces"] = cm.multi_ev_faces;
  j["elements"] = s.elements().size();
  j["fit"] = discretisation::to_string(s.fit_mode());
  j["fit_residual"] = s.fit_residual();
  j["fit_amplification"] = s.fit_amplification();
  j["kB"] = moduli.kB;
  j["kG"] = moduli.kG;
  j["H0"] = moduli.H0;
  return j;
}

}  // namespace memshell::output
