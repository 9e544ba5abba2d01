// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/io/checkpoint.hpp"

#include <dirent.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <sstream>

#include "impactsph/core/options.hpp"
#include "impactsph/core/version.hpp"
#include "impactsph/io/particle_h5.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/io/run_identity.hpp"
#include "impactsph/io/snapshot.hpp"

namespace impactsph {

namespace {

constexpr const char *kGroup = "/particles";  // the particle fields
constexpr const char *kRun = "/run";          // the run state (attributes, per-phase counts)
constexpr const char *kState = "/state";      // the modules' sections
constexpr const char *kFormat =
    "impactsph-checkpoint-2";  // with the record of the run (run_identity.hpp)
constexpr const char *kLegacyFormat =
    "impactsph-checkpoint-1";  // without it: loaded unchecked, with a warning
// PETSc 3.18's HDF5 attributes have no PETSC_INT64: 64-bit counts go as PETSC_LONG.
static_assert(sizeof(long) == 8, "64-bit long needed for the checkpoint's id and count attributes");

// Silences HDF5's error stack while a file that may be damaged is probed: its own message
// names neither the option nor the file; the caller reports instead.
class QuietHDF5 {
 public:
  QuietHDF5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHDF5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHDF5(const QuietHDF5 &) = delete;
  QuietHDF5 &operator=(const QuietHDF5 &) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void *data_ = nullptr;
};

template <typename T>
PetscErrorCode ReadAttr(PetscViewer v, const char *path, const char *name, PetscDataType type,
                        T *value) {
  PetscFunctionBeginUser;
  PetscBool has;
  PetscCall(PetscViewerHDF5HasAttribute(v, kRun, name, &has));
  PetscCheck(has, PetscObjectComm((PetscObject)v), PETSC_ERR_FILE_UNEXPECTED,
             "checkpoint %s lacks attribute %s/%s", path, kRun, name);
  PetscCall(PetscViewerHDF5ReadAttribute(v, kRun, name, type, nullptr, value));
  PetscFunctionReturn(0);
}

bool KeepsSetupValue(const std::string &name) {
  return name == field::kPosition || name == field::kVelocity;
}

// Testing (-checkpoint_kill_at_step): rank 0 kills itself in the middle of this step's write.
PetscInt g_kill_at_step = -1;

PetscErrorCode ReadStringAttr(PetscViewer v, const char *path, const char *name,
                              std::string *value) {
  PetscFunctionBeginUser;
  char *text = nullptr;
  PetscCall(ReadAttr(v, path, name, PETSC_STRING, &text));
  *value = text ? text : "";
  PetscCall(PetscFree(text));
  PetscFunctionReturn(0);
}

std::string Join(const std::vector<std::string> &items) {
  std::string s;
  for (const auto &i : items) s += (s.empty() ? "" : ",") + i;
  return s;
}

std::vector<std::string> Split(const std::string &s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// "-impact_D0=2.5000000000000001e-05;..." (exact round trip) for the domain or droplet options
std::string GeometryText(const RunIdentity &r, bool domain) {
  std::string s;
  for (const auto &g : r.geometry) {
    if (g.domain != domain) continue;
    char v[64];
    std::snprintf(v, sizeof v, "%.17g", (double)g.value);
    s += (s.empty() ? "" : ";") + g.option + "=" + v;
  }
  return s;
}

void ParseGeometry(const std::string &text, bool domain, std::vector<GeometryOption> *out) {
  for (const auto &item : Split(text, ';')) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    out->push_back({item.substr(0, eq), (Real)std::strtod(item.c_str() + eq + 1, nullptr), domain});
  }
}

bool SameReal(Real a, Real b) {
  return a == b || std::fabs(a - b) <= 1e-12 * std::max(std::fabs(a), std::fabs(b));
}

const char *WallName(Real w) { return w == 1 ? "noslip" : w == 2 ? "slip" : "none (fluid)"; }

// Particle count per phase over the swarm (nphase >= 1 + the largest phase index).
PetscErrorCode CountPerPhase(const Particles &particles, int nphase,
                             std::vector<long long> *count) {
  PetscFunctionBeginUser;
  PetscInt n, *phase;
  PetscCall(particles.LocalSize(&n));
  PetscCall(particles.GetField(field::kPhase, &phase));
  PetscInt top = -1;
  for (PetscInt i = 0; i < n; ++i) top = std::max(top, phase[i]);
  PetscInt gtop;
  PetscCallMPI(MPI_Allreduce(&top, &gtop, 1, MPIU_INT, MPI_MAX, particles.Comm()));
  nphase = std::max(nphase, (int)gtop + 1);
  std::vector<long long> loc(nphase, 0);
  for (PetscInt i = 0; i < n; ++i)
    if (phase[i] >= 0) loc[phase[i]]++;
  PetscCall(particles.RestoreField(field::kPhase, &phase));
  count->assign(nphase, 0);
  PetscCallMPI(
      MPI_Allreduce(loc.data(), count->data(), nphase, MPI_LONG_LONG, MPI_SUM, particles.Comm()));
  PetscFunctionReturn(0);
}

// Every attribute of /run in one text (reals exact, as hexadecimal floats) and its checksum:
// the run record (step, time, dt, counts, the identity of the run) is covered as the datasets
// are. Written after the attributes; compared before any is used.
PetscErrorCode RunRecordChecksum(PetscViewer v, const char *path, std::string *hex) {
  PetscFunctionBeginUser;
  static const char *const strings[] = {"format",           "kind",   "case",
                                        "code_version",     "phases", "geometry_domain",
                                        "geometry_droplet", "physics"};
  static const char *const reals[] = {"time", "dt", "removed_mass", "dx", "h_over_dx"};
  static const char *const ints[] = {"step", "dim", "ranks"};
  static const char *const longs[] = {"particles", "next_id", "removed_count"};
  std::string text;
  char buf[64];
  for (const char *n : strings) {
    std::string value;
    PetscCall(ReadStringAttr(v, path, n, &value));
    text += std::string(n) + "=" + value + ";";
  }
  for (const char *n : reals) {
    PetscReal x;
    PetscCall(ReadAttr(v, path, n, PETSC_REAL, &x));
    std::snprintf(buf, sizeof buf, "%a", (double)x);
    text += std::string(n) + "=" + buf + ";";
  }
  for (const char *n : ints) {
    PetscInt x;
    PetscCall(ReadAttr(v, path, n, PETSC_INT, &x));
    text += std::string(n) + "=" + std::to_string((long long)x) + ";";
  }
  for (const char *n : longs) {
    long x;
    PetscCall(ReadAttr(v, path, n, PETSC_LONG, &x));
    text += std::string(n) + "=" + std::to_string(x) + ";";
  }
  *hex = ChecksumHex(FieldHashSum(text.data(), 1, text.size()));
  PetscFunctionReturn(0);
}

// Whether every attribute of /run can be read (raw HDF5, errors silenced by the caller).
bool RunAttributesReadable(hid_t f) {
  const hid_t g = H5Oopen(f, kRun, H5P_DEFAULT);
  if (g < 0) return false;
  H5O_info_t info;
  bool ok = H5Oget_info(g, &info) >= 0;
  for (hsize_t k = 0; ok && k < info.num_attrs; ++k) {
    const hid_t a = H5Aopen_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) {
      ok = false;
      break;
    }
    const hid_t type = H5Aget_type(a), space = H5Aget_space(a);
    const hssize_t n = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
    const size_t size = type >= 0 ? H5Tget_size(type) : 0;
    if (n < 0 || size == 0 || H5Tis_variable_str(type) > 0)
      ok = ok && n >= 0 && size > 0;
    else {
      std::vector<char> buf(size * (size_t)std::max<hssize_t>(n, 1));
      ok = H5Aread(a, type, buf.data()) >= 0;
    }
    if (space >= 0) H5Sclose(space);
    if (type >= 0) H5Tclose(type);
    H5Aclose(a);
  }
  H5Oclose(g);
  return ok;
}

// Rank 0 alone (PETSC_COMM_SELF), for -restart latest's choice: 1 when the run record
// matches its checksum or has none (an older file), 0 when it differs, -1 when unreadable.
int RunRecordIntact(const std::string &path) {
  PetscViewer v = nullptr;
  int result = -1;
  PetscPushErrorHandler(PetscReturnErrorHandler,
                        nullptr);  // a damaged candidate is skipped, not reported here
  if (!OpenHDF5(PETSC_COMM_SELF, path, FILE_MODE_READ, &v)) {  // paths of any length (io/paths.hpp)
    PetscBool has = PETSC_FALSE;
    std::string want, got;
    if (!PetscViewerHDF5HasAttribute(v, kRun, "run_checksum", &has)) {
      if (!has)
        result = 1;
      else if (!ReadStringAttr(v, path.c_str(), "run_checksum", &want) &&
               !RunRecordChecksum(v, path.c_str(), &got))
        result = want == got ? 1 : 0;
    }
    PetscViewerDestroy(&v);
  }
  PetscPopErrorHandler();
  return result;
}

// The record of a file as written (run_identity.hpp): what it is and which run wrote it.
struct FileRecord {
  std::string kind, case_name, version, phases_text, dom_text, drop_text;
  PetscReal dx, h_over_dx;
  std::vector<Real> mat;  // per phase, RunIdentity::materials order
  bool packed;            // a packed state, else a checkpoint
};

PetscErrorCode ReadFileRecord(MPI_Comm comm, PetscViewer v, const char *path, const char *option,
                              FileRecord *f, std::vector<long long> *counts) {
  PetscFunctionBeginUser;
  PetscCall(ReadStringAttr(v, path, "kind", &f->kind));
  PetscCall(ReadStringAttr(v, path, "case", &f->case_name));
  PetscCall(ReadStringAttr(v, path, "code_version", &f->version));
  PetscCall(ReadStringAttr(v, path, "phases", &f->phases_text));
  PetscCall(ReadStringAttr(v, path, "geometry_domain", &f->dom_text));
  PetscCall(ReadStringAttr(v, path, "geometry_droplet", &f->drop_text));
  PetscCall(ReadAttr(v, path, "dx", PETSC_REAL, &f->dx));
  PetscCall(ReadAttr(v, path, "h_over_dx", PETSC_REAL, &f->h_over_dx));
  const std::string source = std::string(option) + " " + path;
  PetscCall(ReadReplicatedReal(v, comm, "/run/materials", &f->mat, source.c_str()));
  PetscCall(ReadReplicatedInt64(v, comm, "/run/count_per_phase", counts, source.c_str()));
  f->packed = f->kind == StateKindName(StateKind::PackedState);
  PetscFunctionReturn(0);
}

// The file's kind is the one expected, and its case this run's.
PetscErrorCode CheckKindAndCase(MPI_Comm comm, const FileRecord &f, const RunIdentity &run,
                                const char *path, const char *option, StateKind expect,
                                PetscInt step, Real t) {
  PetscFunctionBeginUser;
  PetscCheck(f.kind == StateKindName(StateKind::Checkpoint) || f.packed, comm,
             PETSC_ERR_FILE_UNEXPECTED, "%s %s: unknown kind '%s'", option, path, f.kind.c_str());
  PetscCheck(!(expect == StateKind::Checkpoint && f.packed), comm, PETSC_ERR_ARG_WRONG,
             "%s %s is a packed state (written by -impact_stage pack), not a checkpoint: start a "
             "run from it with "
             "-impact_packed_state %s",
             option, path, path);
  PetscCheck(!(expect == StateKind::PackedState && !f.packed), comm, PETSC_ERR_ARG_WRONG,
             "%s %s is a checkpoint (step %d, t = %g s), not a packed state: continue that run "
             "with -restart %s, or write a "
             "packed state with -impact_stage pack",
             option, path, (int)step, (double)t, path);
  PetscCheck(run.case_name.empty() || f.case_name == run.case_name, comm, PETSC_ERR_ARG_WRONG,
             "%s %s was written by -case %s; this run is -case %s", option, path,
             f.case_name.c_str(), run.case_name.c_str());
  PetscFunctionReturn(0);
}

// The options that shape the geometry (a packed state: those of the domain only), dx and h / dx.
PetscErrorCode CheckGeometry(MPI_Comm comm, const FileRecord &f, const RunIdentity &run,
                             const char *path, const char *option) {
  PetscFunctionBeginUser;
  std::vector<GeometryOption> file_geometry;
  ParseGeometry(f.dom_text, true, &file_geometry);
  if (!f.packed) ParseGeometry(f.drop_text, false, &file_geometry);
  for (const auto &fg : file_geometry)
    for (const auto &rg : run.geometry)
      PetscCheck(rg.option != fg.option || SameReal(rg.value, fg.value), comm, PETSC_ERR_ARG_WRONG,
                 "%s %s was written with %s %s; this run has %s %s (a restart continues the same "
                 "geometry and physics)",
                 option, path, fg.option.c_str(), GeometryValueText(fg.value, rg.names).c_str(),
                 rg.option.c_str(), GeometryValueText(rg.value, rg.names).c_str());
  PetscCheck(run.dx <= 0 || SameReal(f.dx, run.dx), comm, PETSC_ERR_ARG_WRONG,
             "%s %s has the particle spacing dx = %g m; this run has dx = %g m (another "
             "resolution: -impact_resolution or -dx)",
             option, path, (double)f.dx, (double)run.dx);
  PetscCheck(run.h_over_dx <= 0 || SameReal(f.h_over_dx, run.h_over_dx), comm, PETSC_ERR_ARG_WRONG,
             "%s %s was written with -sph_h_over_dx %g; this run has %g", option, path,
             (double)f.h_over_dx, (double)run.h_over_dx);
  PetscFunctionReturn(0);
}

// The file's phases fp are this run's -phases, in the same order (each particle stores its
// phase number).
PetscErrorCode CheckPhaseNames(MPI_Comm comm, const FileRecord &f, const RunIdentity &run,
                               const std::vector<std::string> &fp, const char *path,
                               const char *option) {
  PetscFunctionBeginUser;
  if (run.phases.empty() || fp == run.phases) PetscFunctionReturn(0);
  std::vector<std::string> a = fp, b = run.phases;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  PetscCheck(a != b, comm, PETSC_ERR_ARG_WRONG,
             "%s %s holds the phases %s in this order, -phases gives %s: each particle stores "
             "its phase number, so give "
             "-phases %s",
             option, path, f.phases_text.c_str(), Join(run.phases).c_str(), f.phases_text.c_str());
  SETERRQ(comm, PETSC_ERR_ARG_WRONG, "%s %s holds the phases %s; this run's -phases are %s", option,
          path, f.phases_text.c_str(), Join(run.phases).c_str());
}

// The materials of the file's phases fp are this run's (a packed state: of the phases with
// particles).
PetscErrorCode CheckMaterials(MPI_Comm comm, const FileRecord &f, const RunIdentity &run,
                              const std::vector<std::string> &fp,
                              const std::vector<long long> &counts, const char *path,
                              const char *option) {
  PetscFunctionBeginUser;
  PetscCheck(fp.empty() || (f.mat.size() == 5 * fp.size() && counts.size() == fp.size()), comm,
             PETSC_ERR_FILE_UNEXPECTED,
             "%s %s: the materials or counts of its %d phases are incomplete", option, path,
             (int)fp.size());
  if (run.phases.empty()) PetscFunctionReturn(0);
  for (size_t i = 0; i < fp.size(); ++i) {
    // a phase without particles in a packed state (the droplet's)
    if (f.packed && counts[i] == 0) continue;
    for (int k = 0; k < 5; ++k) {
      const Real fv = f.mat[5 * i + k], r = run.materials[i][k];
      if (SameReal(fv, r)) continue;
      if (k == 4)
        SETERRQ(comm, PETSC_ERR_ARG_WRONG,
                "%s %s: phase %s is a wall of kind %s in the file; this run has -%s_wall %s",
                option, path, fp[i].c_str(), WallName(fv), fp[i].c_str(), WallName(r));
      SETERRQ(comm, PETSC_ERR_ARG_WRONG,
              "%s %s: phase %s has %s = %g in the file; this run has -%s_%s %g", option, path,
              fp[i].c_str(), kMaterialOptionSuffix[k], (double)fv, fp[i].c_str(),
              kMaterialOptionSuffix[k], (double)r);
    }
  }
  PetscFunctionReturn(0);
}

// The record of the file against this run's (CurrentRun); an error naming the mismatch.
PetscErrorCode CheckIdentity(MPI_Comm comm, PetscViewer v, const char *path, const char *option,
                             StateKind expect, PetscInt step, Real t,
                             std::vector<long long> *counts) {
  PetscFunctionBeginUser;
  const RunIdentity &run = CurrentRun();
  FileRecord f;
  PetscCall(ReadFileRecord(comm, v, path, option, &f, counts));
  PetscCall(CheckKindAndCase(comm, f, run, path, option, expect, step, t));
  PetscCall(CheckGeometry(comm, f, run, path, option));
  const std::vector<std::string> fp = Split(f.phases_text, ',');
  PetscCall(CheckPhaseNames(comm, f, run, fp, path, option));
  PetscCall(CheckMaterials(comm, f, run, fp, *counts, path, option));
  PetscCall(PetscPrintf(comm,
                        "# %s %s: %s of -case %s, dx = %g m, phases %s, written by impactsph %s\n",
                        option, path, f.kind.c_str(), f.case_name.c_str(), (double)f.dx,
                        f.phases_text.c_str(), f.version.c_str()));
  PetscFunctionReturn(0);
}

// The run's state in /run: step, time, dt, counts and the mass bookkeeping.
PetscErrorCode WriteRunState(PetscViewer v, Integrator &integrator) {
  PetscFunctionBeginUser;
  Particles &particles = integrator.GetParticles();
  MPI_Comm comm = particles.Comm();
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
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
  PetscCall(
      WriteReplicatedInt64(v, comm, "/run/removed_per_phase", integrator.Book().removed_per_phase));
  PetscCall(
      WriteReplicatedInt64(v, comm, "/run/added_per_phase", integrator.Book().added_per_phase));
  PetscFunctionReturn(0);
}

// What the file is and which run wrote it (run_identity.hpp), into /run.
PetscErrorCode WriteRunIdentity(PetscViewer v, const Particles &particles, StateKind kind) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  const RunIdentity &run = CurrentRun();
  const std::string phases = Join(run.phases), dom = GeometryText(run, true),
                    drop = GeometryText(run, false);
  PetscReal rdx = run.dx, rh = run.h_over_dx;
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "kind", PETSC_STRING, StateKindName(kind)));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "case", PETSC_STRING, run.case_name.c_str()));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "code_version", PETSC_STRING, CodeVersion()));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "phases", PETSC_STRING, phases.c_str()));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "geometry_domain", PETSC_STRING, dom.c_str()));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "geometry_droplet", PETSC_STRING, drop.c_str()));
  std::string physics;
  for (const auto &t : run.physics)
    physics += (physics.empty() ? "" : ";") + t.option + "=" + t.text;
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "physics", PETSC_STRING, physics.c_str()));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "dx", PETSC_REAL, &rdx));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "h_over_dx", PETSC_REAL, &rh));
  std::vector<Real> mat;
  for (const auto &m : run.materials) mat.insert(mat.end(), m.begin(), m.end());
  std::vector<long long> counts;
  PetscCall(CountPerPhase(particles, (int)run.phases.size(), &counts));
  if (run.phases.empty())
    mat.assign(5 * counts.size(), 0);  // no record of the materials (a unit test)
  PetscCall(WriteReplicatedReal(v, comm, "/run/materials", mat));
  PetscCall(WriteReplicatedInt64(v, comm, "/run/count_per_phase", counts));
  PetscFunctionReturn(0);
}

