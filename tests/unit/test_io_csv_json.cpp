/// \file test_io_csv_json.cpp
/// CSV round trip, JSON escaping and atomic writes, PNG plots of CSV columns.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "blastsph/io/csv.hpp"
#include "blastsph/analysis/json_reader.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/io/plot.hpp"

namespace fs = std::filesystem;
using namespace blastsph::io;

namespace {

/// A fresh folder under the system temp dir, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() /
           (std::string("blastsph_") + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(IoCsv, RoundTripIsExact) {
  TempDir dir;
  const fs::path file = dir.path / "gauges.csv";
  const std::vector<std::vector<double>> rows = {
      {0.0, 1.0 / 3.0, -2.5e-300, 6.02214076e23},
      {1e-7, std::nextafter(1.0, 2.0), 123456789.123456789, -0.0},
      {2e-7, 4.9e-324, std::numeric_limits<double>::max(), 0.1}};
  {
    CsvWriter w(file, {"time", "p_1", "p_2", "p_3"});
    for (const auto& r : rows) w.row(r);
    w.flush();
    EXPECT_EQ(w.rows(), 3u);
  }
  std::vector<std::string> header;
  const auto back = read_csv(file, &header);
  EXPECT_EQ(header, (std::vector<std::string>{"time", "p_1", "p_2", "p_3"}));
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(back[i].size(), rows[i].size());
    for (std::size_t j = 0; j < rows[i].size(); ++j) EXPECT_EQ(back[i][j], rows[i][j]) << i << "," << j;
  }
  EXPECT_EQ(slurp(file).substr(0, 19), "time,p_1,p_2,p_3\n0,");
}

// A whole table appears under its name only at commit(); an exception before
// it leaves the previous file untouched and no temporary file behind
// (docs/deck.md 13).
TEST(IoCsv, TableAppearsWholeOnCommitOnly) {
  TempDir dir;
  const fs::path file = dir.path / "arrivals.csv";
  {
    blastsph::io::CsvTable t(file, {"distance", "time"});
    t.row({1.0, 2.0});
    EXPECT_FALSE(fs::exists(file));
    t.commit();
  }
  EXPECT_EQ(slurp(file), "distance,time\n1,2\n");
  try {
    blastsph::io::CsvTable t(file, {"distance", "time"});
    t.row({3.0, 4.0});
    t.row({5.0});  // wrong column count: throws before commit
    t.commit();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument&) {
  }
  EXPECT_EQ(slurp(file), "distance,time\n1,2\n");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++entries;
  EXPECT_EQ(entries, 1u);
}

TEST(IoCsv, NonFiniteValuesRoundTrip) {
  TempDir dir;
  const fs::path file = dir.path / "x.csv";
  {
    CsvWriter w(file, {"a", "b", "c"});
    w.row({std::nan(""), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()});
  }
  const auto back = read_csv(file);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(std::isnan(back[0][0]));
  EXPECT_EQ(back[0][1], std::numeric_limits<double>::infinity());
  EXPECT_EQ(back[0][2], -std::numeric_limits<double>::infinity());
}

TEST(IoCsv, HeaderIsOnDiskBeforeAnyRow) {
  TempDir dir;
  const fs::path file = dir.path / "energy.csv";
  CsvWriter w(file, {"time", "kinetic"});
  EXPECT_EQ(slurp(file), "time,kinetic\n");
  EXPECT_TRUE(read_csv(file).empty());
}

TEST(IoCsv, ColumnCountMismatchThrows) {
  TempDir dir;
  CsvWriter w(dir.path / "m.csv", {"time", "p"});
  EXPECT_THROW(w.row({1.0}), std::invalid_argument);
  EXPECT_THROW(w.row({1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_NO_THROW(w.row({1.0, 2.0}));
  EXPECT_EQ(w.rows(), 1u);
}

TEST(IoCsv, BadColumnNamesAndPathsThrow) {
  TempDir dir;
  EXPECT_THROW(CsvWriter(dir.path / "a.csv", {}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir.path / "a.csv", {"a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir.path / "a.csv", {""}), std::invalid_argument);
  const fs::path missing = dir.path / "no_such_dir" / "a.csv";
  try {
    CsvWriter w(missing, {"t"});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_csv(missing), std::runtime_error);
}

TEST(IoCsv, ReaderReportsRaggedAndNonNumericRows) {
  TempDir dir;
  const fs::path file = dir.path / "r.csv";
  std::ofstream(file) << "# comment\n\na, b\n1, 2\n3\n";
  try {
    read_csv(file);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("r.csv:5"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "a,b\n1,x\n";
  EXPECT_THROW(read_csv(file), std::runtime_error);
  std::ofstream(file) << "# comment\na, b\n 1 , 2e3\n";
  std::vector<std::string> header;
  const auto rows = read_csv(file, &header);
  EXPECT_EQ(header, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0], (std::vector<double>{1.0, 2000.0}));
}

TEST(IoCsv, PlotWritesPng) {
  TempDir dir;
  const fs::path csv = dir.path / "sensor.csv";
  {
    CsvWriter w(csv, {"time", "p", "q"});
    for (int i = 0; i < 20; ++i) w.row({i * 1e-6, std::exp(-0.2 * i), 1.0 + i});
  }
  const fs::path png = dir.path / "sensor.png";
  if (!plot_csv(csv, png, "time", {"p", "q"}, "Sensor", "t [s]", "p [Pa]", true)) {
    GTEST_SKIP() << "plotting unavailable (see warning above)";
  }
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST(IoCsv, PolarPlotWritesPng) {
  TempDir dir;
  const fs::path csv = dir.path / "angles.csv";
  {
    CsvWriter w(csv, {"angle_deg", "peak_p"});
    for (int a = 0; a <= 180; a += 15) w.row({double(a), 2e5 + 1e5 * std::cos(a * std::numbers::pi / 180.0)});
  }
  const fs::path png = dir.path / "angles.png";
  if (!plot_csv_polar(csv, png, "angle_deg", {"peak_p"}, "Peak pressure", "p [Pa]")) {
    GTEST_SKIP() << "plotting unavailable (see warning above)";
  }
  EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
}

TEST(IoCsv, PlotFailureIsAWarningNotAnError) {
  TempDir dir;
  const fs::path csv = dir.path / "s.csv";
  {
    CsvWriter w(csv, {"time", "p"});
    w.row({0.0, 1.0});
  }
  // Unknown column: the script fails, plot_csv returns false.
  EXPECT_FALSE(plot_csv(csv, dir.path / "a.png", "time", {"nope"}, "", "", ""));
  EXPECT_FALSE(fs::exists(dir.path / "a.png"));
  // Missing script.
  const char* old = std::getenv("BLASTSPH_TOOLS_DIR");
  const std::string saved = old ? old : "";
  ::setenv("BLASTSPH_TOOLS_DIR", (dir.path / "nowhere").c_str(), 1);
  EXPECT_FALSE(plot_csv(csv, dir.path / "b.png", "time", {"p"}, "", "", ""));
  if (old) {
    ::setenv("BLASTSPH_TOOLS_DIR", saved.c_str(), 1);
  } else {
    ::unsetenv("BLASTSPH_TOOLS_DIR");
  }
}

TEST(IoJson, EscapesStrings) {
  EXPECT_EQ(json_quote("plain"), "\"plain\"");
  EXPECT_EQ(json_quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_quote("l1\nl2\tx\r\b\f"), "\"l1\\nl2\\tx\\r\\b\\f\"");
  EXPECT_EQ(json_quote(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  EXPECT_EQ(json_quote("d\xc3\xa9tonation"), "\"d\xc3\xa9tonation\"");  // UTF-8 kept
  JsonObject o;
  o.set("we\"ird\nkey", "va\\lue");
  EXPECT_EQ(o.dump(0), "{\"we\\\"ird\\nkey\":\"va\\\\lue\"}");
}

TEST(IoJson, NumbersAndNonFinite) {
  JsonObject o;
  o.set("one", 1.0)
      .set("third", 1.0 / 3.0)
      .set("big", 1e300)
      .set("nan", std::nan(""))
      .set("inf", -std::numeric_limits<double>::infinity())
      .set("n", 42)
      .set("neg", -7L)
      .set("u", std::numeric_limits<std::uint64_t>::max())
      .set("flag", true)
      .set("off", false)
      .set_null("nothing");
  EXPECT_EQ(o.dump(0),
            "{\"one\":1.0,\"third\":0.3333333333333333,\"big\":1e+300,\"nan\":null,"
            "\"inf\":null,\"n\":42,\"neg\":-7,\"u\":18446744073709551615,\"flag\":true,"
            "\"off\":false,\"nothing\":null}");
}

TEST(IoJson, NestedObjectsArraysAndOrder) {
  JsonObject o;
  o.set("case", "free_air");
  o.object("timings").set("total_s", 2.5).set("steps", 100);
  o.set("peaks", std::vector<double>{1.5, std::nan(""), 3.0});
  o.set("names", std::vector<std::string>{"g1", "g\"2"});
  JsonObject g;
  g.set("x", 0.5);
  o.set("gauges", std::vector<JsonObject>{g, g});
  o.set("empty", JsonObject{});
  o.set("case", "replaced");  // keeps its position
  EXPECT_EQ(o.size(), 6u);
  EXPECT_TRUE(o.contains("timings"));
  EXPECT_FALSE(o.contains("nope"));
  EXPECT_EQ(o.dump(2),
            "{\n"
            "  \"case\": \"replaced\",\n"
            "  \"timings\": {\n"
            "    \"total_s\": 2.5,\n"
            "    \"steps\": 100\n"
            "  },\n"
            "  \"peaks\": [\n"
            "    1.5,\n"
            "    null,\n"
            "    3.0\n"
            "  ],\n"
            "  \"names\": [\n"
            "    \"g1\",\n"
            "    \"g\\\"2\"\n"
            "  ],\n"
            "  \"gauges\": [\n"
            "    {\n"
            "      \"x\": 0.5\n"
            "    },\n"
            "    {\n"
            "      \"x\": 0.5\n"
            "    }\n"
            "  ],\n"
            "  \"empty\": {}\n"
            "}");
  EXPECT_EQ(JsonObject{}.dump(), "{}");
  // A copy is deep.
  JsonObject copy = o;
  copy.object("timings").set("total_s", 9.0);
  EXPECT_NE(o.dump(), copy.dump());
}

TEST(IoJson, InvalidUtf8IsReplacedNotFatal) {
  // A path or title with a Latin-1 byte must not make summary.json unwritable.
  EXPECT_EQ(json_quote("caf\xe9"), "\"caf\xef\xbf\xbd\"");
}

TEST(IoJson, ObjectReferenceStaysValidAsParentGrows) {
  JsonObject o;
  JsonObject& t = o.object("timings");
  for (int i = 0; i < 100; ++i) o.set("k" + std::to_string(i), i);
  t.set("late", 1);
  EXPECT_NE(o.dump(0).find("\"timings\":{\"late\":1}"), std::string::npos);
}

TEST(IoJson, WriteTextAtomic) {
  TempDir dir;
  const fs::path file = dir.path / "summary.json";
  write_text_atomic(file, "{}\n");
  write_text_atomic(file, "{\"a\":1}\n");
  EXPECT_EQ(slurp(file), "{\"a\":1}\n");
  int count = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++count;
  EXPECT_EQ(count, 1) << "temporary file left behind";
  const fs::path bad = dir.path / "missing" / "summary.json";
  try {
    write_text_atomic(bad, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

// The reader (analysis/json_reader.hpp, parsing by nlohmann-json) reads back
// what the writer writes: key order, numbers exactly (the writer's shortest
// round-trip form), null for non-finite numbers, nested objects and arrays.
TEST(JsonReader, ReadsBackTheWriter) {
  JsonObject o;
  o.set("status", "finished").set("third", 1.0 / 3.0).set("steps", 123).set("nan", std::nan(""));
  o.set("big", std::numeric_limits<std::uint64_t>::max()).set("flag", true);
  o.object("inner").set("x", -2.5e-300);
  o.set("list", std::vector<double>{1.0, 2.0});
  const auto v = blastsph::analysis::parse_json(o.dump(2), "mem.json");
  using K = blastsph::analysis::JsonValue::Kind;
  ASSERT_EQ(v.kind, K::Object);
  EXPECT_EQ(v.keys, (std::vector<std::string>{"status", "third", "steps", "nan", "big", "flag", "inner", "list"}));
  EXPECT_EQ(v.find("status")->string, "finished");
  EXPECT_EQ(v.find("third")->number, 1.0 / 3.0);  // exact round trip
  EXPECT_EQ(v.find("steps")->number, 123.0);
  EXPECT_EQ(v.find("nan")->kind, K::Null);
  EXPECT_EQ(v.find("big")->number, 18446744073709551615.0);
  EXPECT_TRUE(v.find("flag")->boolean);
  EXPECT_EQ(v.find("inner")->find("x")->number, -2.5e-300);
  ASSERT_EQ(v.find("list")->items.size(), 2u);
  EXPECT_EQ(v.find("list")->items[1].number, 2.0);
}

TEST(JsonReader, SyntaxErrorNamesFileLineAndColumn) {
  try {
    blastsph::analysis::parse_json("{\n  \"a\": 1,\n  \"b\": tru\n}\n", "summary.json");
    FAIL() << "expected InputError";
  } catch (const blastsph::analysis::InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("summary.json:3:", 0), 0u) << m;
    EXPECT_NE(m.find("invalid JSON"), std::string::npos) << m;
  }
}
