#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "render/offscreen_renderer.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>

#include "common/mujoco_model.h"
#include "render/image.h"

namespace handjog::render {
namespace {

// A red box on a grey floor, a blue box in geom group 2 (shown) and a green box
// in group 3 (hidden), and a fixed camera looking at the red box.
constexpr char kSceneXml[] = R"(
<mujoco model="render_test">
  <visual><global offwidth="640" offheight="480"/></visual>
  <asset>
    <material name="red" rgba="1 0 0 1"/>
    <material name="grey" rgba="0.5 0.5 0.5 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="grey"/>
    <body name="box" pos="0 0 0.2">
      <joint name="slide" type="slide" axis="0 1 0"/>
      <geom name="red_box" type="box" size="0.15 0.15 0.15" material="red"/>
    </body>
    <geom name="group2_box" type="box" pos="0 0.5 0.15" size="0.1 0.1 0.1"
          rgba="0 0 1 1" group="2"/>
    <geom name="group3_box" type="box" pos="0 -0.5 0.15" size="0.1 0.1 0.1"
          rgba="0 1 0 1" group="3"/>
    <camera name="front" pos="1.2 0 0.5" xyaxes="0 1 0 -0.3 0 1"/>
  </worldbody>
</mujoco>
)";

using handjog::testing::MjDataPtr;
using handjog::testing::MjModelPtr;

// Loads an MJCF string through MuJoCo's virtual file system.
MjModelPtr LoadXmlString(const char* xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
  mj_defaultVFS(vfs.get());
  const int size = static_cast<int>(std::strlen(xml));
  if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", size) != 0) return nullptr;
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml, size);
  char error[1000] = "";
  mjModel* m = mj_loadXML("scene.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  EXPECT_NE(m, nullptr) << error;
  return MjModelPtr(m);
}

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadXmlString(kSceneXml);
    ASSERT_NE(model_, nullptr);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }

  Image RenderWith(OffscreenRenderer& renderer, const CameraSpec& cam,
                   const HudText& hud = {}) {
    Image image;
    renderer.Render(model_.get(), data_.get(), cam, hud, &image);
    return image;
  }

  static CameraSpec Front() {
    CameraSpec cam;
    cam.fixed_camera = "front";
    return cam;
  }

  MjModelPtr model_;
  MjDataPtr data_;
};

const std::uint8_t* Pixel(const Image& image, int x, int y) {
  return image.rgb.data() + (static_cast<std::size_t>(y) * image.width + x) * 3;
}

bool IsRed(const std::uint8_t* p) { return p[0] > 120 && p[1] < 60 && p[2] < 60; }
bool IsBlue(const std::uint8_t* p) { return p[2] > 120 && p[0] < 60 && p[1] < 60; }
bool IsGreen(const std::uint8_t* p) { return p[1] > 120 && p[0] < 60 && p[2] < 60; }

// Pixels in [x0, x1) x [y0, y1) for which pred holds.
template <typename Pred>
int Count(const Image& image, int x0, int y0, int x1, int y1, Pred pred) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += pred(Pixel(image, x, y)) ? 1 : 0;
  }
  return n;
}

// True when the two images differ anywhere in [x0, x1) x [y0, y1).
bool RegionDiffers(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (std::memcmp(Pixel(a, x, y), Pixel(b, x, y), 3) != 0) return true;
    }
  }
  return false;
}

TEST_F(RendererTest, ImageHasRequestedSizeAndIsNotBlank) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  EXPECT_EQ(renderer.width(), 640);
  EXPECT_EQ(renderer.height(), 480);
  const Image image = RenderWith(renderer, Front());
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);
  ASSERT_EQ(image.rgb.size(), 640u * 480u * 3u);

  // variance of the grey level over the whole picture
  double sum = 0, sum_sq = 0;
  const int n = image.width * image.height;
  for (int i = 0; i < n; ++i) {
    const double v = (image.rgb[3 * i] + image.rgb[3 * i + 1] + image.rgb[3 * i + 2]) / 3.0;
    sum += v;
    sum_sq += v * v;
  }
  const double mean = sum / n;
  EXPECT_GT(sum_sq / n - mean * mean, 100.0);
}

