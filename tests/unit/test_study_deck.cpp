// Study deck reading and base-deck key substitution (src/blastsph/study/
// study_deck.hpp, deck_substitution.hpp; docs/study.md 5, docs/deck.md 21).
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "blastsph/io/deck_reader.hpp"
#include "blastsph/study/gauge_responses.hpp"
#include "blastsph/study/study_deck.hpp"

namespace bs = blastsph::study;
namespace fs = std::filesystem;

namespace {

const char* kBase = R"(# base deck
units = "SI"
geometry = "1d"

[domain]
min = [-1.5]
max = [1.5]   # a comment that stays

[[materials]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4

[[materials]]
name = "air"
eos = "ideal_gas"
gamma = 1.4

[[shapes]]
type = "box"
material = "gas"
min = [-1.0]
max = [0.0]
spacing = 0.01
density = 1
pressure = 1.0
)";

struct TempDir {
  fs::path dir;
  TempDir() {
    dir = fs::temp_directory_path() / ("blastsph_study_deck_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

}  // namespace

TEST(StudyDeck, KeysAreFoundByIndexAndByName) {
  TempDir t;
  const bs::BaseDeck base(t.write("base.toml", kBase));
  EXPECT_EQ(base.locate("materials.air.gamma").line, 17u);
  EXPECT_EQ(base.locate("materials[1].gamma").line, 17u);
  EXPECT_EQ(base.locate("materials.gas.gamma").line, 12u);
  EXPECT_EQ(base.locate("shapes[0].pressure").line, 26u);
  EXPECT_EQ(base.locate("domain.max[0]").line, 7u);
  EXPECT_EQ(base.locate("shapes[0].density").line, 25u);  // an integer is a number too
  for (const char* bad : {"materials.argon.gamma", "shapes[1].pressure", "domain.max[1]", "numerics.t_end",
                          "shapes[0].material", "domain.max", "materials..gamma", "shapes[x].min", "domain."})
    EXPECT_THROW(base.locate(bad), std::invalid_argument) << bad;
}

TEST(StudyDeck, SubstitutionKeepsTheRestOfTheText) {
  TempDir t;
  const bs::BaseDeck base(t.write("base.toml", kBase));
  const std::string out = base.substitute(
      {base.locate("domain.max[0]"), base.locate("materials.air.gamma"), base.locate("shapes[0].density")},
      {2.5, 1.67, 3.0});
  const toml::table tbl = toml::parse(out);
  EXPECT_EQ(tbl["domain"]["max"][0].value<double>(), 2.5);
  EXPECT_EQ(tbl["materials"][1]["gamma"].value<double>(), 1.67);
  EXPECT_EQ(tbl["materials"][0]["gamma"].value<double>(), 1.4);
  EXPECT_EQ(tbl["shapes"][0]["density"].value<double>(), 3.0);
  EXPECT_NE(out.find("max = [2.5]   # a comment that stays"), std::string::npos) << out;
  EXPECT_NE(out.find("gamma = 1.67\n"), std::string::npos);
  EXPECT_NE(out.find("density = 3.0\n"), std::string::npos);  // stays a float
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), std::count(kBase, kBase + std::strlen(kBase), '\n'));
}

TEST(StudyDeck, ReadsAStudyAndNamesLineAndKeyOfAFault) {
  TempDir t;
  t.write("base.toml", kBase);
  const std::string study = R"(base = "base.toml"
responses = ["steps"]

[[parameters]]
name = "p"
key = "shapes[0].pressure"
min = 0.5
max = 2.0

[[parameters]]
name = "g"
key = "materials.gas.gamma"
values = [1.2, 1.4, 1.67]

[sampler]
type = "grid"
levels = 4
)";
  const bs::StudySpec s = bs::read_study_deck(t.write("study.toml", study));
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[1].range.lo, 1.2);
  EXPECT_EQ(s.parameters[1].range.hi, 1.67);
  EXPECT_EQ(s.metamodels.size(), 4u);
  const bs::Designs d = bs::plan_designs(s);
  EXPECT_EQ(d.size(), 12u);
  EXPECT_EQ(d.back(), (std::vector<double>{2.0, 1.67}));

  struct Bad {
    std::string from, to, key, words;
    std::uint32_t line;
  };
  for (const Bad& b : {Bad{"materials.gas.gamma", "materials.gaz.gamma", "parameters[1].key", "name = \"gaz\"", 12},
                       Bad{"max = 2.0", "max = 0.1", "parameters[0].max", "must be > 0.5", 8},
                       Bad{"levels = 4", "levels = 4\ncorner = true", "sampler.corner", "did you mean 'corners'", 18},
                       Bad{"levels = 4", "", "sampler.levels", "required key is missing", 15},
                       Bad{"type = \"grid\"", "type = \"latin_hypercube\"\ncount = 5", "parameters[1].values",
                           "need sampler type 'grid'", 13}}) {
    std::string text = study;
    text.replace(text.find(b.from), b.from.size(), b.to);
    try {
      bs::read_study_deck(t.write("bad.toml", text));
      ADD_FAILURE() << "accepted: " << b.to;
    } catch (const blastsph::io::DeckError& e) {
      EXPECT_EQ(e.line(), b.line) << e.what();
      EXPECT_EQ(e.key_path(), b.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
    }
  }
}

