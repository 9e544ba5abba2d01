// SPDX-License-Identifier: BSD-2-Clause
// Particle snapshots (io/snapshot.hpp), read back with the serial HDF5 C API (not the
// writer's code): a 2D channel with -output_every 10 over 40 steps and a 3D channel with
// -output_interval (3.7 initial steps) and -output_fields. For every snapshot: the group
// set is exactly the expected steps (for the interval: the first step at or after each
// multiple, plus step 0 and the last step), time and step attributes equal the run's,
// every written field has the right shape and type and equals, bit for bit and by id, the
// swarm at that step; the XDMF file lists one grid per snapshot with the right time, and
// every DataItem names an existing dataset of the stated dimensions (the Polyvertex topology
// carries the vertex list 0..N-1, which ParaView's Xdmf3 readers need). Then the option errors.
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "check.hpp"
#include "impactsph/io/checkpoint.hpp"
#include "impactsph/io/snapshot.hpp"
#include "io_support.hpp"

using namespace impactsph;
using namespace impactsph_test;

namespace {

struct Recorded {
  std::map<PetscInt, FieldTable> tables;  // rank 0 only
  std::map<PetscInt, double> times;       // every step, every rank
};

std::string Attr(const std::string &tag, const char *name) {
  const std::string key = std::string(name) + "=\"";
  const size_t a = tag.find(key);
  if (a == std::string::npos) return "";
  const size_t b = tag.find('"', a + key.size());
  return tag.substr(a + key.size(), b - a - key.size());
}

// Minimal XDMF check: grid times, DataItem targets exist with the stated dimensions.
void CheckXdmf(const std::string &xmf, const std::string &h5_name, hid_t file,
               const std::vector<double> &times, size_t items_per_grid, const char *geometry,
               const char *label) {
  std::ifstream in(xmf);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  CheckTrue((std::string(label) + ": XDMF file exists and is a temporal collection").c_str(),
            !text.empty() && text.find("CollectionType=\"Temporal\"") != std::string::npos);
  std::vector<double> xt;
  for (size_t p = text.find("<Time "); p != std::string::npos; p = text.find("<Time ", p + 1))
    xt.push_back(
        std::strtod(Attr(text.substr(p, text.find('>', p) - p), "Value").c_str(), nullptr));
  CheckTrue((std::string(label) + ": XDMF grid times equal the snapshot times (in order)").c_str(),
            xt == times);
  size_t items = 0, good = 0, polyvertex = 0, geom = 0;
  for (size_t p = text.find("<DataItem"); p != std::string::npos;
       p = text.find("<DataItem", p + 1)) {
    const size_t gt = text.find('>', p), end = text.find("</DataItem>", gt);
    const std::string tag = text.substr(p, gt - p), body = text.substr(gt + 1, end - gt - 1);
    ++items;
    const size_t colon = body.find(':');
    if (colon == std::string::npos || body.substr(0, colon) != h5_name) continue;
    const std::string path = body.substr(colon + 1);
    const size_t slash = path.find('/', 1);
    if (H5Lexists(file, path.substr(0, slash).c_str(), H5P_DEFAULT) <= 0 ||
        H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0)
      continue;
    hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT), sp = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    const int nd = H5Sget_simple_extent_dims(sp, dims, nullptr);
    H5Sclose(sp);
    H5Dclose(d);
    std::string ds = std::to_string((unsigned long long)dims[0]);
    if (nd == 2) ds += " " + std::to_string((unsigned long long)dims[1]);
    if (Attr(tag, "Dimensions") == ds && Attr(tag, "Format") == "HDF") ++good;
  }
  for (size_t p = text.find("TopologyType=\"Polyvertex\""); p != std::string::npos;
       p = text.find("TopologyType=\"Polyvertex\"", p + 1))
    ++polyvertex;
  const std::string g = std::string("GeometryType=\"") + geometry + "\"";
  for (size_t p = text.find(g); p != std::string::npos; p = text.find(g, p + 1)) ++geom;
  char what[256];
  std::snprintf(
      what, sizeof what,
      "%s: XDMF has %zu DataItems (expected %zu), %zu point at existing datasets of that shape",
      label, items, items_per_grid * times.size(), good);
  CheckTrue(what, items == items_per_grid * times.size() && good == items);
  CheckTrue(
      (std::string(label) + ": one Polyvertex grid with " + geometry + " geometry per snapshot")
          .c_str(),
      polyvertex == times.size() && geom == times.size());
}

