// [[gauges]] (single points) and [[gauge_arcs]] (gauges every step_deg on a
// circle arc, 2d and rz) of a deck. Every key is documented in docs/deck.md.
#include <cmath>
#include <numbers>
#include <fmt/format.h>
#include <set>

#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

namespace {

int material_index(const io::DeckTable& t, const RunSpec& spec) {
  const auto name = t.find_string("material");
  return name ? material_by_name(t, "material", spec, *name) : -1;
}

void check_inside(const io::DeckTable& t, const char* key, const RunSpec& spec, const std::vector<double>& x) {
  for (int k = 0; k < spec.dim; ++k)
    if (x[k] < spec.domain_min[k] || x[k] > spec.domain_max[k])
      throw t.error(key, "gauge lies outside the [domain] box");
}

}  // namespace

void parse_gauges(const io::DeckTable& root, RunSpec& spec) {
  std::set<std::string> names;
  auto add = [&](const io::DeckTable& t, const char* key, GaugeSpec g) {
    if (!names.insert(g.name).second) throw t.error(key, "duplicate gauge name '" + g.name + "'");
    spec.gauges.push_back(std::move(g));
  };
  int k = 0;
  for (const io::DeckTable& t : root.array_of_tables("gauges")) {
    GaugeSpec g;
    g.name = t.get_string_or("name", fmt::format("g{}", k++));
    if (g.name.empty() || g.name.find_first_of(",\"\n") != std::string::npos)
      throw t.error("name", "a gauge name must be non-empty without commas or quotes");
    g.position = t.get_vec("position", spec.dim);
    check_inside(t, "position", spec, g.position);
    g.material = material_index(t, spec);
    g.p_ambient = t.get_double_or("p_ambient", 0.0);
    add(t, "name", g);
  }
  constexpr double kMaxArcGauges = 10000.0;
  for (const io::DeckTable& t : root.array_of_tables("gauge_arcs")) {
    if (spec.dim != 2) throw t.error("center", "[[gauge_arcs]] needs geometry 2d or rz");
    const std::string prefix = t.get_string_or("name", "theta");
    const std::vector<double> c = t.get_vec("center", 2);
    const double R = t.get_double("radius", io::Range::positive());
    const double a0 = t.get_double_or("from_deg", 0.0, io::Range::closed(0.0, 360.0));
    const double a1 = t.get_double_or("to_deg", 180.0, io::Range::closed(0.0, 360.0));
    const double da = t.get_double_or("step_deg", 10.0, io::Range::positive());
    if (a1 < a0) throw t.error("to_deg", "must be >= from_deg");
    const int mat = material_index(t, spec);
    const double pamb = t.get_double_or("p_ambient", 0.0);
    // in double first: a tiny step must neither overflow the int nor make
    // millions of gauges (docs/deck.md 17)
    const double steps = std::floor((a1 - a0) / da + 1e-9);
    if (steps + 1.0 > kMaxArcGauges)
      throw t.error("step_deg", fmt::format("gives {:.3g} gauges from from_deg to to_deg, more than {:g}; "
                                            "increase step_deg", steps + 1.0, kMaxArcGauges));
    const int n = static_cast<int>(steps);
    for (int i = 0; i <= n; ++i) {
      const double deg = a0 + i * da;
      const double th = deg * std::numbers::pi / 180.0;
      // theta from the lower end of the axis (-z, or -y in 2d), towards +r (+x)
      GaugeSpec g;
      g.name = fmt::format("{}{:g}", prefix, deg);
      g.position = {c[0] + R * std::sin(th), c[1] - R * std::cos(th)};
      if (std::abs(g.position[0]) < 1e-12 * R) g.position[0] = 0.0;
      check_inside(t, "radius", spec, g.position);
      g.material = mat;
      g.p_ambient = pamb;
      add(t, "name", g);
    }
  }
}

}  // namespace blastsph
