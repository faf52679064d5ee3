#pragma once
/// \file stage_rates_rz.hpp
/// The stages of the axisymmetric (RZ) geometry that differ from the
/// Cartesian ones: summation density, Shepard filter and the force sweep,
/// each for the two formulations of docs/theory/rz.md 3 and 4,
///  - `ring` (physics/rz_ring.hpp): rings of full mass, ring kernel W_c of
///    core/ring_kernel.hpp, rho = sum m W_c is the 3-D density;
///  - `area` (physics/rz_area.hpp): 2-D kernel K in (r, z), area density
///    eta = 2 pi r rho = sum m W2, hoop terms p/(rho r) and v_r/r;
/// plus the `dynamic_boundary` axis repulsion (physics/axis_repulsion.hpp).
/// Coordinate 0 is r (>= 0 for real particles; mirror ghosts of the area
/// formulation sit at -r and enter with |r|), coordinate 1 is z. The loops
/// own the parallelism; the pair terms live in physics/. Equations as
/// implemented: docs/theory/rz.md.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "blastsph/core/parallel.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/core/ring_kernel.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/physics/artificial_viscosity.hpp"
#include "blastsph/physics/axis_repulsion.hpp"
#include "blastsph/physics/contact_pair.hpp"
#include "blastsph/physics/energy.hpp"
#include "blastsph/physics/rz_area.hpp"
#include "blastsph/physics/rz_ring.hpp"
#include "blastsph/physics/shepard.hpp"
#include "blastsph/physics/smoothing_length.hpp"
#include "blastsph/solver/config.hpp"
#include "blastsph/solver/stage_gradients.hpp"

namespace blastsph {

namespace rz {

/// |r| floored at 1e-6 h: a particle exactly on the axis (r = 0, possible
/// only after a reflection) keeps finite hoop terms.
inline double safe_r(double r, double h) { return std::max(std::abs(r), 1e-6 * h); }

/// Name of the per-particle hoop strain rate v_r/r written by the RZ force
/// stage (physics/rz_stress.hpp; zero-stress fluids only report it).
inline constexpr const char* hoop_strain_rate_field = "hoop_strain_rate";

}  // namespace rz

/// rho_i = sum_j m_j W_c(i, j), self term included (ring formulation).
inline void stage_summation_density_ring(Particles<2>& P, const NeighbourSearch<2>& ns, const RingKernelTable& T) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(dynamic, 256) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P.active[i]) continue;
    const double ri = P.x[i][0], zi = P.x[i][1], hi = P.h[i];
    double rho = P.m[i] * T.value(ri, zi, ri, zi, hi);
    for (const uint32_t* it = ns.begin(i); it != ns.end(i); ++it) {
      const uint32_t j = *it;
      rho += P.m[j] * T.value(ri, zi, P.x[j][0], P.x[j][1], 0.5 * (hi + P.h[j]));
    }
    P.rho[i] = rho;
  }
}

/// eta_i = sum_j m_j W2_ij (self included), rho_i = eta_i / (2 pi r_i) (area formulation).
template <class K>
void stage_summation_density_area(Particles<2>& P, const NeighbourSearch<2>& ns) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(dynamic, 256) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P.active[i]) continue;
    double eta = P.m[i] * K::w(0.0, P.h[i]);
    for (const uint32_t* it = ns.begin(i); it != ns.end(i); ++it) {
      const uint32_t j = *it;
      eta += P.m[j] * K::w(norm(P.x[i] - P.x[j]), 0.5 * (P.h[i] + P.h[j]));
    }
    P.rho[i] = eta / (2.0 * std::numbers::pi * rz::safe_r(P.x[i][0], P.h[i]));
  }
}

template <class K>
void stage_summation_density_rz(Particles<2>& P, const NeighbourSearch<2>& ns, const NumericsConfig& cfg) {
  if (cfg.rz_formulation == RzFormulation::ring) stage_summation_density_ring(P, ns, RingKernelTable::shared());
  else stage_summation_density_area<K>(P, ns);
}

/// Shepard filter within one material (physics/shepard.hpp): with the ring
/// kernel on rho, or with the 2-D kernel on eta (then rho = eta / 2 pi r).
template <class K>
void stage_shepard_rz(Particles<2>& P, const NeighbourSearch<2>& ns, const NumericsConfig& cfg) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P.size());
  const bool ring = cfg.rz_formulation == RzFormulation::ring;
  const RingKernelTable* T = ring ? &RingKernelTable::shared() : nullptr;
  std::vector<double> out(P.rho);
