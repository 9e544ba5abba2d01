#include "impactsph/io/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "impactsph/io/particle_h5.hpp"
#include "impactsph/io/snapshot.hpp"

namespace impactsph {

namespace {

constexpr const char *kGroup = "/particles";  // the particle fields
constexpr const char *kRun = "/run";          // the run state (attributes, per-phase counts)
constexpr const char *kState = "/state";      // the modules' sections
constexpr const char *kFormat = "impactsph-checkpoint-1";
// PETSc 3.18's HDF5 attributes have no PETSC_INT64: 64-bit counts go as PETSC_LONG.
static_assert(sizeof(long) == 8, "64-bit long needed for the checkpoint's id and count attributes");

template <typename T>
PetscErrorCode ReadAttr(PetscViewer v, const char *path, const char *name, PetscDataType type, T *value) {
  PetscFunctionBeginUser;
  PetscBool has;
  PetscCall(PetscViewerHDF5HasAttribute(v, kRun, name, &has));
  PetscCheck(has, PetscObjectComm((PetscObject)v), PETSC_ERR_FILE_UNEXPECTED, "checkpoint %s lacks attribute %s/%s", path, kRun, name);
  PetscCall(PetscViewerHDF5ReadAttribute(v, kRun, name, type, nullptr, value));
  PetscFunctionReturn(0);
}

bool KeepsSetupValue(const std::string &name) { return name == field::kPosition || name == field::kVelocity; }

}  // namespace

PetscErrorCode WriteCheckpoint(const char *path, Integrator &integrator) {
  PetscFunctionBeginUser;
  Particles &particles = integrator.GetParticles();
  MPI_Comm comm = particles.Comm();
  const std::string tmp = std::string(path) + ".tmp";
  const IOEvents *ev;
  PetscCall(GetIOEvents(&ev));
  PetscCall(PetscLogEventBegin(ev->checkpoint, 0, 0, 0, 0));
  PetscViewer v;
  PetscCall(PetscViewerHDF5Open(comm, tmp.c_str(), FILE_MODE_WRITE, &v));
  PetscCall(WriteParticleFields(v, kGroup, particles, {}));
  PetscMPIInt size, rank;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscReal t = integrator.Time(), dt, removed_mass = integrator.Book().removed_mass;
  PetscCall(TSGetTimeStep(integrator.GetTS(), &dt));
  PetscInt step = integrator.StepNumber(), dim = particles.Dim(), ranks = size, N;
  PetscCall(particles.GlobalSize(&N));
  long next_id = (long)particles.NextId(), removed = (long)integrator.Book().removed_count, n64 = N;
  PetscCall(PetscViewerHDF5PushGroup(v, kRun));
  PetscCall(PetscViewerHDF5WriteGroup(v, nullptr));
  PetscCall(PetscViewerHDF5PopGroup(v));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "format", PETSC_STRING, kFormat));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "time", PETSC_REAL, &t));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "dt", PETSC_REAL, &dt));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "step", PETSC_INT, &step));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "dim", PETSC_INT, &dim));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "particles", PETSC_LONG, &n64));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "ranks", PETSC_INT, &ranks));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "next_id", PETSC_LONG, &next_id));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "removed_count", PETSC_LONG, &removed));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "removed_mass", PETSC_REAL, &removed_mass));
  PetscCall(WriteReplicatedInt64(v, comm, "/run/removed_per_phase", integrator.Book().removed_per_phase));
  PetscCall(WriteReplicatedInt64(v, comm, "/run/added_per_phase", integrator.Book().added_per_phase));
  if (!integrator.CheckpointStates().empty()) {
    PetscCall(PetscViewerHDF5PushGroup(v, kState));
    PetscCall(PetscViewerHDF5WriteGroup(v, nullptr));
    PetscCall(PetscViewerHDF5PopGroup(v));
  }
  for (const auto &entry : integrator.CheckpointStates()) {
    StateSection section;
    PetscCall(entry.second(&section));
    const std::string base = std::string(kState) + "/" + entry.first;
    PetscCall(WriteReplicatedReal(v, comm, (base + ".reals").c_str(), section.reals));
    PetscCall(WriteReplicatedInt64(v, comm, (base + ".ints").c_str(), section.ints));
  }
  PetscCall(PetscViewerDestroy(&v));
  int status = 0;
  if (rank == 0) status = std::rename(tmp.c_str(), path) == 0 ? 0 : 1;
  PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  PetscCheck(!status, comm, PETSC_ERR_FILE_WRITE, "cannot rename checkpoint %s to %s", tmp.c_str(), path);
  PetscCall(PetscLogEventEnd(ev->checkpoint, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

// (About 90 lines: one collective read — counts, even split, every field, migration — in file order.)
PetscErrorCode LoadCheckpoint(const char *path, Particles &particles, const Domain &domain, RestartState *st) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscCheck(domain.Comm() != MPI_COMM_NULL, comm, PETSC_ERR_ORDER, "restart: set up the domain before loading %s", path);
  PetscMPIInt size, rank;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscBool exists = PETSC_FALSE;
  if (rank == 0) PetscCall(PetscTestFile(path, 'r', &exists));
  PetscCallMPI(MPI_Bcast(&exists, 1, MPIU_BOOL, 0, comm));
  PetscCheck(exists, comm, PETSC_ERR_FILE_OPEN, "-restart: cannot read checkpoint file %s", path);
  const IOEvents *ev;
  PetscCall(GetIOEvents(&ev));
  PetscCall(PetscLogEventBegin(ev->restart, 0, 0, 0, 0));
  PetscViewer v;
  PetscCall(PetscViewerHDF5Open(comm, path, FILE_MODE_READ, &v));
  char *format = nullptr;
  PetscCall(ReadAttr(v, path, "format", PETSC_STRING, &format));
  const bool ok = std::strcmp(format, kFormat) == 0;
  PetscCall(PetscFree(format));
  PetscCheck(ok, comm, PETSC_ERR_FILE_UNEXPECTED, "%s is not an impactsph checkpoint of format %s", path, kFormat);
  PetscInt dim, step, ranks;
  long n64, next_id, removed;
  PetscReal t, dt, removed_mass;
  PetscCall(ReadAttr(v, path, "dim", PETSC_INT, &dim));
  PetscCall(ReadAttr(v, path, "step", PETSC_INT, &step));
  PetscCall(ReadAttr(v, path, "ranks", PETSC_INT, &ranks));
  PetscCall(ReadAttr(v, path, "particles", PETSC_LONG, &n64));
  PetscCall(ReadAttr(v, path, "next_id", PETSC_LONG, &next_id));
  PetscCall(ReadAttr(v, path, "removed_count", PETSC_LONG, &removed));
  PetscCall(ReadAttr(v, path, "time", PETSC_REAL, &t));
  PetscCall(ReadAttr(v, path, "dt", PETSC_REAL, &dt));
  PetscCall(ReadAttr(v, path, "removed_mass", PETSC_REAL, &removed_mass));
  PetscCheck(dim == particles.Dim(), comm, PETSC_ERR_ARG_WRONG, "checkpoint %s is %dD, this run is %dD (-dim)", path, (int)dim,
             particles.Dim());
  PetscCheck(n64 >= 0 && n64 <= PETSC_MAX_INT, comm, PETSC_ERR_FILE_UNEXPECTED, "checkpoint %s: bad particle count %lld", path,
             (long long)n64);
  // Even split in file order; Migrate below sends each particle to its owner.
  const PetscInt N = (PetscInt)n64, n = N / size + (rank < N % size ? 1 : 0);
  PetscCall(particles.SetLocalSize(0));
  PetscCall(particles.SetLocalSize(n));
  PetscCall(ReadParticleFields(v, kGroup, particles));
  PetscCall(ReadReplicatedInt64(v, comm, "/run/removed_per_phase", &st->book.removed_per_phase));
  PetscCall(ReadReplicatedInt64(v, comm, "/run/added_per_phase", &st->book.added_per_phase));
  PetscCall(PetscViewerDestroy(&v));
  particles.SetNextId(next_id);
  MassBookkeeping scratch;
  PetscCall(Migrate(particles, domain, &scratch));
  PetscCall(PetscLogEventEnd(ev->restart, 0, 0, 0, 0));
  PetscCheck(scratch.removed_count == 0, comm, PETSC_ERR_ARG_WRONG,
             "restart: %lld checkpointed particles lie outside this domain (is it the same case and options?)", scratch.removed_count);

  st->pending = true;
  st->file = path;
  st->time = t;
  st->dt = dt;
  st->step = step;
  st->book.removed_count = removed;
  st->book.removed_mass = removed_mass;
  st->written_ranks = (int)ranks;
  // Keep the field values by id: Setup recomputes some of them and may reorder particles.
  PetscInt nl;
  PetscCall(particles.LocalSize(&nl));
  GlobalId *id;
  PetscCall(particles.GetField(field::kId, &id));
  std::vector<PetscInt> order(nl);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](PetscInt a, PetscInt b) { return id[a] < id[b]; });
  st->ids.resize(nl);
  for (PetscInt k = 0; k < nl; ++k) st->ids[k] = id[order[k]];
  PetscCall(particles.RestoreField(field::kId, &id));
  for (PetscInt k = 1; k < nl; ++k)
    PetscCheck(st->ids[k] != st->ids[k - 1], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "checkpoint %s: particle id %lld appears twice",
               path, (long long)st->ids[k]);
  st->values.assign(particles.Fields().size(), {});
  for (size_t f = 0; f < particles.Fields().size(); ++f) {
    const FieldSpec &spec = particles.Fields()[f];
    size_t tsize;
    PetscCall(PetscDataTypeGetSize(spec.type, &tsize));
    const size_t row = tsize * (size_t)spec.bs;
    char *data;
    PetscCall(particles.GetField(spec.name.c_str(), &data));
    st->values[f].resize(row * (size_t)nl);
    for (PetscInt k = 0; k < nl; ++k) std::memcpy(&st->values[f][row * k], data + row * order[k], row);
    PetscCall(particles.RestoreField(spec.name.c_str(), &data));
  }
  PetscCall(PetscPrintf(comm, "# restart: %s: %d particles, step %d, t = %.9e s, dt = %.6e s (written on %d ranks, read on %d)\n",
                        path, (int)N, (int)step, (double)t, (double)dt, (int)ranks, (int)size));
  PetscFunctionReturn(0);
}

