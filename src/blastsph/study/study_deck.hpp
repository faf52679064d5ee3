#pragma once
/// \file study_deck.hpp
/// The study deck of `blastsph study STUDY.toml` (docs/study.md 5,
/// docs/deck.md 21): a base deck, named parameters that substitute keys of
/// it, a sampler, the responses (summary.json keys) and the metamodels.
/// Read with the strict deck reader (io/deck_reader.hpp): errors name the
/// file, line, column and key; unknown keys are refused.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "blastsph/study/deck_substitution.hpp"
#include "blastsph/study/sampler.hpp"

namespace blastsph::study {

/// One study parameter.
struct Parameter {
  std::string name;            ///< column name in the CSVs
  std::string key;             ///< dotted key of the base deck; empty: only through [orientation].axis
  Interval range;              ///< [min, max] (from `values` when listed)
  std::vector<double> values;  ///< listed levels (grid sampler); empty: a range
  std::vector<std::string> decks;  ///< one base deck per listed level (docs/study.md 5.1); empty: none
};

/// The sampler table.
struct SamplerSpec {
  std::string type;                ///< grid, monte_carlo, latin_hypercube, fibonacci_cap
  int count = 0;                   ///< designs (not for grid)
  int levels = 0;                  ///< grid: levels of each ranged parameter
  std::uint64_t seed = 1;          ///< monte_carlo, latin_hypercube; fibonacci_cap: the comparison samples of designs.png
  bool corners = false;            ///< add the 2^d corners of the box
  Designs extra;                   ///< listed extra designs
};

/// The optional [orientation] table: which parameters are the zenith Phi and
/// the azimuth theta of an axis (degrees), and the 3-number key of the base
/// deck set to the unit axis (sin Phi cos theta, sin Phi sin theta, cos Phi).
struct OrientationSpec {
  bool given = false;
  std::size_t zenith = 0;          ///< parameter index of Phi
  std::size_t azimuth = 1;         ///< parameter index of theta
  std::string axis_key;            ///< empty: no axis substitution
};

/// A parsed study deck.
struct StudySpec {
  std::filesystem::path file;       ///< the study deck
  std::filesystem::path base;       ///< the base deck (absolute): bases[0]
  std::string title;
  std::vector<Parameter> parameters;
  std::vector<ValueSpot> spots;     ///< the substituted values in the base deck (see substituted_values): spots_of[0]
  /// The base decks (absolute): `base`, or one per level of the parameter
  /// `variant` whose levels are decks (docs/study.md 5.1), in its order.
  std::vector<std::filesystem::path> bases;
  std::vector<std::vector<ValueSpot>> spots_of;  ///< the spots in each of `bases`
  std::optional<std::size_t> variant;            ///< the parameter with `decks`, if any
  SamplerSpec sampler;
  OrientationSpec orientation;
  std::vector<std::string> responses;   ///< dotted summary.json paths
  std::vector<std::string> metamodels;  ///< metamodel names
  int threads = 1;                  ///< blastsph run --threads of each design
  double scale = 1.0;               ///< blastsph run --scale of each design
};

/// Reads a study deck. Throws io::DeckError (FILE:LINE:COL: key 'K': ...)
/// for every fault, including a parameter key the base deck lacks.
StudySpec read_study_deck(const std::filesystem::path& file);

/// The values written at spec.spots for one design: the parameters that have
/// a key, in order, then the three axis components if [orientation].axis is
/// given.
std::vector<double> substituted_values(const StudySpec& spec, const std::vector<double>& design);

/// Which of spec.bases design `design` runs: the level of the `decks`
/// parameter it has (0 without one). Throws std::invalid_argument for a value
/// that is none of the listed levels.
std::size_t base_index(const StudySpec& spec, const std::vector<double>& design);

/// The study's designs: the sampler's points, then the corners and the extra
/// designs that are not already among them.
Designs plan_designs(const StudySpec& spec);

}  // namespace blastsph::study
