/// \file pvd.cpp
/// ParaView .pvd collection writer.
#include "blastsph/io/pvd.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "blastsph/io/json.hpp"  // write_text_atomic
#include "blastsph/io/vtu.hpp"   // xml_escape

namespace blastsph::io {


PvdWriter::PvdWriter(std::filesystem::path pvd_file) : file_(std::move(pvd_file)) { rewrite(); }

PvdWriter::PvdWriter(std::filesystem::path pvd_file, std::vector<Entry> entries)
    : file_(std::move(pvd_file)), entries_(std::move(entries)) {
  rewrite();
}

void PvdWriter::add(double time, const std::string& relative_vtu_path) {
  if (relative_vtu_path.empty()) {
    throw std::invalid_argument("pvd: empty dataset path for " + file_.string());
  }
  // Forward slashes, as ParaView expects on every platform.
  entries_.push_back({time, std::filesystem::path(relative_vtu_path).generic_string()});
  rewrite();
}

void PvdWriter::rewrite() const {
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  xml += "  <Collection>\n";
  for (const auto& e : entries_) {
    // "{}" is the shortest text that reads back to the same double.
    xml += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       e.time, xml_escape(e.file));
  }
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  write_text_atomic(file_, xml);
}

}  // namespace blastsph::io