// The Polyvertex vertex list of a snapshot: PetscInt [N] holding 0..N-1.
bool ConnectivityIsRowIndex(hid_t file, const std::string &path, size_t N) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) return false;
  hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT), sp = H5Dget_space(d), ty = H5Dget_type(d);
  hsize_t dims[2] = {0, 0};
  const int nd = H5Sget_simple_extent_dims(sp, dims, nullptr);
  const bool shape = nd == 1 && dims[0] == N && H5Tget_class(ty) == H5T_INTEGER &&
                     H5Tget_size(ty) == sizeof(PetscInt);
  std::vector<long long> v(shape ? N : 0);  // read as int64 whatever the stored width
  const bool read = shape && (N == 0 || H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                                v.data()) >= 0);
  H5Tclose(ty);
  H5Sclose(sp);
  H5Dclose(d);
  for (size_t i = 0; read && i < N; ++i)
    if (v[i] != (long long)i) return false;
  return read;
}

// Reads every group of the file and compares it with the recorded swarm (rank 0).
void CheckFile(const std::string &h5, const Recorded &rec, const std::set<PetscInt> &expected_steps,
               const std::vector<std::string> &expected_fields, const Particles &particles,
               const char *label) {
  hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  CheckTrue((std::string(label) + ": HDF5 file opens").c_str(), file >= 0);
  if (file < 0) return;
  std::set<PetscInt> steps;
  for (const auto &name : H5Links(file))
    if (name.rfind("step_", 0) == 0) steps.insert(std::atoi(name.c_str() + 5));
  std::string list;
  for (auto s : steps) list += " " + std::to_string(s);
  CheckTrue((std::string(label) + ": groups are exactly the expected steps:" + list).c_str(),
            steps == expected_steps);
  std::vector<double> times;
  int bad_shape = 0, bad_values = 0, bad_attr = 0;
  for (PetscInt s : steps) {
    char group[64];
    std::snprintf(group, sizeof group, "/step_%08d", (int)s);
    FieldTable t;
    std::vector<H5Set> sets;
    std::string why;
    if (!ReadH5Group(file, group, &t, &sets, &why)) {
      CheckTrue((std::string(label) + ": read " + group + ": " + why).c_str(), false);
      continue;
    }
    auto it = rec.tables.find(s);
    if (it == rec.tables.end()) continue;  // reported by the group-set check
    const FieldTable &swarm = it->second;
    // shape and type of every expected field, and nothing else
    std::set<std::string> names;
    for (const auto &x : sets) names.insert(x.name);
    if (names != std::set<std::string>(expected_fields.begin(), expected_fields.end())) ++bad_shape;
    if (!ConnectivityIsRowIndex(file, std::string(group) + "/connectivity", swarm.id.size())) {
      ++bad_shape;
      std::printf("  %s %s/connectivity: not the PetscInt rows 0..N-1\n", label, group);
    }
    for (const auto &x : sets) {
      const FieldSpec *spec = nullptr;
      for (const auto &f : particles.Fields())
        if (f.name == x.name) spec = &f;
      const size_t want_bytes = spec && spec->type == PETSC_REAL    ? 8
                                : spec && spec->type == PETSC_INT64 ? 8
                                                                    : 4;
      const bool ok = spec && x.dims.size() == (spec->bs > 1 ? 2u : 1u) &&
                      x.dims[0] == swarm.id.size() &&
                      (spec->bs == 1 || x.dims[1] == (hsize_t)spec->bs) &&
                      x.integer == (spec->type != PETSC_REAL) && x.bytes == want_bytes;
      if (!ok) {
        ++bad_shape;
        std::printf("  %s %s/%s: bad shape or type\n", label, group, x.name.c_str());
      }
    }
    const Diff d = Compare(swarm, t, expected_fields);
    if (!(d.same_ids && d.same_fields && d.bitwise)) {
      ++bad_values;
      std::printf("  %s %s: ids %d fields %d bitwise %d (max rel %.3e in %s)\n", label, group,
                  d.same_ids, d.same_fields, d.bitwise, d.max_rel, d.worst_field.c_str());
    }
    hid_t g = H5Gopen2(file, group, H5P_DEFAULT);
    double t_attr = -1, step_attr = -1;
    H5ReadDoubleAttr(g, "time", &t_attr);
    H5ReadDoubleAttr(g, "step", &step_attr);
    H5Gclose(g);
    if (t_attr != rec.times.at(s) || step_attr != (double)s) ++bad_attr;
    times.push_back(t_attr);
  }
  CheckTrue((std::string(label) +
             ": every snapshot has exactly the expected fields with the right shape and type")
                .c_str(),
            bad_shape == 0);
  CheckTrue((std::string(label) +
             ": every field of every snapshot equals the swarm at that step, bitwise by id")
                .c_str(),
            bad_values == 0);
  CheckTrue((std::string(label) + ": time and step attributes equal the run's (exactly)").c_str(),
            bad_attr == 0);
  const std::string xmf = h5.substr(0, h5.size() - 3) + ".xmf";
  const std::string h5_name = h5.substr(h5.rfind('/') + 1);
  CheckXdmf(xmf, h5_name, file, times, expected_fields.size() + 1,
            particles.Dim() == 2 ? "XY" : "XYZ", label);
  H5Fclose(file);
}

