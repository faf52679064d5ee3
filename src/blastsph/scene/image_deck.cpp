// [[images]]: PNG pictures of one scalar particle field at given times.
// Every key is documented in docs/deck.md, section 19.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>
#include <toml++/toml.h>

#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

namespace {

// Scalar fields a picture may show: the scalar arrays of the particle store
// (docs/deck.md section 8; the explosive and rz ones exist only in such runs,
// which the driver checks once the particles are built) and two magnitudes.
const std::vector<std::string>& image_fields() {
  static const std::vector<std::string> f = {
      "pressure", "density", "internal_energy", "velocity_magnitude", "acceleration_magnitude",
      "sound_speed", "h", "mass", "dx0", "material", "id", "density_rate", "energy_rate", "h_rate",
      "mu_max", "burn_fraction", "lighting_time", "burnout_V", "burnout_pressure", "burnout_term",
      "mass_per_radian", "hoop_strain_rate", "von_mises_stress", "plastic_strain", "failed"};
  return f;
}

// The colormaps of matplotlib (matplotlib.colormaps(), 3.6), each also
// reversed with the suffix "_r".
const std::vector<std::string>& colormaps() {
  static const std::vector<std::string> c = [] {
    const std::vector<std::string> base = {
        "Accent", "Blues", "BrBG", "BuGn", "BuPu", "CMRmap", "Dark2", "GnBu", "Greens", "Greys", "OrRd",
        "Oranges", "PRGn", "Paired", "Pastel1", "Pastel2", "PiYG", "PuBu", "PuBuGn", "PuOr", "PuRd",
        "Purples", "RdBu", "RdGy", "RdPu", "RdYlBu", "RdYlGn", "Reds", "Set1", "Set2", "Set3", "Spectral",
        "Wistia", "YlGn", "YlGnBu", "YlOrBr", "YlOrRd", "afmhot", "autumn", "binary", "bone", "brg", "bwr",
        "cividis", "cool", "coolwarm", "copper", "cubehelix", "flag", "gist_earth", "gist_gray",
        "gist_heat", "gist_ncar", "gist_rainbow", "gist_stern", "gist_yarg", "gnuplot", "gnuplot2", "gray",
        "hot", "hsv", "inferno", "jet", "magma", "nipy_spectral", "ocean", "pink", "plasma", "prism",
        "rainbow", "seismic", "spring", "summer", "tab10", "tab20", "tab20b", "tab20c", "terrain", "turbo",
        "twilight", "twilight_shifted", "viridis", "winter"};
    std::vector<std::string> all = base;
    for (const std::string& b : base) all.push_back(b + "_r");
    return all;
  }();
  return c;
}

// A choice from a long list: the error names the nearest entry instead of
// listing them all.
std::string get_long_choice(const io::DeckTable& t, const char* key, const std::vector<std::string>& choices,
                            const std::string& fallback, const char* what) {
  const std::string s = t.get_string_or(key, fallback);
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string near;
  try {
    t.get_choice(key, choices);
  } catch (const io::DeckError& e) {
    const auto p = e.message().find("; did you mean");
    if (p != std::string::npos) near = e.message().substr(p);
  }
  throw t.error(key, fmt::format("unknown {} '{}'{}", what, s, near));
}

// [[xmin, ymin], [xmax, ymax]] (one number per corner in 1d)
void read_region(const io::DeckTable& t, int n, ImageSpec& im) {
  const toml::node* node = t.raw("region");
  if (node == nullptr) return;
  const std::string want = n == 1 ? "[[xmin], [xmax]]" : "[[xmin, ymin], [xmax, ymax]]";
  const toml::array* a = node->as_array();
  if (a == nullptr || a->size() != 2) throw t.error("region", "expected " + want);
  std::vector<double> corner[2];
  for (int c = 0; c < 2; ++c) {
    const toml::array* p = (*a)[static_cast<std::size_t>(c)].as_array();
    if (p == nullptr || static_cast<int>(p->size()) != n) throw t.error("region", "expected " + want);
    for (const toml::node& v : *p) {
      const std::optional<double> d = v.value<double>();
      if (!d || !std::isfinite(*d)) throw t.error("region", "expected " + want + " of finite numbers");
      corner[c].push_back(*d);
    }
  }
  for (int k = 0; k < n; ++k)
    if (!(corner[1][k] > corner[0][k]))
      throw t.error("region", "the second corner must be greater than the first in every coordinate");
  im.has_region = true;
  im.region_min = corner[0];
  im.region_max = corner[1];
  t.set_resolved("region", *node);
}

}  // namespace

void parse_images(const io::DeckTable& root, RunSpec& spec) {
  std::set<std::string> names;
  for (const io::DeckTable& t : root.array_of_tables("images")) {
    ImageSpec im;
    im.table = t;
    if (const auto f = t.find_string("field"); f && (*f == "velocity" || *f == "acceleration"))
      throw t.error("field", fmt::format("'{}' is a vector field; use '{}_magnitude'", *f, *f));
    im.field = t.get_choice("field", image_fields());
    im.times = t.get_vec("times", -1, io::Range::non_negative());
    if (im.times.empty()) throw t.error("times", "give at least one time");
    for (std::size_t k = 0; k < im.times.size(); ++k) {
      if (k > 0 && !(im.times[k] > im.times[k - 1])) throw t.error("times", "the times must be increasing");
      if (im.times[k] > spec.numerics.t_end)
        throw t.error("times", fmt::format("time {} lies after numerics.t_end = {}", im.times[k],
                                           spec.numerics.t_end));
    }
    if (const toml::node* r = t.raw("range"); r != nullptr && r->is_string()) {
      t.get_choice("range", {"auto"});
    } else if (r != nullptr) {
      const std::vector<double> v = t.get_vec("range", 2);
      if (!(v[1] > v[0])) throw t.error("range", fmt::format("max must be > min, got [{}, {}]", v[0], v[1]));
      im.auto_range = false;
      im.range_min = v[0];
      im.range_max = v[1];
    } else {
      t.get_choice("range", {"auto"}, "auto");
    }
    im.colormap = get_long_choice(t, "colormap", colormaps(), "viridis", "matplotlib colormap");
    read_region(t, spec.dim == 1 ? 1 : 2, im);
    im.units = t.get_choice("units", {"mm", "m"}, "mm");
    im.name = t.get_string_or("name", im.field);
    if (const auto m = t.find_string("material")) im.material = material_by_name(t, "material", spec, *m);
    if (im.name.empty() || im.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                      "0123456789_-.") != std::string::npos)
      throw t.error("name", "a file stem of letters, digits, '_', '-' and '.' only");
    if (!names.insert(im.name).second)
      throw t.error("name", fmt::format("two [[images]] entries are both called '{}'; give each its own 'name'",
                                        im.name));
    spec.images.push_back(std::move(im));
  }
}

}  // namespace blastsph
