/// \file study_folder.cpp
/// Study folder layout, design status and the CSV tables (docs/study.md 6).
#include "blastsph/study/study_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "blastsph/io/csv.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/scene/run_spec.hpp"
#include "blastsph/study/gauge_responses.hpp"

namespace blastsph::study {

namespace fs = std::filesystem;

std::string design_label(std::size_t k) { return fmt::format("{:04d}", k); }

fs::path StudyFolder::deck(std::size_t k) const { return root / "decks" / (design_label(k) + ".toml"); }
fs::path StudyFolder::run_dir(std::size_t k) const { return root / "designs" / design_label(k); }
fs::path StudyFolder::log(std::size_t k) const { return root / "logs" / (design_label(k) + ".txt"); }

DesignStatus StudyFolder::status(std::size_t k) const {
  const fs::path summary = run_dir(k) / "summary.json";
  std::error_code ec;
  if (!fs::is_regular_file(summary, ec)) return DesignStatus::pending;
  try {
    const auto j = analysis::load_json_object(summary);
    const auto* s = j.find("status");
    if (s != nullptr && s->kind == analysis::JsonValue::Kind::String) {
      if (s->string == "finished") return DesignStatus::finished;
      if (s->string == "failed") return DesignStatus::failed;
    }
  } catch (const analysis::InputError&) {
    // a summary.json cut short by a kill: not finished
  }
  return DesignStatus::pending;
}

std::optional<double> json_number(const analysis::JsonValue& root, const std::string& path) {
  const analysis::JsonValue* v = &root;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || v->kind != analysis::JsonValue::Kind::Array) return std::nullopt;
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
      const std::size_t idx = std::stoul(digits);
      if (idx >= v->items.size()) return std::nullopt;
      v = &v->items[idx];
      i = close + 1;
    } else {
      if (path[i] == '.') ++i;
      std::size_t end = i;
      while (end < path.size() && path[end] != '.' && path[end] != '[') ++end;
      if (v->kind != analysis::JsonValue::Kind::Object) return std::nullopt;
      v = v->find(path.substr(i, end - i));
      if (v == nullptr) return std::nullopt;
      i = end;
    }
  }
  if (v->kind == analysis::JsonValue::Kind::Number) return v->number;
  if (v->kind == analysis::JsonValue::Kind::Bool) return v->boolean ? 1.0 : 0.0;
  return std::nullopt;
}