TEST_F(RendererTest, RedBoxIsInTheCentreAndTheRightWayUp) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  const Image image = RenderWith(renderer, Front());
  // the box fills the centre
  EXPECT_GT(Count(image, 288, 208, 352, 272, IsRed), 64 * 64 * 9 / 10);
  // the camera looks down at the floor: the bottom rows are floor, not sky, which
  // a missing row flip would swap
  const auto grey = [](const std::uint8_t* p) {
    return p[0] > 40 && std::abs(p[0] - p[1]) < 20 && std::abs(p[1] - p[2]) < 20;
  };
  EXPECT_GT(Count(image, 0, 470, 640, 480, grey), 640 * 10 / 2);
}

TEST_F(RendererTest, FreeCameraSeesTheBox) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  CameraSpec cam;  // free camera
  cam.lookat[0] = 0;
  cam.lookat[1] = 0;
  cam.lookat[2] = 0.2;
  cam.distance = 1.5;
  cam.azimuth_deg = 180;
  cam.elevation_deg = -20;
  const Image image = RenderWith(renderer, cam);
  EXPECT_GT(Count(image, 300, 220, 340, 260, IsRed), 40 * 40 * 9 / 10);
}

TEST_F(RendererTest, ShowsGeomGroupTwoAndHidesGroupThree) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  const Image image = RenderWith(renderer, Front());
  EXPECT_GT(Count(image, 0, 0, 640, 480, IsBlue), 500);
  EXPECT_EQ(Count(image, 0, 0, 640, 480, IsGreen), 0);
}

TEST_F(RendererTest, FollowsTheState) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  const Image before = RenderWith(renderer, Front());
  // slide the box out of the camera's centre
  data_->qpos[0] = 0.6;
  mj_forward(model_.get(), data_.get());
  const Image after = RenderWith(renderer, Front());
  EXPECT_GT(Count(before, 310, 230, 330, 250, IsRed), 0);
  EXPECT_EQ(Count(after, 310, 230, 330, 250, IsRed), 0);
}

TEST_F(RendererTest, HudStripAndMenuChangeOnlyTheirBoxes) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  const Image plain = RenderWith(renderer, Front());
  HudText strip;
  strip.strip = {{"mode linear", HudTone::kPlain}, {"safety ok", HudTone::kGood}};
  const HudLayout sl = renderer.Layout(strip);
  const Image with_strip = RenderWith(renderer, Front(), strip);
  EXPECT_TRUE(RegionDiffers(plain, with_strip, 0, 0, 640, sl.strip.height));
  EXPECT_FALSE(RegionDiffers(plain, with_strip, 0, sl.strip.height, 640, 480));
  HudText menu;
  menu.menu_title = "Linear commandment";
  menu.menu = {"R pinky: Back"};
  const HudLayout ml = renderer.Layout(menu);
  const Image with_menu = RenderWith(renderer, Front(), menu);
  EXPECT_TRUE(RegionDiffers(plain, with_menu, ml.menu.x, ml.menu.y, ml.menu.right(), ml.menu.bottom()));
  EXPECT_FALSE(RegionDiffers(plain, with_menu, 0, 0, 640, ml.menu.y));
  EXPECT_FALSE(RegionDiffers(plain, with_menu, ml.menu.right(), 0, 640, 480));
}

TEST_F(RendererTest, SameStateGivesIdenticalBytes) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  HudText hud;
  hud.strip = {{"frame 17", HudTone::kAlarm}};
  hud.menu_title = "menu";
  const Image first = RenderWith(renderer, Front(), hud);
  const Image second = RenderWith(renderer, Front(), hud);
  EXPECT_EQ(first.rgb, second.rgb);
}

TEST_F(RendererTest, TwoRenderersOnOneThreadTakeTurns) {
  OffscreenRenderer a(model_.get(), 640, 480);
  const Image alone = RenderWith(a, Front());
  OffscreenRenderer b(model_.get(), 320, 240);
  const Image small = RenderWith(b, Front());
  EXPECT_EQ(small.width, 320);
  EXPECT_EQ(small.height, 240);
  EXPECT_GT(Count(small, 150, 110, 170, 130, IsRed), 20 * 20 * 9 / 10);
  // a's context is made current again and draws exactly as before
  EXPECT_EQ(RenderWith(a, Front()).rgb, alone.rgb);
}

