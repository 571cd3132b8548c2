#include "slow_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "integration.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {
namespace {

// A = L L^T in place (lower triangle); false unless A is symmetric positive definite. Plain
// loops: for nv ~ 13 they beat Eigen's blocked dynamic-size paths several times.
bool CholeskyInPlace(MatrixX& A) {
  // Right-looking: each step scales a column and updates the trailing columns by axpys over
  // contiguous entries (no dependent dot products).
  const int n = static_cast<int>(A.rows());
  for (int j = 0; j < n; ++j) {
    double* __restrict cj = A.col(j).data();
    if (!(cj[j] > 0.0)) return false;
    const double ljj = std::sqrt(cj[j]);
    cj[j] = ljj;
    const double inv = 1.0 / ljj;
    for (int i = j + 1; i < n; ++i) cj[i] *= inv;
    for (int k = j + 1; k < n; ++k) {
      double* __restrict ck = A.col(k).data();
      const double l = cj[k];
      for (int i = k; i < n; ++i) ck[i] -= l * cj[i];
    }
  }
  return true;
}

// B := (L L^T)^-1 B for a row-major B (nv x m): the m right-hand sides are updated together, so
// the inner loops run over contiguous, independent entries. Columns 1.. of B are the unit
// vectors e_{r0}, e_{r0 + 1}, ...: in L Y = B column c stays zero above row r0 + c - 1, so the
// forward pass at row k updates only the columns already nonzero (the same numbers: the skipped
// updates would add zeros).
void CholeskySolve(const MatrixX& L, int r0, RowMatrixX& B) {
  const int n = static_cast<int>(L.rows());
  const int m = static_cast<int>(B.cols());
  for (int k = 0; k < n; ++k) {  // L Y = B
    // Column 0 and the units e_{<= k}.
    const int active = std::clamp(k - r0 + 2, 1, m);
    double* __restrict bk = B.row(k).data();
    const double inv = 1.0 / L(k, k);
    for (int c = 0; c < active; ++c) bk[c] *= inv;
    for (int i = k + 1; i < n; ++i) {
      double* __restrict bi = B.row(i).data();
      const double l = L(i, k);
      for (int c = 0; c < active; ++c) bi[c] -= l * bk[c];
    }
  }
  for (int k = n - 1; k >= 0; --k) {  // L^T Z = Y
    double* __restrict bk = B.row(k).data();
    const double inv = 1.0 / L(k, k);
    for (int c = 0; c < m; ++c) bk[c] *= inv;
    for (int i = 0; i < k; ++i) {
      double* __restrict bi = B.row(i).data();
      const double l = L(k, i);
      for (int c = 0; c < m; ++c) bi[c] -= l * bk[c];
    }
  }
}

void EvaluateNode(const PlantModel& m, const PlantState& s, PlantData* d, SlowNode* node) {
  const Model& model = m.model();
  Data& kin = d->stage_data;
  if (!m.sites.empty()) {
    ForwardKinematics(model, kin, s.q);
    for (std::size_t i = 0; i < m.sites.size(); ++i) {
      FrameJacobian(model, kin, m.sites[i].frame, ReferenceFrame::kWorld, node->J[i]);
      node->p[i] = kin.X_WF[m.sites[i].frame].translation();
    }
  }
  VectorX& tau = d->tau_gen;
  tau.setZero();  // every force is a stage force (split_forward.cpp)
  // (2) without the fast forces: M_s and the bias, one dense Cholesky factorization of M_s.
  Crba(model, kin, s.q);
  if (model.gravity.isZero(0.0)) {
    tau -= VelocityProductsAtLastPose(model, kin, s.v);  // C_s nu on Crba's placements
  } else {
    tau -= NonLinearEffects(model, kin, s.q, s.v);
  }
  MatrixX& L = d->slow.chol;
  L = kin.M;
  if (!CholeskyInPlace(L)) {  // a non-finite state: let CheckState stop the step
    node->a.setConstant(std::numeric_limits<double>::quiet_NaN());
    node->Minv.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  // Right-hand sides [tau | the unit columns the stages need]: the joints' (tau of (3)), or all
  // when scripted wrenches act.
  RowMatrixX& B = d->slow.rhs;
  const int cols = static_cast<int>(node->Minv.cols());
  const int c0 = m.nv - cols;
  B.setZero();
  B.col(0) = tau;
  for (int c = 0; c < cols; ++c) B(c0 + c, 1 + c) = 1.0;
  CholeskySolve(L, c0, B);
  node->a = B.col(0);
  node->Minv = B.rightCols(cols);
}

}  // namespace

void SlowTerms::Weights(double t, double w[3]) const {
  const double s = (t - t0) / H;
  if (nodes == 1) {
    w[0] = 1.0;
    w[1] = w[2] = 0.0;
    return;
  }
  if (nodes == 2) {
    w[0] = 1.0 - s;
    w[1] = s;
    w[2] = 0.0;
    return;
  }
  w[0] = (1.0 - s) * (1.0 - 2.0 * s);
  w[1] = 4.0 * s * (1.0 - s);
  w[2] = s * (2.0 * s - 1.0);
}

void SlowTerms::Acceleration(const double w[3], const VectorX& f, VectorX* ddq) const {
  // One pass over the columns of the nodes' M_s^-1 (column-major, contiguous rows); the unused
  // nodes of the predictor get weight 0 through node 0's entries (never read: they may be stale).
  const int rows = static_cast<int>(ddq->size());
  const int k1 = nodes == 3 ? 1 : 0, k2 = nodes == 3 ? 2 : 0;
  const double w1 = nodes == 3 ? w[1] : 0.0, w2 = nodes == 3 ? w[2] : 0.0;
  const SlowNode &n0 = node[0], &n1 = node[k1], &n2 = node[k2];
  double* __restrict out = ddq->data();
  {
    const double *a0 = n0.a.data(), *a1 = n1.a.data(), *a2 = n2.a.data();
    for (int r = 0; r < rows; ++r) out[r] = w[0] * a0[r] + w1 * a1[r] + w2 * a2[r];
  }
  for (int c = 0; c < n0.Minv.cols(); ++c) {
    const double c0 = w[0] * f[c], c1 = w1 * f[c], c2 = w2 * f[c];
    const double *m0 = n0.Minv.col(c).data(), *m1 = n1.Minv.col(c).data(),
                 *m2 = n2.Minv.col(c).data();
    for (int r = 0; r < rows; ++r) out[r] += c0 * m0[r] + c1 * m1[r] + c2 * m2[r];
  }
}

void SizeSlowTerms(const PlantModel& m, SlowTerms* st) {
  const int cols = FullInverse(m) ? m.nv : m.n;
  st->chol.setZero(m.nv, m.nv);
  st->rhs.setZero(m.nv, 1 + cols);
  for (SlowNode& node : st->node) {
    node.Minv.setZero(m.nv, cols);
    node.a.setZero(m.nv);
    node.J.assign(m.sites.size(), Matrix6X::Zero(6, m.nv));
    node.p.assign(m.sites.size(), Vector3::Zero());
  }
}

bool FullInverse(const PlantModel& m) {
  return !m.sites.empty() || (m.floating && m.options.base_attitude_control.enabled);
}

void PrepareSlowTerms(const PlantModel& m, PlantData* d) {
  SlowTerms& st = d->slow;
  st.t0 = d->state.t;
  st.H = m.control_dt;
  st.nodes = 1;
  // Node 0: the last period's end node, when that period completed from where this one starts.
  // (Not with wrench sites: their positions restart from node 0's kinematics every period.)
  if (st.carry && m.sites.empty()) {
    std::swap(st.node[0], st.node[2]);
  } else {
    EvaluateNode(m, d->state, d, &st.node[0]);
  }
  st.carry = false;
  // Predictor (the state and info at the period start are d->backup and the info copy).
  const PlantStepInfo info = d->info;
  for (std::size_t i = 0; i < m.sites.size(); ++i) d->site_p[i] = st.node[0].p[i];
  PredictPeriod(m, d);
  EvaluateNode(m, d->predicted_mid, d, &st.node[1]);
  EvaluateNode(m, d->state, d, &st.node[2]);
  d->state = d->backup;
  d->info = info;
  for (std::size_t i = 0; i < m.sites.size(); ++i) d->site_p[i] = st.node[0].p[i];
  st.nodes = 3;
}

}  // namespace orbitank::plant
