#pragma once
/// \file rz_ring.hpp
/// Pair terms of the RZ ring formulation (docs/theory/rz.md 3, `rz_formulation =
/// "ring"`): particles are rings of full mass m, the kernel is the ring
/// kernel W_c of core/ring_kernel.hpp (the 3-D cubic spline averaged over the
/// azimuth; M. Omang, S. Borve & J. Trulsen, J. Comput. Phys. 213 (2006)
/// 391-412), and the equations are those that follow from the Lagrangian
/// L = sum_i m_i (v_i^2/2 - e_i(rho_i)) with rho_i = sum_j m_j W_c(i, j), the
/// route of Omang et al. 2006. Derivation as implemented: docs/theory/rz.md.
///
/// Notation for a pair (i, j) with common h_ij:
///   A_ij = dW_c/dr_i,  B_ij = dW_c/dr_j (= A_ji),  Z_ij = dW_c/dz_i (= -Z_ji),
/// and the self term S_i = d/dr_i W_c(r_i, z_i; r_i, z_i; h_i) (both rings
/// move; nonzero off the axis, zero on it).
///   drho_i/dt = rho_i sum_j (m_j/rho_j) d_ij + m_i v_ri S_i,
///   d_ij = v_ri A_ij + v_rj B_ij + (v_zi - v_zj) Z_ij            (= -(div v) term)
///   dv_ri/dt = -sum_j m_j F_ij A_ij - (p_i/rho_i^2) m_i S_i,
///   dv_zi/dt = -sum_j m_j F_ij Z_ij,   F_ij = p_i/rho_i^2 + p_j/rho_j^2,
///   de_i/dt  = 1/2 sum_j m_j F_ij d_ij + (p_i/rho_i^2) m_i v_ri S_i,
/// plus the artificial viscosity as a central pair force in the (r, z) plane
/// (ring_viscous_work below).
/// z-momentum is conserved pair by pair (Z antisymmetric) and the total
/// energy sum m (v^2/2 + e) exactly in the time-continuous limit; the radial
/// momentum is not a conserved quantity of an axisymmetric flow, and the
/// asymmetry A_ij != -A_ji carries the hoop (p/r) force.
#include <cmath>

#include "blastsph/core/ring_kernel.hpp"
#include "blastsph/physics/contact_pair.hpp"

