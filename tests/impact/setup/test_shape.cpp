// SPDX-License-Identifier: BSD-2-Clause
// Droplet shapes (Section 4.3): lattice volume of the sphere and of the cube of equal
// volume within 2% of pi D0^3 / 6 at D0/dx >= 10, and the exact rotation of the cube.
#include <cmath>
#include <vector>

#include "check.hpp"
#include "impactsph/impact/setup/shape.hpp"

using namespace impactsph;

// Lattice volume of the shape after BestCentreShift (as the impact case places it); with
// search_z false the shift's z must stay 0 (the droplet's height, and gap, held).
static double LatticeVolume(DropletShape s, double D0, double dx, bool search_z = true) {
  const int M = (int)std::ceil(D0 / dx) + 2;
  std::vector<Real> pts;
  for (int k = -M; k < M; ++k)
    for (int j = -M; j < M; ++j)
      for (int i = -M; i < M; ++i)
        for (double c : {(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx}) pts.push_back(c);
  Real shift[3], err;
  const Real zero[3] = {0, 0, 0};
  s.SetCentre(zero);
  if (s.BestCentreShift(PETSC_COMM_WORLD, pts.data(), (PetscInt)(pts.size() / 3), dx, dx * dx * dx,
                        search_z, shift, &err))
    return -1;
  if (!search_z)
    impactsph_test::CheckClose("centre search in x, y only: z shift", shift[2], 0.0, 0.0);
  s.SetCentre(shift);
  long long n = 0;
  for (size_t q = 0; q < pts.size() / 3; ++q) n += s.Contains(&pts[3 * q]);
  return n * dx * dx * dx;
}

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  const double D0 = 25e-6, V0 = M_PI * D0 * D0 * D0 / 6;
  const double angles[][2] = {{0, 0}, {45, 0}, {45, 45}, {30, 30}, {30, 45}, {0, 45}};
  // Sphere: within 2% at every D0/dx >= 10. Cubes: a lattice cube holds whole planes of
  // particles, so an axis-aligned cube of side a = 8.06 dx (D0/dx = 10) cannot be nearer
  // than 8^3 dx^3 = 0.978 of nominal: for (0,0) the shift search must find that optimum
  // exactly (min over n_i in {floor, ceil}(a/dx) of |n1 n2 n3 dx^3 / V0 - 1|); rotated
  // cubes are within 2% at D0/dx = 14 and 20; at D0/dx = 10 their errors are printed.
  for (double res : {10.0, 14.0, 20.0}) {
    DropletShape s;
    s.Set(ShapeKind::Sphere, D0);
    char what[160];
    const double dx = D0 / res;
    const double vs = LatticeVolume(s, D0, dx);
    std::snprintf(what, sizeof what, "sphere volume / (pi D0^3/6) at D0/dx = %g", res);
    impactsph_test::CheckClose(what, vs / V0, 1.0, 0.02);
    std::snprintf(what, sizeof what, "sphere volume / (pi D0^3/6) at D0/dx = %g, x-y search", res);
    impactsph_test::CheckClose(what, LatticeVolume(s, D0, dx, false) / V0, 1.0, 0.02);
    for (const auto &a : angles) {
      s.Set(ShapeKind::Cube, D0, a[0], a[1]);
      const double vc = LatticeVolume(s, D0, dx) / V0;
      if (a[0] == 0 && a[1] == 0) {
        const double n = s.Side() / dx, lo = std::floor(n), hi = std::ceil(n);
        double best = INFINITY, bestv = 0;
        for (double n1 : {lo, hi})
          for (double n2 : {lo, hi})
            for (double n3 : {lo, hi}) {
              const double v = n1 * n2 * n3 * dx * dx * dx / V0;
              if (std::fabs(v - 1) < best) {
                best = std::fabs(v - 1);
                bestv = v;
              }
            }
        std::snprintf(what, sizeof what,
                      "cube (0,0) volume at D0/dx = %g equals the lattice-plane optimum", res);
        impactsph_test::CheckClose(what, vc, bestv, 1e-12);
      } else if (res >= 14) {
        std::snprintf(what, sizeof what, "cube (%g,%g) volume / (pi D0^3/6) at D0/dx = %g", a[0],
                      a[1], res);
        impactsph_test::CheckClose(what, vc, 1.0, 0.02);
      } else {
        std::printf("[0] INFO cube (%g,%g) volume / (pi D0^3/6) at D0/dx = %g: %.6f\n", a[0], a[1],
                    res, vc);
      }
    }
  }
  // Exact rotation: (45, 0) turns the vertex (a/2, a/2, a/2) about x into (a/2, 0, a/sqrt 2);
  // then (45, 45) turns that about y into (a/2 (1/sqrt2 + 1), 0, a/2 (1 - 1/sqrt2)).
  DropletShape c;
  c.Set(ShapeKind::Cube, D0, 45, 0);
  const double a = c.Side();
  impactsph_test::CheckClose("cube side a^3 = pi D0^3 / 6", a * a * a / V0, 1.0, 1e-15);
  auto v = c.Vertices();
  impactsph_test::CheckClose("(45,0) vertex +++ x", v[7][0], a / 2, 1e-15 * a);
  impactsph_test::CheckClose("(45,0) vertex +++ y", v[7][1], 0.0, 1e-15 * a);
  impactsph_test::CheckClose("(45,0) vertex +++ z", v[7][2], a / std::sqrt(2.0), 1e-15 * a);
  impactsph_test::CheckClose("(45,0) lowest point: the edge at -a/sqrt2", c.LowestOffset(),
                             -a / std::sqrt(2.0), 1e-15 * a);
  c.Set(ShapeKind::Cube, D0, 45, 45);
  v = c.Vertices();
  const double r2 = 1 / std::sqrt(2.0);
  impactsph_test::CheckClose("(45,45) vertex +++ x", v[7][0], a / 2 * (r2 + 1), 1e-15 * a);
  impactsph_test::CheckClose("(45,45) vertex +++ y", v[7][1], 0.0, 1e-15 * a);
  impactsph_test::CheckClose("(45,45) vertex +++ z", v[7][2], a / 2 * (1 - r2), 1e-15 * a);
  // Face, edge, corner: how many vertices share the lowest z.
  const double ang[3][2] = {{0, 0}, {45, 0}, {45, 45}};
  const int expect[3] = {4, 2, 1};
  for (int k = 0; k < 3; ++k) {
    c.Set(ShapeKind::Cube, D0, ang[k][0], ang[k][1]);
    v = c.Vertices();
    const double zmin = c.LowestOffset();
    int count = 0;
    for (const auto &p : v) count += std::fabs(p[2] - zmin) < 1e-12 * a;
    char what[96];
    std::snprintf(what, sizeof what,
                  "(%g,%g) presents %d lowest vertices (face 4, edge 2, corner 1)", ang[k][0],
                  ang[k][1], expect[k]);
    impactsph_test::CheckTrue(what, count == expect[k]);
  }
  // Edge-to-edge distances stay a (rigid rotation).
  c.Set(ShapeKind::Cube, D0, 30, 45);
  v = c.Vertices();
  const double d01 = std::sqrt(std::pow(v[1][0] - v[0][0], 2) + std::pow(v[1][1] - v[0][1], 2) +
                               std::pow(v[1][2] - v[0][2], 2));
  impactsph_test::CheckClose("(30,45) edge length", d01, a, 1e-15 * a);
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
