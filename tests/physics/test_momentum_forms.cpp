// SPDX-License-Identifier: BSD-2-Clause
// The wide passes of the right-hand side give the portable passes' bits: the 3D
// pressure-viscous pair pass (eqs. 5a, 5b with eq. 6; AVX-512 and AVX2 from per-slot records)
// and the list passes of the cell list (AVX-512) where the CPU has them. A periodic 3D two-phase
// box (rho ratio 10, ball of the light phase, random velocities, positions jittered by up to
// 0.1 dx so that distances, list lengths and pressures vary) is evaluated with every
// combination of the two forms; du/dt must be equal bit for bit, not zero, and conserve
// linear momentum to round-off (sum m du/dt over sum |m du/dt|). 1 and 2 ranks.
#include <petscsys.h>

#include <cmath>
#include <cstring>

#include "check.hpp"
#include "impactsph/physics/momentum.hpp"
#include "periodic_box.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  {
    MPI_Comm comm = PETSC_COMM_WORLD;
    impactsph_test::BoxProblem b = impactsph_test::TwoPhaseBox(0);
    b.dim = 3;
    b.n = 14;
    b.disc_radius = 0.3 * b.L;
    Simulation sim;
    PetscCall(impactsph_test::SetupBox(comm, b, &sim, 1.0));
    PetscCall(sim.scheme.Rebuild(sim.particles));
    PetscInt n;
    PetscCall(sim.particles.LocalSize(&n));
    Real *xs, *us, *ms;
    GlobalId *id;
    PetscCall(sim.particles.GetField(field::kPosition, &xs));
    PetscCall(sim.particles.GetField(field::kVelocity, &us));
    PetscCall(sim.particles.GetField(field::kMass, &ms));
    PetscCall(sim.particles.GetField(field::kId, &id));
    const Real dx = b.L / b.n;
    std::vector<Real> X(xs, xs + 3 * n), U(us, us + 3 * n), m(ms, ms + n);
    for (PetscInt i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d)
        X[3 * i + d] +=
            0.1 * dx * impactsph_test::Symmetric((std::uint64_t)id[i], (std::uint64_t)(d + 3));
    PetscCall(sim.particles.RestoreField(field::kId, &id));
    PetscCall(sim.particles.RestoreField(field::kMass, &ms));
    PetscCall(sim.particles.RestoreField(field::kVelocity, &us));
    PetscCall(sim.particles.RestoreField(field::kPosition, &xs));

    const bool avx2_pairs = UseWidePairScale(true, true), wide_pairs = UseWidePairScale(true),
               wide_rows = CellList::UseWideRows(true);
    PetscCall(PetscPrintf(comm, "# wide pair pass: %s (AVX2 form: %s); wide list passes: %s\n",
                          wide_pairs ? "present" : "absent on this CPU",
                          avx2_pairs ? "present" : "absent",
                          wide_rows ? "present" : "absent on this CPU"));
    std::vector<Real> ref(3 * n), A(3 * n);
    PetscCall(sim.scheme.Evaluate(X.data(), U.data(), ref.data()));
    const char *pair_names[3] = {"portable", "AVX2", "widest"};
    for (int pairs = 0; pairs < 3; ++pairs)  // against the widest forms of both
      for (int rows = 0; rows < 2; ++rows) {
        if (pairs == 2 && rows == 1) continue;
        UseWidePairScale(pairs > 0, pairs == 1);
        CellList::UseWideRows(rows == 1);
        PetscCall(sim.scheme.Evaluate(X.data(), U.data(), A.data()));
        int same = std::memcmp(A.data(), ref.data(), sizeof(Real) * A.size()) == 0, all = 0;
        PetscCallMPI(MPI_Allreduce(&same, &all, 1, MPI_INT, MPI_MIN, comm));
        char what[160];
        std::snprintf(what, sizeof what,
                      "du/dt with the pair pass %s and the list passes %s equals the widest forms' "
                      "bit for bit",
                      pair_names[pairs], rows == 1 ? "wide" : "portable");
        CheckTrue(what, all == 1);
      }
    UseWidePairScale(true);
    CellList::UseWideRows(true);

    double loc[4] = {0, 0, 0, 0}, glob[4];  // sum m du/dt (3), sum |m du/dt|
    for (PetscInt i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        loc[d] += m[i] * ref[3 * i + d];
        loc[3] += std::fabs(m[i] * ref[3 * i + d]);
      }
    PetscCallMPI(MPI_Allreduce(loc, glob, 4, MPI_DOUBLE, MPI_SUM, comm));
    PetscCall(PetscPrintf(comm, "# sum |m du/dt| = %.6e N\n", glob[3]));
    CheckTrue("the forces are not zero", glob[3] > 0 && std::isfinite(glob[3]));
    const double drift =
        std::sqrt(glob[0] * glob[0] + glob[1] * glob[1] + glob[2] * glob[2]) / glob[3];
    CheckClose("|sum m du/dt| / sum |m du/dt| (pairwise antisymmetric 5a, 5b)", drift, 0.0, 1e-13);
  }
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
