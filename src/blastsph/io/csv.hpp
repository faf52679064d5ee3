#pragma once
/// \file csv.hpp
/// Comma-separated time series (gauges, sensors, energy): one header line of
/// column names, then one row of numbers per call. Numbers are written in the
/// shortest form that reads back to the same double (full precision); NaN and
/// infinities are written as `nan`, `inf`, `-inf` (read back by strtod and
/// Python's float()).
#include <filesystem>
#include <memory>
#include <fstream>
#include <string>
#include <vector>

namespace blastsph::io {

/// Streams rows of doubles to a CSV file opened (truncated) at construction.
class CsvWriter {
public:
  /// Creates `file`, writes the header line and flushes it. Throws
  /// std::invalid_argument if `columns` is empty or a name is empty or holds a
  /// comma, quote or line break; std::runtime_error (with the path) if the
  /// file cannot be opened.
  CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns);
  /// Resumes a file an earlier CsvWriter wrote (restart from a checkpoint,
  /// docs/checkpoint.md): cuts it back to its first `resume_bytes` bytes (what
  /// it held at the checkpoint, header included), appends from there and
  /// counts `rows` rows already written. Throws std::runtime_error if the file
  /// is missing or shorter than `resume_bytes`.
  CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns, std::uintmax_t resume_bytes,
            std::size_t rows);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  CsvWriter(CsvWriter&&) = default;
  CsvWriter& operator=(CsvWriter&&) = default;
  /// Flushes what is buffered (errors are not reported from the destructor).
  ~CsvWriter();

  /// Appends one row. Throws std::invalid_argument if `values.size()` differs
  /// from the number of columns, std::runtime_error if the write fails.
  void row(const std::vector<double>& values);
  /// Pushes buffered rows to the file (call after each output interval so a
  /// running case can be watched). Throws std::runtime_error on failure.
  void flush();
  /// Flushes and returns the length of the file in bytes (what a checkpoint
  /// stores to resume it).
  std::uintmax_t flushed_bytes();

  /// The column names, in order.
  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  /// The file being written.
  [[nodiscard]] const std::filesystem::path& path() const { return file_; }
  /// Rows written so far.
  [[nodiscard]] std::size_t rows() const { return rows_; }

private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::size_t rows_ = 0;
};

/// A whole CSV table (not a time series): CsvWriter's format, written under
/// a temporary name beside `file` and renamed over it by commit(), so that a
/// reader never finds half a table (docs/deck.md 13). Destroyed without
/// commit() (an exception on the way), it removes the temporary file and
/// leaves `file` as it was.
class CsvTable {
 public:
  CsvTable(const std::filesystem::path& file, std::vector<std::string> columns);
  CsvTable(const CsvTable&) = delete;
  CsvTable& operator=(const CsvTable&) = delete;
  ~CsvTable();
  void row(const std::vector<double>& values) { writer_->row(values); }
  /// Flushes, closes and renames onto the final name. Throws
  /// std::runtime_error (with the path) on failure.
  void commit();

 private:
  std::filesystem::path file_, tmp_;
  std::unique_ptr<CsvWriter> writer_;
};

/// Reads a CSV file written by CsvWriter (or any numeric CSV with one header
/// line). Blank lines and lines starting with '#' are skipped. Returns the rows;
/// stores the column names in `*header` when `header` is not null. Throws
/// std::runtime_error (path and line number) if the file cannot be read, a
/// field is not a number or a row has the wrong number of fields.
std::vector<std::vector<double>> read_csv(const std::filesystem::path& file,
                                          std::vector<std::string>* header = nullptr);

}  // namespace blastsph::io
