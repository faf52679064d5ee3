#pragma once
/// \file gauge_responses.hpp
/// Study responses read from a design's gauge_summary.csv instead of its
/// summary.json (docs/study.md 1): `gauges.NAME.COLUMN`, e.g.
/// `gauges.R6.47_theta90.peak_pressure`. NAME may itself hold dots (the
/// gauge-arc names do); COLUMN is the text after the last dot, one of the
/// columns gauge_summary.csv has for every gauge (docs/deck.md 17).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace blastsph::study {

/// The columns of gauge_summary.csv a response may name.
const std::vector<std::string>& gauge_response_columns();

/// (NAME, COLUMN) of a `gauges.NAME.COLUMN` response; empty for any other
/// response (a summary.json path). Throws std::invalid_argument for a
/// `gauges.` response without a name or with an unknown column.
std::optional<std::pair<std::string, std::string>> gauge_response(const std::string& response);

/// gauge_summary.csv of one run: the number in row NAME, column COLUMN.
class GaugeTable {
 public:
  /// Empty (every value absent) if the file does not exist or cannot be read.
  [[nodiscard]] std::optional<double> value(const std::string& gauge, const std::string& column) const;
  std::map<std::string, std::map<std::string, double>> rows;  ///< gauge -> column -> value
};

GaugeTable read_gauge_table(const std::filesystem::path& file);

}  // namespace blastsph::study
