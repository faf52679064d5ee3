/// \file csv.cpp
/// CSV writing and reading.
#include "blastsph/io/csv.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace blastsph::io {

namespace {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);  // shortest round-trip representation
}

std::string trim(const std::string& s) {
  const char* ws = " \t\r";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns)
    : file_(file), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CSV needs at least one column: " + file_.string());
  for (const auto& c : columns_) {
    if (c.empty() || c.find_first_of(",\"\n\r") != std::string::npos) {
      throw std::invalid_argument("bad CSV column name '" + c + "' for " + file_.string());
    }
  }
  out_.open(file_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot open for writing: " + file_.string());
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) header += ',';
    header += columns_[i];
  }
  header += '\n';
  out_ << header;
  flush();
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                     std::uintmax_t resume_bytes, std::size_t rows)
    : file_(file), columns_(std::move(columns)), rows_(rows) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file_, ec);
  if (ec) throw std::runtime_error("cannot resume " + file_.string() + ": " + ec.message());
  if (size < resume_bytes)
    throw std::runtime_error(fmt::format("cannot resume {}: it has {} bytes, the checkpoint expects at least {}",
                                         file_.string(), size, resume_bytes));
  std::filesystem::resize_file(file_, resume_bytes, ec);
  if (ec) throw std::runtime_error("cannot truncate " + file_.string() + ": " + ec.message());
  out_.open(file_, std::ios::out | std::ios::app);
  if (!out_) throw std::runtime_error("cannot open for appending: " + file_.string());
}

std::uintmax_t CsvWriter::flushed_bytes() {
  flush();
  return std::filesystem::file_size(file_);
}

CsvWriter::~CsvWriter() {
  if (out_.is_open()) out_.flush();
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument(fmt::format("CSV row has {} values but {} has {} columns",
                                            values.size(), file_.string(), columns_.size()));
  }
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += format_number(values[i]);
  }
  line += '\n';
  out_ << line;
  if (!out_) throw std::runtime_error("write failed: " + file_.string() + ": " + std::strerror(errno));
  ++rows_;
}

void CsvWriter::flush() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed: " + file_.string() + ": " + std::strerror(errno));
}

std::vector<std::vector<double>> read_csv(const std::filesystem::path& file,
                                          std::vector<std::string>* header) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open for reading: " + file.string());
  std::vector<std::vector<double>> rows;
  std::vector<std::string> names;
  bool have_header = false;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    auto fields = split(t);
    if (!have_header) {
      names = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != names.size()) {
      throw std::runtime_error(fmt::format("{}:{}: {} fields, header has {}", file.string(),
                                           line_no, fields.size(), names.size()));
    }
    std::vector<double> r;
    r.reserve(fields.size());
    for (const auto& f : fields) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      // ERANGE on underflow (denormals) still yields the right value; reject
      // only fields that are empty or not fully consumed.
      if (f.empty() || end != f.c_str() + f.size()) {
        throw std::runtime_error(
            fmt::format("{}:{}: '{}' is not a number", file.string(), line_no, f));
      }
      r.push_back(v);
    }
    rows.push_back(std::move(r));
  }
  if (in.bad()) throw std::runtime_error("read failed: " + file.string());
  if (!have_header) throw std::runtime_error("no header line in " + file.string());
  if (header) *header = std::move(names);
  return rows;
}

CsvTable::CsvTable(const std::filesystem::path& file, std::vector<std::string> columns)
    : file_(file), tmp_(file.string() + fmt::format(".tmp.{}", static_cast<long>(::getpid()))),
      writer_(std::make_unique<CsvWriter>(tmp_, std::move(columns))) {}

CsvTable::~CsvTable() {
  if (!writer_) return;
  writer_.reset();
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

void CsvTable::commit() {
  writer_->flush();
  writer_.reset();
  std::error_code ec;
  std::filesystem::rename(tmp_, file_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    throw std::runtime_error("cannot rename " + tmp_.string() + " to " + file_.string() + ": " + ec.message());
  }
}

}  // namespace blastsph::io
