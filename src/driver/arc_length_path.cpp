// Pseudo-arc-length continuation as a run's path (arc_length_path.h).
#include "memshell/driver/arc_length_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "memshell/core/error.h"
#include "memshell/driver/critical_point_location.h"
#include "memshell/driver/stability_check.h"
#include "memshell/model/load_section.h"
#include "memshell/model/overrides.h"
#include "memshell/solver/critical_points.h"
#include "memshell/solver/eigen_analysis.h"

namespace memshell::driver {

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// The case with the continuation parameter set to p (loads with a `ramp` at t = (p - start) /
// (stop - start)): p is not one of the listed values.
model::Case case_at_parameter(const model::LoadedCase& loaded, double p) {
  const model::Continuation& k = loaded.model.continuation;
  toml::table table = loaded.table;
  model::set_key_path(table, k.parameter, toml::value<double>(p), loaded.file);
  model::Case c = model::parse_case(table, loaded.file);
  c.continuation = k;
  const double t = (p - k.values.front()) / (k.values.back() - k.values.front());
  for (auto& l : c.loads) l.value = model::load_magnitude(l, t);
  return c;
}

}  // namespace

void ArcLengthPath::check_supported(const model::Case& c, bool resuming) {
  if (resuming)
    throw InputError("--resume is not supported with continuation.method = \"arc_length\" "
                     "(the checkpoint does not hold the path's tangent and step)",
                     c.file, "continuation.method", c.line("continuation.method"));
  // (constraints.area = "local": its Uzawa updates run inside each arc-length point, on its
  // hyperplane.) The rim multipliers' updates do not yet: their re-solves would be at fixed
  // parameter, singular at the limit points arc length is for.
  for (std::size_t bi = 0; bi < c.boundaries.size(); ++bi)
    if (c.boundaries[bi].augmented)
      throw InputError("boundary.enforcement = \"augmented\" (Uzawa updates between steps) "
                       "is not supported with continuation.method = \"arc_length\"",
                       c.file, "boundary[" + std::to_string(bi) + "].enforcement",
                       c.line("boundary[" + std::to_string(bi) + "].enforcement"));
}

ArcLengthPath::ArcLengthPath(const PathContext& context)
    : ctx_(context), c_(context.loaded.model) {
  const scene::Scene& scene = ctx_.scene;
  from_ = scene.parameters(ctx_.step_cases.front());
  to_ = scene.parameters(ctx_.step_cases.back());
  p0_ = c_.continuation.values.front();
  p1_ = c_.continuation.values.back();
  step_start_parameter_ = p0_;
  const double mid = 0.5 * (p0_ + p1_);
  const double mismatch = scene::parameter_mismatch(scene.parameters(case_at_parameter(ctx_.loaded, mid)),
                                             interpolate(from_, to_, (mid - p0_) / (p1_ - p0_)));
  linear_ = !(mismatch > 1e-9);
  if (!linear_)
    ctx_.log.info("arc length: '" + c_.continuation.parameter +
                  fmt("' enters the problem nonlinearly (the midpoint case differs from the "
                      "interpolation by %.3g relative): the scene's numbers are rebuilt from "
                      "the case at each parameter value",
                      mismatch));
}

scene::SceneParameters ArcLengthPath::parameters(double p) const {
  return linear_ ? interpolate(from_, to_, (p - p0_) / (p1_ - p0_))
                 : ctx_.scene.parameters(case_at_parameter(ctx_.loaded, p));
}

std::size_t ArcLengthPath::total_steps() const {
  return static_cast<std::size_t>(c_.continuation.arc_length.max_steps) + 1;
}

double ArcLengthPath::parameter_shown(std::size_t) const {
  return arc_ ? arc_->parameter() : p0_;
}

void ArcLengthPath::resume_after(std::size_t steps) {
  if (steps > 0) throw Error("arc-length continuation cannot resume");
}

bool ArcLengthPath::last_step(std::size_t) const { return arc_->done(); }

