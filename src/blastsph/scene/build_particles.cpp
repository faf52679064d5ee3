#include "blastsph/scene/build_particles.hpp"

#include <cmath>
#include <string>
#include <numbers>

#include "blastsph/core/kernel.hpp"
#include "blastsph/scene/detonators.hpp"
#include "blastsph/solver/solid_fields.hpp"
#include "blastsph/scene/lattice.hpp"

namespace blastsph {

namespace {

template <int D>
Vec<D> to_vec(const std::vector<double>& a) {
  Vec<D> v{};
  for (int k = 0; k < D; ++k) v[k] = a[static_cast<std::size_t>(k)];
  return v;
}

template <int D>
void deposit_energy(Particles<D>& P, const EnergyDepositSpec& d, bool rz) {
  // kernel-weighted: particle i gets E m_i W_i / sum_j m_j W_j with a cubic
  // spline whose support equals the deposit radius. In rz the particles are
  // rings of full mass and a deposit centred on the axis is a 3-D sphere: the
  // weight is the 3-D spline of the (r, z) distance, so the deposit is the
  // one a 3-D run gets.
  const Vec<D> c = to_vec<D>(d.center);
  std::vector<double> w(P.size(), 0.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double dist = norm(P.x[i] - c);
    w[i] = P.m[i] * (rz ? kernel::CubicSpline<3>::w(dist, 0.5 * d.radius)
                        : kernel::CubicSpline<D>::w(dist, 0.5 * d.radius));
    sum += w[i];
  }
  if (!(sum > 0.0))
    throw d.table->error("radius", "no particle lies within the deposit radius; increase it");
  for (std::size_t i = 0; i < P.size(); ++i)
    if (w[i] > 0.0) P.e[i] += d.energy * w[i] / (sum * P.m[i]);
}

}  // namespace

template <int D>
Particles<D> build_particles(const RunSpec& spec) {
  Particles<D> P;
  // rz: coordinates (r, z), r = (i + 1/2) dr from the axis; a particle is a
  // ring of full mass m = rho 2 pi r dr dz (docs/theory/rz.md 1)
  const bool rz = spec.geometry == "rz";
  std::vector<uint32_t> shape_of;  // index in spec.shapes of each particle (carving check)
  for (std::size_t si = 0; si < spec.shapes.size(); ++si) {
    const ShapeSpec& s = spec.shapes[si];
    LatticeFill<D> fill = fill_shape<D>(s);
    // clip to the domain box (shapes reach beyond it only across symmetry planes)
    std::erase_if(fill.points, [&](const Vec<D>& p) {
      for (int k = 0; k < D; ++k)
        if (p[k] < spec.domain_min[static_cast<std::size_t>(k)] || p[k] > spec.domain_max[static_cast<std::size_t>(k)])
          return true;
      return false;
    });
    if (fill.points.empty())
      throw s.table->error("spacing", "the shape holds no lattice point at this spacing");
    // carve: drop earlier particles inside this shape
    std::vector<uint32_t> keep;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (!inside_shape<D>(s, P.x[i])) keep.push_back(static_cast<uint32_t>(i));
    if (keep.size() != P.size()) {
      // an earlier shape of another material that this one removes entirely is
      // an ordering mistake (the enclosing shape must come first, docs/deck.md 9)
      std::vector<std::size_t> before(si, 0), left(si, 0);
      for (uint32_t j : shape_of) ++before[j];
      for (uint32_t i : keep) ++left[shape_of[i]];
      for (std::size_t j = 0; j < si; ++j) {
        const ShapeSpec& e = spec.shapes[j];
        if (before[j] > 0 && left[j] == 0 && e.material != s.material)
          throw e.table->error(
              "material", "every particle of this shape lies inside the later shapes[" + std::to_string(si) +
                              "] of another material, which replaces them (a later shape carves an earlier "
                              "one): list the enclosing shape first");
      }
      std::vector<uint32_t> kept_shape(keep.size());
      for (std::size_t k = 0; k < keep.size(); ++k) kept_shape[k] = shape_of[keep[k]];
      shape_of = std::move(kept_shape);
      P.permute(keep);  // keep[k] < size, so this gathers the kept ones first
      P.resize(keep.size());
    }
    const Material& mat = spec.materials[static_cast<std::size_t>(s.material)];
    const double e = s.internal_energy ? *s.internal_energy
                                       : eos::internal_energy_for_pressure(mat.eos, s.density, *s.pressure);
    const std::size_t n0 = P.size();
    P.resize(n0 + fill.points.size());
    shape_of.resize(P.size(), static_cast<uint32_t>(si));
    for (std::size_t a = 0; a < fill.points.size(); ++a) {
      const std::size_t i = n0 + a;
      P.x[i] = fill.points[a];
      P.v[i] = to_vec<D>(s.velocity);
      P.rho[i] = s.density;
      P.e[i] = e;
      P.m[i] = s.density * fill.cell_volume * (rz ? 2.0 * std::numbers::pi * fill.points[a][0] : 1.0);
      P.dx0[i] = fill.spacing;
      P.h[i] = spec.numerics.h_factor * fill.spacing;
      P.mat[i] = s.material;
      P.active[i] = 1;
    }
  }
  for (std::size_t i = 0; i < P.size(); ++i) P.id[i] = static_cast<int32_t>(i);
  if (rz) {
    // mass per radian m / 2 pi = rho r dr dz: grows with r (docs/theory/rz.md 1;
    // docs/theory/materials.md 11, `sphere-1kg`)
    std::vector<double>& mpr = P.extra_field("mass_per_radian");
    for (std::size_t i = 0; i < P.size(); ++i) mpr[i] = P.m[i] / (2.0 * std::numbers::pi);
  }
  if (solid::any_strength(spec.materials)) solid::create_fields(P);  // docs/theory/solids.md 8
  for (const EnergyDepositSpec& d : spec.deposits) deposit_energy(P, d, rz);
  assign_lighting_times(P, spec);
  return P;
}

template Particles<1> build_particles<1>(const RunSpec&);
template Particles<2> build_particles<2>(const RunSpec&);
template Particles<3> build_particles<3>(const RunSpec&);

}  // namespace blastsph
