// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/io/snapshot.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "impactsph/core/options.hpp"
#include "impactsph/io/particle_h5.hpp"
#include "impactsph/io/paths.hpp"

namespace impactsph {

namespace {

constexpr const char *kStepPrefix = "step_";
constexpr const char *kConnectivity = "connectivity";  // 0..N-1 per step: the XDMF vertex list
constexpr const char *kPhaseNames =
    "phase_names";  // group attribute: the -phases list, phase index order

std::string StepGroup(PetscInt step) {
  char g[64];
  std::snprintf(g, sizeof g, "/%s%08d", kStepPrefix, (int)step);
  return g;
}

// Runs a rank-0-only task and makes its failure an error on every rank.
template <typename F>
PetscErrorCode OnRankZero(MPI_Comm comm, const char *what, F &&task) {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  int status = 0;
  if (rank == 0) status = (int)task();
  PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  PetscCheck(status == 0, comm, PETSC_ERR_FILE_WRITE, "%s failed (error %d on rank 0)", what,
             status);
  PetscFunctionReturn(0);
}

struct H5Dataset {
  std::string name;
  std::vector<hsize_t> dims;
  bool integer = false;
  size_t bytes = 8;
  std::string units;
};

std::vector<std::string> LinkNames(hid_t group) {
  std::vector<std::string> names;
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) return names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char buf[256];
    if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, sizeof buf,
                           H5P_DEFAULT) < 0)
      continue;
    names.emplace_back(buf);
  }
  return names;
}

std::string ReadStringAttribute(hid_t obj, const char *name) {
  std::string s;
  if (H5Aexists(obj, name) <= 0) return s;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT), t = H5Aget_type(a);
  if (a >= 0 && t >= 0 && H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) == 0) {
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    if (H5Aread(a, t, buf.data()) >= 0) s = buf.data();
  }
  if (t >= 0) H5Tclose(t);
  if (a >= 0) H5Aclose(a);
  return s;
}

bool ReadRealAttribute(hid_t obj, const char *name, double *v) {
  if (H5Aexists(obj, name) <= 0) return false;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const bool ok = a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, v) >= 0;
  if (a >= 0) H5Aclose(a);
  return ok;
}

std::string DimsText(const std::vector<hsize_t> &d) {
  std::string s;
  for (size_t k = 0; k < d.size(); ++k)
    s += (k ? " " : "") + std::to_string((unsigned long long)d[k]);
  return s;
}

// Rank 0: deletes the step groups later than last_step (a restarted run rewrites them).
int PruneLaterSteps(const std::string &h5, PetscInt last_step) {
  hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return 1;
  int status = 0;
  for (const auto &name : LinkNames(f)) {
    if (name.compare(0, std::strlen(kStepPrefix), kStepPrefix) != 0) continue;
    const long step = std::strtol(name.c_str() + std::strlen(kStepPrefix), nullptr, 10);
    if (step > last_step && H5Ldelete(f, name.c_str(), H5P_DEFAULT) < 0) status = 2;
  }
  if (H5Fclose(f) < 0) status = 3;
  return status;
}

}  // namespace

// (About 90 lines: writes one XML document from top to bottom.)
// The 1- and 2-dimensional datasets of a step's group, with their shapes, types and units.
static std::vector<H5Dataset> StepDatasets(hid_t g) {
  std::vector<H5Dataset> sets;
  for (const auto &dname : LinkNames(g)) {
    hid_t d = H5Dopen2(g, dname.c_str(), H5P_DEFAULT);
    if (d < 0) continue;
    H5Dataset ds;
    ds.name = dname;
    hid_t sp = H5Dget_space(d), ty = H5Dget_type(d);
    const int nd = H5Sget_simple_extent_ndims(sp);
    ds.dims.resize(nd > 0 ? nd : 0);
    if (nd > 0) H5Sget_simple_extent_dims(sp, ds.dims.data(), nullptr);
    ds.integer = H5Tget_class(ty) == H5T_INTEGER;
    ds.bytes = H5Tget_size(ty);
    ds.units = ReadStringAttribute(d, "units");
    H5Tclose(ty);
    H5Sclose(sp);
    H5Dclose(d);
    if (nd >= 1 && nd <= 2) sets.push_back(ds);
  }
  return sets;
}