std::string ArcLengthPath::end_note() const {
  // Arc length ended by max_steps before `stop`: converged points, say so.
  return arc_ && !arc_->finished() ? arc_->message() : std::string();
}

void ArcLengthPath::begin_step(std::size_t i, assembly::State& state) {
  step_ = i;
  if (!arc_) {
    const auto& k = c_.continuation.arc_length;
    solver::ArcLengthOptions ao;
    ao.start = p0_;
    ao.end = p1_;
    ao.initial_step = k.initial_step;
    ao.min_step = k.min_step;
    ao.max_step = k.max_step;
    ao.max_steps = k.max_steps;
    ao.scale = k.scale;
    arc_ = std::make_unique<solver::ArcLengthContinuation>(
        ctx_.newton, ao, [this](double p, assembly::State&) { ctx_.scene.apply(parameters(p)); },
        ctx_.relaxation.arc_length_hook(&step_), ctx_.newton_log);
  }
  if (!switch_) return;
  // Keller's branch switching (arc_length.h): the first predictor moves along the mode by
  // `branch_amplitude` mean edge lengths (largest control-point component).
  const double umax =
      solver::mode_displacement(ctx_.scene.assembler(), switch_->mode).cwiseAbs().maxCoeff();
  const double ds = c_.continuation.branch_amplitude * ctx_.scene.edge_length() *
                    switch_->mode.norm() / (arc_->scale() * umax);
  state = switch_->state;
  ctx_.scene.apply(parameters(switch_->parameter));
  arc_->switch_branch(state, switch_->parameter, switch_->mode, switch_->mode_multipliers, ds);
  step_start_parameter_ = switch_->parameter;
  branch_start_ = i;
  ++switches_;
  switch_.reset();
}

StepSolution ArcLengthPath::solve(std::size_t i, assembly::State& state) {
  StepSolution step;
  step.start = state;  // re-solves inside the step start here
  if (!(i == 0 ? arc_->start(state, point_) : arc_->next(state, point_)))
    throw StepFailed("arc-length continuation stopped after " + std::to_string(i) +
                         " points: " + arc_->message(),
                     0.0);
  step.parameter = point_.parameter;
  step.target = parameters(step.parameter);
  step.last = point_.newton;
  step.iterations = point_.newton.iterations;
  if (ctx_.relaxation.max_passes() > 0) step.relaxation = ctx_.relaxation.last_report();
  step.series_time = point_.arc_length;  // (the parameter turns back)
  history_.emplace_back(point_.arc_length, step.parameter);
  return step;
}

void ArcLengthPath::locate(std::size_t i, assembly::State& state, StepSolution& step,
                           const scene::StateStability& stability,
                           const scene::StateStability& previous, std::size_t record_index) {
  const scene::SceneParameters from = parameters(step_start_parameter_);
  CrossingSteps s;
  s.step = i;
  s.record_index = record_index;
  s.p0 = step_start_parameter_;
  s.p1 = step.parameter;
  s.from = &from;
  s.to = &step.target;
  s.start = &step.start;
  s.a = &previous;
  s.end = &state;
  s.b = &stability;
  s.reference = scene::CrossingReference::keep;
  const auto crossing = locate_crossing(ctx_.scene, ctx_.newton, c_, s, ctx_.log);
  if (!crossing) return;
  step.critical = crossing->record;
  const scene::StepCritical& cr = crossing->located;
  // A crossing classified as a fold is the path's own turn one point before or after this
  // one (the count and dp/ds change a step apart near a fold); it is recorded where the path
  // turns, not twice.
  if (cr.classification.type == solver::CriticalType::limit_point) {
    ctx_.log.info("  (a fold: recorded where the path turns)");
    step.critical.reset();
  }
  // One switch per run (the branch the path leaves is the one it started on; later
  // bifurcations on the new branch are reported, not followed: a second switch at the pear
  // branch's own bifurcation sent the path round a loop of other branches).
  if (c_.continuation.branch_switch && switches_ == 0 &&
      cr.classification.type == solver::CriticalType::bifurcation && cr.mode.size() > 0) {
    switch_ = Switch{cr.state, s.p0 + cr.state_t * (s.p1 - s.p0), cr.mode, cr.mode_multipliers};
    ctx_.log.info("branch switch requested: the next point leaves the branch at parameter " +
                  fmt("%.8g along the crossing mode", switch_->parameter));
  }
}

