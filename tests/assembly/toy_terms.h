#pragma once
// Toy terms and meshes for the assembly and solver tests: linear triangles (3 controls,
// one quadrature point at the centroid) in the ElementBasis layout, with analytic energy,
// gradient and Hessian. They stand in for the physics terms (which are tested on their
// own); the assembly and the solvers are generic over physics::Term.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "memshell/discretisation/element_basis.h"
#include "memshell/physics/term.h"

namespace memshell::toy {

using discretisation::ElementBasis;
using physics::ElementState;
using physics::EnergyCategory;

inline Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Linear triangle basis: N = (1 - xi1 - xi2, xi1, xi2) at the centroid, weight 1/2.
inline ElementBasis linear_triangle(int a, int b, int c, int face) {
  ElementBasis e;
  e.controls = {discretisation::ControlId(a), discretisation::ControlId(b),
                discretisation::ControlId(c)};
  e.weights = {0.5};
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(3, 6);
  values.col(0).setConstant(1.0 / 3.0);
  values.col(1) << -1, 1, 0;
  values.col(2) << -1, 0, 1;
  e.set_values(std::move(values));
  e.parameters = Eigen::MatrixX2d::Constant(1, 2, 1.0 / 3.0);
  e.face = mesh::FaceId(face);
  return e;
}

/// A two-node edge element (boundary domain), weight 1, N = (1/2, 1/2).
inline ElementBasis linear_edge(int a, int b) {
  ElementBasis e;
  e.controls = {discretisation::ControlId(a), discretisation::ControlId(b)};
  e.weights = {1.0};
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(2, 6);
  values.col(0).setConstant(0.5);
  values.col(1) << -1, 1;
  e.set_values(std::move(values));
  e.parameters = Eigen::MatrixX2d::Constant(1, 2, 0.5);
  return e;
}

/// (nx+1) x (ny+1) grid on [0, lx] x [0, ly] in the plane z = 0, two triangles per cell.
struct Grid {
  int nx = 0, ny = 0;
  Eigen::MatrixX3d x;
  std::vector<ElementBasis> triangles;
  std::vector<ElementBasis> edges;  // boundary edges
  std::vector<int> boundary_vertices;
  int vertex(int i, int j) const { return j * (nx + 1) + i; }
};

inline Grid make_grid(int nx, int ny, double lx = 1.0, double ly = 1.0) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.x.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) g.x.row(g.vertex(i, j)) << lx * i / nx, ly * j / ny, 0.0;
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v00 = g.vertex(i, j), v10 = g.vertex(i + 1, j), v01 = g.vertex(i, j + 1),
                v11 = g.vertex(i + 1, j + 1);
      g.triangles.push_back(linear_triangle(v00, v10, v11, f++));
      g.triangles.push_back(linear_triangle(v00, v11, v01, f++));
    }
  for (int i = 0; i < nx; ++i) {
    g.edges.push_back(linear_edge(g.vertex(i, 0), g.vertex(i + 1, 0)));
    g.edges.push_back(linear_edge(g.vertex(i + 1, ny), g.vertex(i, ny)));
  }
  for (int j = 0; j < ny; ++j) {
    g.edges.push_back(linear_edge(g.vertex(nx, j), g.vertex(nx, j + 1)));
    g.edges.push_back(linear_edge(g.vertex(0, j + 1), g.vertex(0, j)));
  }
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      if (i == 0 || j == 0 || i == nx || j == ny) g.boundary_vertices.push_back(g.vertex(i, j));
  return g;
}