namespace {

std::vector<std::string> parameter_columns(const StudySpec& spec) {
  std::vector<std::string> c{"design"};
  for (const auto& p : spec.parameters) c.push_back(p.name);
  return c;
}

void write_csv_atomic(const fs::path& file, const std::vector<std::string>& columns,
                      const std::vector<std::vector<double>>& rows) {
  io::CsvTable w(file, columns);
  for (const auto& r : rows) w.row(r);
  w.commit();
}

// derived.csv: columns of designs.csv that are not parameters but follow
// from each design's deck (today Delta_det of the first cylinder_charge,
// the height of the charge centre above the sensor plane)
std::pair<std::vector<std::string>, std::vector<std::vector<double>>> read_derived(const StudyFolder& folder) {
  const fs::path f = folder.root / "derived.csv";
  std::error_code ec;
  if (!fs::is_regular_file(f, ec)) return {};
  std::vector<std::string> header;
  auto rows = io::read_csv(f, &header);
  header.erase(header.begin());  // design
  for (auto& r : rows) r.erase(r.begin());
  return {header, rows};
}

void write_derived(const StudySpec& spec, const Designs& designs, const StudyFolder& folder) {
  std::vector<std::vector<double>> rows;
  bool any = false;
  for (std::size_t k = 0; k < designs.size(); ++k) {
    double d = std::numeric_limits<double>::quiet_NaN();
    try {
      const ParsedDeck p = load_run_spec(folder.deck(k).string(), spec.scale);
      for (const auto& s : p.spec.shapes)
        if (s.charge) {
          d = s.charge->delta_det;
          any = true;
          break;
        }
    } catch (const std::exception&) {
      // a deck blastsph run will refuse, with its message, when the design runs
    }
    rows.push_back({static_cast<double>(k), d});
    if (k == 0 && !any) break;  // the base deck has no cylinder_charge
  }
  const fs::path f = folder.root / "derived.csv";
  std::error_code ec;
  if (!any) {
    fs::remove(f, ec);
    return;
  }
  write_csv_atomic(f, {"design", "Delta_det"}, rows);
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

}  // namespace

void prepare_folder(const StudySpec& spec, const Designs& designs, const StudyFolder& folder) {
  // like blastsph run's --force rule: never write into (and delete design
  // folders of) a folder that is not a study folder
  std::error_code ec;
  if (fs::exists(folder.root) && !fs::is_empty(folder.root, ec) && !fs::exists(folder.root / "designs.csv"))
    throw analysis::InputError(fmt::format("output folder '{}' is not empty and holds no designs.csv, so it is not a "
                                           "blastsph study folder; give another -o",
                                           folder.root.string()));
  fs::create_directories(folder.root / "decks");
  fs::create_directories(folder.root / "designs");
  fs::create_directories(folder.root / "logs");
  const fs::path table = folder.root / "designs.csv";
  if (fs::exists(table)) {
    std::vector<std::string> header;
    const auto rows = io::read_csv(table, &header);
    const auto cols = parameter_columns(spec);
    if (header.size() < cols.size() + 1 || !std::equal(cols.begin(), cols.end(), header.begin()) ||
        header.back() != "status")
      throw analysis::InputError(fmt::format("{}:1: the columns differ from the study deck's parameters; "
                                             "the study deck changed: use another output folder",
                                             table.string()));
    if (rows.size() != designs.size())
      throw analysis::InputError(fmt::format("{}: holds {} designs, the study deck plans {}; the study deck "
                                             "changed: use another output folder",
                                             table.string(), rows.size(), designs.size()));
    for (std::size_t k = 0; k < rows.size(); ++k)
      for (std::size_t j = 0; j < designs[k].size(); ++j)
        if (!same_value(rows[k][1 + j], designs[k][j]))
          throw analysis::InputError(fmt::format("{}:{}: design {} differs from the study deck's plan ({} = {} "
                                                 "there, {} now); the study deck changed: use another output folder",
                                                 table.string(), k + 2, k, spec.parameters[j].name, rows[k][1 + j],
                                                 designs[k][j]));
  }
  if (!fs::equivalent(spec.file, folder.root / "study.toml", ec))
    fs::copy_file(spec.file, folder.root / "study.toml", fs::copy_options::overwrite_existing);
  std::vector<BaseDeck> bases;
  for (const auto& b : spec.bases) bases.emplace_back(b);
  for (std::size_t k = 0; k < designs.size(); ++k) {
    const std::size_t b = base_index(spec, designs[k]);
    const std::vector<ValueSpot>& spots = spec.spots_of[b];
    std::string header = fmt::format("# design {} of study {} (base deck {}):", design_label(k),
                                     spec.file.filename().string(), spec.bases[b].string());
    for (std::size_t j = 0; j < designs[k].size(); ++j)
      header += fmt::format(" {} = {}{}", spec.parameters[j].name, designs[k][j], j + 1 < designs[k].size() ? "," : ";");
    const std::vector<double> values = substituted_values(spec, designs[k]);
    for (std::size_t j = 0; j < values.size(); ++j) header += fmt::format(" {} = {}", spots[j].key, values[j]);
    io::write_text_atomic(folder.deck(k), header + "\n" + bases[b].substitute(spots, values));
  }
  write_derived(spec, designs, folder);
  refresh_tables(spec, designs, folder);
}

std::vector<DesignStatus> refresh_tables(const StudySpec& spec, const Designs& designs, const StudyFolder& folder) {
  std::vector<DesignStatus> status(designs.size());
  std::vector<std::vector<double>> design_rows;
  const auto [derived_cols, derived] = read_derived(folder);
  for (std::size_t k = 0; k < designs.size(); ++k) {
    status[k] = folder.status(k);
    std::vector<double> row{static_cast<double>(k)};
    row.insert(row.end(), designs[k].begin(), designs[k].end());
    for (std::size_t c = 0; c < derived_cols.size(); ++c)
      row.push_back(k < derived.size() ? derived[k][c] : std::numeric_limits<double>::quiet_NaN());
    row.push_back(status[k] == DesignStatus::finished ? 1.0 : status[k] == DesignStatus::failed ? -1.0 : 0.0);
    design_rows.push_back(std::move(row));
  }
  auto cols = parameter_columns(spec);
  cols.insert(cols.end(), derived_cols.begin(), derived_cols.end());
  cols.push_back("status");
  write_csv_atomic(folder.root / "designs.csv", cols, design_rows);

  const Collected c = collect_responses(spec, designs, folder);
  std::vector<std::vector<double>> rows;
  for (std::size_t r = 0; r < c.design.size(); ++r) {
    std::vector<double> row{static_cast<double>(c.design[r])};
    row.insert(row.end(), c.x[r].begin(), c.x[r].end());
    for (const auto& resp : c.responses) row.push_back(resp[r]);
    rows.push_back(std::move(row));
  }
  cols = parameter_columns(spec);
  for (const auto& r : spec.responses) cols.push_back(r);
  write_csv_atomic(folder.root / "responses.csv", cols, rows);
  return status;
}

Collected collect_responses(const StudySpec& spec, const Designs& designs, const StudyFolder& folder) {
  Collected c;
  c.responses.resize(spec.responses.size());
  for (std::size_t k = 0; k < designs.size(); ++k) {
    if (folder.status(k) != DesignStatus::finished) continue;
    const auto j = analysis::load_json_object(folder.run_dir(k) / "summary.json");
    std::optional<GaugeTable> gauges;
    c.design.push_back(k);
    c.x.push_back(designs[k]);
    for (std::size_t r = 0; r < spec.responses.size(); ++r) {
      std::optional<double> y;
      if (const auto g = gauge_response(spec.responses[r])) {
        if (!gauges) gauges = read_gauge_table(folder.run_dir(k) / "gauge_summary.csv");
        y = gauges->value(g->first, g->second);
      } else {
        y = json_number(j, spec.responses[r]);
      }
      c.responses[r].push_back(y.value_or(std::numeric_limits<double>::quiet_NaN()));
    }
  }
  return c;
}

}  // namespace blastsph::study
