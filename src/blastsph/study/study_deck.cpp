/// \file study_deck.cpp
/// Reading and checking a study deck (docs/study.md 5).
#include "blastsph/study/study_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <set>

#include "blastsph/io/deck_reader.hpp"
#include "blastsph/study/gauge_responses.hpp"
#include "blastsph/study/metamodel.hpp"

namespace blastsph::study {

namespace {

bool is_column_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::size_t parameter_index(const io::DeckTable& t, const std::string& key, const std::vector<Parameter>& ps) {
  const std::string name = t.get_string(key);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps[i].name == name) return i;
  throw t.error(key, fmt::format("no [[parameters]] entry named '{}'", name));
}

}  // namespace

StudySpec read_study_deck(const std::filesystem::path& file) {
  io::Deck deck = io::Deck::load(file.string());
  io::DeckTable root = deck.root();
  StudySpec s;
  s.file = file;
  s.title = root.get_string_or("title", "");
  const auto params = root.array_of_tables("parameters");
  if (params.empty()) throw root.error("parameters", "at least one [[parameters]] entry is required");
  std::set<std::string> names;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = params[i];
    Parameter par;
    par.name = p.get_string("name");
    if (!is_column_name(par.name)) throw p.error("name", "must be letters, digits and '_' only (a CSV column)");
    if (!names.insert(par.name).second) throw p.error("name", fmt::format("parameter '{}' given twice", par.name));
    par.key = p.get_string_or("key", "");
    if (p.has("values")) {
      par.values = p.get_vec("values");
      if (par.values.empty()) throw p.error("values", "needs at least one value");
      if (p.has("min") || p.has("max")) throw p.error("values", "give either 'values' or 'min' and 'max', not both");
      par.range = {*std::min_element(par.values.begin(), par.values.end()),
                   *std::max_element(par.values.begin(), par.values.end())};
    } else {
      par.range.lo = p.get_double("min");
      par.range.hi = p.get_double("max", io::Range::greater_than(par.range.lo));
    }
    if (p.has("decks")) {
      // levels that are whole decks (docs/study.md 5.1)
      par.decks = p.get_string_vec("decks");
      if (par.values.empty()) throw p.error("decks", "needs 'values': the number that stands for each deck");
      if (par.decks.size() != par.values.size())
        throw p.error("decks", fmt::format("{} decks for {} values: give one deck per value", par.decks.size(),
                                           par.values.size()));
      if (!par.key.empty()) throw p.error("key", "a parameter with 'decks' substitutes no key: remove 'key'");
      if (std::set<double>(par.values.begin(), par.values.end()).size() != par.values.size())
        throw p.error("values", "the values of a parameter with 'decks' must differ (each names one deck)");
      if (s.variant) throw p.error("decks", "only one parameter may list decks");
      s.variant = i;
    }
    s.parameters.push_back(std::move(par));
  }

  // the base decks: `base`, or the decks of the variant parameter
  const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
  std::vector<std::pair<std::string, const io::DeckTable*>> base_names;  // as written, and where
  if (s.variant) {
    if (root.has("base"))
      throw root.error("base", fmt::format("give either 'base' or the decks of parameter '{}', not both",
                                           s.parameters[*s.variant].name));
    for (const auto& d : s.parameters[*s.variant].decks) base_names.emplace_back(d, &params[*s.variant]);
  } else {
    base_names.emplace_back(root.get_string("base"), &root);
  }
  std::vector<std::unique_ptr<BaseDeck>> base_decks;
  for (const auto& [name, where] : base_names) {
    s.bases.push_back(folder / name);
    try {
      base_decks.push_back(std::make_unique<BaseDeck>(s.bases.back()));
    } catch (const std::exception& e) {
      throw where->error(s.variant ? "decks" : "base", fmt::format("cannot use the base deck: {}", e.what()));
    }
  }
  s.base = s.bases.front();
  s.spots_of.resize(s.bases.size());
  auto locate = [&](const io::DeckTable& t, const char* key, const std::string& path) {
    for (std::size_t b = 0; b < base_decks.size(); ++b) {
      try {
        s.spots_of[b].push_back(base_decks[b]->locate(path));
      } catch (const std::invalid_argument& e) {
        throw t.error(key, fmt::format("{} (base deck {})", e.what(), s.bases[b].string()));
      }
    }
  };
  for (std::size_t i = 0; i < s.parameters.size(); ++i)
    if (!s.parameters[i].key.empty()) locate(params[i], "key", s.parameters[i].key);

  const io::DeckTable smp = root.table("sampler");
  SamplerSpec& sm = s.sampler;
  sm.type = smp.get_choice("type", {"grid", "monte_carlo", "latin_hypercube", "fibonacci_cap"});
  const bool grid = sm.type == "grid";
  if (grid) {
    bool ranged = false;
    for (const auto& p : s.parameters) ranged = ranged || p.values.empty();
    if (ranged) sm.levels = static_cast<int>(smp.get_int("levels", io::Range::at_least(1)));
  } else {
    sm.count = static_cast<int>(smp.get_int("count", io::Range::at_least(1)));
    for (std::size_t i = 0; i < s.parameters.size(); ++i)
      if (!s.parameters[i].values.empty())
        throw params[i].error("values", fmt::format("listed values need sampler type 'grid' (the sampler is '{}'); "
                                                    "give min and max",
                                                    sm.type));
  }
  // fibonacci_cap: the seed of the Monte Carlo and Latin hypercube samples drawn beside it in designs.png
  if (sm.type != "grid")
    sm.seed = static_cast<std::uint64_t>(smp.get_int_or("seed", 1, io::Range::at_least(0)));
  OrientationSpec& o = s.orientation;
  if (const auto ot = root.find_table("orientation")) {
    o.given = true;
    o.zenith = parameter_index(*ot, "zenith", s.parameters);
    o.azimuth = parameter_index(*ot, "azimuth", s.parameters);
    if (o.zenith == o.azimuth) throw ot->error("azimuth", "must name another parameter than 'zenith'");
    const Interval z = s.parameters[o.zenith].range;
    if (z.lo < 0.0 || z.hi > 180.0)
      throw params[o.zenith].error("max", "a zenith angle range must lie in [0, 180] degrees");
    o.axis_key = ot->get_string_or("axis", "");
    if (!o.axis_key.empty()) {
      for (int c = 0; c < 3; ++c) locate(*ot, "axis", fmt::format("{}[{}]", o.axis_key, c));
      bool fourth = false;
      for (const auto& b : base_decks) {
        try {
          b->locate(o.axis_key + "[3]");
          fourth = true;
        } catch (const std::invalid_argument&) {
        }
      }
      if (fourth)
        throw ot->error("axis", fmt::format("'{}' must be an array of 3 numbers in the base deck", o.axis_key));
    }
  }
  for (std::size_t i = 0; i < s.parameters.size(); ++i)
    if (s.parameters[i].key.empty() && s.parameters[i].decks.empty() &&
        (o.axis_key.empty() || (i != o.zenith && i != o.azimuth)))
      throw params[i].error("key", "required key is missing (only a parameter with 'decks' and the zenith and "
                                   "azimuth of an [orientation] with 'axis' may go without one)");
  if (s.variant && !grid)
    throw smp.error("type", fmt::format("parameter '{}' lists decks: its levels need sampler type 'grid'",
                                        s.parameters[*s.variant].name));
  if (sm.type == "fibonacci_cap") {
    if (s.parameters.size() != 2 || !o.given)
      throw smp.error("type", "fibonacci_cap needs exactly two parameters, named as zenith and azimuth in [orientation]");
  }
  sm.corners = smp.get_bool_or("corners", false);
  if (smp.has("extra")) {
    const toml::node* raw = smp.raw("extra");
    const toml::array* rows = raw->as_array();
    if (rows == nullptr) throw smp.error("extra", "expected an array of designs, e.g. [[0.0, 0.0], [45.0, 90.0]]");
    for (const auto& row : *rows) {
      const toml::array* r = row.as_array();
      if (r == nullptr || r->size() != s.parameters.size())
        throw smp.error("extra", fmt::format("each extra design needs {} numbers (one per parameter)",
                                             s.parameters.size()));
      std::vector<double> d;
      for (const auto& v : *r) {
        const auto x = v.value<double>();
        if (!x || !std::isfinite(*x)) throw smp.error("extra", "each extra design value must be a finite number");
        d.push_back(*x);
      }
      if (s.variant) {
        try {
          base_index(s, d);
        } catch (const std::invalid_argument& e) {
          throw smp.error("extra", e.what());
        }
      }
      sm.extra.push_back(std::move(d));
    }
  }
  smp.finish();

  s.responses = root.get_string_vec("responses");
  if (s.responses.empty()) throw root.error("responses", "at least one response (a summary.json key) is required");
  for (const auto& r : s.responses) {
    try {
      gauge_response(r);
    } catch (const std::invalid_argument& e) {
      throw root.error("responses", e.what());
    }
  }
  s.metamodels = root.get_string_vec_or("metamodels", metamodel_names());
  for (const auto& m : s.metamodels)
    if (std::find(metamodel_names().begin(), metamodel_names().end(), m) == metamodel_names().end())
      throw root.error("metamodels", fmt::format("unknown metamodel '{}' (known: linear, quadratic, mls, kriging)", m));
  const io::DeckTable run = root.optional_table("run");
  s.threads = static_cast<int>(run.get_int_or("threads", 1, io::Range::at_least(1)));
  s.scale = run.get_double_or("scale", 1.0, io::Range::positive());
  deck.check_all();
  s.spots = s.spots_of.front();
  return s;
}