// The XDMF file's comment naming every field with its units, and the phases' names.
static std::string XdmfHeader(hid_t f, const std::string &gname, const std::vector<H5Dataset> &sets,
                              const H5Dataset *conn) {
  std::ostringstream o;
  o << "  <!-- impactsph particle snapshots; fields [units]:";
  for (const auto &s : sets)
    if (&s != conn) o << " " << s.name << " [" << (s.units.empty() ? "-" : s.units) << "]";
  hid_t g2 = H5Gopen2(f, gname.c_str(), H5P_DEFAULT);
  const std::string phases = g2 >= 0 ? ReadStringAttribute(g2, kPhaseNames) : std::string();
  if (g2 >= 0) H5Gclose(g2);
  if (!phases.empty()) o << "; phase 0, 1, ...: " << phases;
  o << " -->\n";
  return o.str();
}

// One step's Grid: its time, the particles as a Polyvertex with explicit connectivity, the
// positions and every per-particle dataset as an attribute.
static std::string XdmfGrid(const std::string &h5_name, const std::string &gname, double t,
                            const std::vector<H5Dataset> &sets, const H5Dataset *pos,
                            const H5Dataset *conn) {
  const unsigned long long N = pos->dims[0];
  const int dim = pos->dims.size() == 2 ? (int)pos->dims[1] : 1;
  std::ostringstream o;
  auto item = [&](const H5Dataset &s) {
    std::ostringstream di;
    di << "<DataItem Dimensions=\"" << DimsText(s.dims) << "\" NumberType=\""
       << (s.integer ? "Int" : "Float") << "\" Precision=\"" << s.bytes << "\" Format=\"HDF\">"
       << h5_name << ":/" << gname << "/" << s.name << "</DataItem>";
    return di.str();
  };
  char tbuf[64];
  std::snprintf(tbuf, sizeof tbuf, "%.17g", t);
  o << "      <Grid Name=\"" << gname << "\" GridType=\"Uniform\">\n"
    << "        <Time Value=\"" << tbuf << "\"/>\n"
    << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << N
    << "\" NodesPerElement=\"1\"";
  // ParaView's Xdmf3 readers make no cells from a Polyvertex without connectivity
  // (the Xdmf2 reader does): the explicit vertex list makes both show the particles.
  if (conn && conn->dims[0] == N)
    o << ">\n          " << item(*conn) << "\n        </Topology>\n";
  else
    o << "/>\n";
  o << "        <Geometry GeometryType=\"" << (dim == 2 ? "XY" : "XYZ") << "\">\n"
    << "          " << item(*pos) << "\n"
    << "        </Geometry>\n";
  for (const auto &s : sets) {
    if (&s == pos || &s == conn || s.dims[0] != N) continue;
    const unsigned long long cols = s.dims.size() == 2 ? s.dims[1] : 1;
    const char *type = cols == 1 ? "Scalar" : cols == (unsigned long long)dim ? "Vector" : "Matrix";
    o << "        <Attribute Name=\"" << s.name << "\" AttributeType=\"" << type
      << "\" Center=\"Node\">\n"
      << "          " << item(s) << "\n"
      << "        </Attribute>\n";
  }
  o << "      </Grid>\n";
  return o.str();
}

