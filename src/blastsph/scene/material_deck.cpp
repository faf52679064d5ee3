// [[materials]] tables of a deck: a library entry (`material = "NAME"`) or an
// explicit `eos`, any parameter overridden by its keyword.
#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <set>

#include "blastsph/materials/explosives.hpp"
#include "blastsph/materials/library.hpp"
#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

namespace {

double parameter_range_check(const io::DeckTable& t, const std::string& key, double value) {
  // densities, sound speeds and gammas must be positive; others may be signed
  static const std::set<std::string> positive = {"rho0", "C", "c0", "gamma", "R1", "R2"};
  if (positive.count(key) && !(value > 0.0)) throw t.error(key, fmt::format("must be > 0, got {}", value));
  return value;
}

/// Programmed burn keys of an explosive material (docs/theory/materials.md 2): `burn`
/// (programmed | programmed_only | beta_only | none), `D`, `P_CJ`,
/// `lighting_factor`, and for a
/// non-JWL products EOS (gamma_law) `rho0` and `E0` [J/m^3]. A library
/// explosive (tnt, tnt_1515) burns by default with its own D and P_CJ.
void parse_burn(const io::DeckTable& t, Material& m, const std::string& lib) {
  const materials::Explosive* x = lib.empty() ? nullptr : materials::find_explosive(lib);
  m.library = lib;
  const bool jwl = std::holds_alternative<eos::jwl::Params>(m.eos);
  const bool gas = std::holds_alternative<eos::gamma_law::Params>(m.eos);
  const std::string mode =
      t.get_choice("burn", {"programmed", "programmed_only", "beta_only", "none"}, x ? "programmed" : "none");
  if (mode == "none") return;
  if (!jwl && !gas) throw t.error("burn", "a programmed burn needs eos 'jwl' or 'gamma_law'");
  burn::BurnParams b{};
  b.mode = mode == "programmed" ? burn::BurnMode::programmed
                                : (mode == "beta_only" ? burn::BurnMode::beta_only : burn::BurnMode::programmed_only);
  b.D = x ? t.get_double_or("D", x->D, io::Range::positive()) : t.get_double("D", io::Range::positive());
  b.P_CJ = x ? t.get_double_or("P_CJ", x->P_CJ, io::Range::positive()) : t.get_double("P_CJ", io::Range::positive());
  if (jwl) {
    const auto& j = std::get<eos::jwl::Params>(m.eos);
    b.rho0 = j.rho0;
    m.e_chem = j.E0 / j.rho0;
  } else {
    b.rho0 = t.get_double("rho0", io::Range::positive());
    m.e_chem = t.get_double("E0", io::Range::non_negative()) / b.rho0;
  }
  // absent: 0, each detonator's default (burn::default_lighting_factor)
  b.lighting_factor = t.get_double_or("lighting_factor", 0.0, io::Range{0.0, 1.0, false, true});
  if (!(b.P_CJ < b.rho0 * b.D * b.D))
    throw t.error("P_CJ", "must be below rho0 D^2 (the Rayleigh line needs V_CJ > 0)");
  b.dx = 0.0;  // per particle
  m.burn = b;
}

/// Keys of a solid's strength (docs/theory/solids.md, docs/deck.md 4.3).
const std::vector<std::string>& strength_keys() {
  static const std::vector<std::string> k = {"G", "yield_stress", "jc_A", "jc_B", "jc_n", "jc_C", "jc_eps_dot0",
                                             "jc_m", "T_room", "T_melt", "c_v", "artificial_stress",
                                             "artificial_stress_eps", "artificial_stress_n", "p_spall",
                                             "eps_fail", "gradient_correction"};
  return k;
}

/// `strength` = none | elastic | perfectly_plastic | johnson_cook and its
/// keys; a library solid (steel_4340) brings its own defaults.
void parse_strength(const io::DeckTable& t, Material& m, const std::optional<strength::Params>& lib) {
  const std::string mode = t.get_choice("strength", {"none", "elastic", "perfectly_plastic", "johnson_cook"},
                                        lib ? strength::model_name(lib->yield) : "none");
  if (mode == "none") {
    for (const std::string& k : strength_keys())
      if (t.has(k)) throw t.error(k, "only used by a material with strength (give 'strength')");
    return;
  }
  strength::Params s = lib ? *lib : strength::Params{};
  s.G = lib ? t.get_double_or("G", lib->G, io::Range::positive()) : t.get_double("G", io::Range::positive());
  const auto* jc_lib = lib ? std::get_if<strength::johnson_cook::Params>(&lib->yield) : nullptr;
  const auto num = [&](const char* key, const double* fallback, io::Range r) {
    return fallback ? t.get_double_or(key, *fallback, r) : t.get_double(key, r);
  };
  if (mode == "elastic") {
    s.yield = strength::Elastic{};
  } else if (mode == "perfectly_plastic") {
    const auto* pp = lib ? std::get_if<strength::PerfectlyPlastic>(&lib->yield) : nullptr;
    s.yield = strength::PerfectlyPlastic{num("yield_stress", pp ? &pp->yield_stress : nullptr, io::Range::positive())};
  } else {
    strength::johnson_cook::Params j{};
    const auto* d = jc_lib;
    j.A = num("jc_A", d ? &d->A : nullptr, io::Range::positive());
    j.B = num("jc_B", d ? &d->B : nullptr, io::Range::non_negative());
    j.n = num("jc_n", d ? &d->n : nullptr, io::Range::positive());
    j.C = num("jc_C", d ? &d->C : nullptr, io::Range::non_negative());
    j.eps_dot0 = num("jc_eps_dot0", d ? &d->eps_dot0 : nullptr, io::Range::positive());
    j.m = num("jc_m", d ? &d->m : nullptr, io::Range::positive());
    j.T_room = num("T_room", d ? &d->T_room : nullptr, io::Range::positive());
    j.T_melt = num("T_melt", d ? &d->T_melt : nullptr, io::Range::positive());
    j.c_v = num("c_v", d ? &d->c_v : nullptr, io::Range::positive());
    if (!(j.T_melt > j.T_room)) throw t.error("T_melt", fmt::format("must be above T_room = {}", j.T_room));
    s.yield = j;
  }
  if (mode != "perfectly_plastic" && t.has("yield_stress"))
    throw t.error("yield_stress", "only used with strength = \"perfectly_plastic\"");
  if (mode != "johnson_cook")
    for (const char* k : {"jc_A", "jc_B", "jc_n", "jc_C", "jc_eps_dot0", "jc_m", "T_room", "T_melt", "c_v"})
      if (t.has(k)) throw t.error(k, "only used with strength = \"johnson_cook\"");
  s.artificial_stress = t.get_bool_or("artificial_stress", s.artificial_stress);
  s.artificial_stress_eps = t.get_double_or("artificial_stress_eps", s.artificial_stress_eps,
                                            io::Range::closed(0.0, 1.0));
  s.artificial_stress_n = t.get_double_or("artificial_stress_n", s.artificial_stress_n, io::Range::positive());
  if (!s.artificial_stress)
    for (const char* k : {"artificial_stress_eps", "artificial_stress_n"})
      if (t.has(k)) throw t.error(k, "only used with artificial_stress = true");
  s.eps_fail = t.get_double_or("eps_fail", s.eps_fail, io::Range::positive());  // docs/theory/solids.md 9
  s.gradient_correction = t.get_bool_or("gradient_correction", s.gradient_correction);  // solids.md 2.1
  if (t.has("p_spall")) {
    if (t.has("p_min")) throw t.error("p_spall", "give either 'p_spall' or 'p_min', not both");
    m.p_min = t.get_double("p_spall", io::Range::less_than(0.0));
  }
  m.strength = s;
}

}  // namespace

