// SPDX-License-Identifier: BSD-2-Clause
// Impact diagnostics (Sections 3.2, 4.1-4.4) on hand-placed particle sets with known answers,
// no time integration: a contact disc gives D* by Methods 1 and 2 (eq. 11); a prescribed
// uniform deceleration gives F*, p* (eqs. 13, 16, 17); a smooth momentum pulse gives the
// impulse (integral of F_N* over t* = change of q_N*) and the smoothed peak; a translation
// gives L* (eq. 19); a rigidly rotating cube gives the roll rate; an approaching droplet the
// time of impact; a layered pressure field the (r, z) map. Every sample is also taken on a
// second particle distribution (other ranks, reversed order) and must agree bitwise.
#include <petscsys.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "impactsph/impact/diagnostics/impact_diagnostics.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

constexpr PetscInt kDrop = 0, kGas = 1;
const Real D0 = 2e-3, dx = 1e-4, zw = 3.7e-5, rho = 1000;

struct Part {
  Real x[3] = {0, 0, 0}, u[3] = {0, 0, 0};
  Real m = rho * dx * dx * dx, V = dx * dx * dx, p = 0;
  PetscInt phase = kDrop;
  bool contact = false;  // expected flag
};

std::string g_outdir = ".";

ImpactReference Reference(Real theta, Real U0) {
  ImpactReference r;
  r.D0 = D0;
  r.U0 = U0;
  r.theta_deg = theta;
  r.dx = dx;
  r.z_wall = zw;
  r.droplet_phase = kDrop;
  r.rho = rho;
  r.mu = 0.1;
  r.sigma = 0.07;
  r.rho_gas = 1;
  r.mu_gas = 1.8e-5;
  return r;
}

// Oblique: the tangential direction 20 deg from x in the plate plane (no axis is special).
ImpactReference ObliqueReference(Real theta, Real U0) {
  ImpactReference r = Reference(theta, U0);
  r.tangent[0] = std::cos(20 * M_PI / 180);
  r.tangent[1] = std::sin(20 * M_PI / 180);
  return r;
}

// Policy 0: particle k on rank k % size, natural order; policy 1: all on the last rank,
// reversed order. Not collective beyond the swarm's own bookkeeping.
PetscErrorCode Load(Particles &P, const std::vector<Part> &all, int policy) {
  PetscFunctionBeginUser;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(P.Comm(), &rank));
  PetscCallMPI(MPI_Comm_size(P.Comm(), &size));
  std::vector<size_t> mine;
  for (size_t k = 0; k < all.size(); ++k)
    if (policy == 0 ? (int)(k % size) == rank : rank == size - 1) mine.push_back(k);
  if (policy == 1) std::reverse(mine.begin(), mine.end());
  PetscCall(P.SetLocalSize((PetscInt)mine.size()));
  Real *x, *u, *m, *V, *p, *rhof;
  PetscInt *phase, *contact;
  GlobalId *id;
  PetscCall(P.GetField(field::kPosition, &x));
  PetscCall(P.GetField(field::kVelocity, &u));
  PetscCall(P.GetField(field::kMass, &m));
  PetscCall(P.GetField(field::kVolume, &V));
  PetscCall(P.GetField(field::kDensity, &rhof));
  PetscCall(P.GetField(field::kPressure, &p));
  PetscCall(P.GetField(field::kPhase, &phase));
  PetscCall(P.GetField(field::kId, &id));
  PetscCall(P.GetField(field::kContact, &contact));
  for (size_t a = 0; a < mine.size(); ++a) {
    const Part &q = all[mine[a]];
    for (int d = 0; d < 3; ++d) {
      x[3 * a + d] = q.x[d];
      u[3 * a + d] = q.u[d];
    }
    m[a] = q.m;
    V[a] = q.V;
    rhof[a] = q.m / q.V;
    p[a] = q.p;
    phase[a] = q.phase;
    id[a] = (GlobalId)mine[a];
    contact[a] = -7;  // must be overwritten by Sample
  }
  PetscCall(P.RestoreField(field::kContact, &contact));
  PetscCall(P.RestoreField(field::kId, &id));
  PetscCall(P.RestoreField(field::kPhase, &phase));
  PetscCall(P.RestoreField(field::kPressure, &p));
  PetscCall(P.RestoreField(field::kDensity, &rhof));
  PetscCall(P.RestoreField(field::kVolume, &V));
  PetscCall(P.RestoreField(field::kMass, &m));
  PetscCall(P.RestoreField(field::kVelocity, &u));
  PetscCall(P.RestoreField(field::kPosition, &x));
  PetscFunctionReturn(0);
}

// Every particle's contact flag equals the expected one; returns the global mismatch count.
PetscErrorCode ContactMismatches(const Particles &P, const std::vector<Part> &all, long long *bad) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscInt *contact;
  GlobalId *id;
  PetscCall(P.LocalSize(&n));
  PetscCall(P.GetField(field::kContact, &contact));
  PetscCall(P.GetField(field::kId, &id));
  long long local = 0;
  for (PetscInt i = 0; i < n; ++i)
    if (contact[i] != (all[id[i]].contact ? 1 : 0)) ++local;
  PetscCall(P.RestoreField(field::kId, &id));
  PetscCall(P.RestoreField(field::kContact, &contact));
  PetscCallMPI(MPI_Allreduce(&local, bad, 1, MPI_LONG_LONG, MPI_SUM, P.Comm()));
  PetscFunctionReturn(0);
}

// Contact disc of radius R about (cx, cy) at height zw + dx/2: rings r_m = m dx, m = 1..M
// (R = M dx), the rim with exactly one particle per 1-degree sector at the sector's centre
// angle; each particle carries its share of the annulus (r_{m-1}, r_m] times dz, so that the
// contact volume is exactly pi R^2 dz. Inner rings have an even count of about 2 pi m particles.
void AddDisc(std::vector<Part> *v, Real cx, Real cy, int M, bool half_plane = false) {
  const Real dz = dx;
  for (int mring = 1; mring <= M; ++mring) {
    const Real r = mring * dx, r0 = (mring - 1) * dx;
    const int nm =
        mring == M
            ? 360
            : 2 * std::max(3, (int)std::lround(M_PI * mring));  // even: a half plane holds half
    const Real Vp = M_PI * (r * r - r0 * r0) * dz / nm;
    for (int j = 0; j < nm; ++j) {
      const Real phi = -M_PI + (j + 0.5) * 2 * M_PI / nm;
      if (half_plane && !(phi > 0)) continue;
      Part q;
      q.x[0] = cx + r * std::cos(phi);
      q.x[1] = cy + r * std::sin(phi);
      q.x[2] = zw + 0.5 * dx;
      q.V = Vp;
      q.contact = true;
      v->push_back(q);
    }
  }
}

// Droplet particles above the contact layer (a block) and gas particles inside it.
void AddBlockAndGas(std::vector<Part> *v, Real cx, Real cy) {
  for (int i = -4; i < 4; ++i)
    for (int j = -4; j < 4; ++j)
      for (int k = 0; k < 6; ++k) {
        Part q;
        q.x[0] = cx + (i + 0.5) * dx;
        q.x[1] = cy + (j + 0.5) * dx;
        q.x[2] = zw + (1.5 + k) * dx;  // z - z_wall >= 1.5 dx: above the layer [0, dx)
        v->push_back(q);
      }
  for (int j = 0; j < 20; ++j) {  // gas in the layer: never contact
    Part q;
    q.phase = kGas;
    q.x[0] = cx + (20 + j) * dx;
    q.x[1] = cy;
    q.x[2] = zw + 0.3 * dx;
    v->push_back(q);
  }
}

