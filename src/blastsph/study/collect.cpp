/// \file collect.cpp
/// CoP table, surfaces and the designs picture (docs/study.md 4, 6).
#include "blastsph/study/collect.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "blastsph/io/csv.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/io/plot.hpp"
#include "blastsph/study/cop.hpp"
#include "blastsph/study/metamodel.hpp"

namespace blastsph::study {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A response name as a file name: '.', '[' and ']' become '_'.
std::string file_name(const std::string& response) {
  std::string s;
  for (char c : response) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return s;
}

// The rows of c with a finite value of response r.
void finite_rows(const Collected& c, std::size_t r, Designs& x, std::vector<double>& y) {
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (std::isfinite(c.responses[r][i])) {
      x.push_back(c.x[i]);
      y.push_back(c.responses[r][i]);
    }
}

}  // namespace

std::vector<CopRow> prognosis_table(const StudySpec& spec, const Collected& c) {
  std::vector<CopRow> rows;
  for (std::size_t r = 0; r < spec.responses.size(); ++r) {
    Designs x;
    std::vector<double> y;
    finite_rows(c, r, x, y);
    const std::size_t first = rows.size();
    for (const auto& m : spec.metamodels) {
      CopRow row{spec.responses[r], m, kNaN, false, y.size(), ""};
      try {
        row.cop = coefficient_of_prognosis(m, x, y).cop;
      } catch (const std::invalid_argument& e) {
        row.note = e.what();
      }
      rows.push_back(row);
    }
    std::size_t best = rows.size();
    for (std::size_t i = first; i < rows.size(); ++i)
      if (std::isfinite(rows[i].cop) && (best == rows.size() || rows[i].cop > rows[best].cop)) best = i;
    if (best < rows.size()) rows[best].best = true;
  }
  return rows;
}

std::string write_cop_tables(const std::vector<CopRow>& rows, const StudyFolder& folder) {
  std::string csv = "response,metamodel,cop,best,designs\n";
  std::string md = "| response | metamodel | CoP | best | designs |\n|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    csv += fmt::format("{},{},{},{},{}\n", r.response, r.metamodel, std::isfinite(r.cop) ? fmt::format("{}", r.cop) : "nan",
                       r.best ? 1 : 0, r.designs);
    md += fmt::format("| {} | {} | {} | {} | {} |\n", r.response, r.metamodel,
                      std::isfinite(r.cop) ? fmt::format("{:.4f}", r.cop) : "- (" + r.note + ")", r.best ? "best" : "",
                      r.designs);
  }
  md += "\nCoP = 1 - SSE(cross-validated) / SST: leave-one-out up to 200 designs, else 10-fold (docs/study.md 4).\n";
  io::write_text_atomic(folder.root / "cop.csv", csv);
  io::write_text_atomic(folder.root / "cop.md", md);
  return md;
}

void draw_surfaces(const StudySpec& spec, const Collected& c, const std::vector<CopRow>& rows,
                   const StudyFolder& folder) {
  fs::create_directories(folder.root / "surfaces");
  const std::size_t d = spec.parameters.size();
  for (std::size_t r = 0; r < spec.responses.size(); ++r) {
    const CopRow* best = nullptr;
    for (const auto& row : rows)
      if (row.response == spec.responses[r] && row.best) best = &row;
    if (best == nullptr) continue;
    Designs x;
    std::vector<double> y;
    finite_rows(c, r, x, y);
    auto model = make_metamodel(best->metamodel);
    model->fit(x, y);
    const std::string stem = file_name(spec.responses[r]);
    const fs::path surface = folder.root / "surfaces" / (stem + ".csv");
    const fs::path points = folder.root / "surfaces" / (stem + "_designs.csv");
    std::vector<double> probe(d);
    for (std::size_t j = 0; j < d; ++j) probe[j] = 0.5 * (spec.parameters[j].range.lo + spec.parameters[j].range.hi);
    const Interval a = spec.parameters[0].range;
    if (d == 1) {
      io::CsvTable w(surface, {"x", "value"});
      for (const double v : even_levels(a, 201)) {
        probe[0] = v;
        w.row({v, model->predict(probe)});
      }
      w.commit();
      io::CsvTable p(points, {"x", "value"});
      for (std::size_t i = 0; i < x.size(); ++i) p.row({x[i][0], y[i]});
      p.commit();
    } else {
      const Interval b = spec.parameters[1].range;
      io::CsvTable w(surface, {"x", "y", "value"});
      for (const double u : even_levels(a, 41))
        for (const double v : even_levels(b, 41)) {
          probe[0] = u;
          probe[1] = v;
          w.row({u, v, model->predict(probe)});
        }
      w.commit();
      io::CsvTable p(points, {"x", "y", "value"});
      for (std::size_t i = 0; i < x.size(); ++i) p.row({x[i][0], x[i][1], y[i]});
      p.commit();
    }
    std::string title = fmt::format("{}: {} metamodel (CoP {:.3f}); {} designs{}", spec.responses[r],
                                    best->metamodel, best->cop, x.size(), d > 1 ? " (white dots)" : "");
    if (d > 2) title += "; other parameters at mid-range";
    io::run_plot_script("study_plot.py", folder.root / "surfaces" / (stem + ".png"),
                        {{"mode", "surface"},
                         {"csv", surface.string()},
                         {"points", points.string()},
                         {"png", (folder.root / "surfaces" / (stem + ".png")).string()},
                         {"xlabel", spec.parameters[0].name},
                         {"ylabel", d > 1 ? spec.parameters[1].name : spec.responses[r]},
                         {"zlabel", spec.responses[r]},
                         {"title", title}});
  }
}

void draw_designs(const StudySpec& spec, const Designs& designs, const StudyFolder& folder) {
  const fs::path csv = folder.root / "designs_plot.csv";
  const bool cap = spec.sampler.type == "fibonacci_cap";
  const std::size_t d = spec.parameters.size();
  {
    io::CsvTable w(csv, {"sampler", "x", "y"});
    auto put = [&](double sampler, const Designs& ds, std::size_t i, std::size_t j) {
      for (const auto& row : ds) w.row({sampler, row[i], d > 1 ? row[j] : 0.0});
    };
    if (cap) {
      // the comparison: the same count drawn uniformly in (Phi, theta)
      std::vector<Interval> box(2);
      box[0] = spec.parameters[spec.orientation.zenith].range;
      box[1] = spec.parameters[spec.orientation.azimuth].range;
      put(0.0, monte_carlo_design(box, spec.sampler.count, spec.sampler.seed), 0, 1);
      put(1.0, latin_hypercube_design(box, spec.sampler.count, spec.sampler.seed), 0, 1);
      put(2.0, designs, spec.orientation.zenith, spec.orientation.azimuth);
    } else {
      put(0.0, designs, 0, 1);
    }
    w.commit();
  }
  std::vector<std::pair<std::string, std::string>> o = {
      {"mode", cap ? "sphere" : "designs"}, {"csv", csv.string()}, {"png", (folder.root / "designs.png").string()},
      {"xlabel", spec.parameters[0].name},  {"ylabel", d > 1 ? spec.parameters[1].name : ""},
      {"title", fmt::format("{}: {} designs ({})", spec.title.empty() ? spec.file.stem().string() : spec.title,
                            designs.size(), spec.sampler.type)}};
  if (cap) o.emplace_back("labels", "monte_carlo,latin_hypercube,fibonacci_cap");
  io::run_plot_script("study_plot.py", folder.root / "designs.png", o);
}

}  // namespace blastsph::study
