/// \file report.cpp
/// The static HTML report of a run or study folder (docs/study.md 8).
#include "blastsph/study/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "blastsph/analysis/json_reader.hpp"

namespace blastsph::study {

namespace fs = std::filesystem;

std::string base64(const std::string& bytes) {
  static const char* A = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += A[(v >> 18) & 63], out += A[(v >> 12) & 63], out += A[(v >> 6) & 63], out += A[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += A[(v >> 18) & 63], out += A[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += A[(v >> 18) & 63], out += A[(v >> 12) & 63], out += A[(v >> 6) & 63], out += '=';
  }
  return out;
}

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CSV of our writers (no quoted commas): header and rows of strings.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) f.push_back(cur), cur.clear();
    else if (c != '\r') cur += c;
  }
  f.push_back(cur);
  return f;
}

Table read_table(const fs::path& f) {
  Table t;
  std::ifstream in(f);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (t.header.empty()) t.header = split(line);
    else t.rows.push_back(split(line));
  }
  return t;
}

std::string number_text(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return fmt::format("{:.6g}", v);
  } catch (const std::exception&) {
  }
  return s;
}

std::string html_table(const Table& t, const std::string& id, int bold_col = -1) {
  std::string h = fmt::format("<table id=\"{}\">\n<thead><tr>", esc(id));
  for (const auto& c : t.header) h += "<th>" + esc(c) + "</th>";
  h += "</tr></thead>\n<tbody>\n";
  for (const auto& r : t.rows) {
    const bool bold = bold_col >= 0 && static_cast<std::size_t>(bold_col) < r.size() && r[static_cast<std::size_t>(bold_col)] == "1";
    h += bold ? "<tr class=\"best\">" : "<tr>";
    for (const auto& c : r) h += "<td>" + esc(number_text(c)) + "</td>";
    h += "</tr>\n";
  }
  return h + "</tbody></table>\n";
}

void flatten(const analysis::JsonValue& v, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  using K = analysis::JsonValue::Kind;
  switch (v.kind) {
    case K::Number: out.emplace_back(path, fmt::format("{:.6g}", v.number)); break;
    case K::Bool: out.emplace_back(path, v.boolean ? "true" : "false"); break;
    case K::String: out.emplace_back(path, v.string); break;
    case K::Null: out.emplace_back(path, "null"); break;
    case K::Object:
      for (std::size_t i = 0; i < v.items.size(); ++i) flatten(v.items[i], path.empty() ? v.keys[i] : path + "." + v.keys[i], out);
      break;
    case K::Array: {
      const bool numbers = v.items.size() <= 8 && std::all_of(v.items.begin(), v.items.end(), [](const auto& x) {
                             return x.kind == K::Number;
                           });
      if (numbers) {
        std::string s = "[";
        for (std::size_t i = 0; i < v.items.size(); ++i) s += (i ? ", " : "") + fmt::format("{:.6g}", v.items[i].number);
        out.emplace_back(path, s + "]");
      } else {
        for (std::size_t i = 0; i < v.items.size(); ++i) flatten(v.items[i], fmt::format("{}[{}]", path, i), out);
      }
      break;
    }
  }
}

std::string summary_section(const fs::path& summary, const std::string& id) {
  const auto j = analysis::load_json_object(summary);
  std::vector<std::pair<std::string, std::string>> kv;
  flatten(j, "", kv);
  std::string h = fmt::format("<table id=\"{}\">\n<thead><tr><th>key</th><th>value</th></tr></thead>\n<tbody>\n", id);
  for (const auto& [k, v] : kv) h += "<tr><td><code>" + esc(k) + "</code></td><td>" + esc(v) + "</td></tr>\n";
  return h + "</tbody></table>\n";
}

// every PNG under dir (sorted), optionally not under dir/skip
std::vector<fs::path> pngs(const fs::path& dir, const std::string& skip = {}) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const fs::path rel = fs::relative(it->path(), dir);
    if (!skip.empty() && it->is_directory() && rel == fs::path(skip)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".png") out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string figures(const fs::path& dir, const std::vector<fs::path>& files, const std::string& label_prefix) {
  std::string h;
  for (const auto& f : files) {
    const std::string data = slurp(dir / f);
    if (data.empty()) continue;
    const std::string name = label_prefix + f.generic_string();
    h += fmt::format("<figure><img src=\"data:image/png;base64,{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                     base64(data), esc(name), esc(name));
  }
  return h;
}

const char* kStyle =
    "body{font-family:sans-serif;margin:1.5em;color:#222;background:#fff}"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em;font-size:0.9em}"
    "th,td{border:1px solid #bbb;padding:2px 8px;text-align:right}th{background:#e8eef6}"
    "td:first-child{text-align:left}tr.best{font-weight:bold;background:#eef8e8}"
    "figure{display:inline-block;margin:0.5em;vertical-align:top}figure img{max-width:560px;border:1px solid #ccc}"
    "figcaption{font-size:0.8em;text-align:center}";

std::string page(const std::string& title, const std::string& body) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n"
      "<style>{}</style>\n</head>\n<body>\n<h1>{}</h1>\n{}<p><small>written by blastsph report</small></p>\n"
      "</body>\n</html>\n",
      esc(title), kStyle, esc(title), body);
}

