// study match (docs/study.md 7): normalised cross-correlation, resampling,
// smoothing and the PNG reader on synthetic maps; the MPI rank detection
// and base64 of the report.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "blastsph/study/match.hpp"
#include "blastsph/study/ranks.hpp"
#include "blastsph/study/report.hpp"

using namespace blastsph::study;

namespace {

// an elongated Gaussian blob on a 60 x 60 grid over [-0.25, 0.25]^2, its long
// axis at angle `deg` from x, centred at (cx, cy)
Raster blob(double deg, double cx = 0.05, double cy = 0.0, int n = 60) {
  Raster r;
  r.nx = r.ny = n;
  r.dx = r.dy = 0.5 / n;
  r.x0 = r.y0 = -0.25 + 0.5 * r.dx;
  r.v.resize(static_cast<std::size_t>(n * n));
  const double a = deg * M_PI / 180.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = r.x0 + i * r.dx - cx, y = r.y0 + j * r.dy - cy;
      const double u = x * std::cos(a) + y * std::sin(a), v = -x * std::sin(a) + y * std::cos(a);
      r.v[static_cast<std::size_t>(j * n + i)] = 1e6 * std::exp(-u * u / (2 * 0.06 * 0.06) - v * v / (2 * 0.02 * 0.02));
    }
  return r;
}

}  // namespace

TEST(StudyMatch, NccOfAMapWithItselfAndItsAffineImageIsOne) {
  const Raster a = blob(20);
  Raster b = a;
  for (double& x : b.v) x = 3.0 * x + 7.0;
  EXPECT_NEAR(normalised_cross_correlation(a, a), 1.0, 1e-12);
  EXPECT_NEAR(normalised_cross_correlation(a, b), 1.0, 1e-12);
  Raster c = a;
  for (double& x : c.v) x = -x;
  EXPECT_NEAR(normalised_cross_correlation(a, c), -1.0, 1e-12);
  Raster flat = a;
  for (double& x : flat.v) x = 1.0;
  EXPECT_EQ(normalised_cross_correlation(a, flat), 0.0);
}

TEST(StudyMatch, RotatedNoisyTargetRanksItsOwnOrientationFirst) {
  std::mt19937 gen(5);
  std::normal_distribution<double> noise(0.0, 1e5);  // 10 % of the peak
  // the target: the 40-degree blob rotated by 4 degrees, with noise
  Raster target = blob(44);
  for (double& x : target.v) x += noise(gen);
  double best = -2.0, best_deg = -1.0;
  for (double deg = 0.0; deg <= 90.0; deg += 10.0) {
    const double s = normalised_cross_correlation(smooth(blob(deg), 2.0), smooth(target, 2.0));
    if (s > best) best = s, best_deg = deg;
  }
  EXPECT_EQ(best_deg, 40.0);
  EXPECT_GT(best, 0.9);
}

TEST(StudyMatch, ResampleKeepsAMapOnItsGridAndAveragesAFinerOne) {
  const Raster coarse = blob(30, 0.0, 0.0, 30);
  const Raster same = resample(coarse, coarse);
  EXPECT_EQ(same.v, coarse.v);
  const Raster fine = blob(30, 0.0, 0.0, 120);  // 4 x 4 fine cells per coarse cell
  const Raster down = resample(fine, coarse);
  ASSERT_EQ(down.v.size(), coarse.v.size());
  EXPECT_GT(normalised_cross_correlation(down, coarse), 0.995);
  const Raster up = resample(coarse, fine);  // bilinear
  EXPECT_GT(normalised_cross_correlation(up, fine), 0.99);
}

TEST(StudyMatch, SmoothingKeepsAConstantAndTheTotalOfACentredSpike) {
  Raster r = blob(0);
  for (double& x : r.v) x = 2.5;
  for (double x : smooth(r, 2.0).v) EXPECT_NEAR(x, 2.5, 1e-12);
  for (double& x : r.v) x = 0.0;
  r.v[30 * 60 + 30] = 1.0;
  double total = 0.0;
  for (double x : smooth(r, 1.5).v) total += x;
  EXPECT_NEAR(total, 1.0, 1e-9);
}

TEST(StudyMatch, PngTargetIsReadWithItsTopRowAtTheLargestY) {
  // a 40 x 20 greyscale PNG bright in its top-left quarter only
  const auto file = std::filesystem::temp_directory_path() / "blastsph_test_match.png";
  const int w = 40, h = 20;
  std::vector<unsigned char> px(static_cast<std::size_t>(w * h), 0);
  for (int row = 0; row < h / 2; ++row)
    for (int i = 0; i < w / 2; ++i) px[static_cast<std::size_t>(row * w + i)] = 255;
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = w;
  img.height = h;
  img.format = PNG_FORMAT_GRAY;
  ASSERT_NE(png_image_write_to_file(&img, file.c_str(), 0, px.data(), 0, nullptr), 0);
  Raster plate;
  plate.nx = 10, plate.ny = 10, plate.dx = plate.dy = 0.05, plate.x0 = plate.y0 = -0.225;
  const Raster r = resample(read_png_map(file, plate, false), plate);
  EXPECT_NEAR(r.at(0, 9), 1.0, 1e-9);  // small x, large y: bright
  EXPECT_NEAR(r.at(9, 0), 0.0, 1e-9);
  EXPECT_NEAR(r.at(0, 0), 0.0, 1e-9);
  const Raster d = resample(read_png_map(file, plate, true), plate);
  EXPECT_NEAR(d.at(0, 9), 0.0, 1e-9);
  std::filesystem::remove(file);
}

TEST(StudyRanks, FromTheLaunchersEnvironment) {
  ::unsetenv("OMPI_COMM_WORLD_RANK");
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::unsetenv("PMI_RANK");
  ::unsetenv("PMI_SIZE");
  Ranks r = launcher_ranks();
  EXPECT_EQ(r.rank, 0);
  EXPECT_EQ(r.size, 1);
  ::setenv("PMI_RANK", "2", 1);
  ::setenv("PMI_SIZE", "3", 1);
  r = launcher_ranks();
  EXPECT_EQ(r.rank, 2);
  EXPECT_EQ(r.size, 3);
  EXPECT_EQ(r.launcher, "pmi");
  ::setenv("OMPI_COMM_WORLD_RANK", "1", 1);  // Open MPI's variables come first
  ::setenv("OMPI_COMM_WORLD_SIZE", "4", 1);
  r = launcher_ranks();
  EXPECT_EQ(r.rank, 1);
  EXPECT_EQ(r.size, 4);
  EXPECT_EQ(r.launcher, "open-mpi");
  ::setenv("OMPI_COMM_WORLD_RANK", "4", 1);
  EXPECT_THROW(launcher_ranks(), std::invalid_argument);
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE", "PMI_RANK", "PMI_SIZE"}) ::unsetenv(v);
}

TEST(StudyReport, Base64OfRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}