PetscErrorCode WriteXdmf(const std::string &h5_path, const std::string &h5_name,
                         const std::string &xmf_path) {
  PetscFunctionBeginUser;
  hid_t f = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  PetscCheck(f >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s to index it for XDMF",
             h5_path.c_str());
  std::ostringstream grids, header;
  bool have_header = false;
  for (const auto &gname : LinkNames(f)) {
    if (gname.compare(0, std::strlen(kStepPrefix), kStepPrefix) != 0) continue;
    hid_t g = H5Gopen2(f, gname.c_str(), H5P_DEFAULT);
    if (g < 0) continue;
    double t = 0;
    ReadRealAttribute(g, "time", &t);
    const std::vector<H5Dataset> sets = StepDatasets(g);
    H5Gclose(g);
    const H5Dataset *pos = nullptr, *conn = nullptr;
    for (const auto &s : sets) {
      if (s.name == field::kPosition) pos = &s;
      if (s.name == kConnectivity) conn = &s;
    }
    if (!pos) continue;  // not a particle group
    if (!have_header) {
      header << XdmfHeader(f, gname, sets, conn);
      have_header = true;
    }
    grids << XdmfGrid(h5_name, gname, t, sets, pos, conn);
  }
  PetscCheck(H5Fclose(f) >= 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "H5Fclose(%s) failed",
             h5_path.c_str());
  // Write to a temporary name and rename, so a reader never sees a half-written file.
  const std::string tmp = xmf_path + ".tmp";
  FILE *fp = std::fopen(tmp.c_str(), "w");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write %s", tmp.c_str());
  std::fprintf(
      fp,
      "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n");
  std::fprintf(fp, "%s", header.str().c_str());
  std::fprintf(fp,
               "  <Domain>\n    <Grid Name=\"particles\" GridType=\"Collection\" "
               "CollectionType=\"Temporal\">\n");
  std::fprintf(fp, "%s", grids.str().c_str());
  std::fprintf(fp, "    </Grid>\n  </Domain>\n</Xdmf>\n");
  PetscCheck(std::fclose(fp) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "error writing %s",
             tmp.c_str());
  PetscCheck(std::rename(tmp.c_str(), xmf_path.c_str()) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
             "cannot rename %s to %s", tmp.c_str(), xmf_path.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotOptions::SetFromOptions(MPI_Comm comm, const Particles &particles) {
  PetscFunctionBeginUser;
  char dirbuf[PETSC_MAX_PATH_LEN], basebuf[PETSC_MAX_PATH_LEN], fieldbuf[4096] = "";
  PetscCall(PetscStrncpy(dirbuf, dir.c_str(), sizeof dirbuf));
  PetscCall(PetscStrncpy(basebuf, basename.c_str(), sizeof basebuf));
  std::string all;
  for (const auto &f : particles.Fields()) all += (all.empty() ? "" : ",") + f.name;
  const std::string fields_help =
      "Comma-separated fields to write (position and id always), from: " + all;
  PetscBool fin = final ? PETSC_TRUE : PETSC_FALSE, fields_set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Particle snapshots (HDF5 + XDMF)", "impactsph");
  PetscCall(OptionsReal("-output_interval",
                        "Simulated time between particle snapshots [s] (0: off)", "AttachSnapshots",
                        interval, &interval, nullptr));
  PetscCall(OptionsInt("-output_every", "Steps between particle snapshots [-] (0: off)",
                       "AttachSnapshots", every, &every, nullptr));
  PetscCall(OptionsString("-output_dir", "Directory of the snapshot files (created if missing)",
                          "AttachSnapshots", dirbuf, dirbuf, sizeof dirbuf, nullptr));
  PetscCall(OptionsString("-output_basename",
                          "Snapshot file name without extension: <dir>/<basename>.h5 and .xmf",
                          "AttachSnapshots", basebuf, basebuf, sizeof basebuf, nullptr));
  PetscCall(OptionsList("-output_fields", fields_help.c_str(), "AttachSnapshots", fieldbuf,
                        fieldbuf, sizeof fieldbuf, &fields_set));
  PetscCall(OptionsBool("-output_final", "Also write a snapshot of the last step",
                        "AttachSnapshots", fin, &fin, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(interval) && interval >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-output_interval must be >= 0 s, got %g", (double)interval);
  PetscCheck(every >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-output_every must be >= 0 steps, got %d",
             (int)every);
  PetscCheck(!(interval > 0 && every > 0), comm, PETSC_ERR_ARG_INCOMP,
             "give -output_interval or -output_every, not both");
  PetscCheck(basebuf[0] && !std::strchr(basebuf, '/'), comm, PETSC_ERR_ARG_WRONG,
             "-output_basename must be a non-empty file name without '/', got '%s' (use "
             "-output_dir for the directory)",
             basebuf);
  PetscCheck(dirbuf[0], comm, PETSC_ERR_ARG_WRONG, "-output_dir must not be empty");
  dir = dirbuf;
  basename = basebuf;
  PetscCall(CheckPathLength(comm, "-output_dir, -output_basename", dir + "/" + basename + ".h5"));
  final = fin == PETSC_TRUE;
  fields.clear();
  if (fields_set && fieldbuf[0]) {
    std::stringstream ss(fieldbuf);
    std::string name;
    while (std::getline(ss, name, ',')) {
      if (name.empty()) continue;
      bool known = false;
      for (const auto &f : particles.Fields()) known = known || f.name == name;
      PetscCheck(known, comm, PETSC_ERR_ARG_WRONG,
                 "-output_fields: unknown field '%s'; allowed: %s", name.c_str(), all.c_str());
      fields.push_back(name);
    }
    // position is the XDMF geometry; id is needed to follow particles between snapshots
    for (const char *required : {field::kId, field::kPosition})
      if (std::find(fields.begin(), fields.end(), required) == fields.end())
        fields.insert(fields.begin(), required);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotWriter::Setup(const SnapshotOptions &opt, const Particles &particles,
                                     PetscInt first_step, Real first_time) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  opt_ = opt;
  particles_ = &particles;
  h5_name_ = opt.basename + ".h5";
  h5_ = opt.dir + "/" + h5_name_;
  xmf_ = opt.dir + "/" + opt.basename + ".xmf";
  PetscCall(PrepareOutputDir(comm, "-output_dir", opt_.dir));
  PetscCall(ClaimOutputFile(comm, "-output_dir, -output_basename", h5_));
  PetscCall(ClaimOutputFile(comm, "-output_dir, -output_basename", xmf_));
  file_exists_ = false;
  if (first_step > 0) {  // restart: keep the earlier snapshots, drop the later ones
    PetscBool exists = PETSC_FALSE;
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(comm, &rank));
    if (rank == 0) PetscCall(PetscTestFile(h5_.c_str(), 'r', &exists));
    PetscCallMPI(MPI_Bcast(&exists, 1, MPIU_BOOL, 0, comm));
    file_exists_ = exists == PETSC_TRUE;
    if (file_exists_) {
      PetscCall(OnRankZero(comm, "removing snapshots later than the restart step",
                           [&]() { return PruneLaterSteps(h5_, first_step); }));
      PetscCall(OnRankZero(comm, "writing the XDMF file",
                           [&]() { return WriteXdmf(h5_, h5_name_, xmf_); }));
    }
  }
  last_step_ = first_step > 0 ? first_step : -1;
  next_time_ = opt_.interval > 0 && first_step > 0
                   ? (std::floor(first_time / opt_.interval + 1e-9) + 1) * opt_.interval
                   : 0;
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotWriter::Write(PetscInt step, Real t, Real dt) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles_->Comm();
  const double t0 = MPI_Wtime();
  const IOEvents *ev;
  PetscCall(GetIOEvents(&ev));
  PetscCall(PetscLogEventBegin(ev->snapshot, 0, 0, 0, 0));
  PetscViewer viewer;
  PetscCall(OpenHDF5(comm, h5_, file_exists_ ? FILE_MODE_APPEND : FILE_MODE_WRITE, &viewer));
  const std::string group = StepGroup(step);
  PetscBool has;
  PetscCall(PetscViewerHDF5HasGroup(viewer, group.c_str(), &has));
  if (has) {  // the same step written again (restart at an output step): replace it
    hid_t file;
    PetscCall(PetscViewerHDF5GetFileId(viewer, &file));
    PetscCheck(H5Ldelete(file, group.c_str(), H5P_DEFAULT) >= 0, comm, PETSC_ERR_LIB,
               "cannot replace group %s in %s", group.c_str(), h5_.c_str());
  }
  PetscCall(WriteParticleFields(viewer, group.c_str(), *particles_, opt_.fields));
  PetscCall(WriteRowIndex(viewer, (group + "/" + kConnectivity).c_str(), *particles_));
  PetscInt N;
  PetscCall(particles_->GlobalSize(&N));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group.c_str(), "time", PETSC_REAL, &t));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group.c_str(), "dt", PETSC_REAL, &dt));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group.c_str(), "step", PETSC_INT, &step));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group.c_str(), "particles", PETSC_INT, &N));
  if (!phase_names_.empty())
    PetscCall(PetscViewerHDF5WriteAttribute(viewer, group.c_str(), kPhaseNames, PETSC_STRING,
                                            phase_names_.c_str()));
  PetscCall(PetscViewerDestroy(&viewer));
  file_exists_ = true;
  PetscCall(
      OnRankZero(comm, "writing the XDMF file", [&]() { return WriteXdmf(h5_, h5_name_, xmf_); }));
  last_step_ = step;
  ++written_;
  if (opt_.interval > 0) next_time_ = (std::floor(t / opt_.interval + 1e-9) + 1) * opt_.interval;
  PetscCall(PetscLogEventEnd(ev->snapshot, 0, 0, 0, 0));
  seconds_ += MPI_Wtime() - t0;
  PetscFunctionReturn(0);
}

