// Critical-point location between two steps (critical_point_location.h).
#include "memshell/driver/critical_point_location.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "memshell/solver/critical_points.h"

namespace memshell::driver {

namespace {

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

std::optional<LocatedCrossing> locate_crossing(scene::Scene& scene, solver::NewtonSolver& newton,
                                               const model::Case& c, const CrossingSteps& s,
                                               const Log& log) {
  if (!solver::crosses_critical(s.a->sample, s.b->sample)) return std::nullopt;
  const int j = std::max(0, std::min(s.a->sample.negative, s.b->sample.negative));
  LocatedCrossing out;
  const bool locate = c.solver.locate_critical;
  out.located = scene::analyse_crossing(scene, newton, *s.from, *s.to, *s.start, *s.a, *s.end,
                                        *s.b, std::max(c.solver.eigenvalues, j + 1), locate,
                                        s.reference);
  const scene::StepCritical& cr = out.located;
  out.record = output::CriticalPointRecord{static_cast<int>(s.record_index),
                                           s.p0 + cr.t * (s.p1 - s.p0),
                                           solver::to_string(cr.classification.type),
                                           cr.eigenvalue,
                                           cr.index,
                                           cr.classification.cosine,
                                           cr.located};
  log.info(std::string("critical point between steps ") + std::to_string(s.step - 1) + " and " +
           std::to_string(s.step) + ": parameter " + fmt("%.8g", out.record.parameter) +
           ", negative eigenvalues " + std::to_string(s.a->sample.negative) + " -> " +
           std::to_string(s.b->sample.negative) + ", " + out.record.type +
           fmt(" (cosine %.2e, %.0f re-solves)", out.record.cosine, cr.samples));
  return out;
}

}  // namespace memshell::driver
