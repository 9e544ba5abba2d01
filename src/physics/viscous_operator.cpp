// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/physics/viscous_operator.hpp"

#include <algorithm>
#include <numeric>

#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/viscosity.hpp"

namespace impactsph {

PetscErrorCode CheckJacobianType(Mat J) {
  PetscFunctionBeginUser;
  PetscBool ok = PETSC_FALSE;
  PetscCall(PetscObjectBaseTypeCompareAny((PetscObject)J, &ok, MATSEQAIJ, MATMPIAIJ, MATSEQBAIJ,
                                          MATMPIBAIJ, ""));
  MatType type;
  PetscCall(MatGetType(J, &type));
  PetscCheck(ok, PetscObjectComm((PetscObject)J), PETSC_ERR_SUP,
             "-mat_type %s is not supported for the implicit viscosity's Jacobian: use aij (the "
             "default) or baij (blocks of dim x dim)",
             type);
  PetscFunctionReturn(0);
}

void JacobianRows::Begin(int dim, PetscInt n, PetscInt first_gid, const std::vector<PetscInt> *gid,
                         const Real *rho, const unsigned char *prescribed, Real shift, Mat J,
                         bool written_only, const GlobalId *id) {
  dim_ = dim;
  id_ = id;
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
  kept_row_.clear();
  kept_start_.assign(1, 0);
  kept_used_ = 0;  // kept_cols_ / kept_vals_ keep their storage between assemblies
  slot_col_.assign(gid->size(), -1);  // columns are made on first use (ColumnOfSlot)
  col_gid_.clear();
  col_of_gid_.clear();
  acc_.clear();
  touched_flag_.clear();
  touched_.clear();
}

PetscInt JacobianRows::ColumnOfGlobal(PetscInt gid) {
  const auto made = col_of_gid_.try_emplace(gid, (PetscInt)col_gid_.size());
  if (made.second) {
    col_gid_.push_back(gid);
    acc_.resize(col_gid_.size() * dim_ * dim_, 0.0);
    touched_flag_.push_back(0);
  }
  return made.first->second;
}

void JacobianRows::BeginRow(PetscInt i) { row_ = i; }

// Columns in ascending global index, each column's contributions summed in the order given
// (from zero); J = shift I - (1/rho_a) d(force density)/du. The row is kept for End or
// EndReduced.
PetscErrorCode JacobianRows::EndRow() {
  PetscFunctionBeginUser;
  const PetscInt i = row_, self = first_ + i;
  const int bs2 = dim_ * dim_;
  PetscCheck(i >= 0 && i < n_ && !written_[i], PETSC_COMM_SELF, PETSC_ERR_PLIB,
             "Jacobian row %d written twice", (int)i);
  const PetscInt kself = ColumnOfGlobal(self);
  if (!touched_flag_[kself]) {  // the diagonal block, even if no term touched it
    touched_flag_[kself] = 1;
    touched_.push_back(kself);
  }
  const size_t nc = touched_.size();
  order_.resize(nc);
  if (sizeof(PetscInt) ==
      4) {  // one integer compare per step of the sort: (global index, column) packed
    order_keys_.resize(nc);
    for (size_t t = 0; t < nc; ++t)
      order_keys_[t] = (unsigned long long)(std::uint32_t)col_gid_[touched_[t]] << 32 |
                       (std::uint32_t)touched_[t];
    std::sort(order_keys_.begin(), order_keys_.end());
    for (size_t t = 0; t < nc; ++t)
      order_[t] = {(PetscInt)(order_keys_[t] >> 32), (PetscInt)(order_keys_[t] & 0xffffffffu)};
  } else {
    for (size_t t = 0; t < nc; ++t) order_[t] = {col_gid_[touched_[t]], touched_[t]};
    std::sort(order_.begin(), order_.end());  // global indices are distinct
  }
  touched_.clear();
  const size_t base = kept_used_;
  kept_used_ += nc;
  if (kept_cols_.size() < kept_used_) {
    kept_cols_.resize(std::max(kept_used_, 2 * kept_cols_.size()));
    kept_vals_.resize(kept_cols_.size() * bs2);
  }
  const Real s = -1.0 / rho_[i];
  for (size_t t = 0; t < nc; ++t) {
    const PetscInt k = order_[t].second;
    kept_cols_[base + t] = order_[t].first;
    Real *a = &acc_[(size_t)k * bs2], *blk = &kept_vals_[(base + t) * bs2];
    for (int c = 0; c < bs2; ++c) {
      blk[c] = a[c] * s;
      a[c] = 0;
    }
    if (order_[t].first == self)
      for (int d = 0; d < dim_; ++d) blk[d * dim_ + d] += shift_;
    touched_flag_[k] = 0;
  }
  kept_row_.push_back(i);
  kept_start_.push_back((PetscInt)kept_used_);
  written_[i] = 1;
  row_ = -1;
  PetscFunctionReturn(0);
}

// Block row brow of M: nc block columns with dim x dim blocks (block k at vals + k dim^2).
PetscErrorCode JacobianRows::SetBlockRow(Mat M, PetscInt brow, const PetscInt *bcols, PetscInt nc,
                                         const Real *vals) {
  PetscFunctionBeginUser;
  // MatSetValuesBlocked, row oriented: value (p, k, q) at p * nc * dim + k * dim + q
  const int bs = dim_;
  rowvals_.resize((size_t)bs * nc * bs);
  for (PetscInt k = 0; k < nc; ++k)
    for (int p = 0; p < bs; ++p)
      for (int q = 0; q < bs; ++q)
        rowvals_[(size_t)p * nc * bs + k * bs + q] = vals[(size_t)k * bs * bs + p * bs + q];
  PetscCall(MatSetValuesBlocked(M, 1, &brow, nc, bcols, rowvals_.data(), INSERT_VALUES));
  PetscFunctionReturn(0);
}

// The u row of particle i: nc particle columns (global indices) with dim x dim blocks.
PetscErrorCode JacobianRows::InsertRow(PetscInt i, const PetscInt *cols, PetscInt nc,
                                       const Real *vals) {
  PetscFunctionBeginUser;
  bcols_.resize(nc);
  for (PetscInt k = 0; k < nc; ++k) bcols_[k] = 2 * cols[k] + 1;  // the u block of particle cols[k]
  PetscCall(SetBlockRow(J_, 2 * (first_ + i) + 1, bcols_.data(), nc, vals));
  PetscFunctionReturn(0);
}

PetscErrorCode JacobianRows::End() {
  PetscFunctionBeginUser;
  const int bs = dim_;
  std::vector<Real> blk((size_t)bs * bs, 0.0);  // shift I
  for (int d = 0; d < bs; ++d) blk[d * bs + d] = shift_;
  dnnz_.assign(2 * n_, 0);
  onnz_.assign(2 * n_, 0);
  for (size_t r = 0; r < kept_row_.size(); ++r)
    for (PetscInt k = kept_start_[r]; k < kept_start_[r + 1]; ++k) {
      const PetscInt c = kept_cols_[k];
      (c >= first_ && c < first_ + n_ ? dnnz_ : onnz_)[2 * kept_row_[r] + 1]++;
    }
  if (!written_only_)
    for (PetscInt i = 0; i < n_; ++i) {
      if (!written_[i]) dnnz_[2 * i + 1] = 1;  // no implicit term (walls, buffers): shift I
      dnnz_[2 * i] = 1;                        // x rows: f_I has no x part
    }
  PetscCall(MatXAIJSetPreallocation(J_, bs, dnnz_.data(), onnz_.data(), nullptr, nullptr));
  PetscCall(MatSetOption(J_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  for (size_t r = 0; r < kept_row_.size(); ++r) {
    const PetscInt b = kept_start_[r], nc = kept_start_[r + 1] - b;
    PetscCall(InsertRow(kept_row_[r], kept_cols_.data() + b, nc,
                        kept_vals_.data() + (size_t)b * bs * bs));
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

PetscErrorCode JacobianRows::EndReduced(MPI_Comm comm, Mat *Jr) {
  PetscFunctionBeginUser;
  PetscCheck(written_only_, comm, PETSC_ERR_ORDER,
             "JacobianRows::EndReduced: Begin without written_only");
  PetscCheck(id_, comm, PETSC_ERR_ORDER,
             "JacobianRows::EndReduced: Begin without the particles' ids");
  PetscInt m, r0;
  PetscCall(NumberReducedRows(comm, &m, &r0));
  PetscCall(FetchRemoteReduced(comm));
  std::vector<PetscInt> dnnz(m, 0), onnz(m, 0);
  ReduceKeptColumns(m, r0, &dnnz, &onnz);
  PetscCall(CreateReducedMatrix(comm, m, dnnz, onnz, Jr));
  PetscCall(InsertReducedRows(*Jr));
  PetscCall(MatAssemblyBegin(*Jr, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*Jr, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

// The reduced index of each owned particle with a written row (-1: none), in id order after
// the rows of the ranks before (*r0); *m: this rank's rows. Collective.
PetscErrorCode JacobianRows::NumberReducedRows(MPI_Comm comm, PetscInt *m_out, PetscInt *r0_out) {
  PetscFunctionBeginUser;
  PetscInt m = 0, r0 = 0;
  red_of_local_.assign(n_, -1);
  reduced_rows_.clear();
  for (PetscInt i = 0; i < n_; ++i)
    if (written_[i]) reduced_rows_.push_back(i);
  std::sort(reduced_rows_.begin(), reduced_rows_.end(),
            [&](PetscInt a, PetscInt b) { return id_[a] < id_[b]; });
  for (PetscInt i : reduced_rows_) red_of_local_[i] = m++;
  PetscCallMPI(MPI_Exscan(&m, &r0, 1, MPIU_INT, MPI_SUM, comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) r0 = 0;  // MPI_Exscan leaves rank 0's result undefined
  for (PetscInt i = 0; i < n_; ++i)
    if (red_of_local_[i] >= 0) red_of_local_[i] += r0;
  *m_out = m;
  *r0_out = r0;
  PetscFunctionReturn(0);
}

// ... and of the other ranks' particles among the kept columns, from their owners (remote_gid_,
// ascending, and remote_red_). Collective.
PetscErrorCode JacobianRows::FetchRemoteReduced(MPI_Comm comm) {
  PetscFunctionBeginUser;
  remote_gid_.clear();
  for (size_t k = 0; k < kept_used_; ++k)
    if (kept_cols_[k] < first_ || kept_cols_[k] >= first_ + n_)
      remote_gid_.push_back(kept_cols_[k]);
  std::sort(remote_gid_.begin(), remote_gid_.end());
  remote_gid_.erase(std::unique(remote_gid_.begin(), remote_gid_.end()), remote_gid_.end());
  remote_red_.assign(remote_gid_.size(), -1);
  PetscLayout layout;
  PetscSF sf;
  PetscCall(PetscLayoutCreateFromSizes(comm, n_, PETSC_DECIDE, 1, &layout));
  PetscCall(PetscSFCreate(comm, &sf));
  PetscCall(PetscSFSetGraphLayout(sf, layout, (PetscInt)remote_gid_.size(), nullptr,
                                  PETSC_OWN_POINTER, remote_gid_.data()));
  PetscCall(PetscSFBcastBegin(sf, MPIU_INT, red_of_local_.data(), remote_red_.data(), MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(sf, MPIU_INT, red_of_local_.data(), remote_red_.data(), MPI_REPLACE));
  PetscCall(PetscSFDestroy(&sf));
  PetscCall(PetscLayoutDestroy(&layout));
  PetscFunctionReturn(0);
}

// The reduced index of the particle with global index c (-1: it has no written row).
PetscInt JacobianRows::ReducedColumn(PetscInt c) const {
  if (c >= first_ && c < first_ + n_) return red_of_local_[c - first_];
  return remote_red_[std::lower_bound(remote_gid_.begin(), remote_gid_.end(), c) -
                     remote_gid_.begin()];
}

// Kept columns -> reduced columns (in place; dropped: -1), the m rows' diagonal and
// off-diagonal blocks counted for the preallocation.
void JacobianRows::ReduceKeptColumns(PetscInt m, PetscInt r0, std::vector<PetscInt> *dnnz,
                                     std::vector<PetscInt> *onnz) {
  for (size_t r = 0; r < kept_row_.size(); ++r) {
    const PetscInt row = red_of_local_[kept_row_[r]] - r0;
    for (PetscInt k = kept_start_[r]; k < kept_start_[r + 1]; ++k) {
      const PetscInt rc = ReducedColumn(kept_cols_[k]);
      kept_cols_[k] = rc;
      if (rc < 0) continue;
      if (rc >= r0 && rc < r0 + m)
        (*dnnz)[row]++;
      else
        (*onnz)[row]++;
    }
  }
}

// *Jr with this rank's m block rows of dim x dim, preallocated. Collective.
PetscErrorCode JacobianRows::CreateReducedMatrix(MPI_Comm comm, PetscInt m,
                                                 const std::vector<PetscInt> &dnnz,
                                                 const std::vector<PetscInt> &onnz, Mat *Jr) {
  PetscFunctionBeginUser;
  const int bs = dim_;
  PetscCall(MatCreate(comm, Jr));
  PetscCall(MatSetSizes(*Jr, m * bs, m * bs, PETSC_DETERMINE, PETSC_DETERMINE));
  PetscCall(MatSetBlockSize(*Jr, bs));
  PetscCall(MatSetType(*Jr, MATAIJ));
  PetscCall(MatSetFromOptions(*Jr));  // -mat_type baij: the dim x dim blocks as blocks
  PetscCall(CheckJacobianType(*Jr));
  PetscCall(MatXAIJSetPreallocation(*Jr, bs, dnnz.data(), onnz.data(), nullptr, nullptr));
  PetscCall(MatSetOption(*Jr, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  PetscCall(MatSetOption(*Jr, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE));  // every row is this rank's
  PetscFunctionReturn(0);
}

// Each kept row into Jr without its dropped columns (compacted in place).
PetscErrorCode JacobianRows::InsertReducedRows(Mat Jr) {
  PetscFunctionBeginUser;
  const int bs2 = dim_ * dim_;
  for (size_t r = 0; r < kept_row_.size(); ++r) {
    const PetscInt b = kept_start_[r], e = kept_start_[r + 1];
    PetscInt nc = 0;
    for (PetscInt k = b; k < e; ++k) {
      if (kept_cols_[k] < 0) continue;
      if (b + nc != k) {
        kept_cols_[b + nc] = kept_cols_[k];
        std::copy_n(&kept_vals_[(size_t)k * bs2], bs2, &kept_vals_[(size_t)(b + nc) * bs2]);
      }
      ++nc;
    }
    PetscCall(SetBlockRow(Jr, red_of_local_[kept_row_[r]], &kept_cols_[b], nc,
                          &kept_vals_[(size_t)b * bs2]));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode WallShepardWeights(const TermEnv &env, const Evaluation &e, JacobianRows &rows,
                                  WallChains *chains, const unsigned char *reach) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  const CellList &cells = env.nb->Cells();
  const SortedState &s = e.s;
  std::vector<Real> is_fluid(mat.NumPhases());
  for (int k = 0; k < mat.NumPhases(); ++k) is_fluid[k] = mat.Get(k).IsWall() ? 0.0 : 1.0;
  std::vector<unsigned char> selected(e.n, 0);
  for (PetscInt i = 0; i < e.n; ++i)
    selected[i] = mat.Get((int)e.phase[i]).wall == WallKind::NoSlip && (!reach || reach[i]);
  // The fluid neighbours of each selected owned wall (those of ExtrapolateWalls), in list order
  std::vector<PetscInt> offset(e.n, 0), count(e.n, 0), gids;
  std::vector<Real> weights, factor(e.n, 0.0);
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kW, false>(
      cells, *env.kernel, env.kernel->Support(), work,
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
  PetscCall(env.nb->GetHalo().Broadcast(plan, chains->data.data(),
                                        chains->data.data() + (size_t)plan.num_roots * w, w));
  const PetscInt n = e.n;
  chains->row.assign(e.n_total, -1);
  for (PetscInt k = 0; k < e.n_total; ++k) {
    const PetscInt l = cells.Order()[k];
    chains->row[k] =
        l < n ? plan.root_of_owned[l]
              : (plan.leaf_of_ghost[l - n] < 0 ? -1 : plan.num_roots + plan.leaf_of_ghost[l - n]);
  }
  for (PetscInt r = 0; r < plan.num_roots + plan.num_leaves;
       ++r) {  // global index -> this rank's column
    Real *o = &chains->data[(size_t)r * w];
    for (int j = 0; j < gm && o[1 + 2 * j] >= 0; ++j)
      o[1 + 2 * j] = (Real)rows.ColumnOfGlobal((PetscInt)o[1 + 2 * j]);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode AddViscousJacobian(const TermEnv &env, const Evaluation &e, Real K,
                                  const WallChains &chains, JacobianRows &rows, const Real *nu,
                                  const unsigned char *active) {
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
      [&](PetscInt a, PetscInt i) {
        return mat.Get((int)s.phase[a]).IsWall() || e.prescribed[i] || (active && !active[a]) ||
               ierr;
      },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        const Real rhoa = rho[a], nua = nu[a];
        const PetscInt ka = rows.ColumnOfSlot(a);
        rows.BeginRow(i);
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const Real mu_ab = InterParticleViscosity(rhoa, rho[b], nua, nu[b]) * visc[b];  // eq. (6)
          const Real c = V[b] * F[j] * K * mu_ab / (nl.r2[j] + eta2);  // eq. (5b)
          if (c == 0) continue;
          const Real r[3] = {nl.dx[j], nl.dy[j], nl.dz[j]};
          const Phase &pb = mat.Get((int)s.phase[b]);
          if (pb.wall == WallKind::NoSlip) {  // u_b = factor u_wall - sum_f w_bf u_f
            rows.AddOuter(ka, c, r);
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
            rows.AddOuterPair(ka, rows.ColumnOfSlot(b), c, r);
          }
        }
        ierr = rows.EndRow();
      });
  PetscCheck(ierr != PETSC_ERR_PLIB, PETSC_COMM_SELF, PETSC_ERR_PLIB,
             "AddViscousJacobian: an implicit pair reaches a no-slip wall without a Shepard chain");
  PetscCall(ierr);
  PetscCall(PetscLogFlops(20.0 * dim * dim));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