PetscErrorCode IsLastStep(Integrator &integrator, bool *last) {
  PetscFunctionBeginUser;
  TS ts = integrator.GetTS();
  PetscInt max_steps;
  PetscReal max_time;
  PetscCall(TSGetMaxSteps(ts, &max_steps));
  PetscCall(TSGetMaxTime(ts, &max_time));
  // TS_EXACTFINALTIME_MATCHSTEP lands on max_time up to round-off.
  *last = integrator.StepNumber() >= max_steps ||
          integrator.Time() >= max_time - 1e-12 * std::fabs(max_time);
  PetscFunctionReturn(0);
}

PetscErrorCode SnapshotWriter::MaybeWrite(Integrator &integrator) {
  PetscFunctionBeginUser;
  TS ts = integrator.GetTS();
  const PetscInt step = integrator.StepNumber();
  const Real t = integrator.Time();
  PetscReal dt;
  PetscCall(TSGetTimeStep(ts, &dt));
  bool last;
  PetscCall(IsLastStep(integrator, &last));
  bool due = opt_.every > 0 && step % opt_.every == 0;
  due = due || (opt_.interval > 0 && t >= next_time_ - 1e-9 * opt_.interval);
  due = due || (opt_.final && last);
  if (due && step != last_step_) PetscCall(Write(step, t, dt));
  PetscFunctionReturn(0);
}

