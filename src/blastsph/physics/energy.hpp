#pragma once
/// \file energy.hpp
/// Internal energy equation (docs/theory/sph.md 7; Monaghan 1992 eq. 3.10):
///   de_i/dt = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad_i W_ij
/// With the momentum equation this conserves total energy exactly in the
/// time-continuous limit (the pair work is split evenly between i and j).
namespace blastsph::physics {

/// Contribution of neighbour j to de_i/dt.
inline double energy_pair(double m_j, double momentum_factor, double vij_dot_gradw) {
  return 0.5 * m_j * momentum_factor * vij_dot_gradw;
}

/// The pressure part of the pair factor that the energy equation uses
/// (docs/theory/sph.md 7): p_i/rho_i^2 + p_j/rho_j^2 for the symmetric form,
/// 2 p_i/rho_i^2 for the own-pressure form
///   de_i/dt = p_i/rho_i^2 sum_j m_j v_ij . grad_i W_ij + 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij,
/// which makes de_i/dt = (p_i/rho_i^2) drho_i/dt of the summation density
/// away from shocks: a particle's energy follows its own pressure, so an
/// expanding particle whose pressure is proportional to e (ideal gas, JWL far
/// from the solid density) never reaches a negative e, whatever its
/// neighbours' pressures. Summing over i, the pair gets p_i/rho_i^2 +
/// p_j/rho_j^2 as in the momentum equation, so the total is conserved too.
inline double energy_pressure_factor(bool own_pressure, double pr_i, double pr_j) {
  return own_pressure ? 2.0 * pr_i : pr_i + pr_j;
}

}  // namespace blastsph::physics
