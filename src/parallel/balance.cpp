// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/parallel/balance.hpp"

#include <algorithm>
#include <cmath>

#include "impactsph/core/options.hpp"
#include "impactsph/domain/domain.hpp"
#include "impactsph/particles/particles.hpp"

namespace impactsph {

std::vector<int> BalancedCuts(const std::vector<double> &weight, int nproc, int min_cells) {
  const int n = (int)weight.size();
  std::vector<int> start(nproc + 1, 0);
  start[nproc] = n;
  if (nproc <= 1) return start;
  const int m = std::max(1, std::min(min_cells, n / nproc));
  std::vector<double> prefix(n + 1, 0.0);
  for (int c = 0; c < n; ++c) prefix[c + 1] = prefix[c] + weight[c];
  const double total = prefix[n];
  for (int k = 1; k < nproc; ++k) {
    int c;
    if (total > 0) {
      const double target = total * k / nproc;
      c = (int)(std::lower_bound(prefix.begin(), prefix.end(), target) -
                prefix.begin());                                       // first prefix >= target
      if (c > 0 && target - prefix[c - 1] <= prefix[c] - target) --c;  // the nearer boundary
    } else {
      c = (int)((long long)n * k / nproc);
    }
    start[k] = std::min(std::max(c, start[k - 1] + m), n - (nproc - k) * m);
  }
  return start;
}

PetscErrorCode LoadBalance::SetFromOptions(MPI_Comm comm) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Load balance of the process grid", "impactsph");
  PetscCall(OptionsInt("-domain_balance_every",
                       "Cut the process grid's cell ranges by the particles' weights at the start "
                       "and every this many steps "
                       "(0: PETSc's even cells) [steps]",
                       "LoadBalance", every_, &every_, nullptr));
  PetscCall(OptionsReal("-domain_balance_implicit_weight",
                        "Extra weight of a particle with implicit terms (a row of the implicit "
                        "kick), in explicit particle "
                        "evaluations [-] (measured: the kick's cost per row is about 7 of them)",
                        "LoadBalance", implicit_weight_, &implicit_weight_, nullptr));
  PetscOptionsEnd();
  PetscCheck(every_ >= 0 && every_ <= 1000000000, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-domain_balance_every must be in [0, 1e9] (steps), got %d", (int)every_);
  PetscCheck(std::isfinite(implicit_weight_) && implicit_weight_ >= 0 && implicit_weight_ <= 1000,
             comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-domain_balance_implicit_weight must be in [0, 1000], got %g",
             (double)implicit_weight_);
  PetscFunctionReturn(0);
}

PetscErrorCode LoadBalance::Apply(Domain &domain, const Particles &particles,
                                  const std::vector<unsigned char> *rows) const {
  PetscFunctionBeginUser;
  const int dim = domain.Dim();
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  const Real *x;
  PetscCall(particles.GetField(field::kPosition, (Real **)&x));
  for (int d = 0; d < dim; ++d) {
    if (domain.ProcGrid(d) < 2) continue;
    const int nc = domain.NumCells(d);
    // integer counts per cell (exact sums: every rank gets the same cuts)
    std::vector<long long> count(2 * (size_t)nc, 0), all(2 * (size_t)nc, 0);
    for (PetscInt i = 0; i < n; ++i) {
      const int c = std::min(std::max(domain.CellCoord(d, x[dim * i + d]), 0), nc - 1);
      count[c] += 1;
      if (rows && i < (PetscInt)rows->size() && (*rows)[i]) count[nc + c] += 1;
    }
    PetscCallMPI(
        MPI_Allreduce(count.data(), all.data(), 2 * nc, MPI_LONG_LONG, MPI_SUM, domain.Comm()));
    std::vector<double> w(nc);
    for (int c = 0; c < nc; ++c) w[c] = (double)all[c] + implicit_weight_ * (double)all[nc + c];
    PetscCall(
        domain.SetCellStarts(d, BalancedCuts(w, domain.ProcGrid(d), domain.CellsPerRadius())));
  }
  PetscCall(particles.RestoreField(field::kPosition, (Real **)&x));
  PetscFunctionReturn(0);
}

namespace {
int CellsAlong(const Domain &domain, int d) { return d < domain.Dim() ? domain.NumCells(d) : 1; }
}  // namespace

void LoadBalance::SaveCuts(const Domain &domain, StateSection *st) {
  st->reals.clear();
  st->ints.clear();
  for (int d = 0; d < 3; ++d) {
    st->ints.push_back(CellsAlong(domain, d));
    st->ints.push_back(domain.ProcGrid(d));
    for (int c : domain.CellStarts(d)) st->ints.push_back(c);
  }
}

PetscErrorCode LoadBalance::RestoreCuts(const StateSection &st, Domain &domain, bool *restored) {
  PetscFunctionBeginUser;
  *restored = false;
  std::vector<int> starts[3];
  size_t k = 0;
  for (int d = 0; d < 3; ++d) {
    if (k + 2 > st.ints.size() || st.ints[k] != CellsAlong(domain, d) ||
        st.ints[k + 1] != domain.ProcGrid(d))
      PetscFunctionReturn(0);
    const size_t np = (size_t)st.ints[k + 1];
    if (k + 2 + np + 1 > st.ints.size()) PetscFunctionReturn(0);
    starts[d].assign(st.ints.begin() + k + 2, st.ints.begin() + k + 2 + np + 1);
    k += 2 + np + 1;
  }
  for (int d = 0; d < domain.Dim(); ++d) PetscCall(domain.SetCellStarts(d, starts[d]));
  *restored = true;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