// Bitwise comparison of two samples.
bool SameBits(const ImpactSample &a, const ImpactSample &b) {
  auto same = [](Real x, Real y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  bool ok = a.droplet == b.droplet && a.contact == b.contact && a.below_wall == b.below_wall &&
            a.sectors == b.sectors;
  const Real va[] = {a.mass,    a.q_N,        a.q_T,       a.z_min,         a.V_c,
                     a.S_c,     a.D_star,     a.D_star_m1, a.contact_xy[0], a.contact_xy[1],
                     a.slip,    a.omega_roll, a.x_cm[0],   a.x_cm[1],       a.x_cm[2],
                     a.u_cm[0], a.u_cm[1],    a.u_cm[2],   a.V_c3,          a.S_c3,
                     a.D_star3, a.V_c4,       a.S_c4,      a.D_star4};
  const Real vb[] = {b.mass,    b.q_N,        b.q_T,       b.z_min,         b.V_c,
                     b.S_c,     b.D_star,     b.D_star_m1, b.contact_xy[0], b.contact_xy[1],
                     b.slip,    b.omega_roll, b.x_cm[0],   b.x_cm[1],       b.x_cm[2],
                     b.u_cm[0], b.u_cm[1],    b.u_cm[2],   b.V_c3,          b.S_c3,
                     b.D_star3, b.V_c4,       b.S_c4,      b.D_star4};
  for (size_t k = 0; k < sizeof va / sizeof va[0]; ++k) ok = ok && same(va[k], vb[k]);
  return ok;
}

// Two diagnostics fed the same particles on two distributions.
struct Pair {
  Particles P0, P1;
  ImpactDiagnostics d0, d1;
  bool bitwise = true;
  explicit Pair(const ImpactReference &r) : d0(r), d1(r) {}
  PetscErrorCode Setup(const std::string &name) {
    PetscFunctionBeginUser;
    for (Particles *P : {&P0, &P1}) {
      PetscCall(P->Create(PETSC_COMM_WORLD, 3));
      PetscCall(RegisterImpactFields(*P));
      PetscCall(P->FinalizeFields());
    }
    const std::string dir = g_outdir + "/" + name;
    PetscCall(PetscOptionsSetValue(nullptr, "-diag_output_dir", dir.c_str()));
    PetscCall(d0.SetFromOptions(PETSC_COMM_WORLD));
    PetscCall(PetscOptionsSetValue(nullptr, "-diag_output_dir", (dir + "/distribution1").c_str()));
    PetscCall(d1.SetFromOptions(PETSC_COMM_WORLD));
    PetscFunctionReturn(0);
  }
  PetscErrorCode Sample(const std::vector<Part> &all, Real t, PetscInt step) {
    PetscFunctionBeginUser;
    PetscCall(Load(P0, all, 0));
    PetscCall(Load(P1, all, 1));
    PetscCall(d0.Sample(P0, t, step));
    PetscCall(d1.Sample(P1, t, step));
    bitwise = bitwise && SameBits(d0.Samples().back(), d1.Samples().back());
    PetscFunctionReturn(0);
  }
};

// Non-uniform sample times in t*: steps 0.0025 (1 + 0.6 sin(1.7 j)).
std::vector<Real> TimesStar(Real t_end) {
  std::vector<Real> ts = {0};
  for (int j = 1; ts.back() < t_end; ++j)
    ts.push_back(ts.back() + 0.0025 * (1 + 0.6 * std::sin(1.7 * j)));
  return ts;
}

Real MaxStep(const std::vector<Real> &ts) {
  Real h = 0;
  for (size_t k = 1; k < ts.size(); ++k) h = std::max(h, ts[k] - ts[k - 1]);
  return h;
}

// C2 smooth step 6x^5 - 15x^4 + 10x^3 on [0, 1] and its derivative.
Real Step(Real x) { return x <= 0 ? 0 : x >= 1 ? 1 : x * x * x * (10 - 15 * x + 6 * x * x); }
Real StepD(Real x) { return x <= 0 || x >= 1 ? 0 : 30 * x * x * (1 - x) * (1 - x); }

// ---------------------------------------------------------------------------------------------
PetscErrorCode TestDisc() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "--- contact disc: D* by Methods 1 and 2 (eq. 11)\n"));
  const Real cx = 3e-4, cy = -2e-4;
  const int M = 15;
  const Real R = M * dx;
  std::vector<Part> all;
  AddDisc(&all, cx, cy, M);
  AddBlockAndGas(&all, cx, cy);
  {
    Part q;  // a droplet particle below the wall surface, at the centre: below_wall, not contact
    q.x[0] = cx;
    q.x[1] = cy;
    q.x[2] = zw - 0.2 * dx;
    all.push_back(q);
  }
  long long ncontact = 0;
  for (const Part &q : all) ncontact += q.contact;
  Pair pr(Reference(0, 2.0));
  PetscCall(pr.Setup("disc"));
  PetscCall(pr.Sample(all, 0.0, 0));
  const ImpactSample &s = pr.d0.Samples().back();
  CheckClose("disc D* Method 2 = 2R/D0", s.D_star, 2 * R / D0, 1e-13);
  CheckClose("disc D* Method 1 = 2R/D0", s.D_star_m1, 2 * R / D0, 1e-13);
  CheckClose("disc sectors filled", s.sectors, 360, 0);
  CheckClose("disc V_c = pi R^2 dz [m^3]", s.V_c / (M_PI * R * R * dx), 1.0, 1e-13);
  // Method 3: the disc at dz/2 and the 8 x 8 block's first layer at 3 dz/2 weigh 1/2 each.
  CheckClose("disc S_c3 = (pi R^2 + 64 dx^2) / 2 [m^2]",
             s.S_c3 / (0.5 * (M_PI * R * R + 64 * dx * dx)), 1.0, 1e-13);
  // Method 4: the section at 2 dz is the block's (its layers at 3/2 and 5/2 dz weigh 1/2 each),
  // so 2 S_c3 - S(2 dz) is the disc alone: the area on the wall plane.
  CheckClose("disc S_c4 = 2 S_c3 - 64 dx^2 = pi R^2 [m^2]", s.S_c4 / (M_PI * R * R), 1.0, 1e-12);
  CheckClose("disc D* Method 4 = 2R/D0", s.D_star4, 2 * R / D0, 1e-12);
  CheckClose("disc contact particles", s.contact, (double)ncontact, 0);
  CheckClose("disc below-wall particles", s.below_wall, 1, 0);
  CheckClose("disc z_min = -0.2 dx [m]", s.z_min / dx, -0.2, 1e-12);
  CheckTrue("disc impact detected at the first sample", pr.d0.Impacted());
  CheckClose("disc contact centroid x [m]", s.contact_xy[0], cx, 1e-15);
  CheckClose("disc contact centroid y [m]", s.contact_xy[1], cy, 1e-15);
  long long bad;
  PetscCall(ContactMismatches(pr.P0, all, &bad));
  CheckClose("disc particles with a wrong contact flag", (double)bad, 0, 0);
  PetscCall(ContactMismatches(pr.P1, all, &bad));
  CheckClose("disc particles with a wrong contact flag (distribution 1)", (double)bad, 0, 0);
  CheckTrue("disc sample bitwise equal on both distributions", pr.bitwise);

  // Method 1 leaves empty sectors out of the mean: a half disc (rim in 180 sectors) keeps R.
  std::vector<Part> half;
  AddDisc(&half, cx, cy, M, true);
  ImpactReference r = Reference(0, 2.0);
  r.has_impact_point = true;
  r.impact_point[0] = cx;
  r.impact_point[1] = cy;
  Pair ph(r);
  PetscCall(ph.Setup("half_disc"));
  PetscCall(ph.Sample(half, 0.0, 0));
  const ImpactSample &h = ph.d0.Samples().back();
  CheckClose("half disc sectors filled", h.sectors, 180, 0);
  CheckClose("half disc D* Method 1 = 2R/D0 (empty sectors excluded)", h.D_star_m1, 2 * R / D0,
             1e-13);
  CheckClose("half disc D* Method 2 = 2 sqrt(R^2/2)/D0", h.D_star, 2 * R / std::sqrt(2.0) / D0,
             1e-13);
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// A lattice sphere (spacing D0/N, fixed relative to its centre) moving down through the plate
// plane at constant speed, truncated there (particles below z_wall removed). Exact contact
// diameter: D*(t*) = 2 sqrt(t* - t*^2), t* = penetration / D0; Method 3 measures the section
// dz above the plane, 2 sqrt((t* + e)(1 - t* - e)), e = dz / D0; Method 4 extrapolates to the
// plane. Over t* in [0.15, 0.85]: the largest errors, and the largest change |dD*| between
// consecutive samples dt* apart.
// With decel > 0 the sphere decelerates uniformly, F* = decel (eq. 16), penetration
// d* = t* - decel t*^2 / 2 (t* = U0 t / D0 from contact), and the pressure of eq. (17) is
// known: p* = F* D0^2 / S_c = decel / (pi (d* - d*^2)); perr* are its largest relative errors.
struct TruncatedSphereResult {
  Real err2 = 0, err3 = 0, err3_section = 0, err4 = 0, jump2 = 0, jump3 = 0, jump4 = 0;
  Real perr2 = 0, perr3 = 0, perr4 = 0;
};

