#pragma once
/// \file report.hpp
/// `blastsph report DIR` (docs/study.md 8): one self-contained static HTML
/// page for a run folder (summary.json) or a study folder (designs.csv): no
/// script, no network, every image embedded as a base64 data URI.
///   run folder:   the scalar entries of summary.json (dotted keys), every PNG
///                 of the folder;
///   study folder: the design table (designs.csv joined with responses.csv),
///                 the CoP table (cop.csv), the match table (match.csv) when
///                 present, the study's PNGs (designs.png, surfaces/*.png)
///                 and, unless `design_plots` is false, each design's PNGs.
#include <filesystem>
#include <string>

namespace blastsph::study {

struct ReportOptions {
  bool design_plots = true;  ///< study: embed the PNGs of every design folder too
};

/// Base64 (RFC 4648, with padding) of `bytes`.
std::string base64(const std::string& bytes);

/// The HTML page of DIR. Throws analysis::InputError if DIR holds neither a
/// summary.json nor a designs.csv.
std::string render_report(const std::filesystem::path& dir, const ReportOptions& options);

}  // namespace blastsph::study
