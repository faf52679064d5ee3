/// \file test_io_checkpoint.cpp
/// The HDF5 checkpoint container (docs/checkpoint.md): round trip of every
/// kind (empty arrays and strings, NaN and infinities, shapes), atomic
/// replacement, refusal of files that are not checkpoints; CsvWriter resumed
/// at a byte length.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "blastsph/io/checkpoint.hpp"
#include "blastsph/io/csv.hpp"

namespace fs = std::filesystem;
using namespace blastsph::io;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("blastsph_ckpt_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Checkpoint, RoundTripsEveryKind) {
  TempDir tmp;
  const double inf = std::numeric_limits<double>::infinity();
  CheckpointData d;
  d.put("a/b/x", std::vector<double>{1.0 / 3.0, -0.0, 5e-324, inf, -inf, std::nan("")});
  d.put("a/empty", std::vector<double>{});
  d.put("ints", std::vector<std::int64_t>{-1, 0, std::numeric_limits<std::int64_t>::max()});
  d.put_int("n", 42);
  d.put("t", 1.25e-5);
  d.put_text("deck/source", "title = \"x\"\n[numerics]\nt_end = 1.0\n");
  d.put_text("deck/empty", "");
  d.put_vecs<2>("v", std::vector<blastsph::Vec<2>>{{{1.0, 2.0}}, {{3.0, 4.0}}, {{5.0, 6.0}}});
  const fs::path f = tmp.path / "checkpoint.h5";
  write_checkpoint(f, d);
  EXPECT_FALSE(fs::exists(tmp.path / "checkpoint.h5.tmp"));
  const CheckpointData r = read_checkpoint(f);
  const auto& x = r.doubles("a/b/x");
  ASSERT_EQ(x.size(), 6u);
  EXPECT_EQ(x[0], 1.0 / 3.0);
  EXPECT_TRUE(std::signbit(x[1]));
  EXPECT_EQ(x[2], 5e-324);
  EXPECT_EQ(x[3], inf);
  EXPECT_EQ(x[4], -inf);
  EXPECT_TRUE(std::isnan(x[5]));
  EXPECT_TRUE(r.doubles("a/empty").empty());
  EXPECT_EQ(r.ints("ints"), (std::vector<std::int64_t>{-1, 0, std::numeric_limits<std::int64_t>::max()}));
  EXPECT_EQ(r.integer("n"), 42);
  EXPECT_EQ(r.scalar("t"), 1.25e-5);
  EXPECT_EQ(r.text("deck/source"), d.text("deck/source"));
  EXPECT_EQ(r.text("deck/empty"), "");
  const auto v = r.vecs<2>("v");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2][1], 6.0);
  EXPECT_EQ(r.items().at("v").shape, (std::vector<std::uint64_t>{3, 2}));
  EXPECT_EQ(r.items().size(), d.items().size());
  EXPECT_THROW((void)r.doubles("nothing"), CheckpointError);
  EXPECT_THROW((void)r.doubles("ints"), CheckpointError);
  EXPECT_THROW((void)r.scalar("a/b/x"), CheckpointError);
}

TEST(Checkpoint, ReplacesThePreviousFile) {
  TempDir tmp;
  const fs::path f = tmp.path / "checkpoint.h5";
  CheckpointData a, b;
  a.put_int("step", 1);
  b.put_int("step", 2);
  write_checkpoint(f, a);
  write_checkpoint(f, b);
  EXPECT_EQ(read_checkpoint(f).integer("step"), 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path), fs::directory_iterator{}), 1);
}

TEST(Checkpoint, RefusesWhatIsNotACheckpoint) {
  TempDir tmp;
  EXPECT_THROW(read_checkpoint(tmp.path / "missing.h5"), CheckpointError);
  std::ofstream(tmp.path / "junk.h5") << "not hdf5\n";
  try {
    read_checkpoint(tmp.path / "junk.h5");
    FAIL() << "no exception";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos) << e.what();
  }
}

TEST(CsvResume, CutsBackAndAppends) {
  TempDir tmp;
  const fs::path f = tmp.path / "r.csv";
  std::uintmax_t at = 0;
  {
    CsvWriter w(f, {"t", "p"});
    w.row({0.0, 1.0});
    at = w.flushed_bytes();
    w.row({1.0, 2.0});  // after the "checkpoint": must go
  }
  {
    CsvWriter w(f, {"t", "p"}, at, 1);
    EXPECT_EQ(w.rows(), 1u);
    w.row({1.0, 3.0});
  }
  EXPECT_EQ(slurp(f), "t,p\n0,1\n1,3\n");
  EXPECT_THROW(CsvWriter(f, {"t", "p"}, 1000, 1), std::runtime_error);
  EXPECT_THROW(CsvWriter(tmp.path / "none.csv", {"t"}, 0, 0), std::runtime_error);
}
