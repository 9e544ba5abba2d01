// The implicit part of IMEX time stepping (-ts_type arkimex): the Jacobian of
// f_I = [0 ; a_visc] with respect to the packed state X = [x (dim), u (dim)] per particle,
// J = shift I - d f_I / dX, as a MATAIJ with block size dim (two blocks per particle: x rows,
// u rows). The viscous force of eqs. (5b)-(6) is linear in u at fixed positions and
// densities; its derivative with respect to the positions is not assembled (the x rows of J
// are shift I: f_I has no x part).
#pragma once
#include <petscmat.h>

#include <vector>

#include "impactsph/physics/term.hpp"

namespace impactsph {

// Rows of J for the owned particles in two passes over the same loops: kCount (distinct
// block columns per row, for the preallocation), then kInsert. Row order does not matter;
// within a row, contributions to one column are summed in the order given (the neighbour
// order of pair_loop.hpp), so J is the same on any number of ranks.
class JacobianRows {
 public:
  enum class Pass { kCount, kInsert };
  // gid: global particle index per sorted slot (owned + ghosts); rho, prescribed: owned.
  void Begin(Pass pass, int dim, PetscInt n, PetscInt first_gid, const std::vector<PetscInt> *gid, const Real *rho,
             const unsigned char *prescribed, Real shift, Mat J);
  int Dim() const { return dim_; }
  Pass GetPass() const { return pass_; }
  PetscInt GlobalIndex(PetscInt slot) const { return (*gid_)[slot]; }
  // Row of the owned particle i (local order): BeginRow, Add..., EndRow. A row is written once.
  void BeginRow(PetscInt i);
  // d(force density of the row's particle) / d(u of particle col) += c r r^T (r: dim values).
  void AddOuter(PetscInt col, Real c, const Real *r);
  PetscErrorCode EndRow();
  // Rows no unit wrote (walls, buffers, particles without implicit terms: shift I) and the x
  // rows (shift I); kCount: the preallocation; kInsert: the assembly. Collective.
  PetscErrorCode End();

 private:
  PetscErrorCode WriteRow(PetscInt i);
  Pass pass_ = Pass::kCount;
  int dim_ = 3;
  PetscInt n_ = 0, first_ = 0, row_ = -1;
  const std::vector<PetscInt> *gid_ = nullptr;
  const Real *rho_ = nullptr;
  const unsigned char *prescribed_ = nullptr;
  Real shift_ = 0;
  Mat J_ = nullptr;
  std::vector<unsigned char> written_;
  std::vector<PetscInt> dnnz_, onnz_;  // per block row: 2 per particle
  std::vector<PetscInt> cols_, perm_, ucols_;
  std::vector<Real> vals_, uvals_, rowvals_;
};

// d(viscous force density, eq. 5b with eq. 6)/du for the owned fluid particles: for a pair
// (a, b), c_ab r r^T with c_ab = V_b F_ab K mu_ab / (r^2 + eta^2) on the columns a (+) and
// b (-); a no-slip wall b (u_b = 2 u_wall - sum_f W_bf u_f / sum_f W_bf, Adami 2012) passes
// -c_ab r r^T on to its prescribed velocity (x2) and +c_ab W_bf / sum W r r^T to each of its
// fluid neighbours f. Slip walls take no part. shepard: per sorted slot, width pairs
// (global index, weight) of no-slip walls (global index -1: padding). Collective.
PetscErrorCode AddViscousJacobian(const TermEnv &env, const Evaluation &e, Real K, const std::vector<Real> &shepard, int width,
                                  JacobianRows &rows);

// The walls' Shepard weights W_wf / sum_f W_wf of every owned no-slip wall particle over its
// fluid neighbours (those of ExtrapolateWalls), as width pairs (global index, weight) per
// sorted slot, ghosts included; width is the global maximum count. Collective.
PetscErrorCode WallShepardWeights(const TermEnv &env, const Evaluation &e, const JacobianRows &rows,
                                  std::vector<Real> *shepard, int *width);

}  // namespace impactsph
