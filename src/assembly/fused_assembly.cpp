// The Assembler's fused path (assembler.h): for items whose terms all have a jet density,
// one chain rule per element for all of them.
//
// Every term of the element is a pointwise density of the jet j_q = sum_i B_q(i, .) x_i.
// So the element gradient and Hessian of all terms together are
//   g = sum_q B_q G_q,   H = sum_q B_q F_q B_q^T   (3 x 3 blocks per pair of controls),
// with G_q, F_q the jet gradient and Hessian of the sum of the densities (weights and
// multipliers included), done as dense products with the n x 6nq basis matrix
// V = [B_1 .. B_nq]:
//   Z[(c, i), (d, q, l)] = sum_k B_q(i, k) F_q(3k + c, 3l + d),   H^cd = Z^(.d) V^T.
#include "memshell/assembly/assembler.h"
#include "memshell/assembly/assembler_scratch.h"

namespace memshell::assembly {

using discretisation::ElementBasis;

namespace {

discretisation::Jet<double> jet_at(const Eigen::MatrixXd& J, int q) {
  discretisation::Jet<double> j;
  j.x = J.col(6 * q);
  j.a1 = J.col(6 * q + 1);
  j.a2 = J.col(6 * q + 2);
  j.a11 = J.col(6 * q + 3);
  j.a12 = J.col(6 * q + 4);
  j.a22 = J.col(6 * q + 5);
  return j;
}

}  // namespace

void Assembler::fused_jet_sums(int item, const physics::ElementState& es,
                               const Eigen::VectorXd& lambda, bool want_g, bool want_h,
                               Scratch& w) const {
  const ElementBasis& basis = element(item);
  const int n = static_cast<int>(basis.controls.size());
  const int nq = basis.quadrature_count();
  const int nv = 6 * nq;
  const int t0 = task_starts_[item], t1 = task_starts_[item + 1];
  physics::JetGradient G, Gk;
  physics::JetHessian F;
  Eigen::Matrix<double, 18, 18> Fp;  // F in (c, k) order: Fp(6c + k, 6d + l) = F(3k + c, 3l + d)
  for (int q = 0; q < nq; ++q) {
    const discretisation::Jet<double> jx = jet_at(w.jx, q), jX = jet_at(w.jX, q);
    const double wq = basis.weights[q];
    G.setZero();
    if (want_h) F.setZero();
    for (int t = t0; t < t1; ++t) {
      const Task& task = tasks_[t];
      const physics::Term* term = binding_term(task.binding);
      if (!task.jet) continue;  // element-wise in assemble_fused
      if (task.binding < term_count()) {
        w.task_energy[t - t0] +=
            wq * term->add_jet_derivatives(es, q, jx, jX, wq, want_g ? &G : nullptr, wq,
                                           want_h ? &F : nullptr);
      } else {
        const int kc = task.binding - term_count();
        Gk.setZero();
        w.task_energy[t - t0] +=
            wq * term->add_jet_derivatives(es, q, jx, jX, wq, want_g ? &Gk : nullptr,
                                           wq * lambda[kc], want_h ? &F : nullptr);
        if (want_g)
          for (int k = 0; k < 6; ++k)
            for (int c = 0; c < 3; ++c) w.cgm(6 * q + k, 3 * kc + c) = Gk[3 * k + c];
      }
    }
    if (want_g)
      for (int k = 0; k < 6; ++k)
        for (int c = 0; c < 3; ++c) w.gm(6 * q + k, c) = G[3 * k + c];
    if (want_h) {
      for (int k = 0; k < 6; ++k)
        for (int c = 0; c < 3; ++c)
          for (int l = 0; l < 6; ++l)
            for (int d = 0; d < 3; ++d) Fp(6 * c + k, 6 * d + l) = F(3 * k + c, 3 * l + d);
      const auto Bq = basis.values().middleCols(6 * q, 6);  // n x 6
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d)
          w.Z.block(c * n, d * nv + 6 * q, n, 6).noalias() = Bq * Fp.block<6, 6>(6 * c, 6 * d);
    }
  }
}