PetscErrorCode FinishRestart(RestartState *st, Integrator &integrator) {
  PetscFunctionBeginUser;
  PetscCheck(st->pending, PETSC_COMM_SELF, PETSC_ERR_ORDER, "FinishRestart without LoadCheckpoint");
  Particles &particles = integrator.GetParticles();
  MPI_Comm comm = particles.Comm();
  TS ts = integrator.GetTS();
  PetscCall(TSSetTime(ts, st->time));
  PetscCall(TSSetStepNumber(ts, st->step));
  PetscCall(TSSetTimeStep(ts, st->dt));
  integrator.Book() = st->book;
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  PetscCheck(n == (PetscInt)st->ids.size(), PETSC_COMM_SELF, PETSC_ERR_PLIB,
             "restart: %d particles after Setup, %d after loading (Setup moved particles between ranks)", (int)n, (int)st->ids.size());
  GlobalId *id;
  PetscCall(particles.GetField(field::kId, &id));
  std::vector<PetscInt> slot(n);
  bool found = true;
  for (PetscInt i = 0; i < n; ++i) {
    auto it = std::lower_bound(st->ids.begin(), st->ids.end(), id[i]);
    found = found && it != st->ids.end() && *it == id[i];
    slot[i] = found ? (PetscInt)(it - st->ids.begin()) : 0;
  }
  PetscCall(particles.RestoreField(field::kId, &id));
  PetscCheck(found, PETSC_COMM_SELF, PETSC_ERR_PLIB, "restart: a particle changed rank during Setup");
  for (size_t f = 0; f < particles.Fields().size(); ++f) {
    const FieldSpec &spec = particles.Fields()[f];
    if (KeepsSetupValue(spec.name)) continue;  // the TS solution already holds them, bit for bit
    size_t tsize;
    PetscCall(PetscDataTypeGetSize(spec.type, &tsize));
    const size_t row = tsize * (size_t)spec.bs;
    char *data;
    PetscCall(particles.GetField(spec.name.c_str(), &data));
    for (PetscInt i = 0; i < n; ++i) std::memcpy(data + row * i, &st->values[f][row * slot[i]], row);
    PetscCall(particles.RestoreField(spec.name.c_str(), &data));
  }
  st->pending = false;
  st->ids.clear();
  st->values.clear();
  PetscCall(PetscPrintf(comm, "# restart: continuing at step %d, t = %.9e s\n", (int)st->step, (double)st->time));
  PetscFunctionReturn(0);
}

