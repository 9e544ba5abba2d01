// SPDX-License-Identifier: BSD-2-Clause
// Checkpoint / restart (io/checkpoint.hpp) on the 2D and 3D channels of io_support.hpp,
// run as a 2-rank job whose 1-rank runs use a sub-communicator of world rank 0.
// N steps uninterrupted (A2 on 2 ranks, A1 on 1 rank) against runs interrupted after a
// checkpoint and restarted to step N:
//   I2: 2 ranks to 3N/4 with -checkpoint_every N/2 (the crash after the checkpoint) and
//       snapshots every N/2 (so at 0, N/2 and the last step 3N/4), then R22: restart on 2
//       ranks (snapshots appended: the group 3N/4 must be pruned, N added), R22s: the same
//       with the local particle order shuffled after loading, R21: restart on 1 rank;
//   I1: 1 rank to N/2 with -checkpoint_final, then R12: restart on 2 ranks.
// Asserted: the checkpoint at N/2 holds A2's state of step N/2 bit for bit (read back with
// the HDF5 C API against A2's snapshot of that step) with its time and step; R22 and R22s
// end bitwise equal to A2 in every field, time, step, dt, next id and MassBookkeeping (2D:
// set to non-trivial values at the start; 3D: empty per-phase counts); R22's snapshot file
// equals A2's (steps 0, N/2, N) group by group, bitwise; and R21, R12 and A1 equal A2
// bitwise too: the sums are decomposition-independent by construction (tests/parallel
// checks the same), so a restart on another rank count needs no round-off tolerance. The
// largest relative difference is printed with every comparison. Preconditions asserted:
// particles do migrate during the runs, and the shuffled restart has another local order.
#include <sys/stat.h>

#include <cstdio>
#include <map>
#include <set>

#include "check.hpp"
#include "impactsph/io/checkpoint.hpp"
#include "io_support.hpp"

using namespace impactsph;
using namespace impactsph_test;

namespace {

struct Outcome {
  FieldTable table;    // final state, on rank 0 of the run's communicator
  FieldTable initial;  // state after set-up (fresh runs)
  FieldTable at_half;  // fresh runs: the swarm after step N/2; restarts: right after Prepare
  double t = 0, dt = 0;
  PetscInt step = 0;
  long long next_id = 0, removed = 0;
  double removed_mass = 0;
  std::vector<long long> removed_per_phase, added_per_phase;
  double seconds = 0;
  std::vector<GlobalId>
      local_ids_at_half;  // world rank 0's local order at step N/2 (or at the restart)
};

PetscErrorCode RunOnce(MPI_Comm comm, const Channel &c, const Options &opts, PetscInt half,
                       Outcome *out) {
  PetscFunctionBeginUser;
  if (comm == MPI_COMM_NULL) PetscFunctionReturn(0);
  PetscCall(SetOptions(opts, true));
  const double t0 = MPI_Wtime();
  Simulation sim;
  PetscBool restarted;
  PetscCall(SetupChannel(comm, c, &sim, &restarted));
  PetscCall(AttachOutput(sim));
  PetscCall(SetOptions(opts, false));
  if (!restarted) PetscCall(GatherFields(sim.particles, &out->initial));
  if (!restarted && c.dim == 2) {
    // 2D: bookkeeping as an open boundary or an inlet would leave it (the channel has
    // neither), which a restart must carry over; 3D keeps it empty (zero-length datasets).
    MassBookkeeping &b = sim.integrator.Book();
    b.removed_count = 2;
    b.removed_mass = 1.25e-9;
    b.removed_per_phase = {2};
    b.added_per_phase = {7, 11};
  }
  auto local_ids = [out](Integrator &I) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscInt n;
    GlobalId *id;
    PetscCall(I.GetParticles().LocalSize(&n));
    PetscCall(I.GetParticles().GetField(field::kId, &id));
    out->local_ids_at_half.assign(id, id + n);
    PetscCall(I.GetParticles().RestoreField(field::kId, &id));
    PetscFunctionReturn(0);
  };
  if (restarted) {
    PetscCall(local_ids(sim.integrator));
    PetscCall(GatherFields(sim.particles, &out->at_half));
  } else
    sim.integrator.AddPostStepHook([&](Integrator &I) -> PetscErrorCode {
      PetscFunctionBeginUser;
      if (I.StepNumber() == half) {
        PetscCall(local_ids(I));
        PetscCall(GatherFields(I.GetParticles(), &out->at_half));
      }
      PetscFunctionReturn(0);
    });
  PetscCall(sim.integrator.Solve());
  out->seconds = MPI_Wtime() - t0;
  out->t = sim.integrator.Time();
  out->step = sim.integrator.StepNumber();
  PetscReal dt;
  PetscCall(TSGetTimeStep(sim.integrator.GetTS(), &dt));
  out->dt = dt;
  out->next_id = sim.particles.NextId();
  out->removed = sim.integrator.Book().removed_count;
  out->removed_mass = sim.integrator.Book().removed_mass;
  out->removed_per_phase = sim.integrator.Book().removed_per_phase;
  out->added_per_phase = sim.integrator.Book().added_per_phase;
  PetscCall(GatherFields(sim.particles, &out->table));
  PetscFunctionReturn(0);
}