PetscErrorCode TruncatedSphere(int N, Real dts, TruncatedSphereResult *res, Real decel = 0) {
  PetscFunctionBeginUser;
  const Real h = D0 / N, U0 = 2.0, e = h / D0;
  ImpactReference r = Reference(0, U0);
  r.dx = h;
  r.has_impact_point = true;  // the sphere's axis
  Pair pr(r);
  PetscCall(pr.Setup("truncated_sphere_" + std::to_string(N)));
  std::vector<std::array<Real, 3>> rel;  // lattice points inside the sphere, relative to its centre
  for (int i = -N; i < N; ++i)
    for (int j = -N; j < N; ++j)
      for (int k = -N; k < N; ++k) {
        const Real p[3] = {(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h};
        if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < 0.25 * D0 * D0)
          rel.push_back({p[0], p[1], p[2]});
      }
  Real prev2 = NAN, prev3 = NAN, prev4 = NAN;
  const int nsteps = (int)std::lround(0.7 / dts);
  std::vector<Real> pen;  // d* per sample
  PetscCall(PetscOptionsSetValue(nullptr, "-diag_smooth_window",
                                 "0.02"));  // the derivative of a linear q* is exact under it
  for (int step = 0; step <= nsteps; ++step) {
    // d* from 0.15 to 0.85 in steps dts; under deceleration the time t* of that penetration
    const Real ts = 0.15 + step * dts, zc = zw + 0.5 * D0 - ts * D0;
    const Real tt = decel > 0 ? (1 - std::sqrt(1 - 2 * decel * ts)) / decel : ts;
    pen.push_back(ts);
    std::vector<Part> all;
    for (const auto &q : rel) {
      if (zc + q[2] < zw) continue;  // truncated at the plate plane
      Part p;
      p.x[0] = q[0];
      p.x[1] = q[1];
      p.x[2] = zc + q[2];
      p.u[2] = -U0 * (1 - decel * tt);
      p.m = rho * h * h * h;
      p.V = h * h * h;
      all.push_back(p);
    }
    PetscCall(pr.Sample(all, tt * D0 / U0, step));
    const ImpactSample &s = pr.d0.Samples().back();
    const Real exact = 2 * std::sqrt(ts - ts * ts),
               section = 2 * std::sqrt((ts + e) * (1 - ts - e));
    res->err2 = std::max(res->err2, std::fabs(s.D_star - exact));
    res->err3 = std::max(res->err3, std::fabs(s.D_star3 - exact));
    res->err3_section = std::max(res->err3_section, std::fabs(s.D_star3 - section));
    res->err4 = std::max(res->err4, std::fabs(s.D_star4 - exact));
    if (step > 0) {
      res->jump2 = std::max(res->jump2, std::fabs(s.D_star - prev2));
      res->jump3 = std::max(res->jump3, std::fabs(s.D_star3 - prev3));
      res->jump4 = std::max(res->jump4, std::fabs(s.D_star4 - prev4));
    }
    prev2 = s.D_star;
    prev3 = s.D_star3;
    prev4 = s.D_star4;
  }
  CheckTrue(("truncated sphere D0/dx " + std::to_string(N) +
             ": samples bitwise equal on both distributions")
                .c_str(),
            pr.bitwise);
  if (decel > 0) {  // eq. (17) against the exact section, away from the ends of the record (the
                    // smoothing window)
    PetscCall(pr.d0.Finish());
    const ImpactSeries &S = pr.d0.Series();
    for (size_t k = 0; k < pen.size(); ++k) {
      if (pen[k] < 0.2 || pen[k] > 0.8) continue;
      const Real exact = decel / (M_PI * (pen[k] - pen[k] * pen[k]));
      res->perr2 = std::max(res->perr2, std::fabs(S.p_N[k] / exact - 1));
      res->perr3 = std::max(res->perr3, std::fabs(S.p_N3[k] / exact - 1));
      res->perr4 = std::max(res->perr4, std::fabs(S.p_N4[k] / exact - 1));
    }
  }
  PetscCall(PetscOptionsClearValue(nullptr, "-diag_smooth_window"));
  if (N == 10 && decel == 0) {  // a checkpoint written before Method 4 (22 reals per sample) still
                                // loads: Method 4 reads NaN
    StateSection st, old;
    PetscCall(pr.d0.Save(&st));
    const size_t ns = pr.d0.Samples().size();
    old.ints = st.ints;
    old.reals.assign(st.reals.begin(), st.reals.begin() + 2);
    for (size_t k = 0; k < ns; ++k)
      old.reals.insert(old.reals.end(), st.reals.begin() + 2 + 25 * k,
                       st.reals.begin() + 2 + 25 * k + 22);
    ImpactDiagnostics back(pr.d0.Reference()), back_old(pr.d0.Reference());
    PetscCall(back.Load(st));
    PetscCall(back_old.Load(old));
    bool same = back.Samples().size() == ns && back_old.Samples().size() == ns, nan4 = same;
    for (size_t k = 0; same && k < ns; ++k) {
      same = SameBits(back.Samples()[k], pr.d0.Samples()[k]);
      ImpactSample a = back_old.Samples()[k];
      nan4 = nan4 && std::isnan(a.V_c4) && std::isnan(a.S_c4) && std::isnan(a.D_star4);
      a.V_c4 = pr.d0.Samples()[k].V_c4;
      a.S_c4 = pr.d0.Samples()[k].S_c4;
      a.D_star4 = pr.d0.Samples()[k].D_star4;
      same = same && SameBits(a, pr.d0.Samples()[k]);
    }
    CheckTrue(
        "checkpoint section saved and loaded: samples bitwise equal; the pre-Method-4 layout loads "
        "with Method 4 as NaN",
        same && nan4);
  }
  PetscFunctionReturn(0);
}