PetscErrorCode ReadCheckpointState(MPI_Comm comm, const char *path, const char *name, StateSection *section, PetscBool *found) {
  PetscFunctionBeginUser;
  PetscViewer v;
  PetscCall(PetscViewerHDF5Open(comm, path, FILE_MODE_READ, &v));
  const std::string base = std::string(kState) + "/" + name;
  long long rows, cols;
  PetscBool is_int;
  PetscCall(DatasetShape(v, kState, (std::string(name) + ".reals").c_str(), &rows, &cols, &is_int));
  *found = rows >= 0 ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(ReadReplicatedReal(v, comm, (base + ".reals").c_str(), &section->reals));
  PetscCall(ReadReplicatedInt64(v, comm, (base + ".ints").c_str(), &section->ints));
  PetscCall(PetscViewerDestroy(&v));
  PetscFunctionReturn(0);
}

PetscErrorCode AttachCheckpoints(Integrator &integrator) {
  PetscFunctionBeginUser;
  MPI_Comm comm = integrator.GetParticles().Comm();
  PetscInt every = 0;
  char file[PETSC_MAX_PATH_LEN] = "checkpoint.h5";
  PetscBool fin = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Checkpoint / restart", "impactsph");
  PetscCall(PetscOptionsInt("-checkpoint_every", "Steps between checkpoints [-] (0: never)", "AttachCheckpoints", every, &every, nullptr));
  PetscCall(PetscOptionsString("-checkpoint_file", "Checkpoint file (HDF5), overwritten each time; continue with -restart <file>",
                               "AttachCheckpoints", file, file, sizeof file, nullptr));
  PetscCall(PetscOptionsBool("-checkpoint_final", "Also write a checkpoint after the last step", "AttachCheckpoints", fin, &fin, nullptr));
  PetscOptionsEnd();
  PetscCheck(every >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-checkpoint_every must be >= 0 steps, got %d", (int)every);
  PetscCheck(file[0], comm, PETSC_ERR_ARG_WRONG, "-checkpoint_file must not be empty");
  if (every == 0 && !fin) PetscFunctionReturn(0);
  const std::string path = file;
  PetscCall(integrator.AddProcess(StepStage::kOutput, "checkpoint", [every, fin, path](Integrator &I) -> PetscErrorCode {
    PetscFunctionBeginUser;
    bool last;
    PetscCall(IsLastStep(I, &last));
    const PetscInt step = I.StepNumber();
    if ((every > 0 && step % every == 0) || (fin && last)) {
      const double t0 = MPI_Wtime();
      PetscCall(WriteCheckpoint(path.c_str(), I));
      PetscCall(PetscPrintf(I.GetParticles().Comm(), "# checkpoint: step %d, t = %.9e s -> %s (%.3f s)\n", (int)step, (double)I.Time(),
                            path.c_str(), MPI_Wtime() - t0));
    }
    PetscFunctionReturn(0);
  }));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