/// Springs on the element's edges: E = k/2 sum (|x_i - x_j| - s |X_i - X_j|)^2 (s < 1:
/// pre-tension). Hessian block of one spring: k [u u^T + (l - L)/l (I - u u^T)].
class SpringTerm : public physics::Term {
 public:
  SpringTerm(double k, double prestretch) : k_(k), s_(prestretch) {}
  std::string name() const override { return "springs"; }
  EnergyCategory category() const override { return EnergyCategory::tension; }
  double energy(const ElementState& e) const override {
    double sum = 0.0;
    for_edges(e, [&](int i, int j, double l, double rest, const Eigen::Vector3d&) {
      sum += 0.5 * k_ * (l - rest) * (l - rest);
    });
    return sum;
  }
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override {
    g.setZero();
    for_edges(e, [&](int i, int j, double l, double rest, const Eigen::Vector3d& u) {
      g.segment<3>(3 * i) += k_ * (l - rest) * u;
      g.segment<3>(3 * j) -= k_ * (l - rest) * u;
    });
  }
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override {
    h.setZero();
    for_edges(e, [&](int i, int j, double l, double rest, const Eigen::Vector3d& u) {
      const Eigen::Matrix3d uu = u * u.transpose();
      const Eigen::Matrix3d b = k_ * (uu + (l - rest) / l * (Eigen::Matrix3d::Identity() - uu));
      h.block<3, 3>(3 * i, 3 * i) += b;
      h.block<3, 3>(3 * j, 3 * j) += b;
      h.block<3, 3>(3 * i, 3 * j) -= b;
      h.block<3, 3>(3 * j, 3 * i) -= b;
    });
  }

 private:
  template <class F>
  void for_edges(const ElementState& e, F&& f) const {
    const int n = static_cast<int>(e.x.rows());
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      if (n == 2 && i == 1) break;
      const Eigen::Vector3d d = e.x.row(i) - e.x.row(j);
      const double l = d.norm();
      const double rest = s_ * (e.X.row(i) - e.X.row(j)).norm();
      f(i, j, l, rest, Eigen::Vector3d(d / l));
    }
  }
  double k_, s_;
};

/// gamma x area, area = sum_q w_q |a_1 x a_2| (exact for linear triangles). Used with
/// gamma = 1 as the quantity of an area constraint.
class AreaTerm : public physics::Term {
 public:
  explicit AreaTerm(double gamma = 1.0, std::string name = "area") : gamma_(gamma), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  EnergyCategory category() const override { return EnergyCategory::tension; }
  double energy(const ElementState& e) const override {
    double a = 0.0;
    for (int q = 0; q < e.basis.quadrature_count(); ++q) {
      const auto b = e.basis.at(q);
      const Eigen::Vector3d a1 = e.x.transpose() * b.col(1), a2 = e.x.transpose() * b.col(2);
      a += e.basis.weights[q] * a1.cross(a2).norm();
    }
    return gamma_ * a;
  }
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override {
    g.setZero();
    const int n = static_cast<int>(e.x.rows());
    for (int q = 0; q < e.basis.quadrature_count(); ++q) {
      const auto b = e.basis.at(q);
      const Eigen::Vector3d a1 = e.x.transpose() * b.col(1), a2 = e.x.transpose() * b.col(2);
      const Eigen::Vector3d v = a1.cross(a2);
      const Eigen::Vector3d nrm = v / v.norm();
      for (int a = 0; a < n; ++a)
        g.segment<3>(3 * a) += gamma_ * e.basis.weights[q] *
                               (b(a, 1) * a2.cross(nrm) + b(a, 2) * nrm.cross(a1));
    }
  }
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override {
    h.setZero();
    const int n = static_cast<int>(e.x.rows());
    for (int q = 0; q < e.basis.quadrature_count(); ++q) {
      const auto b = e.basis.at(q);
      const Eigen::Vector3d a1 = e.x.transpose() * b.col(1), a2 = e.x.transpose() * b.col(2);
      const Eigen::Vector3d v = a1.cross(a2);
      const double j = v.norm();
      const Eigen::Vector3d nrm = v / j;
      // dv = B dx with B_a = -N1_a [a2]x + N2_a [a1]x;
      // d2J = dv^T (I - n n^T) dv / J + n . (da1 x da2' + da1' x da2).
      Eigen::MatrixXd bm(3, 3 * n);
      for (int a = 0; a < n; ++a)
        bm.block<3, 3>(0, 3 * a) = -b(a, 1) * cross_matrix(a2) + b(a, 2) * cross_matrix(a1);
      const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - nrm * nrm.transpose();
      Eigen::MatrixXd hq = bm.transpose() * p * bm / j;
      const Eigen::Matrix3d nx = cross_matrix(nrm);
      for (int a = 0; a < n; ++a)
        for (int c = 0; c < n; ++c)
          hq.block<3, 3>(3 * a, 3 * c) += (b(a, 2) * b(c, 1) - b(a, 1) * b(c, 2)) * nx;
      h += gamma_ * e.basis.weights[q] * hq;
    }
  }

