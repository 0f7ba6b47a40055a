#include "render/video_writer.h"

#include <signal.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace handjog::render {
namespace {

// Single-quotes a path for /bin/sh.
std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool FfmpegAvailable() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

VideoWriter::VideoWriter(std::string path, int width, int height, int fps)
    : path_(std::move(path)), tmp_(path_ + ".tmp.mp4"), width_(width), height_(height) {
  const std::string what = "cannot write video " + path_ + ": ";
  if (width <= 0 || height <= 0 || fps <= 0)
    throw std::runtime_error(what + "bad size or frame rate");
  if (!FfmpegAvailable())
    throw std::runtime_error(what + "ffmpeg is not installed (scripts/install-deps.sh)");
  // raw RGB in on stdin; H.264 out, even size, no audio, quiet unless it fails
  const std::string cmd = "ffmpeg -nostdin -hide_banner -loglevel error -y -f rawvideo "
                          "-pix_fmt rgb24 -s " +
                          std::to_string(width) + "x" + std::to_string(height) + " -r " +
                          std::to_string(fps) +
                          " -i - -an -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 "
                          "-preset veryfast -crf 23 -pix_fmt yuv420p -movflags +faststart "
                          "-f mp4 " +
                          ShellQuote(tmp_);
  // a dead ffmpeg must show up as a failed write, not end this process by SIGPIPE
  signal(SIGPIPE, SIG_IGN);
  pipe_ = popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) throw std::runtime_error(what + "cannot start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) {
    pclose(pipe_);
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void VideoWriter::AddFrame(const Image& frame) {
  if (pipe_ == nullptr) throw std::runtime_error("cannot write video " + path_ + ": closed");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw std::runtime_error("cannot write video " + path_ + ": frame is not " +
                             std::to_string(width_) + "x" + std::to_string(height_));
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    throw std::runtime_error("cannot write video " + path_ + ": ffmpeg stopped reading");
  ++frames_;
}

void VideoWriter::Close() {
  if (pipe_ == nullptr) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    throw std::runtime_error("cannot write video " + path_ + ": ffmpeg failed (status " +
                             std::to_string(status) + ")");
  }
  std::filesystem::rename(tmp_, path_);
}

}  // namespace handjog::render