// Method 3 converges with dx and changes continuously (its largest step between samples halves
// with the sample spacing); Method 2 staircases (its largest step stays one layer's jump).
// Method 4 (Method 3's sections dz and 2 dz extrapolated to the plane) converges too, with
// errors about 3x below Method 3's (a lattice-sum estimate gives 0.091, 0.034, 0.017).
PetscErrorCode TestContactConvergence() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(
      PETSC_COMM_WORLD,
      "--- truncated sphere through the plate: D*(t*) = 2 sqrt(t* - t*^2), Methods 2 and 3\n"));
  const int Ns[3] = {10, 20, 40};
  TruncatedSphereResult R[3], Rh[3];
  for (int k = 0; k < 3; ++k) {  // the halved sampling at D0/dx 10 and 20 only (the cost of 40)
    PetscCall(TruncatedSphere(Ns[k], 1.0 / (4 * Ns[k]), &R[k]));
    if (k < 2)
      PetscCall(TruncatedSphere(Ns[k], 1.0 / (8 * Ns[k]), &Rh[k]));
    else
      Rh[k].jump2 = Rh[k].jump3 = Rh[k].jump4 = NAN;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# D0/dx %d: max|D* - exact| Method 2 %.4f, Method 3 %.4f (vs its "
                          "section dz above: %.4f), Method 4 %.4f; "
                          "largest step between samples dt* = 1/(4 N) and 1/(8 N): Method 2 %.4f, "
                          "%.4f; Method 3 %.4f, %.4f; "
                          "Method 4 %.4f, %.4f\n",
                          Ns[k], (double)R[k].err2, (double)R[k].err3, (double)R[k].err3_section,
                          (double)R[k].err4, (double)R[k].jump2, (double)Rh[k].jump2,
                          (double)R[k].jump3, (double)Rh[k].jump3, (double)R[k].jump4,
                          (double)Rh[k].jump4));
  }
  // eq. (17) under a uniform deceleration F* = 0.5 (the sphere keeps moving: d* reaches 0.85 at
  // t* 1.09)
  TruncatedSphereResult P[3];
  for (int k = 0; k < 3; ++k) {
    PetscCall(TruncatedSphere(Ns[k], 1.0 / (4 * Ns[k]), &P[k], 0.5));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# D0/dx %d, F* = 0.5: max |p_N*/exact - 1| over d* in [0.2, 0.8]: "
                          "Method 2 %.4f, Method 3 %.4f, Method 4 %.4f\n",
                          Ns[k], (double)P[k].perr2, (double)P[k].perr3, (double)P[k].perr4));
  }
  CheckTrue("p_N* of Method 4 (eq. 17): relative error falls with dx: 10 > 20 > 40",
            P[0].perr4 > P[1].perr4 && P[1].perr4 > P[2].perr4);
  CheckTrue("p_N* of Method 4 at D0/dx 40 within 5% of F* D0^2 / S_c", P[2].perr4 < 0.05);
  CheckTrue("p_N* of Method 4 at least 2x closer than Method 3's at D0/dx 20 and 40",
            P[1].perr4 < 0.5 * P[1].perr3 && P[2].perr4 < 0.5 * P[2].perr3);
  const Real order4 = std::log2(R[0].err4 / R[2].err4) / 2;
  PetscCall(
      PetscPrintf(PETSC_COMM_WORLD, "# Method 4 observed order 10 -> 40: %.2f\n", (double)order4));
  CheckTrue("Method 4 error against the plane falls with dx: 10 > 20 > 40",
            R[0].err4 > R[1].err4 && R[1].err4 > R[2].err4);
  CheckTrue("Method 4 converges at first order or better (observed order 10 -> 40 >= 1)",
            order4 >= 1.0);
  for (int k = 0; k < 3; ++k)
    CheckTrue(
        ("Method 4 at most half Method 3's error (D0/dx " + std::to_string(Ns[k]) + ")").c_str(),
        R[k].err4 < 0.5 * R[k].err3);
  CheckTrue("Method 4 at D0/dx 40 within 0.02 of the exact contact diameter", R[2].err4 < 0.02);
  for (int k = 0; k < 2; ++k)
    CheckTrue(("Method 4 is continuous: halving dt* at least 1.7x smaller largest step (D0/dx " +
               std::to_string(Ns[k]) + ")")
                  .c_str(),
              R[k].jump4 > 1.7 * Rh[k].jump4);
  const Real order3 = std::log2(R[1].err3 / R[2].err3),
             order3s = std::log2(R[1].err3_section / R[2].err3_section);
  PetscCall(PetscPrintf(
      PETSC_COMM_WORLD,
      "# Method 3 observed order 20 -> 40: %.2f against the plane, %.2f against its section\n",
      (double)order3, (double)order3s));
  CheckTrue("Method 3 error against the plane falls with dx: 10 > 20 > 40",
            R[0].err3 > R[1].err3 && R[1].err3 > R[2].err3);
  CheckTrue("Method 3 converges at first order (observed order 20 -> 40 >= 0.9)", order3 >= 0.9);
  CheckTrue("Method 3 against its section dz above the plane: error falls with dx",
            R[0].err3_section > R[1].err3_section && R[1].err3_section > R[2].err3_section);
  CheckTrue("Method 3 against its section at D0/dx 40 below 0.01 (the lattice count of the circle)",
            R[2].err3_section < 0.01);
  for (int k = 0; k < 2; ++k) {
    const std::string n = " (D0/dx " + std::to_string(Ns[k]) + ")";
    CheckTrue(
        ("Method 3 is continuous: halving dt* at least 1.7x smaller largest step" + n).c_str(),
        R[k].jump3 > 1.7 * Rh[k].jump3);
    CheckTrue(("Method 2 staircases: halving dt* leaves its largest step within 30%" + n).c_str(),
              R[k].jump2 < 1.3 * Rh[k].jump2);
  }
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// The fixed-area pressure p_Nf* = F_N* D0^2 / max(S_c4, pi D_f^2 / 4) on a lattice sphere (spacing
// D0/N) pushed through the plate plane and truncated there, decelerated by a smooth pulse from
// the contact on: q_N* = 1 - A S(t*/T), F* = (A/T) S'(t*/T), penetration d* = t* - A T I(t*/T)
// (I the integral of S). The exact section is S/D0^2 = pi (d* - d*^2), so the exact pressure is
// F* / max(pi (d* - d*^2), pi Df^2 / 4). With A 0.5, T 0.2, Df 0.5 its maximum lies just after the
// area leaves the floor (t* ~ 0.07), where the measure depends on both F* and S_c4 (here F* ~ t*^2
// at first contact, so p_N4* has the same maximum; in the impact F* is finite there and only the
// floor keeps the maximum finite). Errors of the maximum, its time and the pulse mean against the
// exact series analysed the same way (AnalysePulse on 20,001 points).
struct FixedAreaResult {
  Real max = 0, t_max = 0, mean = 0;        // measured
  Real e_max = 0, e_t_max = 0, e_mean = 0;  // relative, absolute (t*), relative
  bool bitwise = false;
};

Real PulseIntegral(Real x) {
  return x <= 0 ? 0 : x >= 1 ? 0.5 + (x - 1) : x * x * x * x * (2.5 - 3 * x + x * x);
}

