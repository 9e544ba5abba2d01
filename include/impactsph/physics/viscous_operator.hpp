// SPDX-License-Identifier: BSD-2-Clause
// The viscous term's linear implicit operator (Term::Implicit, the implicit part of a split
// time integration): the Jacobian of f_I = [0 ; a_visc] with respect to the packed state
// X = [x (dim), u (dim)] per particle, J = shift I - d f_I / dX, as a MATAIJ with block size
// dim (two blocks per particle: x rows, u rows). The viscous force of eqs. (5b)-(6) is linear
// in u at fixed positions and densities; its derivative with respect to the positions is not
// assembled (the x rows of J are shift I: f_I has no x part).
#pragma once
#include <petscmat.h>

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "impactsph/physics/term.hpp"

namespace impactsph {

// After MatSetFromOptions on a Jacobian: -mat_type must be of the AIJ or BAIJ families (the
// assembly preallocates with MatXAIJSetPreallocation and inserts blocks by rows); an error
// naming the option otherwise. Collective.
PetscErrorCode CheckJacobianType(Mat J);

// Rows of J for the owned particles in one pass over the loops: each row is counted (distinct
// block columns, for the preallocation) and kept; End preallocates and inserts. Row order does not
// matter; within a row, contributions to one column are summed in the order given (the neighbour
// order of pair_loop.hpp), so J is the same on any number of ranks.
class JacobianRows {
 public:
  // gid: global particle index per sorted slot (owned + ghosts); rho, prescribed: owned.
  // written_only: End leaves the x rows and the rows no unit wrote empty (not shift I).
  // id: owned particles' ids (EndReduced numbers its rows in id order; may be null for End).
  void Begin(int dim, PetscInt n, PetscInt first_gid, const std::vector<PetscInt> *gid,
             const Real *rho, const unsigned char *prescribed, Real shift, Mat J,
             bool written_only = false, const GlobalId *id = nullptr);
  int Dim() const { return dim_; }
  PetscInt GlobalIndex(PetscInt slot) const { return (*gid_)[slot]; }
  // Column index of this rank's accumulator: of a sorted slot; of a global particle index
  // (also fluid beyond the halo seen through a ghost wall). One column per distinct global
  // index (a periodic image and its particle share one), made on first use: an assembly
  // touches the implicit particles' neighbourhoods, not every slot.
  PetscInt ColumnOfSlot(PetscInt slot) {
    PetscInt &c = slot_col_[slot];
    if (c < 0) c = ColumnOfGlobal((*gid_)[slot]);
    return c;
  }
  PetscInt ColumnOfGlobal(PetscInt gid);
  // Row of the owned particle i (local order): BeginRow, Add..., EndRow. A row is written once.
  void BeginRow(PetscInt i);
  // d(force density of the row's particle) / d(u of column k's particle) += c r r^T (r: dim
  // values).
  void AddOuter(PetscInt k, Real c, const Real *r) {
    Touch(k);
    if (dim_ == 3) return Outer<3>(&acc_[(size_t)k * 9], nullptr, c, r);
    Real *a = &acc_[(size_t)k * dim_ * dim_];
    for (int p = 0; p < dim_; ++p)
      for (int q = 0; q < dim_; ++q) a[p * dim_ + q] += c * r[p] * r[q];
  }
  // The pair (a, b) in one pass: += c r r^T on column ka, -= on column kb; the same bits as
  // AddOuter(ka, c, r) then AddOuter(kb, -c, r) (((-c) r_p) r_q is exactly -((c r_p) r_q)).
  void AddOuterPair(PetscInt ka, PetscInt kb, Real c, const Real *r) {
    Touch(ka);
    Touch(kb);
    if (dim_ == 3 && ka != kb) return Outer<3>(&acc_[(size_t)ka * 9], &acc_[(size_t)kb * 9], c, r);
    Real *a = &acc_[(size_t)ka * dim_ * dim_], *b = &acc_[(size_t)kb * dim_ * dim_];
    for (int p = 0; p < dim_; ++p) {
      const Real cr = c * r[p];
      for (int q = 0; q < dim_; ++q) {
        const Real t = cr * r[q];
        a[p * dim_ + q] += t;
        b[p * dim_ + q] -= t;
      }
    }
  }
  PetscErrorCode EndRow();
  // The preallocation, the kept rows, the rows no unit wrote (walls, buffers, particles without
  // implicit terms: shift I) and the x rows (shift I); the assembly. Collective.
  PetscErrorCode End();
  // Instead of End (after Begin with written_only): the u rows of the written particles as a
  // system of their own, rows and columns the written particles (numbered in rank, then local
  // order, as an IS of their u blocks would); columns of particles without a written row drop
  // out (their increment is zero). The same values as MatCreateSubMatrix of End's matrix, without
  // the full-size matrix. *Jr: a new matrix (MATAIJ, then -mat_type). Collective.
  PetscErrorCode EndReduced(MPI_Comm comm, Mat *Jr);
  // Per owned particle: 1 when a unit wrote its u row (an implicit term), after End.
  const std::vector<unsigned char> &Written() const { return written_; }
  // After EndReduced: the owned particles of the reduced rows, in their order (by id, so that
  // the Krylov sums do not depend on the particles' local order, e.g. across a restart).
  const std::vector<PetscInt> &ReducedRows() const { return reduced_rows_; }