#pragma omp parallel for schedule(dynamic, 256) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P.active[i]) continue;
    const double ri = P.x[i][0], zi = P.x[i][1], hi = P.h[i];
    physics::ShepardSums s;
    if (ring) {
      s.add(P.m[i], P.rho[i], T->value(ri, zi, ri, zi, hi));
    } else {
      s.add(P.m[i], physics::area_density(rz::safe_r(ri, hi), P.rho[i]), K::w(0.0, hi));
    }
    for (const uint32_t* it = ns.begin(i); it != ns.end(i); ++it) {
      const uint32_t j = *it;
      if (P.mat[j] != P.mat[i]) continue;
      const double hij = 0.5 * (hi + P.h[j]);
      if (ring)
        s.add(P.m[j], P.rho[j], T->value(ri, zi, P.x[j][0], P.x[j][1], hij));
      else
        s.add(P.m[j], physics::area_density(rz::safe_r(P.x[j][0], P.h[j]), P.rho[j]),
              K::w(norm(P.x[i] - P.x[j]), hij));
    }
    if (ring) {
      out[i] = s.density(P.rho[i]);
    } else {
      const double two_pi_r = 2.0 * std::numbers::pi * rz::safe_r(ri, hi);
      out[i] = s.density(P.rho[i] * two_pi_r) / two_pi_r;
    }
  }
  P.rho.swap(out);
}