PetscErrorCode FixedAreaPressure(int N, FixedAreaResult *res) {
  PetscFunctionBeginUser;
  const Real h = D0 / N, U0 = 2.0, A = 0.5, T = 0.2, Df = 0.5, dts = 0.0025, t_end = 0.3;
  ImpactReference r = Reference(0, U0);
  r.dx = h;
  r.has_impact_point = true;
  Pair pr(r);
  PetscCall(PetscOptionsSetValue(nullptr, "-diag_smooth_window", "0.005"));
  PetscCall(PetscOptionsSetValue(nullptr, "-diag_pressure_area_diameter", "0.5"));
  PetscCall(pr.Setup("fixed_area_" + std::to_string(N)));
  std::vector<std::array<Real, 3>> rel;
  for (int i = -N; i < N; ++i)
    for (int j = -N; j < N; ++j)
      for (int k = -N; k < N; ++k) {
        const Real p[3] = {(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h};
        if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < 0.25 * D0 * D0)
          rel.push_back({p[0], p[1], p[2]});
      }
  auto q = [&](Real ts) { return 1 - A * Step(ts / T); };
  auto pen = [&](Real ts) { return ts - A * T * PulseIntegral(ts / T); };
  const int nsteps = (int)std::lround(t_end / dts);
  for (int step = 0; step <= nsteps; ++step) {
    const Real ts = step * dts, zc = zw + 0.5 * D0 - pen(ts) * D0;
    std::vector<Part> all;
    for (const auto &c : rel) {
      if (zc + c[2] < zw) continue;
      Part p;
      p.x[0] = c[0];
      p.x[1] = c[1];
      p.x[2] = zc + c[2];
      p.u[2] = -U0 * q(ts);
      p.m = rho * h * h * h;
      p.V = h * h * h;
      all.push_back(p);
    }
    PetscCall(pr.Sample(all, ts * D0 / U0, step));
  }
  PetscCall(pr.d0.Finish());
  PetscCall(pr.d1.Finish());
  const ImpactSummary &R = pr.d0.Summary(), &R1 = pr.d1.Summary();
  auto same = [](Real x, Real y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  res->bitwise = pr.bitwise && R.p_Nf.found == R1.p_Nf.found && R.p_Nf.decayed == R1.p_Nf.decayed &&
                 same(R.p_Nf.peak, R1.p_Nf.peak) && same(R.p_Nf.t_peak, R1.p_Nf.t_peak) &&
                 same(R.p_Nf.t_5, R1.p_Nf.t_5) && same(R.p_Nf.mean, R1.p_Nf.mean);
  // the exact series, analysed by the same rule
  std::vector<Real> te, pe;
  for (int k = 0; k <= 20000; ++k) {
    const Real ts = k * t_end / 20000, d = pen(ts);
    te.push_back(ts);
    pe.push_back(A / T * StepD(ts / T) / std::max(M_PI * (d - d * d), 0.25 * M_PI * Df * Df));
  }
  const PulseValues ex = AnalysePulse(te, pe, 0);
  res->max = R.p_Nf.peak;
  res->t_max = R.p_Nf.t_peak;
  res->mean = R.p_Nf.mean;
  res->e_max = std::fabs(R.p_Nf.peak / ex.peak - 1);
  res->e_t_max = std::fabs(R.p_Nf.t_peak - ex.t_peak);
  res->e_mean = std::fabs(R.p_Nf.mean / ex.mean - 1);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "# D0/dx %d: p_Nf* max %.4f at t* %.4f, mean %.4f (exact %.4f at %.4f, "
                        "mean %.4f): errors %.2e, %.4f t*, %.2e "
                        "(p_N4* max %.1f)\n",
                        N, (double)R.p_Nf.peak, (double)R.p_Nf.t_peak, (double)R.p_Nf.mean,
                        (double)ex.peak, (double)ex.t_peak, (double)ex.mean, (double)res->e_max,
                        (double)res->e_t_max, (double)res->e_mean, (double)R.m4.p_N.peak));
  PetscCall(PetscOptionsClearValue(nullptr, "-diag_smooth_window"));
  PetscCall(PetscOptionsClearValue(nullptr, "-diag_pressure_area_diameter"));
  PetscFunctionReturn(0);
}