void CheckSame(const char *what, const Outcome &a, const Outcome &ref) {
  const Diff d = Compare(a.table, ref.table);
  const bool state =
      a.t == ref.t && a.step == ref.step && a.dt == ref.dt && a.next_id == ref.next_id &&
      a.removed == ref.removed && a.removed_mass == ref.removed_mass &&
      a.removed_per_phase == ref.removed_per_phase && a.added_per_phase == ref.added_per_phase;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: ids %s, fields %s, %s (max rel diff %.3e%s%s); t, step, dt, next id, mass "
                "bookkeeping %s",
                what, d.same_ids ? "equal" : "DIFFER", d.same_fields ? "equal" : "DIFFER",
                d.bitwise ? "bitwise equal" : "NOT bitwise", d.max_rel,
                d.worst_field.empty() ? "" : " in ", d.worst_field.c_str(),
                state ? "equal" : "DIFFER");
  CheckTrue(line, d.same_ids && d.same_fields && d.bitwise && state);
}

// Every snapshot group of file a equals file b's, bitwise by id (rank 0).
void CheckSnapshotFiles(const std::string &a, const std::string &b, const char *label) {
  hid_t fa = H5Fopen(a.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
        fb = H5Fopen(b.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  CheckTrue((std::string(label) + ": both snapshot files open").c_str(), fa >= 0 && fb >= 0);
  if (fa < 0 || fb < 0) return;
  const auto ga = H5Links(fa), gb = H5Links(fb);
  std::string list;
  for (const auto &g : ga) list += " " + g.substr(5);
  CheckTrue((std::string(label) + ": same snapshot groups:" + list).c_str(),
            ga == gb && !ga.empty());
  int bad = 0;
  for (const auto &g : ga) {
    FieldTable ta, tb;
    std::vector<H5Set> sa, sb;
    std::string why;
    double t1 = -1, t2 = -2;
    if (!ReadH5Group(fa, "/" + g, &ta, &sa, &why) || !ReadH5Group(fb, "/" + g, &tb, &sb, &why)) {
      ++bad;
      continue;
    }
    hid_t x = H5Gopen2(fa, g.c_str(), H5P_DEFAULT), y = H5Gopen2(fb, g.c_str(), H5P_DEFAULT);
    H5ReadDoubleAttr(x, "time", &t1);
    H5ReadDoubleAttr(y, "time", &t2);
    H5Gclose(x);
    H5Gclose(y);
    const Diff d = Compare(ta, tb);
    if (!(d.bitwise && d.same_fields && ta.names.size() == tb.names.size() && t1 == t2)) ++bad;
  }
  CheckTrue((std::string(label) + ": every snapshot bitwise equal by id, with equal times").c_str(),
            bad == 0);
  H5Fclose(fa);
  H5Fclose(fb);
}

// The checkpoint's particles equal A2's snapshot of the same step (rank 0).
void CheckCheckpointContent(const std::string &ckpt, const std::string &snap, PetscInt step,
                            const char *label) {
  hid_t fc = H5Fopen(ckpt.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
        fs = H5Fopen(snap.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  CheckTrue((std::string(label) + ": checkpoint and snapshot files open").c_str(),
            fc >= 0 && fs >= 0);
  if (fc < 0 || fs < 0) return;
  FieldTable tc, ts;
  std::vector<H5Set> sc, ss;
  std::string why;
  char group[64];
  std::snprintf(group, sizeof group, "/step_%08d", (int)step);
  const bool ok =
      ReadH5Group(fc, "/particles", &tc, &sc, &why) && ReadH5Group(fs, group, &ts, &ss, &why);
  CheckTrue(
      (std::string(label) + ": read /particles and " + group + (ok ? "" : ": " + why)).c_str(), ok);
  if (ok) {
    const Diff d = Compare(tc, ts);
    CheckTrue((std::string(label) + ": checkpoint particles equal the uninterrupted run's state at "
                                    "that step, bitwise, all fields")
                  .c_str(),
              d.bitwise && d.same_fields && tc.names.size() == ts.names.size());
    double tck = -1, tsn = -2, sck = -1;
    hid_t g = H5Gopen2(fc, "/run", H5P_DEFAULT), h = H5Gopen2(fs, group, H5P_DEFAULT);
    H5ReadDoubleAttr(g, "time", &tck);
    H5ReadDoubleAttr(g, "step", &sck);
    H5ReadDoubleAttr(h, "time", &tsn);
    H5Gclose(g);
    H5Gclose(h);
    CheckTrue(
        (std::string(label) + ": checkpoint time and step equal the run's at that step").c_str(),
        tck == tsn && sck == (double)step);
  }
  H5Fclose(fc);
  H5Fclose(fs);
}

PetscErrorCode RunCase(int dim, PetscInt N) {
  PetscFunctionBeginUser;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  MPI_Comm one;
  PetscCallMPI(MPI_Comm_split(PETSC_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &one));
  Channel c;
  c.dim = dim;
  c.n = dim == 2 ? 16 : 8;
  const std::string tag = std::to_string(dim) + "d", dir = "io_restart_" + tag;
  const std::string ck2 = dir + "/ckpt_np2.h5", ck1 = dir + "/ckpt_np1.h5";
  const std::string sN = std::to_string(N), sHalf = std::to_string(N / 2),
                    s3q = std::to_string(3 * N / 4);
  auto snap = [&](const std::string &name) -> Options {
    return {{"-output_every", sHalf}, {"-output_dir", dir}, {"-output_basename", name}};
  };
  auto join = [](Options a, const Options &b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  // 2D: a ramped start (-ts_dt 1e-4 growing by at most 10% per step, -ts_adapt_clip), so
  // dt is history-dependent and a restart must restore it; 3D: the plain eq. (10) step.
  const Options ramp =
      dim == 2 ? Options{{"-ts_dt", "1e-4"}, {"-ts_adapt_clip", "0.1,1.1"}} : Options{};
  PetscCall(SetOptions(ramp, true));
  Outcome A2, A1, I2, R22, R22s, R21, I1, R12;
  PetscCall(RunOnce(PETSC_COMM_WORLD, c, join({{"-ts_max_steps", sN}}, snap("A2")), N / 2, &A2));
  PetscCall(RunOnce(one, c, {{"-ts_max_steps", sN}}, N / 2, &A1));
  PetscCall(RunOnce(
      PETSC_COMM_WORLD, c,
      join({{"-ts_max_steps", s3q}, {"-checkpoint_every", sHalf}, {"-checkpoint_file", ck2}},
           snap("R22")),
      N / 2, &I2));
  PetscCall(RunOnce(PETSC_COMM_WORLD, c,
                    join({{"-ts_max_steps", sN}, {"-restart", ck2}}, snap("R22")), N / 2, &R22));
  Channel cs = c;
  cs.shuffle_after_restart = true;
  PetscCall(
      RunOnce(PETSC_COMM_WORLD, cs, {{"-ts_max_steps", sN}, {"-restart", ck2}}, N / 2, &R22s));
  PetscCall(RunOnce(one, c, {{"-ts_max_steps", sN}, {"-restart", ck2}}, N / 2, &R21));
  PetscCall(RunOnce(
      one, c, {{"-ts_max_steps", sHalf}, {"-checkpoint_final", ""}, {"-checkpoint_file", ck1}},
      N / 2, &I1));
  PetscCall(RunOnce(PETSC_COMM_WORLD, c, {{"-ts_max_steps", sN}, {"-restart", ck1}}, N / 2, &R12));
  PetscCall(SetOptions(ramp, false));
  if (one != MPI_COMM_NULL) PetscCallMPI(MPI_Comm_free(&one));
  // The local order after a restart differs from the uninterrupted run's (gathered on rank 0).
  if (rank == 0) {
    const std::string label =
        tag + " (" + std::to_string(A2.table.id.size()) + " particles, " + sN + " steps)";
    std::printf(
        "# %s: A2 %.2f s, A1 %.2f s, I2 %.2f s, R22 %.2f s, R21 %.2f s, I1 %.2f s, R12 %.2f s; "
        "t_end = %.9e s, dt_end = %.6e s\n",
        label.c_str(), A2.seconds, A1.seconds, I2.seconds, R22.seconds, R21.seconds, I1.seconds,
        R12.seconds, A2.t, A2.dt);
    long long moved = 0;
    if (A2.initial.id == A2.table.id)
      for (size_t k = 0; k < A2.table.rank.size(); ++k)
        moved += A2.initial.rank[k] != A2.table.rank[k];
    std::printf("# %s: %lld particles changed rank during A2\n", tag.c_str(), moved);
    CheckTrue(
        (tag + ": particles migrated between ranks during the uninterrupted 2-rank run").c_str(),
        moved > 0);
    size_t differ = 0;
    const auto &a = A2.local_ids_at_half, &b = R22.local_ids_at_half, &s = R22s.local_ids_at_half;
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) differ += a[k] != b[k];
    size_t differ_s = 0;
    for (size_t k = 0; k < std::min(a.size(), s.size()); ++k) differ_s += a[k] != s[k];
    std::printf(
        "# %s: rank 0 local order at step %s vs after restart: %zu of %zu positions differ "
        "(shuffled: %zu)\n",
        tag.c_str(), sHalf.c_str(), differ, a.size(), differ_s);
    CheckTrue((tag + ": the shuffled restart really has another local particle order").c_str(),
              differ_s > a.size() / 2);
    CheckTrue((tag + ": interrupted run I2 stopped at 3N/4 and I1 at N/2").c_str(),
              I2.step == 3 * N / 4 && I1.step == N / 2);
    CheckCheckpointContent(ck2, dir + "/A2.h5", N / 2, (tag + " checkpoint from 2 ranks").c_str());
    CheckCheckpointContent(ck1, dir + "/A2.h5", N / 2,
                           (tag + " checkpoint from 1 rank (vs 2-rank snapshot)").c_str());
    for (const auto &r :
         {std::make_pair("R22", &R22), std::make_pair("R21", &R21), std::make_pair("R12", &R12)}) {
      const Diff d = Compare(r.second->at_half, A2.at_half);
      CheckTrue((tag + " " + r.first +
                 ": every field right after the restart (volume, density, pressure, ... included) "
                 "equals A2's after step " +
                 sHalf + ", bitwise")
                    .c_str(),
                d.same_ids && d.same_fields && d.bitwise && !A2.at_half.id.empty());
    }
    CheckSame((tag + " R22 (restart 2 -> 2 ranks) vs A2").c_str(), R22, A2);
    CheckSame((tag + " R22s (restart 2 -> 2 ranks, shuffled order) vs A2").c_str(), R22s, A2);
    CheckSame((tag + " A1 (uninterrupted 1 rank) vs A2").c_str(), A1, A2);
    CheckSame((tag + " R21 (restart 2 -> 1 rank) vs A2").c_str(), R21, A2);
    CheckSame((tag + " R12 (restart 1 -> 2 ranks) vs A2").c_str(), R12, A2);
    CheckSnapshotFiles(dir + "/A2.h5", dir + "/R22.h5",
                       (tag + " snapshots of A2 vs interrupted + restarted R22").c_str());
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, "io restart test"));
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  if (size != 2) {
    PetscCall(
        PetscPrintf(PETSC_COMM_WORLD,
                    "test_restart runs on exactly 2 ranks (1-rank parts on a sub-communicator)\n"));
    PetscCall(PetscFinalize());
    return 1;
  }
  PetscCall(RunCase(2, 32));
  PetscCall(RunCase(3, 16));
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
