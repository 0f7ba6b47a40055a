#pragma once
// MP4 video from a sequence of Images: frames are piped as raw RGB into Debian's
// ffmpeg (H.264, yuv420p, +faststart so browsers play it while loading).

#include <cstdio>
#include <string>

#include "render/image.h"

namespace handjog::render {

class VideoWriter {
 public:
  // Starts `ffmpeg` writing `path` (via path + ".tmp.mp4", renamed on Close) for
  // frames of width x height at `fps`. Odd sizes are padded to even ones (H.264
  // with yuv420p needs them). Throws std::runtime_error "cannot write video
  // <path>: ..." when ffmpeg cannot be started (not installed: the message says so).
  VideoWriter(std::string path, int width, int height, int fps = 25);
  // Closes the pipe if Close was not called (the file is then discarded).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame (must be width x height). Throws std::runtime_error on a
  // size mismatch or when ffmpeg stopped reading.
  void AddFrame(const Image& frame);
  // Finishes the file; throws std::runtime_error if ffmpeg failed.
  void Close();

  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string tmp_;
  int width_;
  int height_;
  int frames_ = 0;
  std::FILE* pipe_ = nullptr;
};

// True when an `ffmpeg` executable is on PATH.
bool FfmpegAvailable();

}  // namespace handjog::render
