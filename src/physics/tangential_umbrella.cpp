#include "memshell/physics/tangential_umbrella.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "memshell/core/error.h"
#include "memshell/physics/dual.h"

namespace memshell::physics {

namespace {

using Mat3N = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxUmbrellaVariables>;

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

int valence_of(const Eigen::Ref<const Eigen::MatrixX3d>& x) {
  const int k = static_cast<int>(x.rows()) - 1;
  if (k < 2 || k > kMaxUmbrellaValence)
    throw Error("tangential umbrella: valence " + std::to_string(k) + " outside 2.." +
                std::to_string(kMaxUmbrellaValence));
  return k;
}

/// Faces of the fan as neighbour pairs (a, b); calls f(a, b) for each.
template <class F>
void for_each_face(int k, bool closed, F&& f) {
  for (int a = 0; a + 1 < k; ++a) f(a, a + 1);
  if (closed) f(k - 1, 0);
}

/// H(v) of the header: the Hessian of v . s / |s| with respect to s.
Eigen::Matrix3d normalised_hessian(const Eigen::Vector3d& n, double ns, const Eigen::Vector3d& v) {
  const double nv = n.dot(v);
  return (3.0 * nv * n * n.transpose() - nv * Eigen::Matrix3d::Identity() - v * n.transpose() -
          n * v.transpose()) /
         (ns * ns);
}

}  // namespace

Eigen::Vector3d fan_area_vector(const Eigen::Ref<const Eigen::MatrixX3d>& x, bool closed) {
  const int k = valence_of(x);
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  const Eigen::Vector3d c = x.row(0).transpose();
  for_each_face(k, closed, [&](int a, int b) {
    s += (x.row(a + 1).transpose() - c).cross(x.row(b + 1).transpose() - c);
  });
  return s;
}

namespace {
double weight(const Eigen::VectorXd& weights, int j) { return weights.size() ? weights[j] : 1.0; }
}  // namespace

Eigen::Vector3d tangential_umbrella(const Eigen::Ref<const Eigen::MatrixX3d>& x, bool closed,
                                    const Eigen::VectorXd& weights) {
  const int k = valence_of(x);
  const Eigen::Vector3d s = fan_area_vector(x, closed);
  const double ns = s.norm();
  if (!(ns > 0.0)) throw Error("tangential umbrella: degenerate fan (zero area)");
  const Eigen::Vector3d n = s / ns;
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int j = 0; j < k; ++j)
    d += weight(weights, j) * (x.row(0) - x.row(j + 1)).transpose();
  return d - n * n.dot(d);
}

Eigen::VectorXd mean_value_weights(const Eigen::Ref<const Eigen::MatrixX3d>& x) {
  const int k = valence_of(x);
  const Eigen::Vector3d s = fan_area_vector(x, true);
  if (!(s.norm() > 0.0)) throw Error("mean value weights: degenerate fan (zero area)");
  const Eigen::Vector3d n = s.normalized();
  std::vector<Eigen::Vector3d> u(k);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d e = (x.row(j + 1) - x.row(0)).transpose();
    u[j] = e - n * n.dot(e);
  }
  // tan(alpha_j / 2) for the angle alpha_j between u_j and u_{j+1}, signed by the normal.
  std::vector<double> t(k);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d& a = u[j];
    const Eigen::Vector3d& b = u[(j + 1) % k];
    const double sine = n.dot(a.cross(b)), cosine = a.dot(b);
    const double alpha = std::atan2(sine, cosine);
    if (!(alpha > 0.0 && alpha < M_PI))
      throw Error("mean value weights: the fan is not star-shaped about its centre");
    t[j] = std::tan(0.5 * alpha);
  }
  Eigen::VectorXd w(k);
  for (int j = 0; j < k; ++j) w[j] = (t[(j + k - 1) % k] + t[j]) / u[j].norm();
  return w * (k / w.sum());
}