// The modules' sections (Integrator::CheckpointStates) under /state.
PetscErrorCode WriteStateSections(PetscViewer v, Integrator &integrator) {
  PetscFunctionBeginUser;
  MPI_Comm comm = integrator.GetParticles().Comm();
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
  PetscFunctionReturn(0);
}

// The particle fields, the run record and the modules' sections (WriteCheckpoint).
PetscErrorCode WriteCheckpointContents(PetscViewer v, const std::string &tmp,
                                       Integrator &integrator, StateKind kind) {
  PetscFunctionBeginUser;
  Particles &particles = integrator.GetParticles();
  MPI_Comm comm = particles.Comm();
  PetscCall(WriteParticleFields(v, kGroup, particles, {}));
  if (integrator.StepNumber() == g_kill_at_step &&
      kind == StateKind::Checkpoint) {  // testing: a crash in mid-write
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(comm, &rank));
    PetscCallMPI(MPI_Barrier(comm));
    if (rank == 0) raise(SIGKILL);
    PetscCallMPI(MPI_Barrier(comm));
  }
  PetscCall(WriteRunState(v, integrator));
  PetscCall(WriteRunIdentity(v, particles, kind));
  std::string sum;  // written last: the checksum of all the attributes above
  PetscCall(RunRecordChecksum(v, tmp.c_str(), &sum));
  PetscCall(PetscViewerHDF5WriteAttribute(v, kRun, "run_checksum", PETSC_STRING, sum.c_str()));
  PetscCall(WriteStateSections(v, integrator));
  PetscFunctionReturn(0);
}