output::CriticalPointRecord ArcLengthPath::limit_point(
    std::size_t i, const assembly::State& state, const StepSolution& step,
    const std::optional<scene::StateStability>& stability, std::size_t record_index) {
  // Parameter: the vertex of the parabola p(s) through the last three points, once three
  // points lie on the branch; cosine |q^T F_p| / (|q| |F_p|) with q the smallest eigenmode
  // here and F_p = dF/dp: far from 0 at a limit point (docs/stability.md).
  const auto [s0, q0] = history_[i - 2];
  const auto [s1, q1] = history_[i - 1];
  const auto [s2, q2] = history_[i];
  double p_turn = q1;
  if (i - 2 >= branch_start_)
    p_turn = solver::parabola_vertex(s0, q0, s1, q1, s2, q2).value_or(q1);
  output::CriticalPointRecord cr;
  cr.step = static_cast<int>(record_index);
  cr.parameter = p_turn;
  cr.type = "limit_point";
  cr.located = false;
  if (stability && stability->pairs.ok && stability->pairs.vectors.cols() > 0) {
    const double h = 1e-6 * std::max({std::abs(p0_), std::abs(p1_), std::abs(p1_ - p0_)});
    const Eigen::VectorXd q = stability->pairs.vectors.col(0);
    const Eigen::VectorXd fp = solver::central_difference(
                                   [&](double p) {
                                     ctx_.scene.apply(parameters(p));
                                     return scene::extended_residual(ctx_.scene.assembler(), state);
                                   },
                                   step.parameter, h)
                                   .head(q.size());
    ctx_.scene.apply(parameters(step.parameter));
    cr.cosine = solver::alignment_cosine(q, fp);
    cr.eigenvalue = stability->pairs.values[0];
  }
  ctx_.log.info("limit point between steps " + std::to_string(i - 1) + " and " +
                std::to_string(i) +
                fmt(": parameter %.8g (parabola through the last three points), dp/ds %+.3g -> "
                    "%+.3g, cosine %.3f",
                    p_turn, previous_tangent_, point_.tangent_parameter, cr.cosine));
  return cr;
}

void ArcLengthPath::after_stability(std::size_t i, assembly::State& state, StepSolution& step,
                                    std::optional<scene::StateStability>& stability,
                                    const std::optional<scene::StateStability>& previous,
                                    std::size_t record_index, StabilityCheck&) {
  // Where the path turns, the limit point below (re-solves at fixed p are singular there); a
  // change of the count without a turn is a crossing of the branch (a bifurcation). Not
  // across a branch switch: the previous step is on the other branch.
  const bool turned = i >= 2 && point_.tangent_parameter * previous_tangent_ < 0.0;
  if (stability && previous && i > 0 && !(turned || i <= branch_start_))
    locate(i, state, step, *stability, *previous, record_index);
  if (turned && i > branch_start_) step.critical = limit_point(i, state, step, stability, record_index);
  // The scaled path length s (parameter units) and dp/ds of the arriving secant (a sign
  // change = a limit point); the branch switches done before this point.
  step.measures.emplace_back("arc_length", point_.arc_length);
  step.measures.emplace_back("arc_dp_ds", point_.tangent_parameter);
  if (c_.continuation.branch_switch)
    step.measures.emplace_back("branch", static_cast<double>(switches_));
  previous_tangent_ = point_.tangent_parameter;
  step_start_parameter_ = step.parameter;
}

}  // namespace memshell::driver
