#pragma once
/// \file config.hpp
/// Numerical settings of a run (the [numerics] table of a deck).
#include <cstdint>
#include <limits>

#include "blastsph/core/kernel.hpp"
#include <vector>

#include "blastsph/physics/smoothing_length.hpp"
#include "blastsph/solver/ghosts.hpp"

namespace blastsph {

enum class DensityModel { continuity, summation };
enum class Integrator { leapfrog, predictor_corrector };
/// RZ only (docs/theory/rz.md 3, 4): ring kernel (Omang et al. 2006) or 2-D kernel with
/// area density and hoop terms (Garcia-Senz et al. 2012).
enum class RzFormulation { ring, area };
/// RZ only: how the axis r = 0 is treated (docs/theory/rz.md 6).
enum class AxisTreatment { dynamic_boundary, mirror };
/// RZ dynamic_boundary: the cut-off r0 of the Lennard-Jones force, the local
/// particle spacing h/h_factor (default) or h itself (docs/theory/rz.md 6).
enum class AxisR0 { spacing, h };
/// RZ ring formulation: radial pressure gradient of the rings next to the
/// axis, zero-order consistent (default) or the conservative Lagrangian form.
enum class AxisGradient { consistent, conservative };

/// Pairs of two different materials (docs/theory/sph.md 15): the interparticle
/// contact forms (Parshikov & Medin 2002, default) or the single-material
/// forms of every other pair. 1d, 2d, 3d only; rz always uses the latter.
enum class InterfaceModel { contact, standard };
/// The pressure work in de_i/dt (docs/theory/sph.md 7): half of each pair's
/// p_i/rho_i^2 + p_j/rho_j^2 (symmetric, Monaghan 1992 eq. 3.10) or the whole
/// of p_i/rho_i^2 (own pressure, Monaghan 1992 eq. 2.23 form); both conserve
/// the total energy with the momentum equation.
enum class EnergyEquation { symmetric, own_pressure };
/// Rigid wall ([wall], docs/theory/sensor.md 2): mirror ghosts (Libersky et
/// al. 1993) or fixed boundary particles with extrapolated pressure (Adami,
/// Hu & Adams 2012).
enum class WallModel { mirror, boundary_particles };

struct NumericsConfig {
  kernel::KernelType kernel = kernel::KernelType::cubic_spline;
  double h_factor = 1.3;
  physics::HModel h_model = physics::HModel::benz;
  double h_min = 0.0;
  double h_max = std::numeric_limits<double>::infinity();
  DensityModel density = DensityModel::continuity;
  Integrator integrator = Integrator::leapfrog;
  double cfl = 0.3;
  InterfaceModel interface = InterfaceModel::contact;
  EnergyEquation energy_equation = EnergyEquation::symmetric;
  int shepard_every = 0;          ///< 0 = off
  int reorder_every = 20;         ///< space-filling-curve reorder period [steps]
  /// Keep the neighbour lists even where one pair pass reads them (no deck
  /// key: the benchmark sets it, so that the rates stage is the pair loop
  /// alone and the query is timed in the neighbour stage; docs/performance.md).
  bool keep_neighbour_lists = false;
  double t_end = 0.0;
  double dt_min = 1e-14;          ///< below this the run stops (dt collapse)
  double dt_max = std::numeric_limits<double>::infinity();
  double energy_error_max = 0.05; ///< relative total-energy error that stops a run
  std::int64_t max_steps = 100000000;
  // --- RZ geometry only (ignored elsewhere)
  RzFormulation rz_formulation = RzFormulation::ring;
  AxisTreatment axis = AxisTreatment::dynamic_boundary;
  double beta_axis = 0.001;       ///< Lennard-Jones coefficient of dynamic_boundary (docs/theory/rz.md)
  AxisR0 axis_r0 = AxisR0::spacing;
  AxisGradient axis_gradient = AxisGradient::consistent;
  /// Mirror planes ([[symmetry_planes]] of the deck; boundary, not numerics,
  /// but resolved with them).
  std::vector<SymmetryPlane> symmetry_planes;
  /// Rigid walls of finite extent ([wall] of the deck, docs/theory/sensor.md 2):
  /// mirror planes restricted to a rectangle, applied after the symmetry
  /// planes; the solver keeps the acceleration the wall ghosts give each real
  /// particle (SolverInterface::wall_accelerations). Empty: no wall.
  std::vector<SymmetryPlane> walls;
  WallModel wall_model = WallModel::mirror;
  double wall_spacing = 0.0;  ///< lattice spacing of the boundary particles [m]
};

}  // namespace blastsph