// The whole checkpoint into the file tmp (the viewer is destroyed also on an error).
PetscErrorCode WriteCheckpointFile(const std::string &tmp, Integrator &integrator, StateKind kind) {
  PetscFunctionBeginUser;
  Particles &particles = integrator.GetParticles();
  MPI_Comm comm = particles.Comm();
  PetscViewer v;
  PetscCall(OpenHDF5(comm, tmp, FILE_MODE_WRITE, &v));
  const PetscErrorCode ierr = WriteCheckpointContents(v, tmp, integrator, kind);
  const PetscErrorCode derr = PetscViewerDestroy(&v);  // closing flushes: it may fail as well
  PetscCall(ierr);
  PetscCall(derr);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode WriteCheckpoint(const char *path, Integrator &integrator, StateKind kind,
                               PetscInt keep) {
  PetscFunctionBeginUser;
  if (ListingOnly()) PetscFunctionReturn(0);  // -help writes nothing
  PetscCheck(keep >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "WriteCheckpoint: keep must be >= 1, got %d", (int)keep);
  Particles &particles = integrator.GetParticles();
  MPI_Comm comm = particles.Comm();
  const std::string tmp = std::string(path) + ".tmp";
  const IOEvents *ev;
  PetscCall(GetIOEvents(&ev));
  PetscCall(PetscLogEventBegin(ev->checkpoint, 0, 0, 0, 0));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  {  // A failed write (a full disk, a quota, an I/O error) removes the temporary file and names
     // the file and the system's reason; the previous checkpoints stay as they were.
    PetscErrorCode ierr;
    int err;
    {
      QuietHDF5 quiet;
      PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
      errno = 0;
      ierr = WriteCheckpointFile(tmp, integrator, kind);
      err = errno;
      PetscCall(PetscPopErrorHandler());
    }
    int failed[2] = {ierr ? 1 : 0, ierr ? err : 0}, any[2];
    PetscCallMPI(MPI_Allreduce(failed, any, 2, MPI_INT, MPI_MAX, comm));
    if (any[0]) {
      std::string reason = any[1] ? std::strerror(any[1]) : "";
      if (rank == 0) {
        struct statvfs fs;
        if (statvfs(DirName(tmp).c_str(), &fs) == 0 && fs.f_bavail == 0)
          reason = std::strerror(ENOSPC);
        std::remove(tmp.c_str());
      }
      int len = (int)reason.size();
      PetscCallMPI(MPI_Bcast(&len, 1, MPI_INT, 0, comm));
      reason.resize(len);
      if (len) PetscCallMPI(MPI_Bcast(&reason[0], len, MPI_CHAR, 0, comm));
      SETERRQ(comm, PETSC_ERR_FILE_WRITE,
              "cannot write the %s %s: %s (PETSc/HDF5 error %d); the temporary file is removed, "
              "the previous "
              "checkpoints and outputs are unchanged",
              StateKindName(kind), tmp.c_str(),
              reason.empty() ? "the write failed" : reason.c_str(), (int)ierr);
    }
  }
  // Rotation (keep > 1): <path>.<keep-2> -> <path>.<keep-1>, ..., <path> -> <path>.1, then the new
  // file -> <path>. Each rename is atomic, so at any moment every file of the set is a complete
  // checkpoint (-restart latest takes the newest).
  int status = 0;
  std::string failed;
  if (rank == 0) {
    auto name = [&](PetscInt k) {
      return k == 0 ? std::string(path) : std::string(path) + "." + std::to_string((long long)k);
    };
    for (PetscInt k = keep - 1; k >= 1 && !status; --k) {
      if (access(name(k - 1).c_str(), F_OK) != 0) continue;
      if (std::rename(name(k - 1).c_str(), name(k).c_str()) != 0)
        status = errno, failed = name(k - 1) + " to " + name(k);
    }
    if (!status && std::rename(tmp.c_str(), path) != 0)
      status = errno, failed = tmp + " to " + path;
  }
  PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  PetscCheck(!status, comm, PETSC_ERR_FILE_WRITE, "cannot rename checkpoint %s: %s",
             rank == 0 ? failed.c_str() : path, std::strerror(status));
  PetscCall(PetscLogEventEnd(ev->checkpoint, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

// Before PETSc's HDF5 viewer opens it (HDF5's own messages name neither the option nor the
// file): the file exists, is HDF5, opens, and every dataset is readable. Collective.
static PetscErrorCode CheckReadableHDF5(MPI_Comm comm, const char *path, const char *option) {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscBool exists = PETSC_FALSE;
  int is_hdf5[3] = {0, 0, 0};  // HDF5 signature, opens, objects readable
  if (rank == 0) {
    PetscCall(PetscTestFile(path, 'r', &exists));
    if (exists) is_hdf5[0] = H5Fis_hdf5(path) > 0;
    if (is_hdf5[0]) {  // a truncated or damaged file has the signature but does not open
      hid_t f;
      {
        QuietHDF5 quiet;
        f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
      }
      is_hdf5[1] = f >= 0;
      if (f >= 0) {  // every dataset readable (a zeroed or cut tail opens, but its objects do not)
        QuietHDF5 quiet;
        std::string bad;
        is_hdf5[2] = CompareChecksums(f, "/", &bad) >= 0 && RunAttributesReadable(f);
        H5Fclose(f);
      }
    }
  }
  PetscCallMPI(MPI_Bcast(&exists, 1, MPIU_BOOL, 0, comm));
  PetscCallMPI(MPI_Bcast(is_hdf5, 3, MPI_INT, 0, comm));
  PetscCheck(exists, comm, PETSC_ERR_FILE_OPEN, "%s: cannot read the file %s", option, path);
  PetscCheck(is_hdf5[0], comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s %s is not an HDF5 file (an impactsph checkpoint or packed state is)", option,
             path);
  PetscCheck(is_hdf5[1], comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s %s is a damaged HDF5 file (truncated or overwritten): HDF5 cannot open it", option,
             path);
  PetscCheck(is_hdf5[2], comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s %s is a damaged HDF5 file (truncated, or its end overwritten): it opens but its "
             "datasets cannot be read; use an "
             "older checkpoint (-restart latest skips damaged ones)",
             option, path);
  PetscFunctionReturn(0);
}

// The format of the run record (*legacy: written before the record existed) and, where
// written, the checksum of the run's attributes. Collective.
static PetscErrorCode CheckRunRecord(MPI_Comm comm, PetscViewer v, const char *path,
                                     const char *option, bool *legacy_out) {
  PetscFunctionBeginUser;
  PetscBool has_format;
  PetscCall(PetscViewerHDF5HasAttribute(v, kRun, "format", &has_format));
  PetscCheck(has_format, comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s %s is not an impactsph checkpoint or packed state (no %s/format)", option, path,
             kRun);
  std::string format;
  PetscCall(ReadStringAttr(v, path, "format", &format));
  const bool legacy = format == kLegacyFormat;
  *legacy_out = legacy;
  PetscCheck(legacy || format == kFormat, comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s %s has the format '%s'; this impactsph reads %s (and %s)", option, path,
             format.c_str(), kFormat, kLegacyFormat);
  if (!legacy) {  // the run record under its checksum (files of builds before it have none: said
                  // so)
    PetscBool has_sum;
    PetscCall(PetscViewerHDF5HasAttribute(v, kRun, "run_checksum", &has_sum));
    if (has_sum) {
      std::string want, got;
      PetscCall(ReadStringAttr(v, path, "run_checksum", &want));
      PetscCall(RunRecordChecksum(v, path, &got));
      PetscCheck(want == got, comm, PETSC_ERR_FILE_UNEXPECTED,
                 "%s %s is damaged: the attributes of %s (step, time, dt, counts, the record of "
                 "the run) differ from the checksum "
                 "written with them",
                 option, path, kRun);
    } else {
      PetscCall(PetscPrintf(comm,
                            "# WARNING: %s %s has no checksum of its run record (%s: step, time, "
                            "dt; written by an older "
                            "impactsph): not checked\n",
                            option, path, kRun));
    }
  }
  PetscFunctionReturn(0);
}

// The loaded particles' field values sorted by id, into st (Setup recomputes some of them
// and may reorder the particles; FinishRestart puts them back).
static PetscErrorCode KeepFieldValuesById(Particles &particles, const char *path,
                                          RestartState *st) {
  PetscFunctionBeginUser;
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
    PetscCheck(st->ids[k] != st->ids[k - 1], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "checkpoint %s: particle id %lld appears twice", path, (long long)st->ids[k]);
  st->values.assign(particles.Fields().size(), {});
  for (size_t f = 0; f < particles.Fields().size(); ++f) {
    const FieldSpec &spec = particles.Fields()[f];
    size_t tsize;
    PetscCall(PetscDataTypeGetSize(spec.type, &tsize));
    const size_t row = tsize * (size_t)spec.bs;
    char *data;
    PetscCall(particles.GetField(spec.name.c_str(), &data));
    st->values[f].resize(row * (size_t)nl);
    for (PetscInt k = 0; k < nl; ++k)
      std::memcpy(&st->values[f][row * k], data + row * order[k], row);
    PetscCall(particles.RestoreField(spec.name.c_str(), &data));
  }
  PetscFunctionReturn(0);
}

namespace {
// The run state of /run as LoadCheckpoint reads it.
struct RunAttributes {
  PetscInt dim, step, ranks;
  long n64, next_id, removed;
  PetscReal t, dt, removed_mass;
};
}  // namespace

static PetscErrorCode ReadRunAttributes(PetscViewer v, const char *path, RunAttributes *r) {
  PetscFunctionBeginUser;
  PetscCall(ReadAttr(v, path, "dim", PETSC_INT, &r->dim));
  PetscCall(ReadAttr(v, path, "step", PETSC_INT, &r->step));
  PetscCall(ReadAttr(v, path, "ranks", PETSC_INT, &r->ranks));
  PetscCall(ReadAttr(v, path, "particles", PETSC_LONG, &r->n64));
  PetscCall(ReadAttr(v, path, "next_id", PETSC_LONG, &r->next_id));
  PetscCall(ReadAttr(v, path, "removed_count", PETSC_LONG, &r->removed));
  PetscCall(ReadAttr(v, path, "time", PETSC_REAL, &r->t));
  PetscCall(ReadAttr(v, path, "dt", PETSC_REAL, &r->dt));
  PetscCall(ReadAttr(v, path, "removed_mass", PETSC_REAL, &r->removed_mass));
  PetscFunctionReturn(0);
}

// The file's record of the run against this run's (a legacy file: a warning instead; *counts
// the recorded particles per phase), and the scheme's record into st, compared by
// FinishRestart (the scheme is set up after the load).
static PetscErrorCode CheckLoadedRecord(MPI_Comm comm, PetscViewer v, const char *path,
                                        const char *option, StateKind expect, bool legacy,
                                        const RunAttributes &r, std::vector<long long> *counts,
                                        RestartState *st) {
  PetscFunctionBeginUser;
  if (legacy)
    PetscCall(PetscPrintf(comm,
                          "# WARNING: %s %s was written by an older impactsph without a record of "
                          "its run: its kind, case, phases, "
                          "materials and geometry cannot be checked against this run\n",
                          option, path));
  else
    PetscCall(CheckIdentity(comm, v, path, option, expect, r.step, r.t, counts));
  PetscBool has = PETSC_FALSE;
  PetscCall(PetscViewerHDF5HasAttribute(v, kRun, "physics", &has));
  st->has_physics = has && expect == StateKind::Checkpoint;
  st->physics.clear();
  if (st->has_physics) PetscCall(ReadStringAttr(v, path, "physics", &st->physics));
  PetscFunctionReturn(0);
}

// The file's N particles, split evenly over the ranks in file order, and the per-phase
// bookkeeping, into particles and st.
static PetscErrorCode ReadParticles(PetscViewer v, const char *path, const char *option, PetscInt N,
                                    Particles &particles, RestartState *st) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscMPIInt size, rank;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const PetscInt n = N / size + (rank < N % size ? 1 : 0);
  PetscCall(particles.SetLocalSize(0));
  PetscCall(particles.SetLocalSize(n));
  const std::string source = std::string(option) + " " + path;
  PetscCall(ReadParticleFields(v, kGroup, particles, source.c_str()));
  PetscCall(ReadReplicatedInt64(v, comm, "/run/removed_per_phase", &st->book.removed_per_phase,
                                source.c_str()));
  PetscCall(ReadReplicatedInt64(v, comm, "/run/added_per_phase", &st->book.added_per_phase,
                                source.c_str()));
  PetscFunctionReturn(0);
}

PetscErrorCode LoadCheckpoint(const char *path, Particles &particles, const Domain &domain,
                              RestartState *st, StateKind expect, const char *option) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscCheck(domain.Comm() != MPI_COMM_NULL, comm, PETSC_ERR_ORDER,
             "restart: set up the domain before loading %s", path);
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(CheckReadableHDF5(comm, path, option));
  const IOEvents *ev;
  PetscCall(GetIOEvents(&ev));
  PetscCall(PetscLogEventBegin(ev->restart, 0, 0, 0, 0));
  PetscViewer v;
  PetscCall(OpenHDF5(comm, path, FILE_MODE_READ, &v));
  bool legacy;
  PetscCall(CheckRunRecord(comm, v, path, option, &legacy));
  RunAttributes r;
  PetscCall(ReadRunAttributes(v, path, &r));
  PetscCheck(r.dim == particles.Dim(), comm, PETSC_ERR_ARG_WRONG,
             "%s %s is %dD, this run is %dD (-dim)", option, path, (int)r.dim, particles.Dim());
  std::vector<long long> counts;  // per phase, as recorded
  PetscCall(CheckLoadedRecord(comm, v, path, option, expect, legacy, r, &counts, st));
  PetscCheck(r.n64 >= 0 && r.n64 <= PETSC_MAX_INT, comm, PETSC_ERR_FILE_UNEXPECTED,
             "checkpoint %s: bad particle count %lld", path, (long long)r.n64);
  // An even split in file order (ReadParticles); Migrate below sends each particle to its owner.
  const PetscInt N = (PetscInt)r.n64;
  PetscCall(ReadParticles(v, path, option, N, particles, st));
  PetscCall(PetscViewerDestroy(&v));
  if (!legacy) {  // the particles read hold the recorded counts per phase
    std::vector<long long> read;
    PetscCall(CountPerPhase(particles, (int)counts.size(), &read));
    PetscCheck(read == counts, comm, PETSC_ERR_FILE_UNEXPECTED,
               "%s %s is damaged: its particles' phases do not match its counts per phase", option,
               path);
  }
  particles.SetNextId(r.next_id);
  MassBookkeeping scratch;
  PetscCall(Migrate(particles, domain, &scratch));
  PetscCall(PetscLogEventEnd(ev->restart, 0, 0, 0, 0));
  PetscCheck(scratch.removed_count == 0, comm, PETSC_ERR_ARG_WRONG,
             "restart: %lld checkpointed particles lie outside this domain (is it the same case "
             "and options?)",
             scratch.removed_count);

  st->pending = true;
  st->file = path;
  st->time = r.t;
  st->dt = r.dt;
  st->step = r.step;
  st->book.removed_count = r.removed;
  st->book.removed_mass = r.removed_mass;
  st->written_ranks = (int)r.ranks;
  PetscCall(KeepFieldValuesById(particles, path, st));
  PetscCall(PetscPrintf(comm,
                        "# restart: %s: %d particles, step %d, t = %.9e s, dt = %.6e s (written on "
                        "%d ranks, read on %d)\n",
                        path, (int)N, (int)r.step, (double)r.t, (double)r.dt, (int)r.ranks,
                        (int)size));
  PetscFunctionReturn(0);
}

// A restart must have something left to run: its time before -ts_max_time, its step before
// -ts_max_steps.
static PetscErrorCode CheckRunLeft(TS ts, MPI_Comm comm, const RestartState &st) {
  PetscFunctionBeginUser;
  PetscReal t_max;
  PetscInt max_steps;
  PetscCall(TSGetMaxTime(ts, &t_max));
  PetscCall(TSGetMaxSteps(ts, &max_steps));
  PetscCheck(st.time < t_max * (1 - 1e-12), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-restart %s: the checkpoint is at t = %.9e s, at or after the end of the run t = "
             "%.9e s (-ts_max_time, "
             "-impact_t_star_end): nothing left to run",
             st.file.c_str(), (double)st.time, (double)t_max);
  PetscCheck(st.step < max_steps, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-restart %s: the checkpoint is at step %d, -ts_max_steps is %d: nothing left to run",
             st.file.c_str(), (int)st.step, (int)max_steps);
  PetscFunctionReturn(0);
}

// The units and their choices (-sph_terms, -viscosity_K_mode, ...) as recorded by the run that
// wrote the file are this run's.
static PetscErrorCode CheckPhysicsRecord(MPI_Comm comm, const RestartState &st) {
  PetscFunctionBeginUser;
  std::vector<std::pair<std::string, std::string>> file;
  for (const auto &item : Split(st.physics, ';')) {
    const size_t eq = item.find('=');
    if (eq != std::string::npos) file.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  const auto &mine = CurrentRun().physics;
  for (const auto &f : file) {
    std::string r;
    bool has = false;
    for (const auto &m : mine)
      if (m.option == f.first) has = true, r = m.text;
    PetscCheck(has && r == f.second, comm, PETSC_ERR_ARG_WRONG,
               "-restart %s was written with %s %s; this run has %s %s (a restart continues the "
               "same geometry and physics)",
               st.file.c_str(), f.first.c_str(), f.second.c_str(), f.first.c_str(),
               has ? r.c_str() : "(no such unit or option)");
  }
  // an option of this run the file does not record: a unit the file's -sph_terms lacks (its
  // mismatch is reported above) or a record added by a later version; not compared
  PetscFunctionReturn(0);
}

// The loaded field values (KeepFieldValuesById) back into the particles after Setup, by id;
// position and velocity are left to Setup's values (the TS solution holds them).
static PetscErrorCode RestoreFieldValuesById(Particles &particles, const RestartState &st) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  PetscCheck(
      n == (PetscInt)st.ids.size(), PETSC_COMM_SELF, PETSC_ERR_PLIB,
      "restart: %d particles after Setup, %d after loading (Setup moved particles between ranks)",
      (int)n, (int)st.ids.size());
  GlobalId *id;
  PetscCall(particles.GetField(field::kId, &id));
  std::vector<PetscInt> slot(n);
  bool found = true;
  for (PetscInt i = 0; i < n; ++i) {
    auto it = std::lower_bound(st.ids.begin(), st.ids.end(), id[i]);
    found = found && it != st.ids.end() && *it == id[i];
    slot[i] = found ? (PetscInt)(it - st.ids.begin()) : 0;
  }
  PetscCall(particles.RestoreField(field::kId, &id));
  PetscCheck(found, PETSC_COMM_SELF, PETSC_ERR_PLIB,
             "restart: a particle changed rank during Setup");
  for (size_t f = 0; f < particles.Fields().size(); ++f) {
    const FieldSpec &spec = particles.Fields()[f];
    if (KeepsSetupValue(spec.name)) continue;  // the TS solution already holds them, bit for bit
    size_t tsize;
    PetscCall(PetscDataTypeGetSize(spec.type, &tsize));
    const size_t row = tsize * (size_t)spec.bs;
    char *data;
    PetscCall(particles.GetField(spec.name.c_str(), &data));
    for (PetscInt i = 0; i < n; ++i) std::memcpy(data + row * i, &st.values[f][row * slot[i]], row);
    PetscCall(particles.RestoreField(spec.name.c_str(), &data));
  }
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
  PetscCall(CheckRunLeft(ts, comm, *st));
  if (st->has_physics) PetscCall(CheckPhysicsRecord(comm, *st));
  integrator.Book() = st->book;
  PetscCall(RestoreFieldValuesById(particles, *st));
  st->pending = false;
  st->ids.clear();
  st->values.clear();
  PetscCall(PetscPrintf(comm, "# restart: continuing at step %d, t = %.9e s\n", (int)st->step,
                        (double)st->time));
  PetscFunctionReturn(0);
}

PetscErrorCode ReadCheckpointState(MPI_Comm comm, const char *path, const char *name,
                                   StateSection *section, PetscBool *found) {
  PetscFunctionBeginUser;
  PetscViewer v;
  PetscCall(OpenHDF5(comm, path, FILE_MODE_READ, &v));
  const std::string base = std::string(kState) + "/" + name;
  long long rows, cols;
  PetscBool is_int;
  PetscCall(DatasetShape(v, kState, (std::string(name) + ".reals").c_str(), &rows, &cols, &is_int));
  *found = rows >= 0 ? PETSC_TRUE : PETSC_FALSE;
  const std::string source = std::string("the checkpoint ") + path;
  // the file is closed also when a dataset fails its checksum: an error leaves no open HDF5 file
  PetscErrorCode ierr =
      ReadReplicatedReal(v, comm, (base + ".reals").c_str(), &section->reals, source.c_str());
  if (!ierr)
    ierr = ReadReplicatedInt64(v, comm, (base + ".ints").c_str(), &section->ints, source.c_str());
  PetscCall(PetscViewerDestroy(&v));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

PetscErrorCode FindLatestCheckpoint(MPI_Comm comm, const std::string &file, std::string *latest,
                                    PetscInt *latest_step) {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  std::string best, skipped;
  long long best_step = -1;
  if (rank == 0) {
    struct Candidate {
      long long step;
      bool base;
      std::string path;
    };
    std::vector<Candidate> found;
    const std::string dir = DirName(file), base = BaseName(file);
    QuietHDF5 quiet;  // an unreadable candidate is skipped
    if (DIR *d = opendir(dir.c_str())) {
      while (struct dirent *e = readdir(d)) {
        const std::string name = e->d_name;
        const bool rotated =
            name.size() > base.size() + 1 && name.compare(0, base.size() + 1, base + ".") == 0 &&
            name.find_first_not_of("0123456789", base.size() + 1) == std::string::npos;
        if (name != base && !rotated) continue;
        const std::string path = dir + "/" + name;
        hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        if (f < 0) continue;
        int step = -1;
        if (H5Aexists_by_name(f, kRun, "format", H5P_DEFAULT) > 0 &&
            H5Aexists_by_name(f, kRun, "step", H5P_DEFAULT) > 0) {
          hid_t a = H5Aopen_by_name(f, kRun, "step", H5P_DEFAULT, H5P_DEFAULT);
          if (a >= 0) {
            if (H5Aread(a, H5T_NATIVE_INT, &step) < 0) step = -1;
            H5Aclose(a);
          }
        }
        H5Fclose(f);
        if (step >= 0) found.push_back({step, name == base, path});
      }
      closedir(d);
    }
    // Newest first (the unrotated file first at equal steps); one whose particle fields
    // differ from their checksums (damaged in place) gives way to the next.
    std::sort(found.begin(), found.end(), [](const Candidate &x, const Candidate &y) {
      return x.step != y.step ? x.step > y.step : (x.base != y.base ? x.base : x.path < y.path);
    });
    for (const Candidate &c : found) {
      const hid_t f = H5Fopen(c.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      std::string bad;
      int match = f >= 0 ? CompareChecksums(f, "/", &bad) : -1;
      if (f >= 0) H5Fclose(f);
      if (match == 1 && RunRecordIntact(c.path) == 0)
        match = 0, bad = "/run's attributes (the run record)";
      if (match == 1) {
        best = c.path;
        best_step = c.step;
        break;
      }
      skipped +=
          "# restart latest: skipping " + c.path + " (step " + std::to_string(c.step) + "): " +
          (match == 0 ? "damaged, its dataset " + bad + " differs from the checksum written with it"
                      : std::string("its datasets cannot be read")) +
          "\n";
    }
  }
  if (!skipped.empty()) PetscCall(PetscPrintf(comm, "%s", skipped.c_str()));  // rank 0's text
  int len = (int)best.size();
  PetscCallMPI(MPI_Bcast(&len, 1, MPI_INT, 0, comm));
  PetscCallMPI(MPI_Bcast(&best_step, 1, MPI_LONG_LONG, 0, comm));
  best.resize(len);
  if (len) PetscCallMPI(MPI_Bcast(&best[0], len, MPI_CHAR, 0, comm));
  *latest = best;
  if (latest_step) *latest_step = (PetscInt)best_step;
  PetscFunctionReturn(0);
}

PetscErrorCode CheckpointFileOption(std::string *file) {
  PetscFunctionBeginUser;
  char buf[PETSC_MAX_PATH_LEN] = "checkpoint.h5";
  PetscCall(CheckOptionValue(PETSC_COMM_WORLD, nullptr, nullptr, "-checkpoint_file",
                             OptionKind::kString));
  PetscCall(PetscOptionsGetString(nullptr, nullptr, "-checkpoint_file", buf, sizeof buf, nullptr));
  *file = buf;
  PetscFunctionReturn(0);
}

PetscErrorCode AttachCheckpoints(Integrator &integrator) {
  PetscFunctionBeginUser;
  MPI_Comm comm = integrator.GetParticles().Comm();
  PetscInt every = 0, keep = 1, kill = -1;
  char file[PETSC_MAX_PATH_LEN] = "checkpoint.h5";
  PetscBool fin = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Checkpoint / restart", "impactsph");
  PetscCall(OptionsInt("-checkpoint_every", "Steps between checkpoints [-] (0: never)",
                       "AttachCheckpoints", every, &every, nullptr));
  PetscCall(
      OptionsString("-checkpoint_file",
                    "Checkpoint file (HDF5); continue with -restart <file> or -restart latest",
                    "AttachCheckpoints", file, file, sizeof file, nullptr));
  PetscCall(
      OptionsInt("-checkpoint_keep",
                 "Checkpoints kept [-]: the newest is <file>, older ones <file>.1, <file>.2, ...",
                 "AttachCheckpoints", keep, &keep, nullptr));
  PetscCall(OptionsBool("-checkpoint_final", "Also write a checkpoint after the last step",
                        "AttachCheckpoints", fin, &fin, nullptr));
  PetscCall(OptionsInt(
      "-checkpoint_kill_at_step",
      "Testing only: kill rank 0 (SIGKILL) in the middle of the checkpoint write of this step [-]",
      "AttachCheckpoints", kill, &kill, nullptr));
  PetscOptionsEnd();
  PetscCheck(every >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-checkpoint_every must be >= 0 steps, got %d", (int)every);
  PetscCheck(keep >= 1 && keep <= 1000, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-checkpoint_keep must be in [1, 1000], got %d", (int)keep);
  PetscCheck(file[0], comm, PETSC_ERR_ARG_WRONG, "-checkpoint_file must not be empty");
  g_kill_at_step = kill;
  if (ListingOnly()) PetscFunctionReturn(0);  // -help writes nothing
  const std::string path = file;
  // Without -checkpoint_every or -checkpoint_final a checkpoint is still written when the run
  // is stopped early (a signal, -max_wall_time: Integrator::StopRequested), so that it can go on.
  const bool planned = every > 0 || fin;
  if (planned) {
    PetscCall(
        CheckPathLength(comm, "-checkpoint_file", path + "." + std::to_string((long long)keep)));
    PetscCall(PrepareOutputFile(comm, "-checkpoint_file", path));
  }
  PetscCall(integrator.AddProcess(
      StepStage::kOutput, "checkpoint", [every, fin, path, keep](Integrator &I) -> PetscErrorCode {
        PetscFunctionBeginUser;
        bool last;
        PetscCall(IsLastStep(I, &last));
        const PetscInt step = I.StepNumber();
        if ((every > 0 && step % every == 0) || (fin && last) || I.StopRequested()) {
          const double t0 = MPI_Wtime();
          PetscCall(WriteCheckpoint(path.c_str(), I, StateKind::Checkpoint, keep));
          PetscCall(PetscPrintf(I.GetParticles().Comm(),
                                "# checkpoint: step %d, t = %.9e s -> %s (%.3f s)\n", (int)step,
                                (double)I.Time(), path.c_str(), MPI_Wtime() - t0));
          I.NoteOutputWall(MPI_Wtime() - t0);
          PetscCall(I.RunCheckpointListeners());
        }
        PetscFunctionReturn(0);
      }));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