namespace blastsph::physics {

/// d_ij: the ring-averaged (v_i - v_j) . grad_i W of the pair.
inline double ring_velocity_pair(const RingKernelValue& k, double v_ri, double v_zi, double v_rj, double v_zj) {
  return v_ri * k.dw_dr + v_rj * k.dw_drp + (v_zi - v_zj) * k.dw_dz;
}

/// In-plane part of d_ij for the smoothing length (Benz, d = 2): the
/// pair-antisymmetric radial gradient (A_ij - B_ij)/2 with the velocity
/// difference, (v_ri - v_rj)(A_ij - B_ij)/2 + (v_zi - v_zj) Z_ij. Summed with
/// m_j/rho_j it estimates -(dv_r/dr + dv_z/dz) without the hoop term v_r/r,
/// so it stays regular for a ring next to the axis (d_ij - this part is the
/// hoop part (v_ri + v_rj)(A_ij + B_ij)/2).
inline double ring_plane_velocity_pair(const RingKernelValue& k, double v_ri, double v_zi, double v_rj,
                                       double v_zj) {
  return 0.5 * (v_ri - v_rj) * (k.dw_dr - k.dw_drp) + (v_zi - v_zj) * k.dw_dz;
}

/// Artificial viscosity of the ring formulation: a central pair force in
/// the (r, z) plane, Pi_ij g_ij x_ij with g_ij = 2 Phi_u / h^5 < 0 (the
/// ring kernel's derivative along the in-plane separation, so that
/// g x_ij . e_z = dW_c/dz). It is antisymmetric in i, j (momentum and energy
/// conserved), and its heating 1/2 m_j Pi_ij g v_ij . x_ij is >= 0 for every
/// approaching pair, as in the Cartesian Monaghan form. See docs/theory/rz.md
/// for why it is not Pi_ij added to F_ij.
inline double ring_viscous_work(const RingKernelValue& k, double vx) { return k.g_phi_u * vx; }

/// Near-axis radial pressure gradient (axis_gradient = "consistent",
/// docs/theory/rz.md section 6): the pair term of the zero-order consistent
/// form -(1/rho_i) sum_j (m_j/rho_j)(p_j - p_i) A_ij, which vanishes for a
/// uniform pressure on any particle arrangement, whereas the conservative
/// form pushes the first lattice row next to the axis off a uniform state
/// (midpoint-rule error of the ring lattice at r' = 0).
inline double ring_consistent_pressure_pair(double m_j, double rho_i, double rho_j, double p_i, double p_j,
                                            const RingKernelValue& k) {
  return -m_j / rho_j * (p_j - p_i) / rho_i * k.dw_dr;
}

/// Weight of the consistent form against the conservative one at q = r/h:
/// 1 within 2h of the axis, falling linearly to 0 at 4h (bulk rings keep the
/// conservative Lagrangian form, which carries shocks correctly).
inline double ring_axis_blend(double q) {
  if (q <= 2.0) return 1.0;
  if (q >= 4.0) return 0.0;
  return 0.5 * (4.0 - q);
}

/// The near-axis correction force blend (a^0 - a^cons) that ring_rates adds
/// to a ring's radial acceleration, kept only where it does no positive work
/// on the ring (v_r corr <= 0): its work is booked against the ring's own
/// internal energy, so a correction pushing a ring the way it already moves
/// would feed its kinetic energy from its internal energy, and the inflow
/// it drives raises the pressure difference that drives it (a ring of
/// compressed water thrown onto the axis with e = -340 kJ/kg, docs/theory/rz.md
/// 6, "One-sided correction"). At rest (the static first-row error it exists
/// for) it always acts.
inline double ring_axis_correction(double blend, double a_consistent, double a_conservative, double v_r) {
  const double corr = blend * (a_consistent - a_conservative);
  return v_r * corr > 0.0 ? 0.0 : corr;
}

/// S_i: total r-derivative of a ring's own kernel value W_c(r, z; r, z; h).
inline double ring_self_gradient(const RingKernelValue& self) { return self.dw_dr + self.dw_drp; }

/// Contact pair of two materials in the ring formulation (interface =
/// "contact", docs/theory/rz.md 9; Parshikov & Medin 2002 as in
/// physics/contact_pair.hpp). The ring pair term d_ij splits into the
/// in-plane part (v_i - v_j) . G with G_ij = ((A - B)/2, Z) (antisymmetric,
/// ring_plane_velocity_pair) and the hoop part (v_ri + v_rj)(A + B)/2. The
/// acoustic Riemann problem along the in-plane line of centres e = (dr, dz)/|.|
/// gives p*, u*; the in-plane part takes the contact velocity,
/// (v_i - v_j) . G -> 2 (v_i - u* e) . G, the hoop part stays, and the pressure
/// factor is f = 2 p*/(rho_i rho_j). With momentum -m_j f (A, Z) and energy
/// m_j f work the pair conserves z-momentum and the total energy exactly
/// (e . G is symmetric in i, j and u* changes sign with e).
struct RingContact {
  double f;                 ///< 2 p*/(rho_i rho_j)
  double work;              ///< (v_i - u* e) . G + (v_ri + v_rj)(A + B)/4: de_i += m_j f work
  double divergence;        ///< 2 (v_i - u* e) . G + (v_ri + v_rj)(A + B)/2: as d_ij in the continuity sum
  double plane_divergence;  ///< 2 (v_i - u* e) . G: as the in-plane part, for the smoothing length
};

/// The ring pair's terms from a solved contact state cs (p*, u* along the
/// in-plane e = (er, ez)): the contact of two materials below, and the
/// Riemann pair within one material (physics/riemann_pair.hpp,
/// docs/theory/rz.md 9).
inline RingContact ring_contact_terms(const RingKernelValue& k, double er, double ez, const ContactState& cs,
                                      double v_ri, double v_zi, double v_rj, double rho_i, double rho_j) {
  const double Gr = 0.5 * (k.dw_dr - k.dw_drp), Gz = k.dw_dz;
  const double plane = 2.0 * ((v_ri - cs.u * er) * Gr + (v_zi - cs.u * ez) * Gz);
  const double hoop = 0.5 * (v_ri + v_rj) * (k.dw_dr + k.dw_drp);
  return {contact_pair_factor(cs.p, rho_i, rho_j), 0.5 * (plane + hoop), plane + hoop, plane};
}

inline RingContact ring_contact_pair(const RingKernelValue& k, double dr, double dz, double v_ri, double v_zi,
                                     double v_rj, double v_zj, double p_i, double rho_i, double c_i, double p_j,
                                     double rho_j, double c_j) {
  const double len = std::sqrt(dr * dr + dz * dz);
  const double er = dr / len, ez = dz / len;
  const ContactState cs = acoustic_contact(p_i, v_ri * er + v_zi * ez, rho_i * c_i, p_j, v_rj * er + v_zj * ez,
                                           rho_j * c_j);
  return ring_contact_terms(k, er, ez, cs, v_ri, v_zi, v_rj, rho_i, rho_j);
}

}  // namespace blastsph::physics
