#include "impactsph/physics/viscous_operator.hpp"

#include <algorithm>
#include <numeric>

#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/viscosity.hpp"

namespace impactsph {

void JacobianRows::Begin(int dim, PetscInt n, PetscInt first_gid, const std::vector<PetscInt> *gid, const Real *rho,
                         const unsigned char *prescribed, Real shift, Mat J, bool written_only) {
  dim_ = dim;
  written_only_ = written_only;
  n_ = n;
  first_ = first_gid;
  gid_ = gid;
  rho_ = rho;
  prescribed_ = prescribed;
  shift_ = shift;
  J_ = J;
  row_ = -1;
  written_.assign(n, 0);
  dnnz_.assign(2 * n, 0);
  onnz_.assign(2 * n, 0);
  kept_row_.clear();
  kept_start_.assign(1, 0);
  kept_cols_.clear();
  kept_vals_.clear();
  // accumulator columns: one per distinct global index among the slots (a periodic image
  // and its particle share one), and columns added beyond the slots as they appear
  const PetscInt nt = (PetscInt)gid->size();
  gid_col_.resize(nt);
  for (PetscInt k = 0; k < nt; ++k) gid_col_[k] = {(*gid)[k], k};
  std::sort(gid_col_.begin(), gid_col_.end());
  slot_col_.assign(nt, -1);
  col_gid_.clear();
  for (PetscInt k = 0; k < nt; ++k) {
    if (k == 0 || gid_col_[k].first != gid_col_[k - 1].first) col_gid_.push_back(gid_col_[k].first);
    slot_col_[gid_col_[k].second] = (PetscInt)col_gid_.size() - 1;
  }
  extra_col_.clear();
  acc_.assign(col_gid_.size() * dim * dim, 0.0);
  touched_flag_.assign(col_gid_.size(), 0);
  touched_.clear();
}

PetscInt JacobianRows::ColumnOfGlobal(PetscInt gid) {
  auto it = std::lower_bound(gid_col_.begin(), gid_col_.end(), std::make_pair(gid, (PetscInt)-1));
  if (it != gid_col_.end() && it->first == gid) return slot_col_[it->second];
  auto ex = extra_col_.find(gid);
  if (ex != extra_col_.end()) return ex->second;
  const PetscInt k = (PetscInt)col_gid_.size();
  col_gid_.push_back(gid);
  acc_.resize(col_gid_.size() * dim_ * dim_, 0.0);
  touched_flag_.resize(col_gid_.size(), 0);
  extra_col_[gid] = k;
  return k;
}

void JacobianRows::BeginRow(PetscInt i) { row_ = i; }

// Columns in ascending global index, each column's contributions summed in the order given
// (from zero); J = shift I - (1/rho_a) d(force density)/du.
PetscErrorCode JacobianRows::EndRow() {
  PetscFunctionBeginUser;
  const PetscInt i = row_, self = first_ + i;
  const int bs2 = dim_ * dim_;
  PetscCheck(i >= 0 && i < n_ && !written_[i], PETSC_COMM_SELF, PETSC_ERR_PLIB, "Jacobian row %d written twice", (int)i);
  const PetscInt kself = ColumnOfGlobal(self);
  if (!touched_flag_[kself]) {  // the diagonal block, even if no term touched it
    touched_flag_[kself] = 1;
    touched_.push_back(kself);
  }
  std::sort(touched_.begin(), touched_.end(), [&](PetscInt a, PetscInt b) { return col_gid_[a] < col_gid_[b]; });
  ucols_.resize(touched_.size());
  uvals_.resize(touched_.size() * bs2);
  for (size_t t = 0; t < touched_.size(); ++t) {
    const PetscInt k = touched_[t];
    ucols_[t] = col_gid_[k];
    Real *a = &acc_[(size_t)k * bs2];
    for (int c = 0; c < bs2; ++c) {
      uvals_[t * bs2 + c] = a[c];
      a[c] = 0;
    }
    touched_flag_[k] = 0;
  }
  touched_.clear();
  const Real s = -1.0 / rho_[i];
  for (size_t k = 0; k < ucols_.size(); ++k) {
    Real *blk = &uvals_[k * bs2];
    for (int c = 0; c < bs2; ++c) blk[c] *= s;
    if (ucols_[k] == self)
      for (int d = 0; d < dim_; ++d) blk[d * dim_ + d] += shift_;
  }
  written_[i] = 1;
  PetscCall(KeepRow(i));
  row_ = -1;
  PetscFunctionReturn(0);
}

// The u row of particle i from ucols_ / uvals_ (particle columns, dim x dim blocks).
// Counts the row's block columns for the preallocation and keeps it for End.
PetscErrorCode JacobianRows::KeepRow(PetscInt i) {
  PetscFunctionBeginUser;
  for (PetscInt c : ucols_) {
    if (c >= first_ && c < first_ + n_) dnnz_[2 * i + 1]++;
    else onnz_[2 * i + 1]++;
  }
  kept_row_.push_back(i);
  kept_cols_.insert(kept_cols_.end(), ucols_.begin(), ucols_.end());
  kept_vals_.insert(kept_vals_.end(), uvals_.begin(), uvals_.end());
  kept_start_.push_back((PetscInt)kept_cols_.size());
  PetscFunctionReturn(0);
}

// The u row of particle i: nc particle columns (global indices) with dim x dim blocks.
PetscErrorCode JacobianRows::InsertRow(PetscInt i, const PetscInt *cols, PetscInt nc, const Real *vals) {
  PetscFunctionBeginUser;
  // MatSetValuesBlocked, row oriented: value (p, k, q) at p * nc * dim + k * dim + q
  const int bs = dim_;
  rowvals_.resize((size_t)bs * nc * bs);
  for (PetscInt k = 0; k < nc; ++k)
    for (int p = 0; p < bs; ++p)
      for (int q = 0; q < bs; ++q) rowvals_[(size_t)p * nc * bs + k * bs + q] = vals[(size_t)k * bs * bs + p * bs + q];
  bcols_.resize(nc);
  for (PetscInt k = 0; k < nc; ++k) bcols_[k] = 2 * cols[k] + 1;  // the u block of particle cols[k]
  const PetscInt brow = 2 * (first_ + i) + 1;
  PetscCall(MatSetValuesBlocked(J_, 1, &brow, nc, bcols_.data(), rowvals_.data(), INSERT_VALUES));
  PetscFunctionReturn(0);
}

PetscErrorCode JacobianRows::End() {
  PetscFunctionBeginUser;
  const int bs = dim_;
  std::vector<Real> blk((size_t)bs * bs, 0.0);  // shift I
  for (int d = 0; d < bs; ++d) blk[d * bs + d] = shift_;
  if (!written_only_)
    for (PetscInt i = 0; i < n_; ++i) {
      if (!written_[i]) dnnz_[2 * i + 1] = 1;  // no implicit term (walls, buffers): shift I
      dnnz_[2 * i] = 1;                        // x rows: f_I has no x part
    }
  PetscCall(MatXAIJSetPreallocation(J_, bs, dnnz_.data(), onnz_.data(), nullptr, nullptr));
  PetscCall(MatSetOption(J_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  for (size_t r = 0; r < kept_row_.size(); ++r) {
    const PetscInt b = kept_start_[r], nc = kept_start_[r + 1] - b;
    PetscCall(InsertRow(kept_row_[r], kept_cols_.data() + b, nc, kept_vals_.data() + (size_t)b * bs * bs));
  }
  for (PetscInt i = 0; i < n_ && !written_only_; ++i) {
    const PetscInt self = first_ + i, xb = 2 * self;
    if (!written_[i]) PetscCall(InsertRow(i, &self, 1, blk.data()));
    PetscCall(MatSetValuesBlocked(J_, 1, &xb, 1, &xb, blk.data(), INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(J_, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(J_, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

PetscErrorCode WallShepardWeights(const TermEnv &env, const Evaluation &e, JacobianRows &rows, WallChains *chains,
                                  const unsigned char *reach) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  const CellList &cells = env.nb->Cells();
  const SortedState &s = e.s;
  std::vector<Real> is_fluid(mat.NumPhases());
  for (int k = 0; k < mat.NumPhases(); ++k) is_fluid[k] = mat.Get(k).IsWall() ? 0.0 : 1.0;
  std::vector<unsigned char> selected(e.n, 0);
  for (PetscInt i = 0; i < e.n; ++i) selected[i] = mat.Get((int)e.phase[i]).wall == WallKind::NoSlip && (!reach || reach[i]);
  // The fluid neighbours of each selected owned wall (those of ExtrapolateWalls), in list order
  std::vector<PetscInt> offset(e.n, 0), count(e.n, 0), gids;
  std::vector<Real> weights, factor(e.n, 0.0);
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kW, false>(cells, *env.kernel, env.kernel->Support(), work,
                                                   [&](PetscInt, PetscInt i) { return !selected[i]; },
                                                   [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *W) {
                                                     Real sw = 0;
                                                     for (PetscInt j = 0; j < nl.n; ++j) sw += W[j] * is_fluid[s.phase[nl.b[j]]];
                                                     offset[i] = (PetscInt)gids.size();
                                                     if (sw > 0) {
                                                       factor[i] = 2;  // u_w = 2 u_wall - sum_f W u_f / sum_f W
                                                       for (PetscInt j = 0; j < nl.n; ++j) {
                                                         const Real w = W[j] * is_fluid[s.phase[nl.b[j]]];
                                                         if (w != 0) {
                                                           gids.push_back(rows.GlobalIndex(nl.b[j]));
                                                           weights.push_back(w / sw);
                                                         }
                                                       }
                                                     } else {
                                                       factor[i] = 1;  // no fluid in reach: u_w = u_wall
                                                     }
                                                     count[i] = (PetscInt)gids.size() - offset[i];
                                                   });
  int m = 0, gm = 0;
  for (PetscInt i = 0; i < e.n; ++i) m = std::max(m, (int)count[i]);
  PetscCallMPI(MPI_Allreduce(&m, &gm, 1, MPI_INT, MPI_MAX, env.comm));
  const int w = 1 + 2 * gm;  // factor, then (global index, weight) pairs
  PetscCall(env.nb->GetHalo().Subset(selected, &chains->plan));
  const HaloSubset &plan = chains->plan;
  chains->width = w;
  chains->data.assign((size_t)(plan.num_roots + plan.num_leaves) * w, 0.0);
  for (PetscInt i = 0; i < e.n; ++i) {
    if (plan.root_of_owned[i] < 0) continue;
    Real *o = &chains->data[(size_t)plan.root_of_owned[i] * w];
    o[0] = factor[i];
    for (int k = 0; k < gm; ++k) {
      o[1 + 2 * k] = k < count[i] ? (Real)gids[offset[i] + k] : -1.0;  // exact below 2^53
      o[2 + 2 * k] = k < count[i] ? weights[offset[i] + k] : 0.0;
    }
  }
  PetscCall(env.nb->GetHalo().Broadcast(plan, chains->data.data(), chains->data.data() + (size_t)plan.num_roots * w, w));
  const PetscInt n = e.n;
  chains->row.assign(e.n_total, -1);
  for (PetscInt k = 0; k < e.n_total; ++k) {
    const PetscInt l = cells.Order()[k];
    chains->row[k] = l < n ? plan.root_of_owned[l] : (plan.leaf_of_ghost[l - n] < 0 ? -1 : plan.num_roots + plan.leaf_of_ghost[l - n]);
  }
  for (PetscInt r = 0; r < plan.num_roots + plan.num_leaves; ++r) {  // global index -> this rank's column
    Real *o = &chains->data[(size_t)r * w];
    for (int j = 0; j < gm && o[1 + 2 * j] >= 0; ++j) o[1 + 2 * j] = (Real)rows.ColumnOfGlobal((PetscInt)o[1 + 2 * j]);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode AddViscousJacobian(const TermEnv &env, const Evaluation &e, Real K, const WallChains &chains, JacobianRows &rows,
                                  const Real *nu, const unsigned char *active) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  const SortedState &s = e.s;
  const int dim = env.kernel->Dim();
  const Real eta = mat.EtaOverH() * env.kernel->H(), eta2 = eta * eta;
  const Real *V = s.V.data(), *rho = s.rho.data(), *visc = s.visc.data();
  if (!nu) nu = s.nu.data();
  PetscErrorCode ierr = 0;
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      env.nb->Cells(), *env.kernel, env.kernel->Support(), work,
      [&](PetscInt a, PetscInt i) { return mat.Get((int)s.phase[a]).IsWall() || e.prescribed[i] || (active && !active[a]) || ierr; },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        const Real rhoa = rho[a], nua = nu[a];
        const PetscInt ka = rows.ColumnOfSlot(a);
        rows.BeginRow(i);
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const Real mu_ab = InterParticleViscosity(rhoa, rho[b], nua, nu[b]) * visc[b];  // eq. (6)
          const Real c = V[b] * F[j] * K * mu_ab / (nl.r2[j] + eta2);                   // eq. (5b)
          if (c == 0) continue;
          const Real r[3] = {nl.dx[j], nl.dy[j], nl.dz[j]};
          rows.AddOuter(ka, c, r);
          const Phase &pb = mat.Get((int)s.phase[b]);
          if (pb.wall == WallKind::NoSlip) {  // u_b = factor u_wall - sum_f w_bf u_f
            const Real *sh = chains.Of(b);
            if (!sh) {  // the walls an implicit pair reaches all have a chain
              ierr = PETSC_ERR_PLIB;
              return;
            }
            rows.AddOuter(rows.ColumnOfSlot(b), -sh[0] * c, r);
            if (sh[0] == 2)
              for (int k = 0; k < (chains.width - 1) / 2 && sh[1 + 2 * k] >= 0; ++k)
                rows.AddOuter((PetscInt)sh[1 + 2 * k], c * sh[2 + 2 * k], r);
          } else {
            rows.AddOuter(rows.ColumnOfSlot(b), -c, r);
          }
        }
        ierr = rows.EndRow();
      });
  PetscCheck(ierr != PETSC_ERR_PLIB, PETSC_COMM_SELF, PETSC_ERR_PLIB, "AddViscousJacobian: an implicit pair reaches a no-slip wall without a Shepard chain");
  PetscCall(ierr);
  PetscCall(PetscLogFlops(20.0 * dim * dim));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
