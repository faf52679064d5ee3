/// \file vtu.cpp
/// VTK XML UnstructuredGrid writer with raw appended binary data.
#include "blastsph/io/vtu.hpp"

#include "blastsph/io/json.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>
#include <stdexcept>
#include <system_error>

namespace blastsph::io {

namespace {

/// Buffered little-endian binary output that counts the bytes it writes.
class ByteSink {
public:
  explicit ByteSink(std::ofstream& os) : os_(os) { buf_.reserve(kCapacity); }

  template <typename T>
  void put(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    }
    buf_.insert(buf_.end(), b, b + sizeof(T));
    count_ += sizeof(T);
    if (buf_.size() >= kCapacity) drain();
  }

  /// Copies `bytes` bytes of native little-endian data (callers check endianness).
  void put_raw(const void* data, std::size_t bytes) {
    drain();
    os_.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    count_ += bytes;
  }

  void drain() {
    os_.write(reinterpret_cast<const char*>(buf_.data()), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  [[nodiscard]] std::uint64_t count() const { return count_; }

private:
  static constexpr std::size_t kCapacity = std::size_t{1} << 20;
  std::ofstream& os_;
  std::vector<unsigned char> buf_;
  std::uint64_t count_ = 0;
};

/// One array of the appended block: its XML element and how to emit its bytes.
struct Block {
  std::string type;        ///< VTK type name (Float64, Int32, Int64, UInt8)
  std::string name;        ///< Name attribute
  int components = 1;      ///< NumberOfComponents (0: attribute omitted)
  std::uint64_t bytes = 0; ///< payload size, without the UInt64 header
  std::function<void(ByteSink&)> emit;
  std::uint64_t offset = 0;  ///< filled in once all blocks are known
};


std::string data_array(const Block& b, const char* extra = "") {
  std::string s = fmt::format(R"(<DataArray type="{}" Name="{}")", b.type, xml_escape(b.name));
  if (b.components > 0) s += fmt::format(R"( NumberOfComponents="{}")", b.components);
  s += fmt::format(R"({} format="appended" offset="{}"/>)", extra, b.offset);
  return s;
}

/// Float64 block of n points with `in` values each, padded with zeros to `out`.
Block float_block(std::string name, std::size_t n, const double* data, int in, int out) {
  Block b;
  b.type = "Float64";
  b.name = std::move(name);
  b.components = out;
  b.bytes = static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(out) * sizeof(double);
  b.emit = [n, data, in, out](ByteSink& s) {
    if (std::endian::native == std::endian::little && in == out) {
      s.put_raw(data, n * static_cast<std::size_t>(out) * sizeof(double));
      return;
    }
    const auto ui = static_cast<std::size_t>(in);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < out; ++k) s.put<double>(k < in ? data[i * ui + static_cast<std::size_t>(k)] : 0.0);
    }
  };
  return b;
}

/// Removes the temporary file unless released (the write succeeded).
struct TempGuard {
  std::filesystem::path path;
  bool armed = true;
  ~TempGuard() {
    if (armed) {
      std::error_code ignored;
      std::filesystem::remove(path, ignored);
    }
  }
};

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void write_vtu(const std::filesystem::path& file, std::size_t n, int dim,
               const double* positions, const std::vector<VtuField>& fields,
               const std::vector<VtuIntField>& int_fields, double time) {
  const std::string where = " (writing " + file.string() + ")";
  if (dim < 1 || dim > 3) throw std::invalid_argument(fmt::format("vtu: dim {} not in 1..3", dim) + where);
  if (n > 0 && positions == nullptr) throw std::invalid_argument("vtu: null positions" + where);

  std::vector<Block> blocks;
  blocks.reserve(fields.size() + int_fields.size() + 5);
  // Appended block order: TimeValue, point arrays, points, cells.
  {
    Block b;
    b.type = "Float64";
    b.name = "TimeValue";
    b.components = 0;
    b.bytes = sizeof(double);
    b.emit = [time](ByteSink& s) { s.put<double>(time); };
    blocks.push_back(std::move(b));
  }
  std::set<std::string> names;
  auto check_name = [&](const std::string& name, const void* data) {
    if (name.empty()) throw std::invalid_argument("vtu: empty array name" + where);
    if (!names.insert(name).second) throw std::invalid_argument("vtu: duplicate array '" + name + "'" + where);
    if (n > 0 && data == nullptr) throw std::invalid_argument("vtu: null data for '" + name + "'" + where);
  };
  for (const auto& f : fields) {
    check_name(f.name, f.data);
    if (f.components < 1 || (f.vector && f.components > 3)) {
      throw std::invalid_argument(
          fmt::format("vtu: array '{}' has {} components", f.name, f.components) + where);
    }
    const int out = f.vector ? 3 : f.components;
    blocks.push_back(float_block(f.name, n, f.data, f.components, out));
  }
  for (const auto& f : int_fields) {
    check_name(f.name, f.data);
    Block b;
    b.type = "Int32";
    b.name = f.name;
    b.bytes = static_cast<std::uint64_t>(n) * sizeof(std::int32_t);
    b.emit = [n, data = f.data](ByteSink& s) {
      if (std::endian::native == std::endian::little) {
        s.put_raw(data, n * sizeof(std::int32_t));
        return;
      }
      for (std::size_t i = 0; i < n; ++i) s.put<std::int32_t>(data[i]);
    };
    blocks.push_back(std::move(b));
  }
  const std::size_t first_point_array = 1;
  const std::size_t points_index = blocks.size();
  blocks.push_back(float_block("Points", n, positions, dim, 3));
  {
    Block conn;
    conn.type = "Int64";
    conn.name = "connectivity";
    conn.components = 0;
    conn.bytes = static_cast<std::uint64_t>(n) * sizeof(std::int64_t);
    conn.emit = [n](ByteSink& s) {
      for (std::size_t i = 0; i < n; ++i) s.put<std::int64_t>(static_cast<std::int64_t>(i));
    };
    Block offs = conn;
    offs.name = "offsets";
    offs.emit = [n](ByteSink& s) {
      for (std::size_t i = 0; i < n; ++i) s.put<std::int64_t>(static_cast<std::int64_t>(i + 1));
    };
    Block types;
    types.type = "UInt8";
    types.name = "types";
    types.components = 0;
    types.bytes = static_cast<std::uint64_t>(n);
    types.emit = [n](ByteSink& s) {
      constexpr std::uint8_t kVtkVertex = 1;
      for (std::size_t i = 0; i < n; ++i) s.put<std::uint8_t>(kVtkVertex);
    };
    blocks.push_back(std::move(conn));
    blocks.push_back(std::move(offs));
    blocks.push_back(std::move(types));
  }
  std::uint64_t offset = 0;
  for (auto& b : blocks) {
    b.offset = offset;
    offset += sizeof(std::uint64_t) + b.bytes;
  }

  // XML header.
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n";
  xml += "  <UnstructuredGrid>\n";
  xml += "    <FieldData>\n";
  xml += "      " + data_array(blocks[0], " NumberOfTuples=\"1\"") + "\n";
  xml += "    </FieldData>\n";
  xml += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  xml += "      <PointData>\n";
  for (std::size_t i = first_point_array; i < points_index; ++i) {
    xml += "        " + data_array(blocks[i]) + "\n";
  }
  xml += "      </PointData>\n";
  xml += "      <Points>\n";
  xml += "        " + data_array(blocks[points_index]) + "\n";
  xml += "      </Points>\n";
  xml += "      <Cells>\n";
  for (std::size_t i = points_index + 1; i < blocks.size(); ++i) {
    xml += "        " + data_array(blocks[i]) + "\n";
  }
  xml += "      </Cells>\n";
  xml += "    </Piece>\n";
  xml += "  </UnstructuredGrid>\n";
  xml += "  <AppendedData encoding=\"raw\">\n   _";

  std::filesystem::path tmp = file;
  tmp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  TempGuard guard{tmp};
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw std::runtime_error("cannot open for writing: " + tmp.string());
    os.write(xml.data(), static_cast<std::streamsize>(xml.size()));
    ByteSink sink(os);
    for (const auto& b : blocks) {
      const std::uint64_t start = sink.count();
      sink.put<std::uint64_t>(b.bytes);
      b.emit(sink);
      if (sink.count() - start != sizeof(std::uint64_t) + b.bytes) {
        throw std::logic_error("vtu: block '" + b.name + "' size mismatch" + where);
      }
    }
    sink.drain();
    const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
    os.write(tail.data(), static_cast<std::streamsize>(tail.size()));
    os.close();
    if (!os) {  // a full disk, a quota: say why, leave no partial file
      const int err = errno;
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("write failed: " + tmp.string() + ": " + std::strerror(err));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + file.string() + ": " +
                             ec.message());
  }
  guard.armed = false;
}

void write_pvtu(const std::filesystem::path& file, const std::vector<std::string>& pieces,
                const std::vector<VtuField>& fields, const std::vector<VtuIntField>& int_fields) {
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n";
  xml += "  <PUnstructuredGrid GhostLevel=\"0\">\n";
  xml += "    <PPointData>\n";
  for (const auto& f : fields)
    xml += fmt::format("      <PDataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n",
                       xml_escape(f.name), f.vector ? 3 : f.components);
  for (const auto& f : int_fields)
    xml += fmt::format("      <PDataArray type=\"Int32\" Name=\"{}\"/>\n", xml_escape(f.name));
  xml += "    </PPointData>\n";
  xml += "    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (const auto& p : pieces) xml += fmt::format("    <Piece Source=\"{}\"/>\n", xml_escape(p));
  xml += "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_text_atomic(file, xml);  // io/json.hpp: a temporary file, then renamed
}

}  // namespace blastsph::io
