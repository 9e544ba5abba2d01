// SPDX-License-Identifier: BSD-2-Clause
// The box domain: per-axis boundary kind, the global cell grid of the neighbour search,
// and the process grid (a DMDA over the cells, so -da_processors_x/y/z are honoured)
// that decides which rank owns a position.
#pragma once
#include <petscdmda.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "impactsph/core/types.hpp"

namespace impactsph {

enum class BoundaryKind { Periodic = 0, Closed = 1, Open = 2 };
extern const char *const kBoundaryKindNames[];

class Domain {
 public:
  Domain() = default;
  Domain(const Domain &) = delete;
  Domain &operator=(const Domain &) = delete;
  ~Domain();

  // Reads -domain_lower, -domain_upper [m], -domain_bc, -neighbour_cells_per_radius.
  // interaction_radius R = 3h [m] and skin [m] set the cell size and the halo reach.
  // default_length [m]: the box edge when -domain_upper is not given (lower corner 0).
  PetscErrorCode SetFromOptions(MPI_Comm comm, int dim, Real interaction_radius, Real skin,
                                Real default_length = 1e-3);
  // -neighbour_cells_per_radius alone (default 2; range checked by Setup): for cases that set
  // up their box themselves.
  static PetscErrorCode CellsPerRadiusFromOptions(MPI_Comm comm, int *cells_per_radius);
  // Programmatic set-up (tests, cases); same checks as SetFromOptions.
  PetscErrorCode Setup(MPI_Comm comm, int dim, const Real lower[], const Real upper[],
                       const BoundaryKind bc[], Real interaction_radius, Real skin,
                       int cells_per_radius = 2);

  int Dim() const { return dim_; }
  MPI_Comm Comm() const { return comm_; }
  const Real *Lower() const { return lower_.data(); }
  const Real *Upper() const { return upper_.data(); }
  Real Length(int d) const { return upper_[d] - lower_[d]; }
  BoundaryKind Boundary(int d) const { return bc_[d]; }
  bool Periodic(int d) const { return bc_[d] == BoundaryKind::Periodic; }
  Real InteractionRadius() const { return radius_; }
  Real Skin() const { return skin_; }
  Real HaloReach() const { return radius_ + skin_; }

  // Global cell grid: cells of size CellSize(d) >= R / cells_per_radius.
  int NumCells(int d) const { return ncell_[d]; }
  Real CellSize(int d) const { return cell_size_[d]; }
  Real InvCellSize(int d) const { return inv_cell_size_[d]; }
  int CellsPerRadius() const { return cells_per_radius_; }
  // Global cell coordinate, unclamped (periodic images fall outside [0, NumCells)).
  int CellCoord(int d, Real x) const {
    return static_cast<int>(std::floor((x - lower_[d]) * inv_cell_size_[d]));
  }

  // Process grid.
  int ProcGrid(int d) const { return nproc_[d]; }
  // Process index i of axis d owns the cells [CellStarts(d)[i], CellStarts(d)[i + 1]).
  const std::vector<int> &CellStarts(int d) const { return proc_cell_start_[d]; }
  // New cell ranges along d (parallel/balance.hpp): ProcGrid(d) + 1 increasing starts from 0
  // to NumCells(d), the same on every rank; particles move to their new owners at the next
  // migration. Collective (checks that every rank passed the same).
  PetscErrorCode SetCellStarts(int d, const std::vector<int> &starts);
  int OwnerRank(const Real x[]) const;
  void RankBox(int rank, Real lo[], Real hi[]) const;

  // Periodic wrap into [lower, upper) on periodic axes; x must be finite.
  void Wrap(Real x[]) const;
  // True when x is beyond an open boundary (to be removed) / beyond a closed one (an error).
  bool BeyondOpen(const Real x[]) const;
  bool BeyondClosed(const Real x[]) const;
  void ApplyShift(int shift_code, Real x[]) const;

  // Ranks (with periodic image shift) whose box grown by HaloReach() contains x,
  // excluding (own rank, no shift). Appends (rank, shift code) pairs.
  void HaloDestinations(const Real x[], int my_rank, std::vector<std::pair<int, int>> &out) const;

 private:
  PetscErrorCode CheckAndBuild();
  int ProcIndex(int d, int cell) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  int dim_ = 3;
  std::array<Real, 3> lower_{{0, 0, 0}}, upper_{{1, 1, 1}};
  std::array<BoundaryKind, 3> bc_{
      {BoundaryKind::Periodic, BoundaryKind::Periodic, BoundaryKind::Periodic}};
  Real radius_ = 0, skin_ = 0;
  int cells_per_radius_ = 2;
  std::array<int, 3> ncell_{{1, 1, 1}};
  std::array<Real, 3> cell_size_{{1, 1, 1}}, inv_cell_size_{{1, 1, 1}};
  std::array<int, 3> nproc_{{1, 1, 1}};
  std::array<std::vector<int>, 3> proc_cell_start_;  // size nproc+1 per axis
  DM da_ = nullptr;
  mutable std::array<std::vector<std::pair<int, int>>, 3>
      axis_scratch_;  // HaloDestinations work space
};

}  // namespace impactsph