void Assembler::fused_gradient(int item, Scratch& w, std::vector<double>& item_force,
                               SystemValues& out) const {
  const ElementBasis& basis = element(item);
  const int n = static_cast<int>(basis.controls.size());
  const int nd = 3 * n;
  const int nv = 6 * basis.quadrature_count();
  const int m = constraint_count();
  const auto V = basis.values().leftCols(nv);  // n x 6nq
  // g(3i + c) = sum_(q, k) V(i, 6q + k) G_q(3k + c)
  w.gl.topLeftCorner(n, 3).noalias() = V * w.gm.topRows(nv);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) w.g_sum[3 * i + c] = w.gl(i, c);
  if (m > 0) {
    w.gl.topLeftCorner(n, 3 * m).noalias() = V * w.cgm.topLeftCorner(nv, 3 * m);
    for (int kc = 0; kc < m; ++kc)
      for (int i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
          const int f = w.local_free[3 * i + c];
          if (f >= 0) out.constraint_gradients(f, kc) += w.gl(i, 3 * kc + c);
        }
  }
  double f2 = 0.0;
  for (int i = 0; i < nd; ++i)
    if (w.local_free[i] >= 0) f2 += w.g_sum[i] * w.g_sum[i];
  item_force[item] = f2;
}

void Assembler::fused_hessian(int item, Scratch& w) const {
  const ElementBasis& basis = element(item);
  const int n = static_cast<int>(basis.controls.size());
  const int nd = 3 * n;
  const int nv = 6 * basis.quadrature_count();
  const auto V = basis.values().leftCols(nv);  // n x 6nq
  for (int d = 0; d < 3; ++d)
    w.hp.block(0, d * n, nd, n).noalias() = w.Z.block(0, d * nv, nd, nv) * V.transpose();
  // Back to the (i, c) layout; upper triangle from the product, lower mirrored (exactly
  // symmetric local matrix).
  for (int j = 0; j < n; ++j)
    for (int d = 0; d < 3; ++d) {
      const int col = 3 * j + d;
      for (int i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
          const int row = 3 * i + c;
          if (row > col) continue;
          const double v = w.hp(c * n + i, d * n + j);
          w.h_sum(row, col) = v;
          w.h_sum(col, row) = v;
        }
    }
}

void Assembler::assemble_fused(int item, const State& s, const Eigen::VectorXd& lambda, bool want_g,
                               bool want_h, Scratch& w, std::vector<double>& slot_energy,
                               std::vector<double>& item_force, SystemValues& out,
                               double* h_values) const {
  const ElementBasis& basis = element(item);
  const int n = static_cast<int>(basis.controls.size());
  const int nd = 3 * n;
  const int nv = 6 * basis.quadrature_count();
  const int m = constraint_count();
  gather_element(basis, s, w);
  const physics::ElementState es{basis, w.x.topRows(n), w.X.topRows(n), domain_element(item)};
  const auto V = basis.values().leftCols(nv);  // n x 6nq
  w.jx.leftCols(nv).noalias() = w.x.topRows(n).transpose() * V;
  w.jX.leftCols(nv).noalias() = w.X.topRows(n).transpose() * V;
  const int t0 = task_starts_[item], t1 = task_starts_[item + 1];
  for (int t = t0; t < t1; ++t) w.task_energy[t - t0] = 0.0;
  if (want_g) {
    w.gm.topRows(nv).setZero();
    if (m > 0) w.cgm.topLeftCorner(nv, 3 * m).setZero();
  }
  fused_jet_sums(item, es, lambda, want_g, want_h, w);
  for (int t = t0; t < t1; ++t) slot_energy[tasks_[t].slot] = w.task_energy[t - t0];
  if (want_g) fused_gradient(item, w, item_force, out);
  if (want_h) fused_hessian(item, w);
  // The item's terms without a jet density (build_tasks allows terms only), element-wise.
  bool elementwise = false;
  for (int t = t0; t < t1; ++t) {
    if (tasks_[t].jet) continue;
    const physics::Term* term = binding_term(tasks_[t].binding);
    elementwise = true;
    auto g_term = w.g_term.head(nd);
    auto h_term = w.h_term.topLeftCorner(nd, nd);
    double e = 0.0;
    term->evaluate(es, want_g, want_h, e, g_term, h_term);
    slot_energy[tasks_[t].slot] = e;
    if (want_g) w.g_sum.head(nd) += g_term;
    if (want_h) w.h_sum.topLeftCorner(nd, nd) += h_term;
  }
  if (elementwise && want_g) {
    double f2 = 0.0;
    for (int i = 0; i < nd; ++i)
      if (w.local_free[i] >= 0) f2 += w.g_sum[i] * w.g_sum[i];
    item_force[item] = f2;
  }
  scatter(item, n, w.local_free.data(), want_g ? &w.g_sum : nullptr, want_h ? &w.h_sum : nullptr,
          out.gradient, h_values);
}

}  // namespace memshell::assembly