 private:
  // a += c r r^T (and b -= it): the expressions of AddOuter / AddOuterPair with the block size
  // known (c r_p first, then times r_q: the same bits)
  template <int kDim>
  static void Outer(Real *__restrict a, Real *__restrict b, Real c, const Real *r) {
    for (int p = 0; p < kDim; ++p) {
      const Real cr = c * r[p];
      for (int q = 0; q < kDim; ++q) {
        const Real t = cr * r[q];
        a[p * kDim + q] += t;
        if (b) b[p * kDim + q] -= t;
      }
    }
  }
  void Touch(PetscInt k) {
    if (!touched_flag_[k]) {
      touched_flag_[k] = 1;
      touched_.push_back(k);
    }
  }
  int dim_ = 3;
  PetscInt n_ = 0, first_ = 0, row_ = -1;
  const std::vector<PetscInt> *gid_ = nullptr;
  const Real *rho_ = nullptr;
  const unsigned char *prescribed_ = nullptr;
  const GlobalId *id_ = nullptr;
  std::vector<PetscInt> reduced_rows_;
  Real shift_ = 0;
  bool written_only_ = false;
  Mat J_ = nullptr;
  std::vector<unsigned char> written_;
  std::vector<PetscInt> dnnz_, onnz_;                   // per block row: 2 per particle
  std::vector<PetscInt> slot_col_, col_gid_, touched_;  // column k: its global index col_gid_[k]
  std::vector<unsigned char> touched_flag_;
  std::vector<Real> acc_, rowvals_;  // acc_: dim x dim per column, zero outside the row being built
  std::unordered_map<PetscInt, PetscInt> col_of_gid_;  // global index -> column
  // the rows counted so far (particle, global particle columns, dim x dim blocks), inserted by End
  std::vector<PetscInt> kept_row_, kept_start_, kept_cols_, bcols_, remote_gid_, remote_red_,
      red_of_local_;
  std::vector<Real> kept_vals_;
  size_t kept_used_ = 0;  // blocks in kept_cols_ / kept_vals_ in use
  std::vector<std::pair<PetscInt, PetscInt>>
      order_;  // (global index, column) of the row being ended
  std::vector<unsigned long long>
      order_keys_;  // the same as global index << 32 | column (32-bit PetscInt)
  PetscErrorCode InsertRow(PetscInt i, const PetscInt *cols, PetscInt nc, const Real *vals);
  PetscErrorCode SetBlockRow(Mat M, PetscInt brow, const PetscInt *bcols, PetscInt nc,
                             const Real *vals);
  // the steps of EndReduced
  PetscErrorCode NumberReducedRows(MPI_Comm comm, PetscInt *m, PetscInt *r0);
  PetscErrorCode FetchRemoteReduced(MPI_Comm comm);
  PetscInt ReducedColumn(PetscInt c) const;
  void ReduceKeptColumns(PetscInt m, PetscInt r0, std::vector<PetscInt> *dnnz,
                         std::vector<PetscInt> *onnz);
  PetscErrorCode CreateReducedMatrix(MPI_Comm comm, PetscInt m, const std::vector<PetscInt> &dnnz,
                                     const std::vector<PetscInt> &onnz, Mat *Jr);
  PetscErrorCode InsertReducedRows(Mat Jr);
};

// The walls' Shepard chains of the Jacobian: for a no-slip wall particle b, the factor of its
// prescribed velocity (2; 1 without fluid in reach), then pairs (column of rows, W_bf / sum_f
// W_bf) over its fluid neighbours f (those of ExtrapolateWalls; column -1: padding).
struct WallChains {
  int width = 0;              // 1 + 2 x the global maximum count of fluid neighbours
  std::vector<PetscInt> row;  // per sorted slot: its row in data, -1 without a chain
  std::vector<Real> data;     // width values per row
  HaloSubset plan;            // the walls with a chain and their ghost copies
  const Real *Of(PetscInt slot) const {
    return row[slot] < 0 ? nullptr : &data[(size_t)row[slot] * width];
  }
};

// d(viscous force density, eq. 5b with eq. 6)/du for the owned fluid particles: for a pair
// (a, b), c_ab r r^T with c_ab = V_b F_ab K mu_ab / (r^2 + eta^2) on the columns a (+) and
// b (-); a no-slip wall b (u_b = 2 u_wall - sum_f W_bf u_f / sum_f W_bf, Adami 2012) passes
// -c_ab r r^T on to its prescribed velocity (x2) and +c_ab W_bf / sum W r r^T to each of its
// fluid neighbours f (chains). Slip walls take no part. nu: the nu per sorted slot that
// eq. (6) averages (nullptr: e.s.nu; the implicit part under -imex_implicit_phases); active:
// per sorted slot, 0 leaves the row to End (shift I). Collective.
PetscErrorCode AddViscousJacobian(const TermEnv &env, const Evaluation &e, Real K,
                                  const WallChains &chains, JacobianRows &rows,
                                  const Real *nu = nullptr, const unsigned char *active = nullptr);

// The chains of the owned no-slip walls and of their ghost copies (sent by global index, only
// for the walls that have one). reach (per owned particle, nullptr: every no-slip wall): the
// walls an implicit pair can reach (the phase split); the others get none. Collective.
PetscErrorCode WallShepardWeights(const TermEnv &env, const Evaluation &e, JacobianRows &rows,
                                  WallChains *chains, const unsigned char *reach = nullptr);

}  // namespace impactsph
