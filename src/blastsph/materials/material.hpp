#pragma once
/// \file material.hpp
/// A material is an EOS plus optional models (strength, burn), composed.
#include <limits>
#include <string>

#include <optional>

#include "blastsph/materials/burn/programmed_burn.hpp"
#include "blastsph/materials/eos_model.hpp"
#include "blastsph/materials/strength/strength.hpp"

namespace blastsph {

struct Material {
  std::string name;
  eos::EosModel eos;
  /// Cavitation / pressure floor [Pa]: p = max(p, p_min) (docs/theory/materials.md 6.5).
  double p_min = -std::numeric_limits<double>::infinity();
  /// Monaghan viscosity coefficients; a pair uses the mean of its two materials.
  double alpha = 1.0;
  double beta = 2.0;
  /// Pairs of two particles of this material: the second-order Riemann pair
  /// (physics/riemann_pair.hpp, docs/theory/sph.md 16) instead of the
  /// Monaghan viscosity (deck `pair_model = "riemann"`); alpha and beta then
  /// only enter its pairs with other materials and the time step.
  bool riemann = false;
  /// Programmed burn of a high explosive (docs/theory/materials.md 2); `dx` is taken per
  /// particle from its initial spacing. Absent for inert materials.
  std::optional<burn::BurnParams> burn;
  /// Chemical energy per unit mass E0/rho0 [J/kg] of an explosive: the
  /// default initial e, and what a burn fraction F releases (F e_chem).
  double e_chem = 0.0;
  /// Strength of a solid (docs/theory/solids.md): deviatoric stress, yield,
  /// artificial stress. Absent for fluids, whose deviatoric stress is zero.
  std::optional<strength::Params> strength;
  /// Library name this material came from ("" for an explicit eos).
  std::string library;
};

}  // namespace blastsph
