// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/impact/setup/shape.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace impactsph {

void DropletShape::Set(ShapeKind kind, Real D0, Real alpha_deg, Real beta_deg) {
  kind_ = kind;
  D0_ = D0;
  side_ = D0 * std::cbrt(M_PI / 6.0);  // a^3 = pi D0^3 / 6
  const Real a = alpha_deg * M_PI / 180, b = beta_deg * M_PI / 180;
  const Real ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  // Rx(alpha) then Ry(beta): R = Ry Rx
  const Real Rx[3][3] = {{1, 0, 0}, {0, ca, -sa}, {0, sa, ca}};
  const Real Ry[3][3] = {{cb, 0, sb}, {0, 1, 0}, {-sb, 0, cb}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R_[i][j] = 0;
      for (int k = 0; k < 3; ++k) R_[i][j] += Ry[i][k] * Rx[k][j];
    }
}

Real DropletShape::Volume() const { return M_PI * D0_ * D0_ * D0_ / 6.0; }

bool DropletShape::Contains(const Real x[3]) const {
  const Real r[3] = {x[0] - centre_[0], x[1] - centre_[1], x[2] - centre_[2]};
  if (kind_ == ShapeKind::Sphere)
    return r[0] * r[0] + r[1] * r[1] + r[2] * r[2] <= 0.25 * D0_ * D0_;
  // body coordinates: R^T r
  for (int j = 0; j < 3; ++j) {
    const Real s = R_[0][j] * r[0] + R_[1][j] * r[1] + R_[2][j] * r[2];
    if (std::fabs(s) > 0.5 * side_) return false;
  }
  return true;
}

std::array<std::array<Real, 3>, 8> DropletShape::Vertices() const {
  std::array<std::array<Real, 3>, 8> v;
  for (int k = 0; k < 8; ++k) {
    const Real b[3] = {(k & 1 ? 0.5 : -0.5) * side_, (k & 2 ? 0.5 : -0.5) * side_,
                       (k & 4 ? 0.5 : -0.5) * side_};
    for (int i = 0; i < 3; ++i)
      v[k][i] = centre_[i] + R_[i][0] * b[0] + R_[i][1] * b[1] + R_[i][2] * b[2];
  }
  return v;
}

PetscErrorCode DropletShape::BestCentreShift(MPI_Comm comm, const Real *xyz, PetscInt n, Real dx,
                                             Real volume_per_point, bool search_z, Real shift[3],
                                             Real *rel_error) const {
  PetscFunctionBeginUser;
  const int m = 4, nc = search_z ? m * m * m : m * m;  // z offset (c / m^2) 0 unless searched
  std::vector<long long> count(nc, 0), gcount(nc);
  DropletShape s = *this;
  for (int c = 0; c < nc; ++c) {
    const Real off[3] = {(c % m) * dx / m, ((c / m) % m) * dx / m, (c / (m * m)) * dx / m};
    const Real cc[3] = {centre_[0] + off[0], centre_[1] + off[1], centre_[2] + off[2]};
    s.SetCentre(cc);
    for (PetscInt i = 0; i < n; ++i) count[c] += s.Contains(xyz + 3 * i);
  }
  PetscCallMPI(MPI_Allreduce(count.data(), gcount.data(), nc, MPI_LONG_LONG, MPI_SUM, comm));
  int best = 0;
  Real best_err = INFINITY;
  for (int c = 0; c < nc; ++c) {  // first minimum: the same choice on every rank count
    const Real err = std::fabs(gcount[c] * volume_per_point - Volume()) / Volume();
    if (err < best_err) {
      best_err = err;
      best = c;
    }
  }
  shift[0] = (best % m) * dx / m;
  shift[1] = ((best / m) % m) * dx / m;
  shift[2] = (best / (m * m)) * dx / m;
  *rel_error = best_err;
  PetscFunctionReturn(0);
}

PetscErrorCode DropletShape::LatticeVolumeError(MPI_Comm comm, const Real *xyz, PetscInt n,
                                                Real volume_per_point, const Real shift[3],
                                                Real *rel_error) const {
  PetscFunctionBeginUser;
  DropletShape s = *this;
  const Real cc[3] = {centre_[0] + shift[0], centre_[1] + shift[1], centre_[2] + shift[2]};
  s.SetCentre(cc);
  long long count = 0, gcount = 0;
  for (PetscInt i = 0; i < n; ++i) count += s.Contains(xyz + 3 * i);
  PetscCallMPI(MPI_Allreduce(&count, &gcount, 1, MPI_LONG_LONG, MPI_SUM, comm));
  *rel_error = std::fabs(gcount * volume_per_point - Volume()) / Volume();
  PetscFunctionReturn(0);
}

Real DropletShape::LowestOffset() const {
  if (kind_ == ShapeKind::Sphere) return -0.5 * D0_;
  Real zmin = 0;
  for (const auto &v : Vertices()) zmin = std::min(zmin, v[2] - centre_[2]);
  return zmin;
}

}  // namespace impactsph
