#pragma once
// The heads-up display drawn over every view of the twin (stills, video, the live
// window): one translucent strip of short fields across the top (mode, state,
// speed, safety, ...), the menu in the bottom-left corner and an optional notice in
// the bottom-right. Its geometry is a pure function of the frame size, the text and
// the font's metrics (LayoutHud), so tests check the boxes without GL; DrawHud
// paints a layout with MuJoCo's mjr_rectangle / mjr_label.

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

namespace handjog::render {

// How a strip field is coloured: plain text on the strip, or the text on a box of
// its own: good (green), caution (amber), alarm (red, e.g. a monitor fails now).
enum class HudTone { kPlain, kGood, kCaution, kAlarm };

struct HudField {
  std::string text;
  HudTone tone = HudTone::kPlain;
};

// What the HUD says. Empty parts are not drawn (an all-empty HudText draws nothing).
struct HudText {
  std::vector<HudField> strip;     // top strip, left to right
  std::string menu_title;          // first line of the menu box
  std::vector<std::string> menu;   // the menu box's further lines
  std::string notice;              // bottom-right box; empty: none
};

// A box in image pixels: x from the left edge, y from the TOP edge (image rows,
// as in Image), width and height >= 0. Empty when width or height is 0.
struct HudRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  int right() const { return x + width; }
  int bottom() const { return y + height; }
};

// True when a and b share at least one pixel (empty boxes share none).
bool Overlaps(const HudRect& a, const HudRect& b);
// True when every pixel of `inner` lies in `outer` (an empty inner lies anywhere).
bool Contains(const HudRect& outer, const HudRect& inner);

// At most this many strip fields and menu lines are laid out; the rest are dropped.
inline constexpr int kMaxHudFields = 10;
inline constexpr int kMaxHudMenuLines = 16;

// The font's metrics in pixels: advance widths of characters 0..126 (others count
// as '?') and the line height. MuJoCo's mjrContext holds both (FontOf).
struct HudFont {
  const int* widths = nullptr;   // 127 entries
  int height = 0;
};

// Where everything goes. Fixed size: laying out and drawing allocate nothing.
struct HudLayout {
  int frame_width = 0;
  int frame_height = 0;
  int pad = 0;                     // px, inner padding and gap between boxes
  HudRect strip;                   // full width, at the top; empty without fields
  std::array<HudRect, kMaxHudFields> fields{};  // inside strip, in text order
  int num_fields = 0;              // fields laid out (the rest did not fit)
  HudRect menu;                    // bottom-left; empty without menu text
  int menu_lines = 0;              // lines shown (title first), the rest cut
  int menu_line_height = 0;        // px
  HudRect notice;                  // bottom-right (or below the strip on the right
                                   // when the menu is in the way); empty: none
  // The boxes painted over the scene: strip, menu, notice (some may be empty).
  std::array<HudRect, 3> boxes() const { return {strip, menu, notice}; }
};

// Pixel width of `text` in `font` (characters past 126 count as '?').
int TextWidth(const std::string& text, const HudFont& font);

// Lays out `hud` in a width x height frame (both > 0). Sizes derive from the frame
// and the font: padding height / 144 (at least 2 px), fields wrapped onto further
// strip rows when they do not fit across (at most 3 rows), menu lines cut where the
// frame ends, texts wider than the frame clipped. The boxes never overlap one
// another and stay inside the frame; the fields never overlap and stay in the
// strip. Real-time safe: no allocation.
HudLayout LayoutHud(const HudText& hud, int width, int height, const HudFont& font);

// The metrics of the normal font of a MuJoCo context.
HudFont FontOf(const mjrContext& context);

// Paints `layout` of `hud` into the current buffer over the scene already drawn in
// `viewport` (viewport.width x viewport.height must be the layout's frame size).
// Texts that do not fit their box are cut. No allocation.
void DrawHud(const HudText& hud, const HudLayout& layout, mjrRect viewport,
             const mjrContext& context);

}  // namespace handjog::render