double weighted_tangential_umbrella(const Eigen::Ref<const Eigen::MatrixX3d>& x, bool closed,
                                    const Eigen::Vector3d& w, UmbrellaGradient* grad,
                                    UmbrellaHessian* hess, const Eigen::VectorXd& weights) {
  const int k = valence_of(x);
  const int nu = 3 * k;
  const Eigen::Vector3d c = x.row(0).transpose();
  auto u = [&](int j) -> Eigen::Vector3d { return x.row(j + 1).transpose() - c; };

  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Mat3N ds = Mat3N::Zero(3, nu);
  for_each_face(k, closed, [&](int a, int b) {
    s += u(a).cross(u(b));
    ds.middleCols<3>(3 * a) -= cross_matrix(u(b));
    ds.middleCols<3>(3 * b) += cross_matrix(u(a));
  });
  const double ns = s.norm();
  if (!(ns > 0.0)) throw Error("tangential umbrella: degenerate fan (zero area)");
  const Eigen::Vector3d n = s / ns;
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int j = 0; j < k; ++j) d -= weight(weights, j) * u(j);

  const double A = w.dot(n), B = n.dot(d);
  const double value = w.dot(d) - A * B;
  if (!grad && !hess) return value;

  // Gradients in the u (dd = -w_j I per neighbour: dd^T v is -w_j v in block j).
  UmbrellaGradient gA = ds.transpose() * (P * w) / ns;
  UmbrellaGradient gB = ds.transpose() * (P * d) / ns;
  for (int j = 0; j < k; ++j) gB.segment<3>(3 * j) -= weight(weights, j) * n;
  UmbrellaGradient gu(nu);
  for (int j = 0; j < k; ++j) gu.segment<3>(3 * j) = -weight(weights, j) * w;
  gu -= B * gA + A * gB;

  const int nx = nu + 3;
  if (grad) {
    grad->resize(nx);
    grad->head<3>().setZero();
    for (int j = 0; j < k; ++j) grad->head<3>() -= gu.segment<3>(3 * j);
    grad->tail(nu) = gu;
  }
  if (!hess) return value;

  // hess_u = -(gA gB^T + gB gA^T) + ds^T [-B H(w) - A H(d)] ds + S(-(B P w + A P d) / |s|)
  //          - A (ds^T P dd + dd^T P ds) / |s|
  UmbrellaHessian hu(nu, nu);
  hu.noalias() = -(gA * gB.transpose() + gB * gA.transpose());
  const Eigen::Matrix3d Hs = -B * normalised_hessian(n, ns, w) - A * normalised_hessian(n, ns, d);
  hu.noalias() += ds.transpose() * Hs * ds;
  const Eigen::Matrix3d vx = cross_matrix(-(B * (P * w) + A * (P * d)) / ns);
  for_each_face(k, closed, [&](int a, int b) {
    hu.block<3, 3>(3 * a, 3 * b) -= vx;
    hu.block<3, 3>(3 * b, 3 * a) += vx;
  });
  // ds^T P dd: column block l of dd is -w_l I, so the product's block (., l) is -w_l ds^T P.
  const Mat3N Pds = P * ds / ns;
  for (int l = 0; l < k; ++l) {
    hu.middleCols<3>(3 * l) += A * weight(weights, l) * Pds.transpose();
    hu.middleRows<3>(3 * l) += A * weight(weights, l) * Pds;
  }

  // To the x: H_x = M^T H_u M with u_j = x_j - x_c.
  hess->resize(nx, nx);
  hess->bottomRightCorner(nu, nu) = hu;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxUmbrellaVariables> row_sum =
      Eigen::MatrixXd::Zero(3, nu);
  for (int j = 0; j < k; ++j) row_sum += hu.middleRows<3>(3 * j);
  hess->topRightCorner(3, nu) = -row_sum;
  hess->bottomLeftCorner(nu, 3) = -row_sum.transpose();
  Eigen::Matrix3d corner = Eigen::Matrix3d::Zero();
  for (int l = 0; l < k; ++l) corner += row_sum.middleCols<3>(3 * l);
  hess->topLeftCorner<3, 3>() = corner;
  return value;
}

}  // namespace memshell::physics

namespace memshell::physics {

namespace {
template <class S>
S loop_spacing_value(const std::array<S, 9>& z, const Eigen::Vector2d& w) {
  S a2 = S(0.0), ae = S(0.0);
  for (int c = 0; c < 3; ++c) {
    const S a = z[6 + c] - z[3 + c];
    const S e = w[0] * (z[c] - z[3 + c]) + w[1] * (z[c] - z[6 + c]);
    a2 = a2 + a * a;
    ae = ae + a * e;
  }
  return ae / sqrt(a2);
}
}  // namespace

double loop_spacing(const Eigen::Ref<const Eigen::MatrixX3d>& x, const Eigen::Vector2d& weights,
                    Eigen::Matrix<double, 9, 1>* grad, Eigen::Matrix<double, 9, 9>* hess) {
  using D = Dual<2, 9>;
  std::array<D, 9> z;
  for (int i = 0; i < 9; ++i) z[i] = D::variable(x(i / 3, i % 3), i);
  const D f = loop_spacing_value(z, weights);
  if (!std::isfinite(f.v)) throw Error("loop spacing: coincident loop neighbours");
  if (grad) *grad = f.g;
  if (hess) *hess = f.h.full();
  return f.v;
}

Eigen::Vector2d loop_spacing_weights(const Eigen::Ref<const Eigen::MatrixX3d>& x) {
  const Eigen::Vector3d c = x.row(0).transpose(), p = x.row(1).transpose(), n = x.row(2).transpose();
  const Eigen::Vector3d t = (n - p).normalized();
  const double sp = t.dot(c - p), sn = t.dot(n - c);
  if (!(sp > 0.0 && sn > 0.0)) throw Error("loop spacing: the point is not between its neighbours");
  return Eigen::Vector2d(2.0 * sn / (sp + sn), 2.0 * sp / (sp + sn));
}

}  // namespace memshell::physics
