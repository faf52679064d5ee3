// `blastsph report DIR`: one self-contained static HTML page of a run folder
// or a study folder (docs/study.md 8), images embedded as data URIs.
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <string>

#include "blastsph/analysis/input_error.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/study/report.hpp"
#include "commands.hpp"

namespace blastsph::cli {

namespace {

struct ReportArgs {
  std::string dir, out;
  bool no_design_plots = false;
};

int run_report(const ReportArgs& a) {
  namespace fs = std::filesystem;
  try {
    study::ReportOptions o;
    o.design_plots = !a.no_design_plots;
    const std::string html = study::render_report(a.dir, o);
    const fs::path out = a.out.empty() ? fs::path(a.dir) / "report.html" : fs::path(a.out);
    io::write_text_atomic(out, html);
    fmt::print("report: {} ({:.1f} kB)\n", out.string(), static_cast<double>(html.size()) / 1024.0);
  } catch (const analysis::InputError& e) {
    fmt::print(stderr, "blastsph report: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "blastsph report: error: {}\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

Action add_report(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report",
      "one self-contained static HTML page (no network; images as base64 data URIs) of a run folder (summary.json "
      "and its plots) or a study folder (design table, CoP table, match table, plots); docs/study.md 8");
  sub->add_option("dir", a->dir, "run folder or study folder")->required()->check(CLI::ExistingDirectory);
  sub->add_option("-o,--output", a->out, "HTML file (default DIR/report.html)");
  sub->add_flag("--no-design-plots", a->no_design_plots, "study: leave out the PNGs of the design folders");
  return [a] { return run_report(*a); };
}

}  // namespace blastsph::cli
