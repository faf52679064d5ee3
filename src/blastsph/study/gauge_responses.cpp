/// \file gauge_responses.cpp
/// `gauges.NAME.COLUMN` study responses (gauge_responses.hpp).
#include "blastsph/study/gauge_responses.hpp"

#include "blastsph/analysis/csv_columns.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace blastsph::study {

const std::vector<std::string>& gauge_response_columns() {
  static const std::vector<std::string> c = {"peak_pressure", "peak_time", "arrival_time", "impulse"};
  return c;
}

std::optional<std::pair<std::string, std::string>> gauge_response(const std::string& response) {
  const std::string prefix = "gauges.";
  if (response.rfind(prefix, 0) != 0) return std::nullopt;
  const std::size_t dot = response.rfind('.');
  if (dot < prefix.size() + 1)
    throw std::invalid_argument(fmt::format("'{}': a gauge response is gauges.NAME.COLUMN, e.g. "
                                            "gauges.R6.47_theta90.peak_pressure",
                                            response));
  std::string name = response.substr(prefix.size(), dot - prefix.size());
  std::string column = response.substr(dot + 1);
  const auto& cols = gauge_response_columns();
  if (std::find(cols.begin(), cols.end(), column) == cols.end())
    throw std::invalid_argument(fmt::format("'{}': unknown gauge column '{}' (known: peak_pressure, peak_time, "
                                            "arrival_time, impulse)",
                                            response, column));
  return std::make_pair(std::move(name), std::move(column));
}

std::optional<double> GaugeTable::value(const std::string& gauge, const std::string& column) const {
  const auto r = rows.find(gauge);
  if (r == rows.end()) return std::nullopt;
  const auto c = r->second.find(column);
  if (c == r->second.end()) return std::nullopt;
  return c->second;
}

GaugeTable read_gauge_table(const std::filesystem::path& file) {
  GaugeTable t;
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return t;
  const std::vector<std::string> header = analysis::split_csv_line(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> f = analysis::split_csv_line(line);
    if (f.empty() || f.size() != header.size()) continue;
    auto& row = t.rows[f[0]];
    for (std::size_t c = 1; c < f.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(f[c].c_str(), &end);
      if (end != f[c].c_str() && *end == '\0') row[header[c]] = v;  // "nan" reads as NaN
    }
  }
  return t;
}

}  // namespace blastsph::study