 private:
  double gamma_;
  std::string name_;
};

/// Anchor to the reference: E = k/(2n) sum_a |x_a - X_a|^2 + c/n sum_a |x_a - X_a|^4.
/// c < 0 makes the energy unbounded below (divergence tests).
class AnchorTerm : public physics::Term {
 public:
  AnchorTerm(double k, double quartic = 0.0) : k_(k), c_(quartic) {}
  std::string name() const override { return "anchor"; }
  EnergyCategory category() const override { return EnergyCategory::stabilisation; }
  double energy(const ElementState& e) const override {
    const int n = static_cast<int>(e.x.rows());
    double s = 0.0;
    for (int a = 0; a < n; ++a) {
      const double d2 = (e.x.row(a) - e.X.row(a)).squaredNorm();
      s += 0.5 * k_ * d2 + c_ * d2 * d2;
    }
    return s / n;
  }
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override {
    const int n = static_cast<int>(e.x.rows());
    for (int a = 0; a < n; ++a) {
      const Eigen::Vector3d d = (e.x.row(a) - e.X.row(a)).transpose();
      g.segment<3>(3 * a) = (k_ * d + 4.0 * c_ * d.squaredNorm() * d) / n;
    }
  }
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override {
    const int n = static_cast<int>(e.x.rows());
    h.setZero();
    for (int a = 0; a < n; ++a) {
      const Eigen::Vector3d d = (e.x.row(a) - e.X.row(a)).transpose();
      h.block<3, 3>(3 * a, 3 * a) =
          (k_ * Eigen::Matrix3d::Identity() +
           4.0 * c_ * (d.squaredNorm() * Eigen::Matrix3d::Identity() + 2.0 * d * d.transpose())) / n;
    }
  }

 private:
  double k_, c_;
};

/// Dead load: E = -f . (1/n) sum_a x_a (a force f per element, lumped equally).
class LoadTerm : public physics::Term {
 public:
  LoadTerm(Eigen::Vector3d f, physics::Domain domain = physics::Domain::surface)
      : f_(f), domain_(domain) {}
  std::string name() const override { return "load"; }
  EnergyCategory category() const override { return EnergyCategory::load; }
  physics::Domain domain() const override { return domain_; }
  void set_force(const Eigen::Vector3d& f) { f_ = f; }
  double energy(const ElementState& e) const override {
    return -f_.dot(e.x.colwise().sum().transpose()) / e.x.rows();
  }
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override {
    for (int a = 0; a < e.x.rows(); ++a) g.segment<3>(3 * a) = -f_ / e.x.rows();
  }
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override { h.setZero(); }

 private:
  Eigen::Vector3d f_;
  physics::Domain domain_;
};

/// A term that is NaN wherever some control point has z < z_min (an undefined region,
/// like a log barrier outside its domain), and 0 elsewhere.
class NanBelowTerm : public physics::Term {
 public:
  explicit NanBelowTerm(double z_min) : z_min_(z_min) {}
  std::string name() const override { return "nan_below"; }
  EnergyCategory category() const override { return EnergyCategory::boundary; }
  double energy(const ElementState& e) const override { return bad(e) ? nan() : 0.0; }
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override {
    g.setConstant(bad(e) ? nan() : 0.0);
  }
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override {
    h.setConstant(bad(e) ? nan() : 0.0);
  }

 private:
  static double nan() { return std::numeric_limits<double>::quiet_NaN(); }
  bool bad(const ElementState& e) const { return e.x.col(2).minCoeff() < z_min_; }
  double z_min_;
};

}  // namespace memshell::toy