namespace rz {

/// What every RZ force sweep writes for particle i.
struct Rates {
  Vec<2> acc{};
  double de = 0.0;
  double cont = 0.0;     ///< -div(v) (3-D) estimate; drho/dt = rho * cont
  double div_plane = 0.0;///< in-plane divergence dv_r/dr + dv_z/dz (Benz h, d = 2)
  double hoop = 0.0;     ///< v_r / r
  double mu_max = 0.0;
};

/// Ring formulation, one particle (physics/rz_ring.hpp).
inline Rates ring_rates(const Particles<2>& P, const NeighbourSearch<2>& ns, const std::vector<Material>& mats,
                        const RingKernelTable& T, std::size_t i, bool consistent_axis, bool contact,
                        bool own_pressure, const PairGradients<2>* grads) {
  Rates R;
  const double ri = P.x[i][0], zi = P.x[i][1], vri = P.v[i][0], vzi = P.v[i][1];
  const double hi = P.h[i], rhoi = P.rho[i], ci = P.c[i], mi_mass = P.m[i];
  const double pri = P.p[i] / (rhoi * rhoi);
  const Material& mi = mats[static_cast<std::size_t>(P.mat[i])];
  // self term: the ring's own kernel value depends on its radius
  const double S = physics::ring_self_gradient(T.eval(ri, zi, ri, zi, hi));
  double acc_r = -pri * mi_mass * S, acc_z = 0.0;
  double de = pri * mi_mass * vri * S;
  double cont = mi_mass / rhoi * vri * S;
  double div_plane = 0.0;  // -(in-plane divergence), regular on the axis
  double mu_max = 0.0;
  // near the axis: the radial pressure force in the consistent form, the
  // difference booked in the energy so that the total stays conserved
  const double blend = consistent_axis ? physics::ring_axis_blend(ri / hi) : 0.0;
  double acc_p_cons = acc_r, acc_p_cons_axis = 0.0;
  for (const uint32_t* it = ns.begin(i); it != ns.end(i); ++it) {
    const uint32_t j = *it;
    const double rj = P.x[j][0], zj = P.x[j][1];
    const double dr = ri - rj, dz = zi - zj;
    const double r2 = dr * dr + dz * dz;
    if (r2 <= 0.0) continue;
    const double hij = 0.5 * (hi + P.h[j]);
    const RingKernelValue k = T.eval(ri, zi, rj, zj, hij);
    const double vrj = P.v[j][0], vzj = P.v[j][1];
    const Material& mj = mats[static_cast<std::size_t>(P.mat[j])];
    const double rhoj = P.rho[j];
    const double vx = (vri - vrj) * dr + (vzi - vzj) * dz;
    const auto visc = physics::monaghan_viscosity(vx, r2, hij, 0.5 * (ci + P.c[j]),
                                                  0.5 * (rhoi + rhoj), 0.5 * (mi.alpha + mj.alpha),
                                                  0.5 * (mi.beta + mj.beta));
    mu_max = std::max(mu_max, visc.mu);  // the viscous step limit stays, also for contact pairs
    const bool riemann = grads && mi.riemann && P.mat[j] == P.mat[i];
    if (riemann || (contact && P.mat[j] != P.mat[i])) {
      const double len = std::sqrt(r2);
      const auto c = riemann ? physics::ring_contact_terms(k, dr / len, dz / len,
                                                           riemann_state<2>(P, *grads, i, j, {dr, dz}, len), vri, vzi,
                                                           vrj, rhoi, rhoj)
                             : physics::ring_contact_pair(k, dr, dz, vri, vzi, vrj, vzj, P.p[i], rhoi, ci, P.p[j],
                                                          rhoj, P.c[j]);
      acc_r -= P.m[j] * c.f * k.dw_dr;
      acc_z -= P.m[j] * c.f * k.dw_dz;
      if (blend > 0.0) {
        acc_p_cons -= P.m[j] * c.f * k.dw_dr;
        acc_p_cons_axis += physics::ring_consistent_pressure_pair(P.m[j], rhoi, rhoj, P.p[i], P.p[j], k);
      }
      de += P.m[j] * c.f * c.work;
      cont += P.m[j] / rhoj * c.divergence;
      div_plane += P.m[j] / rhoj * c.plane_divergence;
      continue;
    }
    const double prj = P.p[j] / (rhoj * rhoj);
    const double F = pri + prj;
    const double Fe = physics::energy_pressure_factor(own_pressure, pri, prj);
    const double d = physics::ring_velocity_pair(k, vri, vzi, vrj, vzj);
    // viscosity: central pair force in the (r, z) plane (physics/rz_ring.hpp)
    const double gv = visc.pi * k.g_phi_u;
    acc_r -= P.m[j] * (F * k.dw_dr + gv * dr);
    if (blend > 0.0) {
      acc_p_cons -= P.m[j] * F * k.dw_dr;
      acc_p_cons_axis += physics::ring_consistent_pressure_pair(P.m[j], rhoi, rhoj, P.p[i], P.p[j], k);
    }
    acc_z -= P.m[j] * (F * k.dw_dz + gv * dz);
    de += 0.5 * P.m[j] * (Fe * d + visc.pi * physics::ring_viscous_work(k, vx));
    cont += P.m[j] / rhoj * d;
    div_plane += P.m[j] / rhoj * physics::ring_plane_velocity_pair(k, vri, vzi, vrj, vzj);
  }
  if (blend > 0.0) {
    const double corr = physics::ring_axis_correction(blend, acc_p_cons_axis, acc_p_cons, vri);
    acc_r += corr;
    de -= vri * corr;
  }
  R.acc[0] = acc_r;
  R.acc[1] = acc_z;
  R.de = de;
  R.cont = cont;
  R.hoop = physics::hoop_strain_rate(vri, safe_r(ri, hi));
  R.div_plane = -div_plane;
  R.mu_max = mu_max;
  return R;
}

/// Area formulation, one particle (physics/rz_area.hpp).
template <class K>
Rates area_rates(const Particles<2>& P, const NeighbourSearch<2>& ns, const std::vector<Material>& mats,
                 std::size_t i, bool contact, bool own_pressure, const PairGradients<2>* grads) {
  Rates R;
  const Vec<2> xi = P.x[i], vi = P.v[i];
  const double hi = P.h[i], rhoi = P.rho[i], ci = P.c[i];
  const double ri = safe_r(xi[0], hi);
  const double etai = physics::area_density(ri, rhoi);
  const double Xi = P.p[i] / (rhoi * etai);
  const Material& mi = mats[static_cast<std::size_t>(P.mat[i])];
  Vec<2> acc{};
  double de = 0.0, cont2 = 0.0, mu_max = 0.0;
  for (const uint32_t* it = ns.begin(i); it != ns.end(i); ++it) {
    const uint32_t j = *it;
    const Vec<2> xij = xi - P.x[j];
    const double r2 = norm2(xij);
    const double r = std::sqrt(r2);
    if (r <= 0.0) continue;
    const double hij = 0.5 * (hi + P.h[j]);
    const double dwdr = K::dw(r, hij);
    const Vec<2> gradw = (dwdr / r) * xij;
    const Vec<2> vij = vi - P.v[j];
    const double vg = dot(vij, gradw);
    const double rhoj = P.rho[j];
    const double etaj = physics::area_density(safe_r(P.x[j][0], P.h[j]), rhoj);
    const Material& mj = mats[static_cast<std::size_t>(P.mat[j])];
    const auto visc = physics::monaghan_viscosity(dot(vij, xij), r2, hij, 0.5 * (ci + P.c[j]), 0.5 * (etai + etaj),
                                                  0.5 * (mi.alpha + mj.alpha), 0.5 * (mi.beta + mj.beta));
    mu_max = std::max(mu_max, visc.mu);  // the viscous step limit stays, also for contact pairs
    const bool riemann = grads && mi.riemann && P.mat[j] == P.mat[i];
    if (riemann || (contact && P.mat[j] != P.mat[i])) {
      // docs/theory/rz.md 9: p* (1/(rho_i eta_j) + 1/(rho_j eta_i)) in the pressure term, the
      // in-plane divergence with the contact velocity u* e (the Riemann pair: reconstructed states)
      const auto cs = riemann ? riemann_state<2>(P, *grads, i, j, xij, r)
                              : physics::acoustic_contact(P.p[i], dot(vi, xij) / r, rhoi * ci, P.p[j],
                                                          dot(P.v[j], xij) / r, rhoj * P.c[j]);
      const double f = cs.p * (1.0 / (rhoi * etaj) + 1.0 / (rhoj * etai));
      const double wg = dot(vi, gradw) - cs.u * dwdr;
      acc -= (P.m[j] * f) * gradw;
      de += P.m[j] * f * wg;
      cont2 += 2.0 * P.m[j] / etaj * wg;
      continue;
    }
    const double Xj = P.p[j] / (rhoj * etaj);
    const double F = Xi + Xj + visc.pi;
    acc -= (P.m[j] * F) * gradw;
    de += 0.5 * P.m[j] * (physics::energy_pressure_factor(own_pressure, Xi, Xj) + visc.pi) * vg;
    cont2 += P.m[j] / etaj * vg;
  }
  R.hoop = physics::hoop_strain_rate(vi[0], ri);
  acc[0] += physics::hoop_acceleration(-P.p[i], rhoi, ri);
  de -= P.p[i] / rhoi * R.hoop;
  R.acc = acc;
  R.de = de;
  R.div_plane = -cont2;
  R.cont = cont2 - R.hoop;
  R.mu_max = mu_max;
  return R;
}

}  // namespace rz

