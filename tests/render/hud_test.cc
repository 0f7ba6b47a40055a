// The HUD's geometry: boxes that never overlap, stay in the frame and leave the
// scene visible, for frame sizes from a thumbnail to full HD and the longest texts.

#include "render/hud.h"

#include <array>
#include <string>

#include <gtest/gtest.h>

namespace handjog::render {
namespace {

// A monospace font: every character w px wide, h px tall.
struct Mono {
  std::array<int, 127> widths{};
  HudFont font;
  Mono(int w, int h) {
    widths.fill(w);
    font = {widths.data(), h};
  }
};

// The longest HUD a run shows: every strip field, a menu with all eight fingers
// bound plus the two option lines, and a notice.
HudText Longest() {
  HudText hud;
  hud.strip = {{"safety_imitation_ceiling_labcomm_legacy  12.345 s", HudTone::kPlain},
               {"mode imitation", HudTone::kPlain},
               {"ENGAGED, clutch, joint 6", HudTone::kGood},
               {"speed medium x0.35 (softener 0.80)", HudTone::kPlain},
               {"hands not tracked", HudTone::kCaution},
               {"pad_right 9.4 mm into table", HudTone::kAlarm},
               {"FAIL wall_stop, no_contact, zone_clearance", HudTone::kAlarm}};
  hud.menu_title = "Action list  (page 3/12)";
  for (const char* f : {"L index", "L middle", "L ring", "L pinky", "R index", "R middle",
                        "R ring", "R pinky"})
    hud.menu.push_back(std::string(f) + ": pick_place_2026-01-01T00:00:00 [on]");
  hud.menu.push_back("dims X Y Z rX rY rZ, scaling precise");
  hud.menu.push_back("sphere on, lock off, plane off, thumbs on");
  hud.notice = "action saved as pick_place_2026-01-01T00:00:00";
  return hud;
}

void ExpectSound(const HudLayout& l, const std::string& what) {
  const HudRect frame{0, 0, l.frame_width, l.frame_height};
  const auto boxes = l.boxes();
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(Contains(frame, boxes[i])) << what << " box " << i;
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(Overlaps(boxes[i], boxes[j])) << what << " boxes " << i << " and " << j;
  }
  for (int i = 0; i < l.num_fields; ++i) {
    EXPECT_TRUE(Contains(l.strip, l.fields[i])) << what << " field " << i;
    for (int j = i + 1; j < l.num_fields; ++j)
      EXPECT_FALSE(Overlaps(l.fields[i], l.fields[j])) << what << " fields " << i << ", " << j;
  }
  EXPECT_TRUE(Contains(frame, l.menu)) << what;
}

TEST(HudLayout, BoxesNeverOverlapAtAnySizeWithTheLongestTexts) {
  const HudText hud = Longest();
  // frame sizes and the font MuJoCo's scale gives them (FontScaleFor: 100 % under
  // 400 px high: about 7 x 16 px; 150 %: 10 x 23; 200 %: 14 x 31)
  struct Case {
    int width, height, char_w, char_h;
  };
  for (const Case c : {Case{320, 240, 7, 16}, Case{640, 360, 7, 16}, Case{640, 480, 10, 23},
                       Case{1024, 768, 10, 23}, Case{1280, 720, 10, 23},
                       Case{1920, 1080, 14, 31}, Case{160, 120, 7, 16}}) {
    const Mono mono(c.char_w, c.char_h);
    const HudLayout l = LayoutHud(hud, c.width, c.height, mono.font);
    const std::string what = std::to_string(c.width) + "x" + std::to_string(c.height);
    ExpectSound(l, what);
    EXPECT_GT(l.num_fields, 0) << what;
    EXPECT_GT(l.menu_lines, 0) << what;
    // at the still size everything fits: all fields, every menu line, the notice
    if (c.width == 1280) {
      EXPECT_EQ(l.num_fields, 7);
      EXPECT_EQ(l.menu_lines, 11);
      EXPECT_FALSE(l.notice.empty());
      // the boxes cover far less than 40 % of the frame
      long area = 0;
      for (const HudRect& b : l.boxes()) area += static_cast<long>(b.width) * b.height;
      EXPECT_LT(area, 0.4 * 1280 * 720);
    }
  }
}

TEST(HudLayout, SizesFollowTheFrame) {
  const Mono mono(10, 23);
  HudText hud;
  hud.strip = {{"mode linear", HudTone::kPlain}};
  const HudLayout small = LayoutHud(hud, 640, 360, mono.font);
  const HudLayout big = LayoutHud(hud, 1920, 1080, mono.font);
  EXPECT_EQ(small.pad, 2);   // 360 / 144 = 2
  EXPECT_EQ(big.pad, 7);     // 1080 / 144
  // one row: pad + (23 + pad) + pad
  EXPECT_EQ(small.strip.height, 2 + 25 + 2);
  EXPECT_EQ(small.strip.width, 640);
  EXPECT_EQ(small.fields[0].x, 2);
  EXPECT_EQ(small.fields[0].width, 11 * 10 + 2 * 2);
}

TEST(HudLayout, FieldsWrapAndTheNoticeMovesAsideOfTheMenu) {
  const Mono mono(10, 20);
  HudText hud;
  for (int i = 0; i < 5; ++i) hud.strip.push_back({std::string(25, 'x'), HudTone::kPlain});
  hud.menu_title = std::string(50, 'm');  // 500 px + pads
  hud.notice = std::string(40, 'n');      // 400 px + pads: beside the menu it does not fit
  const HudLayout l = LayoutHud(hud, 800, 600, mono.font);
  // 25 chars = 250 + 8 px: three fields a row of 800 px, then a second row
  EXPECT_EQ(l.num_fields, 5);
  EXPECT_EQ(l.fields[2].y, l.fields[0].y);
  EXPECT_GT(l.fields[3].y, l.fields[0].y);
  EXPECT_EQ(l.fields[3].x, l.fields[0].x);
  ExpectSound(l, "800x600");
  // the notice went up under the strip, on the right
  ASSERT_FALSE(l.notice.empty());
  EXPECT_EQ(l.notice.y, l.strip.bottom() + l.pad);
  EXPECT_EQ(l.notice.right(), 800 - l.pad);
}

TEST(HudLayout, EmptyHudHasNoBoxes) {
  const Mono mono(10, 20);
  const HudLayout l = LayoutHud(HudText{}, 640, 480, mono.font);
  for (const HudRect& b : l.boxes()) EXPECT_TRUE(b.empty());
  EXPECT_EQ(l.num_fields, 0);
}

TEST(HudRect, OverlapAndContainment) {
  const HudRect a{0, 0, 10, 10}, b{10, 0, 5, 5}, c{9, 9, 2, 2}, e{3, 3, 0, 4};
  EXPECT_FALSE(Overlaps(a, b));  // edges touch, no shared pixel
  EXPECT_TRUE(Overlaps(a, c));
  EXPECT_FALSE(Overlaps(a, e));  // empty
  EXPECT_TRUE(Contains(a, HudRect{2, 2, 8, 8}));
  EXPECT_FALSE(Contains(a, c));
  EXPECT_TRUE(Contains(a, e));
}

}  // namespace
}  // namespace handjog::render
