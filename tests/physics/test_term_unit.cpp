// SPDX-License-Identifier: BSD-2-Clause
// A physical term added from outside src/: a linear drag a = -k u (per unit mass) written
// here as a scheme unit, registered by name and enabled by the option -sph_terms_add. The
// right-hand side with it equals the one without plus -k u, bitwise (the unit adds its
// acceleration after du/dt = force / rho, in the acceleration group); the unit's option
// prefix, log event and an unknown or repeated unit name are checked too. 1 and 2 ranks.
#include <petscsys.h>

#include <cmath>
#include <vector>

#include "check.hpp"
#include "impactsph/scheme/scheme.hpp"
#include "periodic_box.hpp"

using namespace impactsph;
using impactsph_test::CheckTrue;

namespace {

class LinearDrag : public Term {
 public:
  const char *Name() const override { return "linear_drag"; }
  TermGroup Group() const override { return TermGroup::kAcceleration; }
  PetscErrorCode SetFromOptions(const TermEnv &env) override {
    PetscFunctionBeginUser;
    PetscOptionsBegin(env.comm, "linear_drag_", "Linear drag (test unit)", "test");
    PetscCall(PetscOptionsReal("-k", "Drag rate k [1/s]", "LinearDrag", k_, &k_, nullptr));
    PetscOptionsEnd();
    PetscFunctionReturn(0);
  }
  PetscErrorCode Apply(const TermEnv &, Evaluation &e) override {
    for (PetscInt i = 0; i < e.n; ++i) {
      if (e.prescribed[i]) continue;
      for (int d = 0; d < e.dim; ++d) e.accel[e.dim * i + d] += -k_ * e.u_given[e.dim * i + d];
    }
    return 0;
  }
  Real k_ = 0;
};

// du/dt of the two-phase box (random velocities) with the scheme of the current options.
PetscErrorCode Evaluate(std::vector<Real> *x, std::vector<Real> *u, std::vector<Real> *dudt,
                        Scheme **used, impactsph::Simulation *sim) {
  PetscFunctionBeginUser;
  impactsph_test::BoxProblem b = impactsph_test::TwoPhaseBox(0.0);
  b.n = 16;
  PetscCall(impactsph_test::SetupBox(PETSC_COMM_WORLD, b, sim, 1.0));
  PetscInt n;
  PetscCall(sim->particles.LocalSize(&n));
  Real *xs, *us;
  PetscCall(sim->particles.GetField(field::kPosition, &xs));
  PetscCall(sim->particles.GetField(field::kVelocity, &us));
  x->assign(xs, xs + 2 * n);
  u->assign(us, us + 2 * n);
  PetscCall(sim->particles.RestoreField(field::kVelocity, &us));
  PetscCall(sim->particles.RestoreField(field::kPosition, &xs));
  dudt->resize(2 * n);
  PetscCall(sim->scheme.Evaluate(x->data(), u->data(), dudt->data()));
  *used = &sim->scheme;
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(
      TermRegistry::Register("linear_drag", [] { return std::unique_ptr<Term>(new LinearDrag); }));
  const Real k = 3.25;  // [1/s]
  std::vector<Real> x0, u0, a0, x1, u1, a1;
  Scheme *s0, *s1;
  {
    impactsph::Simulation sim;
    PetscCall(Evaluate(&x0, &u0, &a0, &s0, &sim));
    CheckTrue("without -sph_terms_add the drag unit is absent", s0->Find<LinearDrag>() == nullptr);
  }
  PetscCall(PetscOptionsSetValue(nullptr, "-sph_terms_add", "linear_drag"));
  PetscCall(PetscOptionsSetValue(nullptr, "-linear_drag_k", "3.25"));
  {
    impactsph::Simulation sim;
    PetscCall(Evaluate(&x1, &u1, &a1, &s1, &sim));
    const LinearDrag *drag = s1->Find<LinearDrag>();
    CheckTrue("-sph_terms_add linear_drag creates the unit", drag != nullptr);
    CheckTrue("the unit read -linear_drag_k", drag && drag->k_ == k);
    CheckTrue("the unit runs last (acceleration group)", s1->Units().back().get() == drag);
    CheckTrue("the unit has its log event", drag && drag->Event() != 0);
    CheckTrue("same particles in both runs", x0 == x1 && u0 == u1 && a0.size() == a1.size());
    // No walls or buffers in the box: every particle's du/dt changes by exactly -k u.
    size_t exact = 0, moved = 0;
    for (size_t j = 0; j < a1.size() && x0 == x1; ++j) {
      exact += a1[j] == a0[j] + -k * u1[j];
      moved += a1[j] != a0[j];
    }
    int loc[2] = {(int)exact, (int)(a1.size() - exact)}, glob[2];
    MPI_Allreduce(loc, glob, 2, MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
    PetscCall(PetscPrintf(
        PETSC_COMM_WORLD,
        "# drag: %d components equal du/dt + (-k u) bitwise, %d differ; %zu changed on rank 0\n",
        glob[0], glob[1], moved));
    CheckTrue("du/dt with the drag == du/dt without + (-k u), every component bitwise",
              glob[1] == 0 && glob[0] > 0);
    CheckTrue("the drag changed du/dt", moved > 0);
  }
  // An unknown and a repeated unit are errors that name the option.
  for (const char *bad : {"no_such_term", "linear_drag,linear_drag"}) {
    PetscCall(PetscOptionsSetValue(nullptr, "-sph_terms_add", bad));
    impactsph::Simulation sim;
    std::vector<Real> x, u, a;
    Scheme *s;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
    PetscErrorCode ierr = Evaluate(&x, &u, &a, &s, &sim);
    PetscCall(PetscPopErrorHandler());
    CheckTrue(bad[0] == 'n' ? "-sph_terms_add no_such_term is an error"
                            : "a unit given twice is an error",
              ierr != 0);
  }
  PetscCall(PetscOptionsClearValue(nullptr, "-sph_terms_add"));
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
