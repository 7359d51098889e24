// Detection, location and classification of critical points (critical_points.h).
#include "memshell/solver/critical_points.h"

#include <algorithm>
#include <cmath>

namespace memshell::solver {

const char* to_string(CriticalType t) {
  return t == CriticalType::limit_point ? "limit_point" : "bifurcation";
}

bool crosses_critical(const StabilitySample& a, const StabilitySample& b) {
  if (a.negative >= 0 && b.negative >= 0) return a.negative != b.negative;
  if (a.eigenvalues.size() > 0 && b.eigenvalues.size() > 0)
    return (a.eigenvalues[0] < 0.0) != (b.eigenvalues[0] < 0.0);
  return false;
}

double alignment_cosine(const Eigen::VectorXd& q, const Eigen::VectorXd& f) {
  const double scale = q.norm() * f.norm();
  return scale > 0.0 ? std::abs(q.dot(f)) / scale : 0.0;
}

Eigen::VectorXd central_difference(const std::function<Eigen::VectorXd(double)>& F, double p,
                                   double h) {
  const Eigen::VectorXd plus = F(p + h);
  const Eigen::VectorXd minus = F(p - h);
  return (plus - minus) / (2.0 * h);
}

std::optional<double> parabola_vertex(double s0, double p0, double s1, double p1, double s2,
                                      double p2) {
  // Newton's form p(s) = p0 + d1 (s - s0) + a2 (s - s0)(s - s1): divided differences d1 and
  // a2; the vertex where p'(s) = d1 + a2 (2 s - s0 - s1) = 0.
  const double d1 = (p1 - p0) / (s1 - s0), a2 = ((p2 - p1) / (s2 - s1) - d1) / (s2 - s0);
  if (!(a2 != 0.0 && std::isfinite(a2))) return std::nullopt;
  const double sv = 0.5 * (s0 + s1) - d1 / (2.0 * a2);
  if (!(sv >= s0 && sv <= s2)) return std::nullopt;
  return p0 + d1 * (sv - s0) + a2 * (sv - s0) * (sv - s1);
}

Classification classify_critical(const Eigen::VectorXd& null_vector,
                                 const Eigen::VectorXd& dF_dp, double tolerance) {
  Classification c;
  c.cosine = std::min(1.0, alignment_cosine(null_vector, dF_dp));
  c.type = c.cosine < tolerance ? CriticalType::bifurcation : CriticalType::limit_point;
  return c;
}

namespace {

/// mu_j of a sample, if computed.
std::optional<double> crossing_value(const StabilitySample& s, int j) {
  if (j < s.eigenvalues.size()) return s.eigenvalues[j];
  return std::nullopt;
}

}  // namespace

CriticalLocation locate_critical(const StabilitySample& a, const StabilitySample& b,
                                 const SampleAt& sample, const LocateOptions& options) {
  CriticalLocation out;
  out.index = a.negative >= 0 && b.negative >= 0 ? std::min(a.negative, b.negative) : 0;
  const int j = out.index;
  StabilitySample lo = a, hi = b;
  std::optional<double> f_lo = crossing_value(lo, j), f_hi = crossing_value(hi, j);
  auto bracketed = [&] { return f_lo && f_hi && ((*f_lo < 0.0) != (*f_hi < 0.0)); };
  if (!bracketed() && !(lo.negative >= 0 && hi.negative >= 0 && lo.negative != hi.negative)) {
    out.lower = lo;
    out.upper = hi;
    return out;  // nothing to follow
  }
  // Illinois weights: the retained end's value is halved when the same end moves twice.
  double w_lo = 1.0, w_hi = 1.0;
  int last_side = 0;  // -1 lower moved, +1 upper moved
  bool bisect_next = false;
  const double width0 = std::abs(b.parameter - a.parameter);
  double width_ref = width0;  // bracket width two regula-falsi steps ago
  int falsi_steps = 0;
  while (out.samples < options.max_samples &&
         std::abs(hi.parameter - lo.parameter) > options.tolerance * width0) {
    double p = 0.5 * (lo.parameter + hi.parameter);
    const bool falsi = bracketed() && !bisect_next;
    if (falsi) {
      const double fl = w_lo * *f_lo, fh = w_hi * *f_hi;
      p = (fl * hi.parameter - fh * lo.parameter) / (fl - fh);
      // Stay strictly inside the bracket (round-off at a flat end).
      const double w = 1e-3 * std::abs(hi.parameter - lo.parameter);
      p = std::clamp(p, std::min(lo.parameter, hi.parameter) + w,
                     std::max(lo.parameter, hi.parameter) - w);
    }
    ++out.samples;
    const std::optional<StabilitySample> s = sample(p);
    if (!s) {
      if (!falsi) break;  // the midpoint failed too: give up with the bracket so far
      bisect_next = true;
      continue;
    }
    bisect_next = false;
    const std::optional<double> f = crossing_value(*s, j);
    bool lower_side;
    if (f && bracketed()) {
      if (*f == 0.0) {
        lo = hi = *s;
        f_lo = f_hi = f;
        break;
      }
      lower_side = (*f < 0.0) == (*f_lo < 0.0);
    } else if (s->negative >= 0 && lo.negative >= 0) {
      lower_side = s->negative == lo.negative;
    } else {
      lower_side = false;  // unknown: shrink towards a (the first crossing)
    }
    const int side = lower_side ? -1 : 1;
    if (lower_side) {
      lo = *s;
      f_lo = f;
      w_lo = 1.0;
      if (last_side == -1) w_hi *= 0.5;
    } else {
      hi = *s;
      f_hi = f;
      w_hi = 1.0;
      if (last_side == 1) w_lo *= 0.5;
    }
    last_side = side;
    // Safeguard (Dekker's idea): two regula-falsi steps that together did not halve the
    // bracket are followed by a bisection. The crossing function can be kinked (mu_j is the
    // smallest of several eigenvalues: a flat in-plane mode until the crossing one passes
    // below it).
    const double width = std::abs(hi.parameter - lo.parameter);
    if (falsi) {
      if (++falsi_steps == 2) {
        falsi_steps = 0;
        if (width > 0.5 * width_ref) bisect_next = true;
        width_ref = width;
      }
    } else {
      falsi_steps = 0;
      width_ref = width;
    }
  }
  out.ok = true;
  out.lower = lo;
  out.upper = hi;
  if (bracketed()) {
    out.parameter = (*f_lo * hi.parameter - *f_hi * lo.parameter) / (*f_lo - *f_hi);
    out.eigenvalue = std::abs(out.parameter - lo.parameter) <= std::abs(out.parameter - hi.parameter)
                         ? *f_lo
                         : *f_hi;
  } else {
    out.parameter = lo.parameter == hi.parameter ? lo.parameter : 0.5 * (lo.parameter + hi.parameter);
    out.eigenvalue = f_hi ? *f_hi : (f_lo ? *f_lo : 0.0);
  }
  return out;
}

}  // namespace memshell::solver
