// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/scheme/scheme.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "impactsph/boundary/walls.hpp"
#include "impactsph/core/log.hpp"

#include "impactsph/core/options.hpp"

namespace impactsph {

namespace {

std::vector<std::string> SplitList(const char *s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

PetscErrorCode RegisterBuiltinUnits() {
  static bool done = false;
  PetscFunctionBeginUser;
  if (done) PetscFunctionReturn(0);
  PetscCall(RegisterBuiltinTerms());
  PetscCall(
      TermRegistry::Register("walls", [] { return std::unique_ptr<Term>(new WallBoundary); }));
  done = true;
  PetscFunctionReturn(0);
}

// -sph_terms and -sph_terms_add (the listed units, in order: *names), the Verlet skin and
// -sph_reuse_state. Collective.
PetscErrorCode Scheme::ReadOptions(const SchemeNeeds &needs, std::vector<std::string> *names) {
  PetscFunctionBeginUser;
  MPI_Comm comm = domain_->Comm();
  char list[PETSC_MAX_PATH_LEN] = "volume,eos,walls,pressure_viscous,surface_tension,gravity",
       extra[PETSC_MAX_PATH_LEN] = "";
  PetscOptionsBegin(comm, nullptr, "Scheme: the units of eq. (4)", "impactsph");
  PetscCall(OptionsList("-sph_terms",
                        "Comma-separated units of the right-hand side, run by group (state, "
                        "boundary, force, acceleration)",
                        "Scheme", list, list, sizeof list, nullptr));
  PetscCall(OptionsList("-sph_terms_add", "Further registered units, appended to -sph_terms",
                        "Scheme", extra, extra, sizeof extra, nullptr));
  // evaluated once per set of positions (kdk), a filter costs about a plain scan and a
  // gathering two, so the default there is a scan every evaluation
  if (!needs.positions_repeat) verlet_skin_ = 0;
  PetscCall(OptionsReal("-neighbour_verlet_skin",
                        "Verlet candidates within (1 + skin) R, filtered while the same particles "
                        "are evaluated again (the stages of a "
                        "step) and none moved skin R / 2: fewer scans, the same lists and bits; 0: "
                        "a scan every evaluation (the "
                        "default under -ts_type kdk, 0.05 otherwise) [-]",
                        "Scheme", verlet_skin_, &verlet_skin_, nullptr));
  PetscCall(OptionsBool("-sph_reuse_state",
                        "Keep the cell list and the position-only state units (volume, eos) when "
                        "an evaluation repeats the last positions (IMEX stages)",
                        "Scheme", reuse_state_, &reuse_state_, nullptr));
  PetscOptionsEnd();
  PetscCheck(
      std::isfinite(verlet_skin_) && verlet_skin_ >= 0 && verlet_skin_ <= 0.5, comm,
      PETSC_ERR_ARG_OUTOFRANGE,
      "-neighbour_verlet_skin must be in [0, 0.5] (a fraction of the interaction radius), got %g",
      (double)verlet_skin_);
  nb_.SetVerletSkin(verlet_skin_);
  *names = SplitList(list);
  const std::vector<std::string> more = SplitList(extra);
  names->insert(names->end(), more.begin(), more.end());
  PetscCheck(!names->empty(), comm, PETSC_ERR_ARG_WRONG,
             "-sph_terms / -sph_terms_add name no unit (default: %s)",
             "volume,eos,walls,pressure_viscous,surface_tension,gravity");
  PetscFunctionReturn(0);
}

// The listed units made and inserted in their groups; under the implicit split a fused unit
// is replaced by the units of its split (TermRegistry::SplitOf; some_explicit:
// -imex_implicit_phases leaves phases explicit). A force added twice or a unit given twice is an
// error. Collective.
PetscErrorCode Scheme::CreateUnits(const std::vector<std::string> &names, bool some_explicit) {
  PetscFunctionBeginUser;
  MPI_Comm comm = domain_->Comm();
  std::vector<std::string> expanded;
  std::vector<std::unique_ptr<Term>> made;
  std::vector<std::pair<std::string, unsigned>> adds;  // listed unit -> what it adds to eq. (4)
  for (const auto &name : names) {
    std::unique_ptr<Term> unit;
    PetscCall(TermRegistry::Create(comm, name, &unit));
    for (const auto &other : adds)
      PetscCheck(!(other.second & unit->Adds()) || other.first == name, comm, PETSC_ERR_ARG_WRONG,
                 "-sph_terms / -sph_terms_add: '%s' adds a force that '%s' already adds "
                 "(pressure_viscous is pressure + viscosity): it "
                 "would count twice",
                 name.c_str(), other.first.c_str());
    adds.emplace_back(name, unit->Adds());
    const std::vector<std::string> split =
        imex_ ? TermRegistry::SplitOf(name, some_explicit) : std::vector<std::string>();
    if (split.empty()) {
      expanded.push_back(name);
      made.push_back(std::move(unit));
    } else {
      for (const auto &part : split) {
        std::unique_ptr<Term> piece;
        PetscCall(TermRegistry::Create(comm, part, &piece));
        expanded.push_back(part);
        made.push_back(std::move(piece));
      }
    }
  }
  for (size_t k = 0; k < made.size(); ++k) {
    for (size_t l = 0; l < k; ++l)
      PetscCheck(expanded[k] != expanded[l], comm, PETSC_ERR_ARG_WRONG,
                 "-sph_terms / -sph_terms_add: unit '%s' given twice%s", expanded[k].c_str(),
                 imex_ ? " (under -ts_type arkimex pressure_viscous is pressure + viscosity)" : "");
    PetscCall(Insert(std::move(made[k])));
  }
  PetscFunctionReturn(0);
}

// A unit that reads a field of its neighbours needs a state unit that computes it (eq. 3:
// volume gives V and rho; eq. 7: eos gives p and nu); otherwise it would read stale memory.
PetscErrorCode Scheme::CheckStateFields() const {
  PetscFunctionBeginUser;
  unsigned state_writes = 0;
  for (const auto &u : units_)
    if (u->Group() == TermGroup::kState) state_writes |= u->Writes();
  for (const auto &u : units_) {
    const unsigned missing =
        u->ReadsNeighbours() & (kFieldV | kFieldRho | kFieldP | kFieldNu) & ~state_writes;
    std::string fields;
    for (const auto &f : {std::make_pair(kFieldV, "V"), std::make_pair(kFieldRho, "rho"),
                          std::make_pair(kFieldP, "p"), std::make_pair(kFieldNu, "nu")})
      if (missing & f.first) fields += std::string(fields.empty() ? "" : ", ") + f.second;
    PetscCheck(!missing, domain_->Comm(), PETSC_ERR_ARG_WRONG,
               "-sph_terms: unit '%s' reads %s of its neighbours, which no unit of the list "
               "computes (volume: V and rho, eq. 3; eos: p and nu, eq. 7)",
               u->Name(), fields.c_str());
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::Setup(const SphConfig &cfg, const Domain &domain, const Materials &materials,
                             const SchemeNeeds &needs) {
  PetscFunctionBeginUser;
  PetscCall(RegisterLogEvents());
  PetscCall(RegisterBuiltinUnits());
  cfg_ = cfg;
  domain_ = &domain;
  materials_ = &materials;
  kernel_.Set(domain.Dim(), cfg.H());
  nb_.KeepListsAt(kernel_.Support());  // one neighbour scan per evaluation, shared by the units
  e_.dim = e_.s.dim = domain.Dim();
  env_ = TermEnv{domain.Comm(), &cfg_, domain_, materials_, &kernel_, &nb_};
  std::vector<std::string> names;
  PetscCall(ReadOptions(needs, &names));
  listed_ = names;
  imex_ = needs.implicit_split;
  bool some_explicit = false;
  std::vector<char> implicit_phase;
  if (imex_) {
    PetscCall(NamedEvent("implicit_jacobian", &jacobian_event_));
    PetscCall(NamedEvent("implicit_matrix",
                         &matrix_event_));  // of the Jacobian: numbering, preallocation, insertion
    PetscCall(ReadImplicitPhases(domain.Comm(), materials, &implicit_phase, &some_explicit));
  }
  split_.Set(std::move(implicit_phase), some_explicit);
  units_.clear();
  implicit_reads_ = 0;
  PetscCall(CreateUnits(names, some_explicit));
  for (auto &unit : pending_) PetscCall(Insert(std::move(unit)));
  pending_.clear();
  PetscCall(CheckStateFields());
  setup_ = true;
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::AddUnit(std::unique_ptr<Term> unit) {
  PetscFunctionBeginUser;
  if (setup_)
    PetscCall(Insert(std::move(unit)));
  else
    pending_.push_back(std::move(unit));
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::Insert(std::unique_ptr<Term> unit) {
  PetscFunctionBeginUser;
  if (auto *user = dynamic_cast<UsesOperatorSplit *>(unit.get())) user->UseSplit(&split_);
  PetscCall(unit->SetFromOptions(env_));
  PetscLogEvent ev;
  PetscCall(NamedEvent(unit->Name(), &ev));
  unit->SetEvent(ev);
  if (imex_ && unit->Implicit()) implicit_reads_ |= unit->ReadsNeighbours();
  // stable: units of one group and priority keep the order in which they were added
  auto pos = std::upper_bound(units_.begin(), units_.end(), unit,
                              [](const std::unique_ptr<Term> &a, const std::unique_ptr<Term> &b) {
                                return std::make_pair((int)a->Group(), a->Priority()) <
                                       std::make_pair((int)b->Group(), b->Priority());
                              });
  units_.insert(pos, std::move(unit));
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::Rebuild(const Particles &particles) {
  PetscFunctionBeginUser;
  positions_valid_ = false;  // new particles, order and halo
  PetscCall(nb_.Rebuild(particles, *domain_));
  const PetscInt n = nb_.NumOwned(), nt = nb_.NumTotal();
  PetscInt *phase;
  Real *m;
  e_.phase.resize(nt);
  e_.m.resize(nt);
  PetscCall(particles.GetField(field::kPhase, &phase));
  PetscCall(particles.GetField(field::kMass, &m));
  for (PetscInt i = 0; i < n; ++i) {
    PetscCheck(phase[i] >= 0 && phase[i] < materials_->NumPhases(), PETSC_COMM_SELF,
               PETSC_ERR_ARG_OUTOFRANGE, "particle %d has phase %d; -phases defines %d phases",
               (int)i, (int)phase[i], materials_->NumPhases());
    e_.phase[i] = phase[i];
    e_.m[i] = m[i];
  }
  PetscCall(particles.RestoreField(field::kMass, &m));
  PetscCall(particles.RestoreField(field::kPhase, &phase));
  PetscCall(nb_.FillGhosts(e_.phase.data()));
  PetscCall(nb_.FillGhosts(e_.m.data()));
  if (imex_) {  // global particle index of owned and ghost particles (Jacobian columns)
    PetscInt first = 0, nn = n;
    PetscCallMPI(MPI_Exscan(&nn, &first, 1, MPIU_INT, MPI_SUM, domain_->Comm()));
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(domain_->Comm(), &rank));
    first_gid_ = rank ? first : 0;
    gid_local_.resize(nt);
    for (PetscInt i = 0; i < n; ++i) gid_local_[i] = first_gid_ + i;
    PetscCall(nb_.FillGhosts(gid_local_.data()));
    GlobalId *id;
    PetscCall(particles.GetField(field::kId, &id));
    id_local_.assign(id, id + n);
    PetscCall(particles.RestoreField(field::kId, &id));
    for (auto &a : accel_part_) a.clear();
  }
  for (auto &u : units_) PetscCall(u->Rebuild(env_, particles));
  PetscFunctionReturn(0);
}

// The owned values of the given fields to their ghost copies and into sorted order.
PetscErrorCode Scheme::RefreshGhosts(unsigned fields) {
  PetscFunctionBeginUser;
  const int dim = e_.dim;
  struct Item {
    const Real *owned;
    std::vector<Real> *sorted;
    int bs;
  };
  std::vector<Item> items;
  if (fields & kFieldV) items.push_back({e_.V.data(), &e_.s.V, 1});
  if (fields & kFieldRho) items.push_back({e_.rho.data(), &e_.s.rho, 1});
  if (fields & kFieldP) items.push_back({e_.p.data(), &e_.s.p, 1});
  if (fields & kFieldNu) items.push_back({e_.nu.data(), &e_.s.nu, 1});
  if (fields & kFieldU) items.push_back({e_.u.data(), &e_.s.u, dim});
  // Each field straight from its owned array to the ghost tail (one broadcast each), then into
  // sorted order: copies only, no packing pass.
  const PetscInt n = e_.n, nt = e_.n_total;
  const std::vector<PetscInt> &order = nb_.Cells().Order();
  for (const Item &it : items) {
    ghost_values_.resize((size_t)(nt - n) * it.bs);
    PetscCall(nb_.GetHalo().Broadcast(it.owned, ghost_values_.data(), it.bs));
    it.sorted->resize((size_t)nt * it.bs);
    Real *out = it.sorted->data();
    const Real *ghost = ghost_values_.data();
    for (PetscInt k = 0; k < nt; ++k) {
      const PetscInt l = order[k];
      const Real *src = l < n ? it.owned + (size_t)l * it.bs : ghost + (size_t)(l - n) * it.bs;
      for (int c = 0; c < it.bs; ++c) out[(size_t)k * it.bs + c] = src[c];
    }
  }
  PetscFunctionReturn(0);
}

bool Scheme::Runs(const Term &unit, EvalPart part) const {
  if (part == EvalPart::kAll || unit.Group() == TermGroup::kState) return true;
  // f_I needs of the boundary units only the fields the implicit units read (the walls'
  // mirrored velocities): an outflow that writes none of them is left out
  if (unit.Group() == TermGroup::kBoundary)
    return part == EvalPart::kExplicit || (unit.Writes() & implicit_reads_) != 0;
  return (part == EvalPart::kImplicit) == (unit.Implicit() != nullptr);
}

// One evaluation of eq. (4): positions to the neighbourhood, then the units group by group;
// before a unit that reads a field of its neighbours written since the last refresh, the
// stale fields are refreshed together. After the forces: du/dt = force / rho, then the
// accelerations.
PetscErrorCode Scheme::Evaluate(const Real *x, const Real *u, Real *dudt, EvalPart part) {
  PetscFunctionBeginUser;
  bool same_x;
  PetscCall(UpdatePositions(x, &same_x));
  BeginEvaluation(x, u, part);
  PetscCall(ApplyUnits(part, same_x));
  StoreAccelerations(part, dudt);
  PetscFunctionReturn(0);
}

// The neighbourhood at the owned positions x, unless they are those of the last evaluation
// (IMEX: the IFunction at the previous stage's value): then the cell list and the
// position-only state units keep their results (*same_x).
PetscErrorCode Scheme::UpdatePositions(const Real *x, bool *same_x) {
  PetscFunctionBeginUser;
  const PetscInt n = nb_.NumOwned(), nt = nb_.NumTotal();
  const size_t nx = (size_t)n * e_.dim;
  // A decision of all ranks: the neighbour update is collective (a rank whose particles did
  // not move, e.g. only walls and fluid at rest, must not skip it alone).
  int same_local = reuse_state_ && positions_valid_ && positions_.size() == nx &&
                   (nx == 0 || std::memcmp(x, positions_.data(), nx * sizeof(Real)) == 0);
  int same_all = same_local;
  if (reuse_state_)
    PetscCallMPI(MPI_Allreduce(&same_local, &same_all, 1, MPI_INT, MPI_MIN, domain_->Comm()));
  *same_x = same_all != 0;
  if (!*same_x) {
    PetscCall(nb_.Update(x));
    const CellList &cells = nb_.Cells();
    e_.s.phase.resize(nt);
    e_.s.m.resize(nt);
    cells.Gather(e_.phase.data(), e_.s.phase.data());
    cells.Gather(e_.m.data(), e_.s.m.data());
    positions_.assign(x, x + nx);
    positions_valid_ = true;
    ++e_.positions_version;
  }
  PetscFunctionReturn(0);
}

// The evaluation's input (x, u) and its owned outputs sized, the force zeroed.
void Scheme::BeginEvaluation(const Real *x, const Real *u, EvalPart part) {
  const int dim = e_.dim;
  const PetscInt n = nb_.NumOwned(), nt = nb_.NumTotal();
  split_.Begin(part);
  e_.n = n;
  e_.n_total = nt;
  e_.x = x;
  e_.u_given = u;
  e_.V.resize(n);
  e_.rho.resize(n);
  e_.p.resize(n);
  e_.nu.resize(n);
  e_.u.assign(u, u + (size_t)n * dim);
  e_.force.assign((size_t)n * dim, 0.0);
  e_.accel.resize((size_t)n * dim);
  e_.prescribed.resize(n);
  e_.drift.clear();
  for (PetscInt i = 0; i < n; ++i) e_.prescribed[i] = materials_->Get((int)e_.phase[i]).IsWall();
}

// The units of this part in run order; before a unit that reads a field of its neighbours
// written since the last refresh, the stale fields are refreshed together. The forces become
// accelerations before the first acceleration unit (or at the end).
PetscErrorCode Scheme::ApplyUnits(EvalPart part, bool same_x) {
  PetscFunctionBeginUser;
  unsigned stale = kFieldV | kFieldRho | kFieldP | kFieldNu | kFieldU;
  bool accelerations = false;
  for (auto &unit : units_) {
    if (!Runs(*unit, part)) continue;
    if (same_x && unit->PositionsOnly())
      continue;  // its owned output (e_.V, rho, p, nu) is that of these positions
    if (unit->Group() == TermGroup::kAcceleration && !accelerations) {
      ToAccelerations();
      accelerations = true;
    }
    if (unit->ReadsNeighbours() & stale) {
      PetscCall(RefreshGhosts(stale));
      stale = 0;
    }
    PetscCall(PetscLogEventBegin(unit->Event(), 0, 0, 0, 0));
    PetscCall(unit->Apply(env_, e_));
    PetscCall(PetscLogEventEnd(unit->Event(), 0, 0, 0, 0));
    stale |= unit->Writes();
  }
  if (!accelerations) ToAccelerations();
  PetscFunctionReturn(0);
}

// Eq. (4): rho du/dt = sum of the force densities (prescribed particles: 0).
void Scheme::ToAccelerations() {
  const int dim = e_.dim;
  const PetscInt n = e_.n;
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d)
      e_.accel[dim * i + d] = e_.prescribed[i] ? 0.0 : e_.force[dim * i + d] / e_.rho[i];
}

// du/dt of this part into dudt, and |a| for eq. (10): of the whole right-hand side (IMEX: from
// the last evaluation of each part).
void Scheme::StoreAccelerations(EvalPart part, Real *dudt) {
  const int dim = e_.dim;
  const PetscInt n = e_.n;
  amag_.resize(n);
  if (part == EvalPart::kAll) {
    for (PetscInt i = 0; i < n; ++i) {
      Real a2 = 0;
      for (int d = 0; d < dim; ++d) {
        const Real a = e_.accel[dim * i + d];
        dudt[dim * i + d] = a;
        a2 += a * a;
      }
      amag_[i] = std::sqrt(a2);
    }
    return;
  }
  std::vector<Real> &mine = accel_part_[part == EvalPart::kImplicit],
                    &other = accel_part_[part != EvalPart::kImplicit];
  mine.assign(e_.accel.begin(), e_.accel.end());
  const bool both = other.size() == mine.size();
  for (PetscInt i = 0; i < n; ++i) {
    Real a2 = 0;
    for (int d = 0; d < dim; ++d) {
      dudt[dim * i + d] = mine[dim * i + d];
      const Real a = mine[dim * i + d] + (both ? other[dim * i + d] : 0.0);
      a2 += a * a;
    }
    amag_[i] = std::sqrt(a2);
  }
}

PetscErrorCode Scheme::AssembleImplicitJacobian(Real shift, Mat J) {
  PetscFunctionBeginUser;
  PetscCheck(imex_, domain_->Comm(), PETSC_ERR_ARG_WRONGSTATE,
             "AssembleImplicitJacobian: the scheme is not in IMEX mode (-ts_type arkimex)");
  PetscCall(PetscLogEventBegin(jacobian_event_, 0, 0, 0, 0));
  PetscCall(ImplicitRowsOf(shift, J, false));
  PetscCall(rows_.End());
  PetscCall(PetscLogEventEnd(jacobian_event_, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::AssembleImplicitSystem(Real shift, Mat *Jr) {
  PetscFunctionBeginUser;
  PetscCheck(
      imex_, domain_->Comm(), PETSC_ERR_ARG_WRONGSTATE,
      "AssembleImplicitSystem: the scheme has no implicit units (-ts_kdk_implicit_viscosity)");
  PetscCall(PetscLogEventBegin(jacobian_event_, 0, 0, 0, 0));
  PetscCall(ImplicitRowsOf(shift, nullptr, true));
  PetscCall(PetscLogEventBegin(matrix_event_, 0, 0, 0, 0));
  PetscCall(rows_.EndReduced(domain_->Comm(), Jr));
  PetscCall(PetscLogEventEnd(matrix_event_, 0, 0, 0, 0));
  PetscCall(PetscLogEventEnd(jacobian_event_, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

// The implicit units' rows, kept by rows_ for End or EndReduced.
PetscErrorCode Scheme::ImplicitRowsOf(Real shift, Mat J, bool written_only) {
  PetscFunctionBeginUser;
  gid_sorted_.resize(e_.n_total);
  nb_.Cells().Gather(gid_local_.data(), gid_sorted_.data());
  PetscCheck((PetscInt)id_local_.size() == e_.n, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "ImplicitRowsOf: %d ids for %d particles (Rebuild first)", (int)id_local_.size(),
             (int)e_.n);
  rows_.Begin(e_.dim, e_.n, first_gid_, &gid_sorted_, e_.rho.data(), e_.prescribed.data(), shift, J,
              written_only, id_local_.data());
  for (auto &unit : units_)
    if (const LinearImplicitOperator *op = unit->Implicit())
      PetscCall(op->AddJacobian(env_, e_, rows_));
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::StoreFields(Particles &particles) const {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  PetscCheck(n == (PetscInt)e_.V.size(), PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "StoreFields: %d particles, %d evaluated", (int)n, (int)e_.V.size());
  Real *V, *rho, *p;
  PetscCall(particles.GetField(field::kVolume, &V));
  PetscCall(particles.GetField(field::kDensity, &rho));
  PetscCall(particles.GetField(field::kPressure, &p));
  for (PetscInt i = 0; i < n; ++i) {
    V[i] = e_.V[i];
    rho[i] = e_.rho[i];
    p[i] = e_.p[i];
  }
  PetscCall(particles.RestoreField(field::kPressure, &p));
  PetscCall(particles.RestoreField(field::kDensity, &rho));
  PetscCall(particles.RestoreField(field::kVolume, &V));
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::StableTimeStep(const Real *u, const TimeStepConstants &k,
                                      TimeStepLimit *limit) const {
  PetscFunctionBeginUser;
  TimeStepLimit lim;
  for (const auto &unit : units_)
    if (!(imex_ && unit->Implicit()))
      unit->StepLimit(env_, e_, u, k, &lim);  // implicit units do not bound dt
  const Real h = kernel_.H();
  for (PetscInt i = 0; i < e_.n; ++i)
    if (!materials_->Get((int)e_.phase[i]).IsWall() && amag_[i] > 0)
      lim.Min(AccelerationStep(k, h, amag_[i]), kAcceleration);
  // Global minimum, keeping which term bound it.
  struct {
    double dt;
    int term;
  } in{(double)lim.dt, lim.binding}, out;
  PetscCallMPI(MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, domain_->Comm()));
  limit->dt = out.dt;
  limit->binding = out.term;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