TEST_F(RendererTest, LargerThanTheModelsOffscreenBuffer) {
  // the model asks for 640x480; the renderer enlarges the buffer on a copy
  OffscreenRenderer renderer(model_.get(), 1024, 768);
  const Image image = RenderWith(renderer, Front());
  ASSERT_EQ(image.width, 1024);
  ASSERT_EQ(image.height, 768);
  EXPECT_GT(Count(image, 462, 334, 562, 434, IsRed), 100 * 100 * 9 / 10);
  EXPECT_EQ(model_->vis.global.offwidth, 640);
  EXPECT_EQ(model_->vis.global.offheight, 480);
}

TEST_F(RendererTest, RenderDoesNotAllocateWhenTheImageIsReused) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  HudText overlay;
  overlay.strip = {{"a fairly long title that does not fit SSO", HudTone::kPlain},
                   {"and its content", HudTone::kAlarm}};
  overlay.menu_title = "a menu title longer than the small string buffer";
  overlay.menu = {"L index: one item", "R pinky: another item"};
  overlay.notice = "a notice";
  const CameraSpec front = Front();
  const CameraSpec free_camera;
  // warm up: Mesa's llvmpipe JIT-compiles shader variants (on the C++ heap) the
  // first time it meets a new GL state, so the first frames of each view allocate
  Image image;
  for (int i = 0; i < 2; ++i) {
    renderer.Render(model_.get(), data_.get(), front, overlay, &image);
    renderer.Render(model_.get(), data_.get(), free_camera, overlay, &image);
  }
  const long before = AllocationCount();
  CountAllocations(true);
  renderer.Render(model_.get(), data_.get(), front, overlay, &image);
  renderer.Render(model_.get(), data_.get(), free_camera, overlay, &image);
  CountAllocations(false);
  EXPECT_EQ(AllocationCount() - before, 0);
}

TEST_F(RendererTest, UnknownCameraIsAnError) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  CameraSpec cam;
  cam.fixed_camera = "nope";
  Image image;
  try {
    renderer.Render(model_.get(), data_.get(), cam, {}, &image);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "OffscreenRenderer::Render: model has no camera named 'nope'");
  }
}

TEST_F(RendererTest, BadSizeIsAnError) {
  try {
    OffscreenRenderer renderer(model_.get(), 0, 480);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "OffscreenRenderer: image size 0x480 is not positive");
  }
}

TEST_F(RendererTest, ImageRoundTripsThroughPng) {
  OffscreenRenderer renderer(model_.get(), 640, 480);
  const Image image = RenderWith(renderer, Front());
  const std::string path = (handjog::testing::TempDir("") / "round_trip.png").string();
  WritePng(path, image);
  const Image read = ReadPng(path);
  std::filesystem::remove(path);
  EXPECT_EQ(read.width, image.width);
  EXPECT_EQ(read.height, image.height);
  EXPECT_EQ(read.rgb, image.rgb);
}

// The build directory: the test binary lives in <build>/bin.
std::filesystem::path BuildDir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path();
}

// Renders the lab cell from its overview camera into <build>/cell.png, for a human
// to look at the framing.
TEST(LabCellRender, OverviewCameraToPng) {
  const std::string path = handjog::testing::ModelPath("lab_cell.xml");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " does not exist yet";
  const handjog::testing::LoadedMjcf cell = handjog::testing::LoadMjcf("lab_cell.xml");
  ASSERT_NE(cell.model, nullptr) << cell.load_error;
  mjModel* m = cell.model.get();
  mjData* d = cell.data.get();
  mj_forward(m, d);

  OffscreenRenderer renderer(m, 1280, 720);
  CameraSpec cam;
  cam.fixed_camera = "overview";
  HudText hud;
  hud.strip = {{"cell lab_cell.xml", HudTone::kPlain}};
  Image image;
  renderer.Render(m, d, cam, hud, &image);
  const std::string out = (BuildDir() / "cell.png").string();
  WritePng(out, image);
  EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace handjog::render
