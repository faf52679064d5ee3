#pragma once
/// \file vtu.hpp
/// Particle snapshots as VTK XML UnstructuredGrid files (.vtu) for ParaView.
///
/// Layout written (VTK XML format version 1.0, see
/// https://docs.vtk.org/en/latest/vtk_file_formats/vtkxml_file_format.html):
/// every particle is a point and one VTK_VERTEX cell; all arrays are stored in
/// one `<AppendedData encoding="raw">` block, little endian, each array
/// preceded by a UInt64 byte count (`header_type="UInt64"`). The simulation
/// time is stored as the FieldData array `TimeValue`, which ParaView shows as
/// the time of the snapshot. Points are always 3-component (the unused
/// coordinates of 1d/2d/rz runs are 0).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace blastsph::io {

/// One Float64 point array: `data` holds n * components doubles, interleaved
/// per point (point i's values at data[i*components ... i*components+components-1]).
struct VtuField {
  std::string name;      ///< array name shown in ParaView (must be unique, non-empty)
  int components = 1;    ///< values per point (>= 1)
  const double* data = nullptr;  ///< not owned; read during write_vtu only
  /// A vector quantity (velocity, acceleration): with 1 or 2 components (as
  /// given by a 1d/2d run) it is padded with zeros to 3 so ParaView can use it
  /// as a vector (glyphs, magnitude). More than 3 components is an error.
  bool vector = false;
};

/// One Int32 scalar point array (material id, particle id, flags): n values.
struct VtuIntField {
  std::string name;               ///< array name (must be unique, non-empty)
  const std::int32_t* data = nullptr;  ///< not owned; n values
};

/// Writes `n` particles to `file` (normally with extension .vtu).
///
/// \param file       target path; written to a temporary file beside it, then
///                   renamed, so a reader never sees a partial snapshot
/// \param n          number of particles (0 is allowed)
/// \param dim        number of coordinates per particle in `positions` (1, 2, 3)
/// \param positions  n * dim doubles, interleaved per particle
/// \param fields     Float64 point arrays
/// \param int_fields Int32 point arrays
/// \param time       simulation time [s], stored as FieldData `TimeValue`
///
/// Throws std::invalid_argument for a bad `dim`, a null data pointer with
/// n > 0, an empty or duplicate name, or bad component counts;
/// std::runtime_error naming the path if the file cannot be written.
/// `s` escaped for an XML attribute value (& < > " ').
std::string xml_escape(const std::string& s);

void write_vtu(const std::filesystem::path& file, std::size_t n, int dim,
               const double* positions, const std::vector<VtuField>& fields,
               const std::vector<VtuIntField>& int_fields, double time);

/// The parallel set of an MPI run (docs/parallel.md): `file` (.pvtu) lists
/// the pieces (paths relative to it, one .vtu per rank, written by
/// write_vtu with the same arrays) and declares their point arrays, so
/// ParaView reads the set as one data set. Written atomically.
void write_pvtu(const std::filesystem::path& file, const std::vector<std::string>& pieces,
                const std::vector<VtuField>& fields, const std::vector<VtuIntField>& int_fields);

}  // namespace blastsph::io