TEST(StudyDeck, OrientationSetsTheUnitAxis) {
  TempDir t;
  t.write("base.toml", R"(units = "SI"
geometry = "3d"
[[shapes]]
axis = [0.0, 0.0, 1.0]
)");
  const bs::StudySpec s = bs::read_study_deck(t.write("o.toml", R"(base = "base.toml"
responses = ["steps"]
[[parameters]]
name = "Phi"
min = 0.0
max = 45.0
[[parameters]]
name = "theta"
min = 0.0
max = 90.0
[orientation]
zenith = "Phi"
azimuth = "theta"
axis = "shapes[0].axis"
[sampler]
type = "fibonacci_cap"
count = 20
extra = [[45.0, 90.0]]
)"));
  const bs::Designs d = bs::plan_designs(s);
  ASSERT_EQ(d.size(), 21u);
  const auto v = bs::substituted_values(s, d.back());
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR(v[0], 0.0, 1e-15);
  EXPECT_NEAR(v[1], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(v[2], std::sqrt(0.5), 1e-15);
  for (const auto& row : d) {
    const auto a = bs::substituted_values(s, row);
    EXPECT_NEAR(a[0] * a[0] + a[1] * a[1] + a[2] * a[2], 1.0, 1e-14);
    EXPECT_NEAR(std::acos(a[2]) * 180.0 / M_PI, row[0], 1e-9);  // the zenith is the angle from +z
  }
}

// A parameter whose levels are whole decks (docs/study.md 5.1): each design
// runs the deck of its level, with the other parameters' keys found in every
// one of them (at different lines here).
TEST(StudyDeck, ParameterLevelsThatAreDecks) {
  TempDir t;
  t.write("a.toml", kBase);
  std::string b = kBase;
  b.insert(0, "# one more line\n# and another\n");
  t.write("b.toml", b);
  const std::string study = R"(responses = ["steps", "gauges.R6.47_theta90.peak_pressure"]

[[parameters]]
name = "variant"
values = [1.0, 2.0]
decks = ["a.toml", "b.toml"]

[[parameters]]
name = "p"
key = "shapes[0].pressure"
values = [0.5, 3.0]

[sampler]
type = "grid"
)";
  const bs::StudySpec s = bs::read_study_deck(t.write("study.toml", study));
  ASSERT_EQ(s.bases.size(), 2u);
  ASSERT_TRUE(s.variant.has_value());
  EXPECT_EQ(*s.variant, 0u);
  EXPECT_EQ(s.bases[1].filename(), "b.toml");
  ASSERT_EQ(s.spots_of.size(), 2u);
  EXPECT_EQ(s.spots_of[1][0].line, s.spots_of[0][0].line + 2);
  const bs::Designs d = bs::plan_designs(s);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(bs::base_index(s, d[0]), 0u);
  EXPECT_EQ(bs::base_index(s, d[3]), 1u);
  EXPECT_THROW(bs::base_index(s, {1.5, 0.5}), std::invalid_argument);

  struct Bad {
    std::string from, to, key, words;
  };
  for (const Bad& e : {Bad{"decks = [\"a.toml\", \"b.toml\"]", "decks = [\"a.toml\"]", "parameters[0].decks",
                           "1 decks for 2 values"},
                       Bad{"decks = [\"a.toml\", \"b.toml\"]", "decks = [\"a.toml\", \"c.toml\"]",
                           "parameters[0].decks", "cannot use the base deck"},
                       Bad{"responses", "base = \"a.toml\"\nresponses", "base", "not both"},
                       Bad{"type = \"grid\"", "type = \"monte_carlo\"\ncount = 3", "parameters[0].values",
                           "need sampler type 'grid'"},
                       Bad{"peak_pressure\"]", "peak\"]", "responses", "unknown gauge column 'peak'"},
                       Bad{"type = \"grid\"", "type = \"grid\"\nextra = [[1.5, 0.5]]", "sampler.extra",
                           "none of its listed values"}}) {
    std::string text = study;
    text.replace(text.find(e.from), e.from.size(), e.to);
    try {
      bs::read_study_deck(t.write("bad.toml", text));
      ADD_FAILURE() << "accepted: " << e.to;
    } catch (const blastsph::io::DeckError& x) {
      EXPECT_EQ(x.key_path(), e.key) << x.what();
      EXPECT_NE(std::string(x.what()).find(e.words), std::string::npos) << x.what();
    }
  }
  // b.toml lacks a key a.toml has: refused, naming the deck
  std::string lacking = kBase;
  const std::string key_line = "pressure = 1.0";
  lacking.replace(lacking.find(key_line), key_line.size(), "internal_energy = 2.5");
  t.write("b.toml", lacking);
  try {
    bs::read_study_deck(t.write("study.toml", study));
    ADD_FAILURE() << "accepted a key missing in one deck";
  } catch (const blastsph::io::DeckError& x) {
    EXPECT_EQ(x.key_path(), "parameters[1].key") << x.what();
    EXPECT_NE(std::string(x.what()).find("b.toml"), std::string::npos) << x.what();
  }
}

TEST(StudyDeck, GaugeResponsesReadGaugeSummary) {
  const auto g = bs::gauge_response("gauges.R6.47_theta90.impulse");
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->first, "R6.47_theta90");
  EXPECT_EQ(g->second, "impulse");
  EXPECT_FALSE(bs::gauge_response("explosive.D").has_value());
  EXPECT_THROW(bs::gauge_response("gauges.impulse"), std::invalid_argument);
  TempDir t;
  const fs::path f = t.write("gauge_summary.csv", "gauge,r,z,peak_pressure,peak_time,arrival_time,impulse\n"
                                                  "R6.47_theta90,0.55,0,2.5e8,1e-4,9e-5,1234.5\n"
                                                  "R4_theta0,0,-0.34,3.5e8,2e-4,nan,99\n");
  const bs::GaugeTable tab = bs::read_gauge_table(f);
  EXPECT_EQ(tab.value("R6.47_theta90", "impulse"), 1234.5);
  EXPECT_EQ(tab.value("R4_theta0", "peak_pressure"), 3.5e8);
  EXPECT_TRUE(std::isnan(*tab.value("R4_theta0", "arrival_time")));
  EXPECT_FALSE(tab.value("R4_theta10", "impulse").has_value());
  EXPECT_FALSE(bs::read_gauge_table(t.dir / "none.csv").value("R4_theta0", "impulse").has_value());
}