std::vector<double> substituted_values(const StudySpec& spec, const std::vector<double>& design) {
  std::vector<double> v;
  for (std::size_t j = 0; j < spec.parameters.size(); ++j)
    if (!spec.parameters[j].key.empty()) v.push_back(design[j]);
  if (!spec.orientation.axis_key.empty()) {
    constexpr double deg = std::numbers::pi / 180.0;
    const double phi = design[spec.orientation.zenith] * deg, theta = design[spec.orientation.azimuth] * deg;
    v.push_back(std::sin(phi) * std::cos(theta));
    v.push_back(std::sin(phi) * std::sin(theta));
    v.push_back(std::cos(phi));
  }
  return v;
}

std::size_t base_index(const StudySpec& spec, const std::vector<double>& design) {
  if (!spec.variant) return 0;
  const Parameter& p = spec.parameters[*spec.variant];
  const double v = design.at(*spec.variant);
  for (std::size_t l = 0; l < p.values.size(); ++l)
    if (std::abs(v - p.values[l]) <= 1e-12 * std::max(1.0, std::abs(p.values[l]))) return l;
  throw std::invalid_argument(fmt::format("parameter '{}' = {} is none of its listed values (each names a deck)",
                                          p.name, v));
}

Designs plan_designs(const StudySpec& spec) {
  std::vector<Interval> box;
  for (const auto& p : spec.parameters) box.push_back(p.range);
  const SamplerSpec& sm = spec.sampler;
  Designs d;
  if (sm.type == "grid") {
    std::vector<std::vector<double>> levels;
    for (const auto& p : spec.parameters) levels.push_back(p.values.empty() ? even_levels(p.range, sm.levels) : p.values);
    d = grid_design(levels);
  } else if (sm.type == "monte_carlo") {
    d = monte_carlo_design(box, sm.count, sm.seed);
  } else if (sm.type == "latin_hypercube") {
    d = latin_hypercube_design(box, sm.count, sm.seed);
  } else {
    const OrientationSpec& o = spec.orientation;
    const Designs cap = fibonacci_cap_design(box[o.zenith], box[o.azimuth], sm.count);
    for (const auto& c : cap) {
      std::vector<double> row(2);
      row[o.zenith] = c[0];
      row[o.azimuth] = c[1];
      d.push_back(row);
    }
  }
  if (sm.corners) d = append_unique(std::move(d), corner_designs(box), box);
  return append_unique(std::move(d), sm.extra, box);
}

}  // namespace blastsph::study
