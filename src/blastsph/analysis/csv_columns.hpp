#pragma once
/// \file csv_columns.hpp
/// Reading a numeric CSV of a run folder by column name (any order, extra
/// columns ignored), with InputError messages naming the file.
#include <filesystem>
#include <string>
#include <vector>

#include "blastsph/analysis/input_error.hpp"

namespace blastsph::analysis {

/// The comma-separated fields of one CSV line (no quoting: the files of a
/// run folder have none).
std::vector<std::string> split_csv_line(const std::string& line);

/// The rows of `file` and in `col` the indices of the columns `need`, in
/// order. `hint` completes the "file not found" message. Throws InputError
/// if the file is missing or unreadable, a field is not a number, or a
/// column of `need` is absent (the message lists the header).
std::vector<std::vector<double>> read_table(const std::filesystem::path& file, const std::vector<const char*>& need,
                                            std::vector<std::size_t>& col, const char* hint);

}  // namespace blastsph::analysis