std::string run_report(const fs::path& dir) {
  const auto j = analysis::load_json_object(dir / "summary.json");
  const auto* t = j.find("title");
  const std::string title = fmt::format("blastsph run {}{}", dir.filename().string(),
                                        t != nullptr && t->kind == analysis::JsonValue::Kind::String ? ": " + t->string : "");
  std::string body = "<h2 id=\"responses\">Key responses (summary.json)</h2>\n" + summary_section(dir / "summary.json", "summary");
  const auto files = pngs(dir);
  body += fmt::format("<h2 id=\"plots\">Plots ({})</h2>\n", files.size()) + figures(dir, files, "");
  return page(title, body);
}

std::string study_report(const fs::path& dir, const ReportOptions& o) {
  std::string body;
  const Table designs = read_table(dir / "designs.csv");
  std::size_t finished = 0, failed = 0;
  const auto status_col = std::find(designs.header.begin(), designs.header.end(), "status") - designs.header.begin();
  for (const auto& r : designs.rows)
    if (static_cast<std::size_t>(status_col) < r.size()) {
      finished += r[static_cast<std::size_t>(status_col)] == "1";
      failed += r[static_cast<std::size_t>(status_col)] == "-1";
    }
  body += fmt::format("<p id=\"counts\">{} designs: {} finished, {} failed, {} not run or unfinished.</p>\n",
                      designs.rows.size(), finished, failed, designs.rows.size() - finished - failed);
  if (fs::is_regular_file(dir / "study.toml"))
    body += "<details><summary>study deck (study.toml)</summary><pre>" + esc(slurp(dir / "study.toml")) + "</pre></details>\n";
  // the design table: designs.csv with the responses of responses.csv appended
  Table dt = designs;
  if (fs::is_regular_file(dir / "responses.csv")) {
    const Table resp = read_table(dir / "responses.csv");
    // the response columns: those of responses.csv that designs.csv lacks
    std::vector<std::size_t> extra;
    for (std::size_t c = 1; c < resp.header.size(); ++c)
      if (std::find(designs.header.begin(), designs.header.end(), resp.header[c]) == designs.header.end())
        extra.push_back(c);
    std::map<std::string, const std::vector<std::string>*> by_design;
    for (const auto& r : resp.rows)
      if (!r.empty()) by_design[r[0]] = &r;
    for (std::size_t c : extra) dt.header.push_back(resp.header[c]);
    for (auto& r : dt.rows) {
      const auto it = by_design.find(r.empty() ? std::string() : r[0]);
      for (std::size_t c : extra) r.push_back(it != by_design.end() && c < it->second->size() ? (*it->second)[c] : "");
    }
  }
  body += "<h2 id=\"designs\">Designs</h2>\n" + html_table(dt, "design-table");
  if (fs::is_regular_file(dir / "cop.csv")) {
    const Table cop = read_table(dir / "cop.csv");
    const int best = static_cast<int>(std::find(cop.header.begin(), cop.header.end(), "best") - cop.header.begin());
    body += "<h2 id=\"cop\">Coefficient of Prognosis (best per response in bold)</h2>\n" + html_table(cop, "cop-table", best);
  } else {
    body += "<h2 id=\"cop\">Coefficient of Prognosis</h2>\n<p>No cop.csv (run <code>blastsph study --collect</code>).</p>\n";
  }
  if (fs::is_regular_file(dir / "match.csv"))
    body += "<h2 id=\"match\">Match against a target map (blastsph study match)</h2>\n" +
            html_table(read_table(dir / "match.csv"), "match-table");
  const auto files = pngs(dir, "designs");
  body += fmt::format("<h2 id=\"plots\">Plots ({})</h2>\n", files.size()) + figures(dir, files, "");
  if (o.design_plots && fs::is_directory(dir / "designs")) {
    std::vector<fs::path> runs;
    for (const auto& e : fs::directory_iterator(dir / "designs"))
      if (e.is_directory()) runs.push_back(e.path());
    std::sort(runs.begin(), runs.end());
    std::string d;
    std::size_t n = 0;
    for (const auto& r : runs) {
      const auto f = pngs(r);
      if (f.empty()) continue;
      n += f.size();
      d += fmt::format("<details class=\"design\"><summary>design {}</summary>\n{}</details>\n",
                       esc(r.filename().string()), figures(r, f, "designs/" + r.filename().string() + "/"));
    }
    body += fmt::format("<h2 id=\"design-plots\">Plots of the designs ({})</h2>\n", n) + d;
  }
  std::string title = "blastsph study " + dir.filename().string();
  if (fs::is_regular_file(dir / "study.toml")) {
    std::istringstream in(slurp(dir / "study.toml"));
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("title", 0) == 0 && line.find('"') != std::string::npos) {
        const auto a = line.find('"'), b = line.rfind('"');
        if (b > a) title += ": " + line.substr(a + 1, b - a - 1);
        break;
      }
  }
  return page(title, body);
}

}  // namespace

std::string render_report(const fs::path& dir, const ReportOptions& options) {
  if (fs::is_regular_file(dir / "designs.csv")) return study_report(dir, options);
  if (fs::is_regular_file(dir / "summary.json")) return run_report(dir);
  throw analysis::InputError(fmt::format("{}: neither a run folder (summary.json) nor a study folder (designs.csv)",
                                         dir.string()));
}

}  // namespace blastsph::study
