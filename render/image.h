#pragma once
// An 8-bit RGB image in memory, and PNG files on disk (libpng).

#include <cstdint>
#include <string>
#include <vector>

namespace handjog::render {

// Packed 8-bit RGB, 3 bytes per pixel, rows stored top row first (the usual image
// convention, not OpenGL's bottom-up order). rgb.size() == width * height * 3.
struct Image {
  int width = 0;   // pixels
  int height = 0;  // pixels
  std::vector<std::uint8_t> rgb;
};

// Writes `image` as an 8-bit RGB PNG at `path`. The data goes to `path + ".tmp"`
// first and is renamed onto `path` only when complete, so a reader never sees a
// half-written file. An existing file at `path` is replaced.
// Throws std::runtime_error whose message starts with "cannot write PNG <path>: "
// when the image is malformed (non-positive size, rgb of the wrong length) or the
// file cannot be opened, written or renamed; no .tmp file is left behind.
// Not real-time safe (allocates, does file I/O).
void WritePng(const std::string& path, const Image& image);

// Reads a PNG of any colour type and bit depth and returns it as 8-bit RGB, top
// row first (alpha, if any, is composited onto black).
// Throws std::runtime_error "cannot read PNG <path>: <reason>" on failure.
// Not real-time safe.
Image ReadPng(const std::string& path);

}  // namespace handjog::render