PetscErrorCode TestFixedAreaPressure() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "--- fixed-area pressure p_Nf* (eq. 17 over max(S_c4, pi D_f^2/4)): a "
                        "decelerated truncated sphere\n"));
  const int Ns[3] = {10, 20, 40};
  FixedAreaResult R[3];
  for (int k = 0; k < 3; ++k) PetscCall(FixedAreaPressure(Ns[k], &R[k]));
  for (int k = 0; k < 3; ++k)
    CheckTrue(("p_Nf* summary and samples bitwise equal on both distributions (D0/dx " +
               std::to_string(Ns[k]) + ")")
                  .c_str(),
              R[k].bitwise);
  const Real order = std::log2(R[0].e_max / R[2].e_max) / 2;
  PetscCall(
      PetscPrintf(PETSC_COMM_WORLD, "# p_Nf* max: observed order 10 -> 40 %.2f\n", (double)order));
  CheckTrue("p_Nf* max error falls with dx: 10 > 20 > 40",
            R[0].e_max > R[1].e_max && R[1].e_max > R[2].e_max);
  CheckTrue("p_Nf* mean error falls with dx: 10 > 20 > 40",
            R[0].e_mean > R[1].e_mean && R[1].e_mean > R[2].e_mean);
  // measured: max 30%, 13%, 3.3%; mean 24%, 6.9%, 0.21%; T_max 0.016, 0.0012, 0.0012 t* (the sample
  // spacing 0.0025)
  CheckTrue("p_Nf* max converges at better than first order (observed order 10 -> 40 >= 1.2)",
            order >= 1.2);
  CheckTrue("p_Nf* max at D0/dx 40 within 5% of the exact maximum", R[2].e_max < 0.05);
  CheckTrue("p_Nf* mean at D0/dx 40 within 1% of the exact mean", R[2].e_mean < 0.01);
  CheckTrue("T_max of p_Nf* at D0/dx 20 and 40 within one sample (0.0025 t*) of the exact time",
            R[1].e_t_max <= 0.0025 && R[2].e_t_max <= 0.0025);
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
PetscErrorCode TestDeceleration() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "--- uniform deceleration: F*, p* (eqs. 13, 16, 17)\n"));
  const Real theta = 30, U0 = 2.0, W = 0.02;
  ImpactReference r = ObliqueReference(theta, U0);
  const Real UN0 = r.UN0(), UT0 = r.UT0();
  const std::vector<Real> ts = TimesStar(0.3);
  const Real T = ts.back() * D0 / U0;
  const Real a = 0.5 * UN0 / T, b = 0.7 * UT0 / T;  // [m/s^2]
  const Real cx = 1e-4, cy = 2e-4;
  const int M = 15;
  const Real Sc = M_PI * std::pow(M * dx, 2);
  std::vector<Part> base;
  AddDisc(&base, cx, cy, M);
  AddBlockAndGas(&base, cx, cy);
  PetscCall(PetscOptionsSetValue(nullptr, "-diag_smooth_window", "0.02"));
  Pair pr(r);
  PetscCall(pr.Setup("deceleration"));
  for (size_t k = 0; k < ts.size(); ++k) {
    const Real t = ts[k] * D0 / U0;
    std::vector<Part> all = base;
    for (Part &q : all) {
      if (q.phase != kDrop) continue;
      const Real un = UN0 - a * t, ut = UT0 - b * t;
      q.u[0] = ut * r.tangent[0];
      q.u[1] = ut * r.tangent[1];
      q.u[2] = -un;
    }
    PetscCall(pr.Sample(all, t, (PetscInt)k));
  }
  PetscCall(pr.d0.Finish());
  const ImpactSeries &S = pr.d0.Series();
  const Real FN = D0 * a / (UN0 * U0), FT = D0 * b / (UT0 * U0);  // eq. (16) [-]
  const Real pN = FN * D0 * D0 / Sc, pT = FT * D0 * D0 / Sc;      // eq. (17) [-]
  double eFNraw = 0, eFTraw = 0, eFN = 0, eFT = 0, epN = 0, epT = 0;
  int inner = 0;
  for (size_t k = 1; k < ts.size(); ++k) {
    eFNraw = std::max(eFNraw, std::fabs(S.F_N_raw[k] / FN - 1));
    eFTraw = std::max(eFTraw, std::fabs(S.F_T_raw[k] / FT - 1));
    if (ts[k] >= ts.front() + W && ts[k] <= ts.back() - W) {  // window inside the record
      ++inner;
      eFN = std::max(eFN, std::fabs(S.F_N[k] / FN - 1));
      eFT = std::max(eFT, std::fabs(S.F_T[k] / FT - 1));
      epN = std::max(epN, std::fabs(S.p_N[k] / pN - 1));
      epT = std::max(epT, std::fabs(S.p_T[k] / pT - 1));
    }
  }
  PetscCall(PetscPrintf(
      PETSC_COMM_WORLD,
      "F_N* = %.6f, F_T* = %.6f, p_N* = %.6f, tau* = %.6f expected; %d samples, %d inside W\n",
      (double)FN, (double)FT, (double)pN, (double)pT, (int)ts.size(), inner));
  CheckClose("raw F_N*: max relative error", eFNraw, 0, 1e-10);
  CheckClose("raw F_T*: max relative error", eFTraw, 0, 1e-10);
  CheckClose("smoothed F_N* (window inside the record): max relative error", eFN, 0, 1e-10);
  CheckClose("smoothed F_T*: max relative error", eFT, 0, 1e-10);
  CheckClose("smoothed p_N*: max relative error", epN, 0, 1e-10);
  CheckClose("smoothed tau* = p_T*: max relative error", epT, 0, 1e-10);
  // zero force is assumed before the record: at its first sample half the kernel sees F
  CheckClose("smoothed F_N* at the first sample = F_N*/2", S.F_N[0] / FN, 0.5, 1e-10);
  CheckClose("q_N* at t = 0", pr.d0.Samples().front().q_N, 1.0, 1e-15);
  // raw rule integrates to the change of q exactly; the smoothed one loses 3W/16 at each end
  const ImpactSummary &R = pr.d0.Summary();
  CheckClose("raw impulse = q_N*(0) - q_N*(end)", R.impulse_N_raw, R.q_N_start - R.q_N_end, 1e-13);
  const Real T_star = ts.back() - ts.front();
  const Real h = MaxStep(ts);
  // trapezoid error of the two end ramps F C(s/W): <= h^2/12 * 2 int |F C''| = h^2 F / (8 W)
  CheckClose("smoothed impulse = F_N* (T* - 3W/8) (zero force outside the record)", R.impulse_N,
             FN * (T_star - 3 * W / 8), FN * h * h / (8 * W));
  CheckTrue("deceleration samples bitwise equal on both distributions", pr.bitwise);
  PetscCall(PetscOptionsClearValue(nullptr, "-diag_smooth_window"));
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// Oblique pulse: q_N* = 1 - 0.8 S((t* - 0.05)/0.3), q_T* = 1 - 0.9 S((t* - 0.05)/0.4), the
// contact disc translated along t by L(t) = 0.4 D0 S((t* - 0.05)/0.4).
PetscErrorCode TestPulse() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "--- oblique pulse: impulse, smoothed peak, slip L* (eq. 19)\n"));
  const Real theta = 30, U0 = 2.0, W = 0.02;
  ImpactReference r = ObliqueReference(theta, U0);
  const Real UN0 = r.UN0(), UT0 = r.UT0();
  const std::vector<Real> ts = TimesStar(0.5);
  const Real cx = -1e-4, cy = 1e-4;
  const int M = 15;
  const Real Sc = M_PI * std::pow(M * dx, 2);
  std::vector<Part> base;
  AddDisc(&base, cx, cy, M);
  AddBlockAndGas(&base, cx, cy);
  PetscCall(PetscOptionsSetValue(nullptr, "-diag_smooth_window", "0.02"));
  Pair pr(r);
  PetscCall(pr.Setup("pulse"));
  double eL = 0, eLs = 0;
  for (size_t k = 0; k < ts.size(); ++k) {
    const Real t = ts[k] * D0 / U0;
    const Real qN = 1 - 0.8 * Step((ts[k] - 0.05) / 0.3), qT = 1 - 0.9 * Step((ts[k] - 0.05) / 0.4);
    const Real L = 0.4 * D0 * Step((ts[k] - 0.05) / 0.4);
    std::vector<Part> all = base;
    for (Part &q : all) {
      if (q.phase != kDrop) continue;
      q.x[0] += L * r.tangent[0];
      q.x[1] += L * r.tangent[1];
      q.u[0] = qT * UT0 * r.tangent[0];
      q.u[1] = qT * UT0 * r.tangent[1];
      q.u[2] = -qN * UN0;
    }
    PetscCall(pr.Sample(all, t, (PetscInt)k));
    const ImpactSample &s = pr.d0.Samples().back();
    eL = std::max(eL, std::fabs(s.slip - L) / D0);
  }
  PetscCall(pr.d0.Finish());
  PetscCall(pr.d1.Finish());
  const ImpactSeries &S = pr.d0.Series();
  const ImpactSummary &R = pr.d0.Summary();
  for (size_t k = 0; k < ts.size(); ++k) {
    const Real L = 0.4 * D0 * Step((ts[k] - 0.05) / 0.4);
    eLs = std::max(eLs, std::fabs(S.L_star[k] - L / D0 * UN0 / UT0));
  }
  CheckClose("slip L: max |L - L_prescribed| / D0", eL, 0, 1e-13);
  CheckClose("L* = L/D0 cot(theta): max error", eLs, 0, 1e-12);
  CheckClose("L*_end = 0.4 cot(30 deg)", R.L_star_end, 0.4 / std::tan(M_PI / 6), 1e-12);
  // impulse: the force has decayed more than W inside both ends, so the smoothed derivative
  // integrates to the change of q up to the trapezoid rule: |E| <= h^2/12 int |F''| dt*.
  const Real h = MaxStep(ts);
  const Real intS3 = 4 * 60 * (std::sqrt(3.0) / 3) * (0.5 + std::sqrt(3.0) / 6) *
                     (0.5 - std::sqrt(3.0) / 6);  // int_0^1 |S'''| = 4 S''(x1)
  const Real boundN = h * h / 12 * 0.8 / (0.3 * 0.3) * intS3,
             boundT = h * h / 12 * 0.9 / (0.4 * 0.4) * intS3;
  PetscCall(
      PetscPrintf(PETSC_COMM_WORLD,
                  "int_0^1 |S'''| = %.6f, h_max = %.5f, trapezoid bounds %.3e (N), %.3e (T)\n",
                  (double)intS3, (double)h, (double)boundN, (double)boundT));
  CheckClose("int F_N* dt* = q_N*(0) - q_N*(end) = 0.8 (smoothed)", R.impulse_N, 0.8, boundN);
  CheckClose("int F_N* dt* (raw rule) = 0.8", R.impulse_N_raw, 0.8, 1e-13);
  CheckClose("int F_T* dt* = q_T*(0) - q_T*(end) = 0.9 (smoothed)", R.impulse_T, 0.9, boundT);
  CheckClose("q_N* change", R.q_N_start - R.q_N_end, 0.8, 1e-14);
  // smoothed peak: Epanechnikov moments on the degree-4 polynomial F = A S'(x), x = (t*-0.05)/0.3:
  // F_s = F + W^2/10 F'' + W^4/280 F'''' with S'''(1/2) = -30, S'''''= 720.
  const Real A = 0.8 / 0.3, c = 0.3;
  const Real peak =
      A * (1.875 + W * W / 10 * (-30) / (c * c) + std::pow(W, 4) / 280 * 720 / std::pow(c, 4));
  const Real Fpp = A * 30 / (c * c);  // |F''| at the peak
  // discretisation (piecewise-linear q) <= h^2/12 |F''|, peak sample off t* = 0.2 by <= h/2: h^2/8
  // |F''|
  CheckClose("smoothed F_N* peak (t* = 0.2, analytic smoothing of the pulse)", R.F_N.peak, peak,
             h * h / 4 * Fpp);
  CheckClose("T_max,F_N = 0.2 (one of the two nearest samples)", R.F_N.t_peak, 0.2, h);
  CheckClose("p_N* peak = F_N* peak D0^2 / S_c", R.p_N.peak, R.F_N.peak * D0 * D0 / Sc,
             1e-12 * R.p_N.peak);
  CheckTrue("F_N* decays to 5% after the peak", R.F_N.decayed);
  // the raw F_N* is the mean of F over each interval: the best interval is below the peak by <=
  // |F''| h^2/6
  Real rawmax = 0;
  for (Real f : S.F_N_raw) rawmax = std::max(rawmax, f);
  CheckClose("raw F_N* peak = 0.8/0.3 S'(1/2) = 5", rawmax, A * 1.875, Fpp * h * h / 6);
  CheckTrue("pulse samples bitwise equal on both distributions", pr.bitwise);
  // both distributions wrote the same CSV
  std::ifstream f0(pr.d0.OutputPath("impact.csv")), f1(pr.d1.OutputPath("impact.csv"));
  std::string s0((std::istreambuf_iterator<char>(f0)), std::istreambuf_iterator<char>());
  std::string s1((std::istreambuf_iterator<char>(f1)), std::istreambuf_iterator<char>());
  CheckTrue("pulse CSV written and byte-identical on both distributions", !s0.empty() && s0 == s1);
  // a header row of names, one per value of a row; the units in the sidecar
  // impact.csv-metadata.json
  const size_t eol = s0.find('\n');
  const std::string header = s0.substr(0, eol),
                    row = s0.substr(eol + 1, s0.find('\n', eol + 1) - eol - 1);
  const std::string last = ",p_Nf_star";
  CheckTrue("impact.csv header of names: step,t,t_star,...,p_Nf_star",
            header.rfind("step,t,t_star,t_N_star,", 0) == 0 && header.size() > last.size() &&
                header.compare(header.size() - last.size(), last.size(), last) == 0 &&
                header.find('[') == std::string::npos);
  CheckClose("impact.csv: as many names as values in a row",
             (double)std::count(header.begin(), header.end(), ','),
             (double)std::count(row.begin(), row.end(), ','), 0);
  std::ifstream fm(pr.d0.OutputPath("impact.csv-metadata.json"));
  const std::string meta((std::istreambuf_iterator<char>(fm)), std::istreambuf_iterator<char>());
  auto has = [&](const std::string &text) { return meta.find(text) != std::string::npos; };
  CheckTrue("impact.csv-metadata.json: CSVW, url impact.csv, t in s and V_c in m^3",
            has("\"@context\": \"http://www.w3.org/ns/csvw\"") && has("\"url\": \"impact.csv\"") &&
                has("{\"name\": \"t\", \"titles\": [\"t[s]\", \"t\"], \"datatype\": \"double\", "
                    "\"schema:unitText\": \"s\"") &&
                has("{\"name\": \"V_c\", \"titles\": [\"V_c[m^3]\", \"V_c\"], \"datatype\": "
                    "\"double\", \"schema:unitText\": \"m^3\""));
  size_t described = 0;
  for (size_t at = meta.find("{\"name\": "); at != std::string::npos;
       at = meta.find("{\"name\": ", at + 1))
    ++described;
  CheckClose("impact.csv-metadata.json: one column per name of the header", (double)described,
             (double)std::count(header.begin(), header.end(), ',') + 1, 0);
  std::ifstream fj(pr.d0.OutputPath("summary.json"));
  std::string js((std::istreambuf_iterator<char>(fj)), std::istreambuf_iterator<char>());
  CheckTrue("summary.json has the characteristic values and the PETSc options",
            js.find("\"D_star_end\"") != std::string::npos &&
                js.find("\"petsc_options\"") != std::string::npos &&
                js.find("-diag_smooth_window") != std::string::npos);
  PetscCall(PetscOptionsClearValue(nullptr, "-diag_smooth_window"));
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
PetscErrorCode TestRoll() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "--- rigidly rolling cube: angular velocity about n x t and roll angle\n"));
  const Real U0 = 2.0, omega = 2000;  // [rad/s]
  ImpactReference r = ObliqueReference(45, U0);
  const Real ax[3] = {-r.tangent[1], r.tangent[0], 0};
  const Real c0[3] = {5e-5, -5e-5, zw + 8 * dx};
  std::vector<Part> cube;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) {
        Part q;
        q.x[0] = c0[0] + (i - 2.5) * dx;
        q.x[1] = c0[1] + (j - 2.5) * dx;
        q.x[2] = c0[2] + (k - 2.5) * dx;
        cube.push_back(q);
      }
  Pair pr(r);
  PetscCall(pr.Setup("roll"));
  const int n = 60;
  const Real dt = 3e-5;  // total angle omega * n dt = 3.54 rad
  double ew = 0;
  for (int s = 0; s <= n; ++s) {
    const Real t = dt * (s + 0.3 * std::sin((Real)s));  // increasing, non-uniform
    const Real al = omega * t, ca = std::cos(al), sa = std::sin(al);
    std::vector<Part> all = cube;
    const Real vtr[3] = {0.3 * r.tangent[0], 0.3 * r.tangent[1], -0.1};
    for (Part &q : all) {
      Real d[3] = {q.x[0] - c0[0], q.x[1] - c0[1], q.x[2] - c0[2]};
      // Rodrigues rotation about ax by al
      const Real kd = ax[0] * d[0] + ax[1] * d[1] + ax[2] * d[2];
      const Real kx[3] = {ax[1] * d[2] - ax[2] * d[1], ax[2] * d[0] - ax[0] * d[2],
                          ax[0] * d[1] - ax[1] * d[0]};
      Real rd[3];
      for (int e = 0; e < 3; ++e) rd[e] = d[e] * ca + kx[e] * sa + ax[e] * kd * (1 - ca);
      const Real w[3] = {omega * ax[0], omega * ax[1], omega * ax[2]};
      for (int e = 0; e < 3; ++e) q.x[e] = c0[e] + vtr[e] * t + rd[e];
      q.u[0] = vtr[0] + w[1] * rd[2] - w[2] * rd[1];
      q.u[1] = vtr[1] + w[2] * rd[0] - w[0] * rd[2];
      q.u[2] = vtr[2] + w[0] * rd[1] - w[1] * rd[0];
    }
    PetscCall(pr.Sample(all, t, s));
    ew = std::max(ew, std::fabs(pr.d0.Samples().back().omega_roll / omega - 1));
  }
  PetscCall(pr.d0.Finish());
  const Real t_end = pr.d0.Samples().back().t;
  CheckClose("omega about n x t: max relative error", ew, 0, 1e-9);
  CheckClose("roll angle = omega t_end [deg]", pr.d0.Summary().roll_angle_end,
             omega * t_end * 180 / M_PI, 1e-7);
  CheckTrue("roll samples bitwise equal on both distributions", pr.bitwise);
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
PetscErrorCode TestTimeOfImpact() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "--- approaching droplet: time of impact (0.75 dx, Section 3.2)\n"));
  const Real U0 = 2.0;
  ImpactReference r = Reference(0, U0);
  std::vector<Part> drop;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k) {
        if (i * i + j * j + k * k > 9) continue;
        Part q;
        q.x[0] = i * dx;
        q.x[1] = j * dx;
        q.x[2] = zw + (5.07 + k) * dx;  // lowest particle at z - z_wall = 2.07 dx
        q.u[2] = -U0;
        drop.push_back(q);
      }
  Pair pr(r);
  PetscCall(pr.Setup("time_of_impact"));
  const Real dt =
      0.1 * dx / U0;  // the lowest particle crosses 0.75 dx at t = 1.32 dx / U0: sample 14
  long expect = -1;
  for (int s = 0; s < 30; ++s) {
    const Real t = s * dt;
    std::vector<Part> all = drop;
    for (Part &q : all) q.x[2] -= U0 * t;
    if (expect < 0 && 2.07 * dx - U0 * t < 0.75 * dx) expect = s;
    PetscCall(pr.Sample(all, t, s));
  }
  PetscCall(pr.d0.Finish());
  const ImpactSummary &R = pr.d0.Summary();
  CheckTrue("impact detected", R.impacted);
  CheckClose("time of impact = first sample within 0.75 dx [s]", R.t_impact, expect * dt, 1e-20);
  CheckClose("t*_impact at the impact sample", pr.d0.Series().t_star_impact[expect], 0, 1e-15);
  CheckClose("t*_impact one sample before", pr.d0.Series().t_star_impact[expect - 1], -U0 * dt / D0,
             1e-15);
  CheckClose("impact point x (centroid of the lowest particle)", R.impact_point[0], 0, 1e-18);
  CheckTrue("approach samples bitwise equal on both distributions", pr.bitwise);
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
PetscErrorCode TestPressureMap() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "--- axisymmetric mean pressure on (r, z) (Figure 4)\n"));
  ImpactReference r = Reference(0, 2.0);
  r.has_impact_point = true;
  r.impact_point[0] = 2e-4;
  r.impact_point[1] = 1e-4;
  std::vector<Part> all;
  for (int ir = 0; ir < 4; ++ir)
    for (int iz = 0; iz < 3; ++iz)
      for (int s = 0; s < 2; ++s) {
        Part q;
        const Real rr = (ir + 0.5) * dx, phi = s == 0 ? 0.3 : 2.3;
        q.x[0] = r.impact_point[0] + rr * std::cos(phi);
        q.x[1] = r.impact_point[1] + rr * std::sin(phi);
        q.x[2] = zw + (iz + 0.5) * dx;
        q.p = 1000 * (ir + 10 * iz) + (s == 0 ? 5 : -5);
        all.push_back(q);
      }
  Part g;  // gas in bin (0, 0) with a large pressure: not averaged (droplet only by default)
  g.phase = kGas;
  g.x[0] = r.impact_point[0];
  g.x[1] = r.impact_point[1];
  g.x[2] = zw + 0.5 * dx;
  g.p = 1e9;
  all.push_back(g);
  PetscCall(PetscOptionsSetValue(nullptr, "-diag_axisymmetric_pressure_times", "0,0.01"));
  Pair pr(r);
  PetscCall(pr.Setup("pressure_map"));
  PetscCall(pr.Sample(all, 0, 0));
  PetscCall(pr.Sample(all, 0.02 * D0 / 2.0, 1));  // t* = 0.02 >= 0.01: the second map
  PetscCall(PetscOptionsClearValue(nullptr, "-diag_axisymmetric_pressure_times"));
  // read the first map back (every rank reads the file rank 0 wrote)
  std::ifstream f(pr.d0.OutputPath("pressure_rz_00.csv"));
  std::string line;
  std::getline(f, line);
  CheckTrue("pressure map header of names",
            line == "t_star_impact,t_star_requested,r,z,particles,p_mean");
  std::ifstream fm(pr.d0.OutputPath("pressure_rz_00.csv-metadata.json"));
  const std::string meta((std::istreambuf_iterator<char>(fm)), std::istreambuf_iterator<char>());
  auto has = [&](const std::string &text) { return meta.find(text) != std::string::npos; };
  CheckTrue(
      "pressure map sidecar: url pressure_rz_00.csv, r in m, particles an integer, p_mean in Pa",
      has("\"url\": \"pressure_rz_00.csv\"") &&
          has("{\"name\": \"r\", \"titles\": [\"r[m]\", \"r\"], \"datatype\": \"double\", "
              "\"schema:unitText\": \"m\"") &&
          has("{\"name\": \"particles\", \"titles\": [\"particles[-]\", \"particles\"], "
              "\"datatype\": \"integer\"") &&
          has("{\"name\": \"p_mean\", \"titles\": [\"p_mean[Pa]\", \"p_mean\"], \"datatype\": "
              "\"double\", \"schema:unitText\": \"Pa\""));
  int rows = 0, checked = 0, wrong = 0;
  while (std::getline(f, line)) {
    double tsi, tsr, rr, z, p;
    long long cnt;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lld,%lf", &tsi, &tsr, &rr, &z, &cnt, &p) != 6) {
      ++wrong;
      ++rows;
      continue;
    }
    ++rows;
    const int ir = (int)std::floor(rr / dx), iz = (int)std::floor(z / dx);
    if (ir < 4 && iz < 3) {
      ++checked;
      if (cnt != 2 || std::fabs(p - 1000 * (ir + 10 * iz)) > 1e-9) ++wrong;
    } else if (cnt != 0) {
      ++wrong;
    }
  }
  CheckClose("pressure map rows = (D0/dx) x (1.5 D0/dx)", rows, 20 * 30, 0);
  CheckClose("pressure map bins holding the particles", checked, 12, 0);
  CheckClose("pressure map bins with a wrong mean or count", wrong, 0, 0);
  std::ifstream f2(pr.d0.OutputPath("pressure_rz_01.csv"));
  CheckTrue("second pressure map written", f2.good());
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
PetscErrorCode TestSeriesFunctions() {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "--- characteristic values (Section 4.2) of analytic series\n"));
  // pulse F = 5 S'(x)/1.875, x = (t - 0.05)/0.3: peak 5 at t = 0.2; 5% where S'(x) = 0.09375
  std::vector<Real> t, F, D;
  for (int k = 0; k <= 5000; ++k) {
    t.push_back(k * 1e-4);
    F.push_back(0.8 / 0.3 * StepD((t.back() - 0.05) / 0.3));
    D.push_back(0.8 * std::sqrt(std::min<Real>(1.0, t.back() / 0.3)));
  }
  const PulseValues v = AnalysePulse(t, F, 0.0);
  // x5 > 1/2 solves 30 x^2 (1-x)^2 = 0.05 * 1.875: x (1 - x) = sqrt(0.003125)
  const Real x5 = 0.5 + std::sqrt(0.25 - std::sqrt(0.003125));
  const Real t5 = 0.05 + 0.3 * x5;
  CheckClose("AnalysePulse peak", v.peak, 0.8 / 0.3 * 1.875, 1e-12);
  CheckClose("AnalysePulse T_max", v.t_peak, 0.2, 1e-12);
  CheckClose("AnalysePulse T_5%", v.t_5, t5, 1e-6);
  CheckClose("AnalysePulse mean = 0.8 S(x5) / T_5%", v.mean, 0.8 * Step(x5) / t5, 1e-6);
  Real t95;
  const bool ok = TimeToFractionOfFinal(t, D, 0.0, 0.95, &t95);
  CheckTrue("T_95% found", ok);
  CheckClose("T_95% of D = sqrt(t/0.3): 0.95^2 * 0.3", t95, 0.95 * 0.95 * 0.3, 1e-6);
  std::vector<Real> y = {0, 0.5, 0.8, 0.6, 0.85, 0.84, 0.86, 0.5, 0.9, 0.3, 0.7};
  // dips 0.8->0.6->0.85, 0.86->0.5->0.9, 0.9->0.3->0.7 count; 0.85->0.84->0.86 is too shallow
  CheckClose("CountDips with prominence 0.1", CountDips(y, 0.1), 3, 0);
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  char dir[PETSC_MAX_PATH_LEN] = ".";
  PetscCall(PetscOptionsGetString(nullptr, nullptr, "-test_output_dir", dir, sizeof dir, nullptr));
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  g_outdir = std::string(dir) + "/np" + std::to_string(size);  // runs on 1 and 2 ranks may overlap
  PetscCall(TestSeriesFunctions());
  PetscCall(TestDisc());
  PetscCall(TestContactConvergence());
  PetscCall(TestFixedAreaPressure());
  PetscCall(TestDeceleration());
  PetscCall(TestPulse());
  PetscCall(TestRoll());
  PetscCall(TestTimeOfImpact());
  PetscCall(TestPressureMap());
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
