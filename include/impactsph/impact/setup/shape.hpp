// SPDX-License-Identifier: BSD-2-Clause
// Droplet shapes of Sections 4.1 and 4.3: a sphere of diameter D0, or a cube of the same
// volume rotated by two angles about the axes of the plate plane (x, then y), so that
// (0,0) presents a face, (45,0) an edge, (45,45) a corner to the plate (normal +z).
#pragma once
#include <array>

#include "impactsph/core/types.hpp"

namespace impactsph {

enum class ShapeKind { Sphere = 0, Cube = 1 };

class DropletShape {
 public:
  // D0 [m]: diameter of the sphere (or of the sphere of equal volume); angles [deg].
  void Set(ShapeKind kind, Real D0, Real alpha_deg = 0, Real beta_deg = 0);
  // Centre [m].
  void SetCentre(const Real c[3]) {
    for (int d = 0; d < 3; ++d) centre_[d] = c[d];
  }
  const Real *Centre() const { return centre_; }
  ShapeKind Kind() const { return kind_; }
  Real D0() const { return D0_; }
  Real Side() const { return side_; }  // cube side a = D0 (pi/6)^(1/3) [m]
  Real Volume() const;                 // pi D0^3 / 6 for both [m^3]
  bool Contains(const Real x[3]) const;
  // Lowest z of the shape relative to its centre [m] (<= 0).
  Real LowestOffset() const;
  // The 8 vertices of the cube (rotated, around the centre) [m].
  std::array<std::array<Real, 3>, 8> Vertices() const;
  // Among centre shifts of a quarter dx in x, y and, if search_z, z (0, 1/4, 1/2, 3/4), the
  // first whose count of the given points inside the shape, times volume_per_point, is
  // closest to Volume(): a shape on a lattice holds whole planes of particles, and the shift
  // keeps its volume (hence its mass and momentum) nearest the nominal one. Without search_z
  // the height, and so the gap to the plate, stays as set. xyz: n local points (3 each);
  // collective over comm. Returns the shift [m] and the relative volume error.
  PetscErrorCode BestCentreShift(MPI_Comm comm, const Real *xyz, PetscInt n, Real dx,
                                 Real volume_per_point, bool search_z, Real shift[3],
                                 Real *rel_error) const;
  // |lattice volume / nominal - 1| with the centre moved by shift [m]: the points of xyz
  // inside, each of volume_per_point [m^3], summed over comm. Collective.
  PetscErrorCode LatticeVolumeError(MPI_Comm comm, const Real *xyz, PetscInt n,
                                    Real volume_per_point, const Real shift[3],
                                    Real *rel_error) const;
  // Rotation matrix R = Ry(beta) Rx(alpha): columns are the cube's axes.
  const Real (*Rotation() const)[3] { return R_; }

 private:
  ShapeKind kind_ = ShapeKind::Sphere;
  Real D0_ = 1, side_ = 1;
  Real centre_[3] = {0, 0, 0};
  Real R_[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

}  // namespace impactsph
