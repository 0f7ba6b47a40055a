#include "render/image.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace handjog::render {
namespace {

[[noreturn]] void WriteError(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write PNG " + path + ": " + why);
}

[[noreturn]] void ReadError(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot read PNG " + path + ": " + why);
}

}  // namespace

void WritePng(const std::string& path, const Image& image) {
  // check the image before touching the file system
  if (image.width <= 0 || image.height <= 0) {
    WriteError(path, "image size " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " is not positive");
  }
  const std::size_t expected = static_cast<std::size_t>(image.width) *
                               static_cast<std::size_t>(image.height) * 3;
  if (image.rgb.size() != expected) {
    WriteError(path, "rgb holds " + std::to_string(image.rgb.size()) + " bytes, " +
                         std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " RGB needs " +
                         std::to_string(expected));
  }

  // open the temporary file next to the target, so the rename stays on one file system
  const std::string tmp = path + ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) {
    const int open_errno = errno;
    WriteError(path, "cannot open " + tmp + ": " + std::strerror(open_errno));
  }

  // encode with libpng's simplified API; it reports errors in png.message
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_stdio(&png, file, /*convert_to_8bit=*/0,
                                          image.rgb.data(), /*row_stride=*/0,
                                          /*colormap=*/nullptr);
  const std::string png_message = png.message;
  png_image_free(&png);

  // flush and close; a full disk often shows up only here
  const bool flushed = std::fflush(file) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file) == 0;
  const int close_errno = errno;
  if (!ok || !flushed || !closed) {
    std::remove(tmp.c_str());
    if (!ok) WriteError(path, "libpng: " + png_message);
    WriteError(path, std::string("writing ") + tmp + ": " +
                         std::strerror(flushed ? close_errno : flush_errno));
  }

  // publish the finished file in one step
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(tmp.c_str());
    WriteError(path, "cannot rename " + tmp + ": " + std::strerror(rename_errno));
  }
}

Image ReadPng(const std::string& path) {
  // read the header
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    ReadError(path, message);
  }

  // decode as 8-bit RGB, top row first
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, /*background=*/nullptr, image.rgb.data(),
                             /*row_stride=*/0, /*colormap=*/nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    ReadError(path, message);
  }
  return image;
}

}  // namespace handjog::render