std::vector<Material> parse_materials(const io::DeckTable& root, double alpha, double beta) {
  std::vector<Material> out;
  std::set<std::string> names;
  for (const io::DeckTable& t : root.array_of_tables("materials")) {
    Material m;
    m.name = t.get_string("name");
    if (!names.insert(m.name).second) throw t.error("name", "duplicate material name '" + m.name + "'");
    std::optional<std::string> lib = t.find_choice("material", materials::library_names());
    std::optional<std::string> eos_name = t.find_choice("eos", materials::eos_model_names());
    bool from_library = false;
    std::optional<strength::Params> lib_strength;
    if (lib) {
      auto entry = materials::find_library_material(*lib);
      lib_strength = entry->strength;
      m.eos = entry->eos;
      m.p_min = entry->p_min;
      from_library = true;
      if (eos_name && *eos_name != eos::model_name(m.eos))
        throw t.error("eos", "library material '" + *lib + "' uses eos '" + eos::model_name(m.eos) +
                                 "'; remove 'eos' or the library entry");
      t.set_resolved("eos", eos::model_name(m.eos));
    } else if (eos_name) {
      m.eos = *materials::eos_model_by_name(*eos_name);
    } else {
      throw t.error("eos", "required key is missing (give 'eos' or a library 'material')");
    }
    for (auto& [key, ptr] : materials::eos_parameter_keys(m.eos)) {
      if (from_library) *ptr = t.get_double_or(key, *ptr);
      else *ptr = t.get_double(key);
      parameter_range_check(t, key, *ptr);
    }
    if (std::holds_alternative<eos::ideal_gas::Params>(m.eos) ||
        std::holds_alternative<eos::gamma_law::Params>(m.eos)) {
      const double g = std::visit([](auto& p) -> double {
        if constexpr (requires { p.gamma; }) return p.gamma; else return 0.0; }, m.eos);
      if (!(g > 1.0)) throw t.error("gamma", fmt::format("must be > 1, got {}", g));
    }
    parse_burn(t, m, lib ? *lib : std::string());
    const double p_min = t.get_double_or("p_min", m.p_min);
    m.p_min = p_min;
    parse_strength(t, m, lib_strength);  // may set p_min from p_spall
    m.alpha = t.get_double_or("alpha", alpha, io::Range::non_negative());
    m.beta = t.get_double_or("beta", beta, io::Range::non_negative());
    m.riemann = t.get_choice("pair_model", {"viscosity", "riemann"}, "viscosity") == "riemann";
    out.push_back(std::move(m));
  }
  if (out.empty()) throw root.error("materials", "required key is missing (at least one [[materials]] table)");
  return out;
}

}  // namespace blastsph