/// The RZ force stage: rates of the real particles [0, n_real).
template <class K>
void stage_rates_rz(Particles<2>& P, const NeighbourSearch<2>& ns, const std::vector<Material>& mats,
                    const NumericsConfig& cfg, std::size_t n_real, const PairGradients<2>* grads = nullptr) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(n_real);
  const bool ring = cfg.rz_formulation == RzFormulation::ring;
  const bool repel = cfg.axis == AxisTreatment::dynamic_boundary;
  const bool consistent_axis = cfg.axis_gradient == AxisGradient::consistent;
  const double axis_r0 = cfg.axis_r0 == AxisR0::spacing ? 1.0 / cfg.h_factor : 1.0;  // r0 / h_i
  const RingKernelTable* T = ring ? &RingKernelTable::shared() : nullptr;  // built on first use
  const bool contact = cfg.interface == InterfaceModel::contact;  // pairs of two materials (docs/theory/rz.md 9)
  const bool own_pressure = cfg.energy_equation == EnergyEquation::own_pressure;  // docs/theory/sph.md 7
  std::vector<double>& hoop = P.extra_field(rz::hoop_strain_rate_field);
#pragma omp parallel for schedule(dynamic, 256) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P.active[i]) continue;
    const std::size_t ui = static_cast<std::size_t>(i);
    rz::Rates R = ring ? rz::ring_rates(P, ns, mats, *T, ui, consistent_axis, contact, own_pressure, grads)
                       : rz::area_rates<K>(P, ns, mats, ui, contact, own_pressure, grads);
    if (repel) R.acc[0] += physics::axis_repulsion(cfg.beta_axis, P.c[i], P.x[i][0], axis_r0 * P.h[i]);
    P.dv[i] = R.acc;
    P.de[i] = R.de;
    P.drho[i] = cfg.density == DensityModel::continuity ? P.rho[i] * R.cont : 0.0;
    P.dh[i] = cfg.h_model == physics::HModel::benz ? physics::benz_h_rate(P.h[i], R.div_plane, 2) : 0.0;
    P.mu_max[i] = R.mu_max;
    hoop[ui] = R.hoop;
  }
}

}  // namespace blastsph