PetscErrorCode Record(Integrator &I, Recorded *rec, bool table) {
  PetscFunctionBeginUser;
  rec->times[I.StepNumber()] = I.Time();
  if (table) PetscCall(GatherFields(I.GetParticles(), &rec->tables[I.StepNumber()]));
  PetscFunctionReturn(0);
}

long long FileSize(const std::string &path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 ? (long long)st.st_size : -1;
}

PetscErrorCode Run2D(const std::string &dir) {
  PetscFunctionBeginUser;
  const Options opts = {{"-ts_max_steps", "40"},
                        {"-output_every", "10"},
                        {"-output_dir", dir},
                        {"-output_basename", "chan2d"}};
  PetscCall(SetOptions(opts, true));
  Simulation sim;
  Channel c;
  c.dim = 2;
  PetscBool restarted;
  PetscCall(SetupChannel(PETSC_COMM_WORLD, c, &sim, &restarted));
  Recorded rec;
  PetscCall(Record(sim.integrator, &rec, true));  // step 0, written by AttachSnapshots
  std::shared_ptr<SnapshotWriter> writer;
  PetscCall(AttachSnapshots(sim.integrator, &writer));
  PetscCall(SetOptions(opts, false));
  CheckTrue("2D: -output_every enables the snapshot writer", writer != nullptr);
  if (!writer) PetscFunctionReturn(0);
  sim.integrator.AddPostStepHook(
      [&rec](Integrator &I) { return Record(I, &rec, I.StepNumber() % 10 == 0); });
  PetscCall(sim.integrator.Solve());
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscInt N;
  PetscCall(sim.particles.GlobalSize(&N));
  if (rank == 0) {
    std::vector<std::string> all;
    for (const auto &f : sim.particles.Fields()) all.push_back(f.name);
    CheckFile(writer->H5Path(), rec, {0, 10, 20, 30, 40}, all, sim.particles, "2D every 10");
    std::printf("# 2D: %d particles, %d snapshots, %s = %lld bytes, %.3f s writing (rank 0)\n",
                (int)N, (int)writer->Written(), writer->H5Path().c_str(),
                FileSize(writer->H5Path()), writer->Seconds());
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Run3D(const std::string &dir) {
  PetscFunctionBeginUser;
  const Options opts = {{"-ts_max_steps", "30"},
                        {"-output_dir", dir},
                        {"-output_basename", "chan3d"},
                        {"-output_fields", "velocity,pressure"}};
  PetscCall(SetOptions(opts, true));
  Simulation sim;
  Channel c;
  c.dim = 3;
  c.n = 8;
  PetscBool restarted;
  PetscCall(SetupChannel(PETSC_COMM_WORLD, c, &sim, &restarted));
  PetscReal dt0;
  PetscCall(TSGetTimeStep(sim.integrator.GetTS(), &dt0));
  const double interval = 3.7 * dt0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", interval);
  PetscCall(PetscOptionsSetValue(nullptr, "-output_interval", buf));
  Recorded rec;
  PetscCall(Record(sim.integrator, &rec, true));
  std::shared_ptr<SnapshotWriter> writer;
  PetscCall(AttachSnapshots(sim.integrator, &writer));
  PetscCall(PetscOptionsClearValue(nullptr, "-output_interval"));
  PetscCall(SetOptions(opts, false));
  CheckTrue("3D: -output_interval enables the snapshot writer", writer != nullptr);
  if (!writer) PetscFunctionReturn(0);
  sim.integrator.AddPostStepHook([&rec](Integrator &I) { return Record(I, &rec, true); });
  PetscCall(sim.integrator.Solve());
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (rank == 0) {
    // Expected: step 0, each step s whose interval (t_{s-1}, t_s] holds a multiple of the
    // interval, and the last step.
    std::set<PetscInt> expected = {0};
    PetscInt last = 0;
    for (const auto &kv : rec.times) {
      last = std::max(last, kv.first);
      if (kv.first == 0) continue;
      const double a = rec.times.at(kv.first - 1), b = kv.second;
      if (std::floor(b / interval) > std::floor(a / interval)) expected.insert(kv.first);
    }
    expected.insert(last);
    std::printf("# 3D: interval %.6e s = 3.7 dt0, %d steps, %zu snapshots expected\n", interval,
                (int)last, expected.size());
    CheckFile(writer->H5Path(), rec, expected,
              {field::kPosition, field::kVelocity, field::kPressure, field::kId}, sim.particles,
              "3D interval + -output_fields");
    PetscInt N;
    PetscCall(sim.particles.GlobalSize(&N));
    std::printf("# 3D: %d particles, %d snapshots, %lld bytes, %.3f s writing (rank 0)\n", (int)N,
                (int)writer->Written(), FileSize(writer->H5Path()), writer->Seconds());
  } else {
    PetscInt N;
    PetscCall(sim.particles.GlobalSize(&N));
  }
  PetscFunctionReturn(0);
}

// Each bad option must be an error (PETSc's return handler keeps the test alive).
PetscErrorCode OptionErrors() {
  PetscFunctionBeginUser;
  Simulation sim;
  Channel c;
  c.dim = 2;
  c.n = 8;
  PetscBool restarted;
  PetscCall(PetscOptionsSetValue(nullptr, "-ts_max_steps", "1"));
  PetscCall(SetupChannel(PETSC_COMM_WORLD, c, &sim, &restarted));
  PetscCall(PetscOptionsClearValue(nullptr, "-ts_max_steps"));
  const std::vector<Options> bad = {{{"-output_every", "-1"}},
                                    {{"-output_interval", "-1e-3"}},
                                    {{"-output_interval", "1e-3"}, {"-output_every", "5"}},
                                    {{"-output_every", "5"}, {"-output_fields", "velocity,bogus"}},
                                    {{"-output_every", "5"}, {"-output_basename", "a/b"}},
                                    {{"-checkpoint_every", "-2"}},
                                    {{"-restart", "no-such-checkpoint.h5"}}};
  for (const auto &opts : bad) {
    PetscCall(SetOptions(opts, true));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
    PetscErrorCode ierr;
    if (opts[0].first == "-checkpoint_every")
      ierr = AttachCheckpoints(sim.integrator);
    else if (opts[0].first == "-restart")
      ierr = RestartIfRequested(sim, nullptr);
    else {
      SnapshotOptions o;
      ierr = o.SetFromOptions(PETSC_COMM_WORLD, sim.particles);
    }
    PetscCall(PetscPopErrorHandler());
    PetscCall(SetOptions(opts, false));
    std::string what = "option error:";
    for (const auto &o : opts) what += " " + o.first + " " + o.second;
    CheckTrue(what.c_str(), ierr != 0);
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, "io snapshot test"));
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  const std::string dir = "io_snapshots_np" + std::to_string(size);
  PetscCall(Run2D(dir));
  PetscCall(Run3D(dir));
  PetscCall(OptionErrors());
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
