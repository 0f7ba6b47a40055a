#include "render/image.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "common/files.h"

namespace handjog::render {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = handjog::testing::TempDir("");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

// Seeded noise, so every byte value and odd sizes are exercised.
Image NoiseImage(int width, int height, unsigned seed) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<std::size_t>(width) * height * 3);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& v : image.rgb) v = static_cast<std::uint8_t>(byte(rng));
  return image;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST_F(PngTest, RoundTripIsExact) {
  const Image written = NoiseImage(37, 23, 7);
  WritePng(Path("noise.png"), written);
  const Image read = ReadPng(Path("noise.png"));
  EXPECT_EQ(read.width, 37);
  EXPECT_EQ(read.height, 23);
  EXPECT_EQ(read.rgb, written.rgb);
}

TEST_F(PngTest, TopRowComesFirst) {
  // a 1x2 image: red on top, blue below
  Image image{1, 2, {255, 0, 0, 0, 0, 255}};
  WritePng(Path("rows.png"), image);
  const Image read = ReadPng(Path("rows.png"));
  EXPECT_EQ(read.rgb, (std::vector<std::uint8_t>{255, 0, 0, 0, 0, 255}));
}

TEST_F(PngTest, FileStartsWithPngSignatureAndNoTmpRemains) {
  WritePng(Path("sig.png"), NoiseImage(4, 4, 1));
  std::ifstream in(Path("sig.png"), std::ios::binary);
  unsigned char head[8] = {};
  in.read(reinterpret_cast<char*>(head), 8);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_EQ(std::memcmp(head, signature, 8), 0);
  EXPECT_FALSE(fs::exists(Path("sig.png.tmp")));
}

TEST_F(PngTest, OverwritesAnExistingFile) {
  WritePng(Path("same.png"), NoiseImage(5, 5, 1));
  const Image second = NoiseImage(3, 2, 2);
  WritePng(Path("same.png"), second);
  EXPECT_EQ(ReadPng(Path("same.png")).rgb, second.rgb);
}

TEST_F(PngTest, BadDirectoryNamesPathAndReason) {
  const std::string path = Path("missing_dir/out.png");
  EXPECT_EQ(ErrorOf([&] { WritePng(path, NoiseImage(2, 2, 3)); }),
            "cannot write PNG " + path + ": cannot open " + path +
                ".tmp: " + std::strerror(ENOENT));
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(PngTest, MalformedImagesAreRejectedWithoutTouchingDisk) {
  const std::string path = Path("bad.png");
  EXPECT_EQ(ErrorOf([&] { WritePng(path, Image{}); }),
            "cannot write PNG " + path + ": image size 0x0 is not positive");
  Image short_image{2, 2, std::vector<std::uint8_t>(11)};
  EXPECT_EQ(ErrorOf([&] { WritePng(path, short_image); }),
            "cannot write PNG " + path + ": rgb holds 11 bytes, 2x2 RGB needs 12");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(PngTest, ReadErrorsNameThePath) {
  const std::string missing = Path("nothing.png");
  EXPECT_EQ(ErrorOf([&] { ReadPng(missing); }).rfind("cannot read PNG " + missing + ": ", 0),
            0u);
  const std::string text = Path("text.png");
  std::ofstream(text) << "not a png at all";
  EXPECT_EQ(ErrorOf([&] { ReadPng(text); }).rfind("cannot read PNG " + text + ": ", 0), 0u);
}

}  // namespace
}  // namespace handjog::render
