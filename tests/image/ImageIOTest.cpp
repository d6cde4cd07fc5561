#include "image/ImageIO.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/Error.h"

namespace ptvr {
namespace {

namespace fs = std::filesystem;

// One folder per test: ctest runs the tests of this file as parallel processes, and one
// test's temporary file in a shared folder would fail another's noTemporaries().
fs::path outDir() {
  fs::path d = fs::path(PTVR_TEST_OUTPUT) / "image_io" /
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

// Left half opaque, right half half-transparent premultiplied; values chosen off the
// 1/255 grid so rounding is exercised.
ImageRGBA testImage(int w, int h) {
  ImageRGBA img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.at(x, y);
      const float a = x < w / 2 ? 1.f : 0.5f;
      p[0] = a * float(x) / float(w - 1);
      p[1] = a * float(y) / float(h - 1);
      p[2] = a * 0.3f;
      p[3] = a;
    }
  return img;
}

bool noTemporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
  return true;
}

TEST(ImageIOTest, ExrRoundTripIsExact) {
  ImageRGBA img = testImage(13, 7);
  img.at(0, 0)[0] = 1e-7f;  // would not survive HALF
  img.at(1, 0)[0] = 3.25f;  // HDR values too
  const auto path = outDir() / "roundtrip.exr";
  writeImage(img, path.string());
  ImageRGBA back = readImage(path.string());
  ASSERT_EQ(back.width, 13);
  ASSERT_EQ(back.height, 7);
  EXPECT_EQ(back.pixels, img.pixels);
  EXPECT_TRUE(noTemporaries(outDir()));
}

TEST(ImageIOTest, PngCompositesOverBackgroundAndRounds) {
  ImageRGBA img = testImage(16, 9);
  const glm::vec3 bg(0.2f, 0.4f, 1.0f);
  const auto path = outDir() / "roundtrip.png";
  writeImage(img, path.string(), bg);
  ImageRGBA back = readImage(path.string());
  ASSERT_EQ(back.width, 16);
  ASSERT_EQ(back.height, 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 16; ++x) {
      const float* p = img.at(x, y);
      const float* q = back.at(x, y);
      for (int c = 0; c < 3; ++c) {
        const float expected = float(quantize8(p[c] + (1 - p[3]) * bg[c])) / 255.f;
        ASSERT_FLOAT_EQ(q[c], expected) << x << "," << y << "," << c;
        ASSERT_LE(std::abs(q[c] - (p[c] + (1 - p[3]) * bg[c])), 0.5f / 255.f + 1e-6f);
      }
      ASSERT_EQ(q[3], 1.f);
    }
}

TEST(ImageIOTest, QuantizeRoundsToNearestAndClamps) {
  EXPECT_EQ(quantize8(0.f), 0);
  EXPECT_EQ(quantize8(1.f), 255);
  EXPECT_EQ(quantize8(0.5f), 128);  // 127.5 rounds away from zero
  EXPECT_EQ(quantize8(0.4f / 255.f), 0);
  EXPECT_EQ(quantize8(0.6f / 255.f), 1);
  EXPECT_EQ(quantize8(-3.f), 0);
  EXPECT_EQ(quantize8(7.f), 255);
  EXPECT_EQ(quantize8(std::nanf("")), 0);
}

TEST(ImageIOTest, WriteReplacesAnExistingFile) {
  const auto path = outDir() / "replace.exr";
  writeImage(testImage(4, 4), path.string());
  ImageRGBA second(2, 3);
  writeImage(second, path.string());
  EXPECT_EQ(readImage(path.string()).width, 2);
}

TEST(ImageIOTest, MissingFolderFailsAndLeavesNothing) {
  const auto dir = outDir() / "does_not_exist";
  fs::remove_all(dir);
  const auto path = dir / "x.png";
  try {
    writeImage(testImage(4, 4), path.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("writeImage: " + path.string() + ": "), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_TRUE(noTemporaries(outDir()));
}

TEST(ImageIOTest, UnknownExtensionListsTheValidOnes) {
  const auto path = outDir() / "x.tiff";
  try {
    writeImage(testImage(4, 4), path.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown image extension '.tiff'; valid: .png, .exr"),
              std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(noTemporaries(outDir()));
}

TEST(ImageIOTest, ReadingAMissingOrBrokenFileNamesIt) {
  EXPECT_THROW(readImage((outDir() / "nothing.exr").string()), Error);
  const auto broken = outDir() / "broken.png";
  std::ofstream(broken) << "not a png";
  try {
    readImage(broken.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(broken.string()), std::string::npos) << e.what();
  }
}

// A file cut short (a full disk, a copy interrupted) is an error naming it, from libpng
// or OpenEXR, never a crash or an image of garbage.
TEST(ImageIOTest, ATruncatedFileIsAnErrorNamingIt) {
  ImageRGBA img(37, 23);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float((i * 7919) % 256) / 255.f;
  for (const char* name : {"cut.png", "cut.exr"}) {
    SCOPED_TRACE(name);
    const auto path = outDir() / name;
    writeImage(img, path.string());
    std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
    try {
      readImage(path.string());
      FAIL() << "read a truncated file";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ptvr
