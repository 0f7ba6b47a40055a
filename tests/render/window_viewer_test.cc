// The live window under a virtual X server (Xvfb): it opens, renders the lab cell
// with markers and overlay.

#include "render/window_viewer.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "common/child_process.h"
#include "common/mujoco_model.h"

namespace handjog::render {
namespace {

// Starts `Xvfb :N` for the test's lifetime and points DISPLAY at it.
class Xvfb {
 public:
  Xvfb() {
    if (std::system("command -v Xvfb >/dev/null 2>&1") != 0) return;
    display_ = ":" + std::to_string(90 + getpid() % 500);
    server_.emplace([this] {
      execlp("Xvfb", "Xvfb", display_.c_str(), "-screen", "0", "1280x1024x24", "-nolisten",
             "tcp", static_cast<char*>(nullptr));
      _exit(127);
    });
    // wait for its socket
    const std::string socket = "/tmp/.X11-unix/X" + display_.substr(1);
    for (int i = 0; i < 100 && !std::filesystem::exists(socket); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    setenv("DISPLAY", display_.c_str(), 1);
  }
  // SIGTERM: the server removes its socket and lock file
  ~Xvfb() {
    if (server_) server_->Kill(SIGTERM);
  }
  bool running() const { return server_.has_value(); }

 private:
  std::string display_;
  std::optional<handjog::testing::ForkedChild> server_;
};

std::size_t Colours(const Image& img) {
  std::set<int> c;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3)
    c.insert(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  return c.size();
}

TEST(WindowViewerTest, OpensUnderXvfbAndRendersTheCellMarkersAndOverlay) {
  Xvfb x;
  if (!x.running()) GTEST_SKIP() << "Xvfb not installed (scripts/install-deps.sh installs xvfb)";
  const handjog::testing::LoadedMjcf cell = handjog::testing::LoadMjcf("lab_cell.xml");
  ASSERT_NE(cell.model, nullptr) << cell.load_error;
  mjModel* m = cell.model.get();
  mjData* d = cell.data.get();
  mj_forward(m, d);
  {
    WindowViewer viewer(m, "handjog test", CameraSpec{}, 640, 480);
    HudText overlay;
    overlay.strip = {{"mode linear", HudTone::kPlain}};
    SceneMarker ball;
    ball.from[0] = 0.5;
    ball.from[2] = 0.6;
    ball.radius = 0.08;
    ball.rgba[0] = 1, ball.rgba[1] = 0, ball.rgba[2] = 1;  // magenta: not in the cell
    Image first;
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(viewer.Show(m, d, overlay, {ball}, &first));
    EXPECT_EQ(viewer.frames_shown(), 3);
    ASSERT_EQ(first.width, 640);
    ASSERT_EQ(first.height, 480);
    // a real picture: many colours, and the marker is in it
    if (const char* dump = std::getenv("HANDJOG_DUMP_WINDOW")) WritePng(dump, first);
    EXPECT_GT(Colours(first), 1000u);
    long magenta = 0;
    for (std::size_t i = 0; i < first.rgb.size(); i += 3)
      // behind the translucent walls, so tinted: red and blue well above green
      if (first.rgb[i] > first.rgb[i + 1] + 60 && first.rgb[i + 2] > first.rgb[i + 1] + 60) ++magenta;
    EXPECT_GT(magenta, 200);
    EXPECT_FALSE(viewer.closed());
  }
}

}  // namespace
}  // namespace handjog::render