PetscErrorCode AttachSnapshots(Integrator &integrator, std::shared_ptr<SnapshotWriter> *out) {
  PetscFunctionBeginUser;
  Particles &particles = integrator.GetParticles();
  MPI_Comm comm = particles.Comm();
  SnapshotOptions opt;
  PetscCall(opt.SetFromOptions(comm, particles));
  if (out) out->reset();
  if (!opt.Enabled() || ListingOnly()) PetscFunctionReturn(0);  // -help writes nothing
  auto writer = std::make_shared<SnapshotWriter>();
  const PetscInt step0 = integrator.StepNumber();
  PetscCall(writer->Setup(opt, particles, step0, integrator.Time()));
  std::string phase_names;  // the value of phase k is the k-th name of -phases
  for (const auto &ph : integrator.GetScheme().GetMaterials().Phases())
    phase_names += (phase_names.empty() ? "" : ",") + ph.name;
  writer->SetPhaseNames(phase_names);
  std::string list;
  for (const auto &f : particles.Fields()) {
    bool wanted = opt.fields.empty();
    for (const auto &w : opt.fields) wanted = wanted || w == f.name;
    if (wanted)
      list +=
          (list.empty() ? "" : ", ") + f.name + " [" + FieldUnits(f.name, particles.Dim()) + "]";
  }
  if (opt.interval > 0)
    PetscCall(PetscPrintf(comm,
                          "# snapshots: %s (+ .xmf) every %g s of simulated time; fields: %s\n",
                          writer->H5Path().c_str(), (double)opt.interval, list.c_str()));
  else
    PetscCall(PetscPrintf(comm, "# snapshots: %s (+ .xmf) every %d steps; fields: %s\n",
                          writer->H5Path().c_str(), (int)opt.every, list.c_str()));
  if (step0 == 0) {
    PetscReal dt;
    PetscCall(TSGetTimeStep(integrator.GetTS(), &dt));
    PetscCall(writer->Write(0, integrator.Time(), dt));
  }
  PetscCall(integrator.AddProcess(
      StepStage::kOutput, "snapshots",
      [writer](Integrator &I) -> PetscErrorCode { return writer->MaybeWrite(I); }));
  if (out) *out = writer;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
