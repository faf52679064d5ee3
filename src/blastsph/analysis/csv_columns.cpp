/// \file csv_columns.cpp
/// See csv_columns.hpp.
#include "blastsph/analysis/csv_columns.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "blastsph/io/csv.hpp"

namespace blastsph::analysis {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

std::vector<std::vector<double>> read_table(const std::filesystem::path& file, const std::vector<const char*>& need,
                                            std::vector<std::size_t>& col, const char* hint) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(fmt::format("{}: file not found ({})", name, hint));
  std::vector<std::string> header;
  std::vector<std::vector<double>> table;
  try {
    table = io::read_csv(file, &header);
  } catch (const std::exception& e) {
    throw InputError(std::string(e.what()));
  }
  col.assign(need.size(), 0);
  std::string missing;
  for (std::size_t k = 0; k < need.size(); ++k) {
    const auto it = std::find(header.begin(), header.end(), need[k]);
    if (it == header.end()) {
      missing += missing.empty() ? "" : ", ";
      missing += need[k];
    } else {
      col[k] = static_cast<std::size_t>(it - header.begin());
    }
  }
  if (!missing.empty()) {
    std::string have;
    for (const auto& h : header) have += (have.empty() ? "" : ",") + h;
    throw InputError(fmt::format("{}: missing column(s) {} (header is '{}')", name, missing, have));
  }
  return table;
}

}  // namespace blastsph::analysis
