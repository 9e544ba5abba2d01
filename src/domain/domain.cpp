// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/domain/domain.hpp"

#include <algorithm>
#include <cmath>

#include "impactsph/core/options.hpp"

namespace impactsph {

const char *const kBoundaryKindNames[] = {"periodic",     "closed",    "open",
                                          "BoundaryKind", "BOUNDARY_", nullptr};

Domain::~Domain() {
  if (da_) DMDestroy(&da_);
}

PetscErrorCode Domain::SetFromOptions(MPI_Comm comm, int dim, Real interaction_radius, Real skin,
                                      Real default_length) {
  PetscFunctionBeginUser;
  // room beyond the axis count, so that values too many are seen (PETSc stops reading at the array
  // size)
  Real lower[8] = {0, 0, 0}, upper[8] = {default_length, default_length, default_length};
  PetscInt bc[8] = {0, 0, 0};
  PetscInt n = 8, nb = 8;
  PetscBool set_lo = PETSC_FALSE, set_hi = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Domain (box) options", "impactsph");
  n = 8;
  PetscCall(OptionsRealArray("-domain_lower", "Lower corner of the box [m]", "Domain", lower, &n,
                             &set_lo));
  if (set_lo)
    PetscCheck(n == dim, comm, PETSC_ERR_ARG_SIZ,
               "-domain_lower needs %d values (one per axis), got %d", dim, (int)n);
  n = 8;
  PetscCall(OptionsRealArray("-domain_upper", "Upper corner of the box [m]", "Domain", upper, &n,
                             &set_hi));
  if (set_hi)
    PetscCheck(n == dim, comm, PETSC_ERR_ARG_SIZ,
               "-domain_upper needs %d values (one per axis), got %d", dim, (int)n);
  nb = 8;
  PetscBool set_bc = PETSC_FALSE;
  PetscCall(PetscOptionsEnumArray("-domain_bc", "Boundary kind per axis", "Domain",
                                  kBoundaryKindNames, (PetscEnum *)bc, &nb, &set_bc));
  if (set_bc)
    PetscCheck(nb == dim, comm, PETSC_ERR_ARG_SIZ,
               "-domain_bc needs %d values (periodic|closed|open per axis), got %d", dim, (int)nb);
  PetscOptionsEnd();
  int cells_per_radius = 2;
  PetscCall(CellsPerRadiusFromOptions(comm, &cells_per_radius));
  BoundaryKind kinds[3];
  for (int d = 0; d < 3; ++d) kinds[d] = static_cast<BoundaryKind>(bc[d]);
  PetscCall(Setup(comm, dim, lower, upper, kinds, interaction_radius, skin, cells_per_radius));
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::CellsPerRadiusFromOptions(MPI_Comm comm, int *cells_per_radius) {
  PetscFunctionBeginUser;
  PetscInt cpr = 2;
  PetscOptionsBegin(comm, nullptr, "Neighbour grid options", "impactsph");
  PetscCall(OptionsInt("-neighbour_cells_per_radius",
                       "Cells of the neighbour grid per interaction radius [1, 8]", "Domain", cpr,
                       &cpr, nullptr));
  PetscOptionsEnd();
  PetscCheck(cpr >= 1 && cpr <= 8, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-neighbour_cells_per_radius must be in [1, 8], got %lld", (long long)cpr);
  *cells_per_radius = (int)cpr;
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::Setup(MPI_Comm comm, int dim, const Real lower[], const Real upper[],
                             const BoundaryKind bc[], Real interaction_radius, Real skin,
                             int cells_per_radius) {
  PetscFunctionBeginUser;
  PetscCheck(dim == 2 || dim == 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "-dim must be 2 or 3, got %d",
             dim);
  comm_ = comm;
  dim_ = dim;
  for (int d = 0; d < 3; ++d) {
    lower_[d] = d < dim ? lower[d] : 0;
    upper_[d] = d < dim ? upper[d] : 0;
    bc_[d] = d < dim ? bc[d] : BoundaryKind::Closed;
  }
  radius_ = interaction_radius;
  skin_ = skin;
  cells_per_radius_ = cells_per_radius;
  PetscCall(CheckAndBuild());
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::CheckAndBuild() {
  PetscFunctionBeginUser;
  PetscCheck(radius_ > 0 && std::isfinite(radius_), comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "interaction radius must be positive and finite (check -dx > 0), got %g m",
             (double)radius_);
  PetscCheck(skin_ >= 0, comm_, PETSC_ERR_ARG_OUTOFRANGE, "halo skin must be >= 0, got %g m",
             (double)skin_);
  PetscCheck(cells_per_radius_ >= 1 && cells_per_radius_ <= 8, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-neighbour_cells_per_radius must be in [1, 8], got %d", cells_per_radius_);
  const char axis[] = "xyz";
  for (int d = 0; d < dim_; ++d) {
    const Real L = upper_[d] - lower_[d];
    PetscCheck(std::isfinite(L) && L > 0, comm_, PETSC_ERR_ARG_OUTOFRANGE,
               "-domain_upper must exceed -domain_lower on axis %c, got lower %g m, upper %g m",
               axis[d], (double)lower_[d], (double)upper_[d]);
    const Real need = Periodic(d) ? radius_ + skin_ : radius_;
    PetscCheck(L >= need, comm_, PETSC_ERR_ARG_OUTOFRANGE,
               "domain length on axis %c (-domain_lower/-domain_upper) is %g m, smaller than the "
               "interaction radius "
               "3h%s = %g m; allowed: length >= %g m",
               axis[d], (double)L, Periodic(d) ? " + halo skin" : "", (double)need, (double)need);
    const Real target = radius_ / cells_per_radius_;
    // Slightly shrink the count so that a cell is never smaller than target by round-off.
    int nc = static_cast<int>(std::floor(L / (target * (1.0 + 1e-12))));
    nc = std::max(nc, 1);
    ncell_[d] = nc;
    cell_size_[d] = L / nc;
    inv_cell_size_[d] = nc / L;
  }
  for (int d = dim_; d < 3; ++d) {
    ncell_[d] = 1;
    cell_size_[d] = 1;
    inv_cell_size_[d] = 1;
  }
  if (da_) PetscCall(DMDestroy(&da_));
  if (dim_ == 2) {
    PetscCall(DMDACreate2d(comm_, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, ncell_[0],
                           ncell_[1], PETSC_DECIDE, PETSC_DECIDE, 1, 0, nullptr, nullptr, &da_));
  } else {
    PetscCall(DMDACreate3d(comm_, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                           DMDA_STENCIL_BOX, ncell_[0], ncell_[1], ncell_[2], PETSC_DECIDE,
                           PETSC_DECIDE, PETSC_DECIDE, 1, 0, nullptr, nullptr, nullptr, &da_));
  }
  {  // -da_processors_x/y/z: whole numbers dividing the ranks (PETSc wraps an integer and names no
     // option)
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(comm_, &size));
    for (const char *p : {"-da_processors_x", "-da_processors_y", "-da_processors_z"}) {
      PetscCall(CheckOptionValue(comm_, nullptr, nullptr, p, OptionKind::kInt));
      PetscInt np = 0;
      PetscBool set = PETSC_FALSE;
      PetscCall(PetscOptionsGetInt(nullptr, nullptr, p, &np, &set));
      PetscCheck(!set || (np >= 1 && np <= size && size % np == 0), comm_, PETSC_ERR_ARG_OUTOFRANGE,
                 "%s must be a whole number in [1, %d] that divides the %d ranks, got %d", p,
                 (int)size, (int)size, (int)np);
    }
  }
  PetscCall(DMSetFromOptions(da_));  // honours -da_processors_x/y/z
  PetscCall(DMSetUp(da_));
  PetscInt M, N, P, m, n, p;
  PetscCall(DMDAGetInfo(da_, nullptr, &M, &N, &P, &m, &n, &p, nullptr, nullptr, nullptr, nullptr,
                        nullptr, nullptr));
  PetscCheck(M == ncell_[0] && N == ncell_[1] && (dim_ == 2 || P == ncell_[2]), comm_,
             PETSC_ERR_ARG_WRONG,
             "the process grid is a DMDA over the neighbour cells; do not set -da_grid_x/y/z (use "
             "-dx and the domain)");
  const PetscInt *l[3] = {nullptr, nullptr, nullptr};
  PetscCall(DMDAGetOwnershipRanges(da_, &l[0], &l[1], dim_ == 3 ? &l[2] : nullptr));
  nproc_[0] = (int)m;
  nproc_[1] = (int)n;
  nproc_[2] = dim_ == 3 ? (int)p : 1;
  for (int d = 0; d < 3; ++d) {
    proc_cell_start_[d].assign(nproc_[d] + 1, 0);
    for (int i = 0; i < nproc_[d]; ++i)
      proc_cell_start_[d][i + 1] = proc_cell_start_[d][i] + (d < dim_ ? (int)l[d][i] : 1);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::SetCellStarts(int d, const std::vector<int> &starts) {
  PetscFunctionBeginUser;
  PetscCheck(d >= 0 && d < dim_, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "SetCellStarts: axis %d of a %dD domain", d, dim_);
  bool ok =
      (int)starts.size() == nproc_[d] + 1 && starts.front() == 0 && starts.back() == ncell_[d];
  for (size_t i = 1; ok && i < starts.size(); ++i) ok = starts[i] > starts[i - 1];
  PetscCheck(ok, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "SetCellStarts: axis %d needs %d increasing cell starts from 0 to %d", d,
             nproc_[d] + 1, ncell_[d]);
  std::vector<int> lo(starts), hi(starts);
  PetscCallMPI(
      MPI_Allreduce(starts.data(), lo.data(), (int)starts.size(), MPI_INT, MPI_MIN, comm_));
  PetscCallMPI(
      MPI_Allreduce(starts.data(), hi.data(), (int)starts.size(), MPI_INT, MPI_MAX, comm_));
  PetscCheck(lo == hi, comm_, PETSC_ERR_ARG_WRONG,
             "SetCellStarts: the ranks passed different cell starts for axis %d", d);
  proc_cell_start_[d] = starts;
  PetscFunctionReturn(0);
}

int Domain::ProcIndex(int d, int cell) const {
  cell = std::min(std::max(cell, 0), ncell_[d] - 1);
  const auto &s = proc_cell_start_[d];
  // s is sorted; find i with s[i] <= cell < s[i+1].
  return static_cast<int>(std::upper_bound(s.begin(), s.end(), cell) - s.begin()) - 1;
}

int Domain::OwnerRank(const Real x[]) const {
  int p[3] = {0, 0, 0};
  for (int d = 0; d < dim_; ++d) p[d] = ProcIndex(d, CellCoord(d, x[d]));
  return p[0] + nproc_[0] * (p[1] + nproc_[1] * p[2]);
}

void Domain::RankBox(int rank, Real lo[], Real hi[]) const {
  int p[3];
  p[0] = rank % nproc_[0];
  p[1] = (rank / nproc_[0]) % nproc_[1];
  p[2] = rank / (nproc_[0] * nproc_[1]);
  for (int d = 0; d < dim_; ++d) {
    lo[d] = lower_[d] + proc_cell_start_[d][p[d]] * cell_size_[d];
    hi[d] = p[d] + 1 == nproc_[d] ? upper_[d]
                                  : lower_[d] + proc_cell_start_[d][p[d] + 1] * cell_size_[d];
  }
}

void Domain::Wrap(Real x[]) const {
  for (int d = 0; d < dim_; ++d) {
    if (!Periodic(d)) continue;
    const Real L = upper_[d] - lower_[d];
    // far outside (a blow-up): one fmod instead of a loop of many periods
    if (std::fabs(x[d] - lower_[d]) > 4 * L) x[d] = lower_[d] + std::fmod(x[d] - lower_[d], L);
    while (x[d] < lower_[d]) x[d] += L;
    while (x[d] >= upper_[d]) x[d] -= L;
    // L = upper - lower is rounded: upper - L (or x + L rounded up to upper, then - L) can
    // land an ulp below lower. The periodic images lower and upper are the same point.
    if (x[d] < lower_[d]) x[d] = lower_[d];
  }
}

bool Domain::BeyondOpen(const Real x[]) const {
  for (int d = 0; d < dim_; ++d)
    if (bc_[d] == BoundaryKind::Open && (x[d] < lower_[d] || x[d] >= upper_[d])) return true;
  return false;
}

bool Domain::BeyondClosed(const Real x[]) const {
  for (int d = 0; d < dim_; ++d)
    if (bc_[d] == BoundaryKind::Closed && (x[d] < lower_[d] || x[d] > upper_[d])) return true;
  return false;
}

void Domain::ApplyShift(int shift_code, Real x[]) const {
  for (int d = 0; d < dim_; ++d) {
    const int s = ShiftComponent(shift_code, d);
    if (s) x[d] += s * (upper_[d] - lower_[d]);
  }
}

void Domain::HaloDestinations(const Real x[], int my_rank,
                              std::vector<std::pair<int, int>> &out) const {
  // Per axis: the (shift, process index) pairs whose grown interval holds the shifted coordinate.
  const Real g = radius_ + skin_;
  auto &axis_list = axis_scratch_;
  for (int d = 0; d < 3; ++d) {
    axis_list[d].clear();
    if (d >= dim_) {
      axis_list[d].push_back({0, 0});
      continue;
    }
    const Real L = upper_[d] - lower_[d];
    for (int s = -1; s <= 1; ++s) {
      if (s != 0 && !Periodic(d)) continue;
      const Real y = x[d] + s * L;
      if (s != 0 && (y < lower_[d] - g || y > upper_[d] + g)) continue;
      // process indices i whose [lo_i - g, hi_i + g] contains y
      const int ilo = ProcIndex(d, CellCoord(d, y - g)), ihi = ProcIndex(d, CellCoord(d, y + g));
      for (int i = ilo; i <= ihi; ++i) {
        const Real lo = lower_[d] + proc_cell_start_[d][i] * cell_size_[d];
        const Real hi =
            i + 1 == nproc_[d] ? upper_[d] : lower_[d] + proc_cell_start_[d][i + 1] * cell_size_[d];
        if (y >= lo - g && y <= hi + g) axis_list[d].push_back({s, i});
      }
    }
  }
  for (const auto &az : axis_list[2])
    for (const auto &ay : axis_list[1])
      for (const auto &ax : axis_list[0]) {
        const int rank = ax.second + nproc_[0] * (ay.second + nproc_[1] * az.second);
        const int code = (ax.first + 1) + 3 * (ay.first + 1) + 9 * (az.first + 1);
        if (rank == my_rank && code == kNoShift) continue;
        out.push_back({rank, code});
      }
}

}  // namespace impactsph
