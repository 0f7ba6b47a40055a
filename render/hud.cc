#include "render/hud.h"

#include <algorithm>

namespace handjog::render {
namespace {

// strip rows at most: fields past the third row are dropped
constexpr int kMaxStripRows = 3;

int CharWidth(unsigned char c, const HudFont& font) {
  return font.widths[c < 127 ? c : '?'];
}

// Copies into `buf` the longest prefix of `text` that is at most `max_width` px
// wide; returns its width.
int Cut(const std::string& text, int max_width, const HudFont& font, char* buf, int buf_size) {
  int w = 0;
  int n = 0;
  for (const char ch : text) {
    const int cw = CharWidth(static_cast<unsigned char>(ch), font);
    if (w + cw > max_width || n + 1 >= buf_size) break;
    buf[n++] = static_cast<unsigned char>(ch) < 127 ? ch : '?';
    w += cw;
  }
  buf[n] = '\0';
  return w;
}

struct Rgba {
  float r, g, b, a;
};

// the box and text colours of a tone; plain fields sit on the strip itself
void ToneColours(HudTone tone, Rgba* box, Rgba* text) {
  switch (tone) {
    case HudTone::kPlain: *box = {0, 0, 0, 0}, *text = {0.93f, 0.94f, 0.96f, 1}; return;
    case HudTone::kGood: *box = {0.12f, 0.52f, 0.24f, 0.9f}, *text = {1, 1, 1, 1}; return;
    case HudTone::kCaution: *box = {0.92f, 0.62f, 0.08f, 0.92f}, *text = {0.08f, 0.08f, 0.08f, 1}; return;
    case HudTone::kAlarm: *box = {0.86f, 0.08f, 0.08f, 0.96f}, *text = {1, 1, 1, 1}; return;
  }
}

constexpr Rgba kPanel = {0.05f, 0.06f, 0.08f, 0.6f};
constexpr Rgba kTitle = {1.0f, 0.84f, 0.4f, 1};
constexpr Rgba kText = {0.93f, 0.94f, 0.96f, 1};

}  // namespace

bool Overlaps(const HudRect& a, const HudRect& b) {
  if (a.empty() || b.empty()) return false;
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

bool Contains(const HudRect& outer, const HudRect& inner) {
  if (inner.empty()) return true;
  return inner.x >= outer.x && inner.y >= outer.y && inner.right() <= outer.right() &&
         inner.bottom() <= outer.bottom();
}

int TextWidth(const std::string& text, const HudFont& font) {
  int w = 0;
  for (const char ch : text) w += CharWidth(static_cast<unsigned char>(ch), font);
  return w;
}

HudFont FontOf(const mjrContext& context) { return {context.charWidth, context.charHeight}; }

HudLayout LayoutHud(const HudText& hud, int width, int height, const HudFont& font) {
  HudLayout l;
  l.frame_width = width;
  l.frame_height = height;
  const int pad = std::max(2, height / 144);
  l.pad = pad;
  const int field_h = font.height + pad;
  const int max_w = width - 2 * pad;
  if (max_w <= 0 || font.widths == nullptr) return l;

  // strip: fields left to right, wrapped onto a new row when the row is full
  int x = pad;
  int row_y = pad;
  int rows = 0;
  for (const HudField& f : hud.strip) {
    if (l.num_fields == kMaxHudFields) break;
    if (f.text.empty()) continue;
    const int w = std::min(TextWidth(f.text, font) + 2 * pad, max_w);
    if (rows == 0) rows = 1;
    if (x + w > width - pad && x > pad) {
      if (rows == kMaxStripRows) break;
      ++rows;
      x = pad;
      row_y += field_h + pad;
    }
    l.fields[l.num_fields++] = {x, row_y, w, field_h};
    x += w + pad;
  }
  if (l.num_fields > 0) l.strip = {0, 0, width, row_y + field_h + pad};
  const int top = l.strip.empty() ? 0 : l.strip.bottom();

  // menu: bottom-left, as many lines as fit between the strip and the bottom edge
  l.menu_line_height = font.height + std::max(1, pad / 2);
  const int lines = std::min<int>(kMaxHudMenuLines, (hud.menu_title.empty() ? 0 : 1) +
                                                        static_cast<int>(hud.menu.size()));
  const int room = height - top - 2 * pad;
  const int shown = std::max(0, std::min(lines, (room - pad) / l.menu_line_height));
  if (shown > 0) {
    int w = 0;
    for (int i = 0; i < shown; ++i) {
      const int line = hud.menu_title.empty() ? i + 1 : i;
      const std::string& text = line == 0 ? hud.menu_title : hud.menu[line - 1];
      w = std::max(w, TextWidth(text, font));
    }
    w = std::min(w + 2 * pad, max_w);
    const int h = shown * l.menu_line_height + pad;
    l.menu = {pad, height - pad - h, w, h};
    l.menu_lines = shown;
  }

  // notice: bottom-right; when the menu is in the way, up under the strip on the
  // right; when the menu is there too, cut to the room beside the menu; where
  // nothing fits it is left out
  if (!hud.notice.empty()) {
    const int w = std::min(TextWidth(hud.notice, font) + 2 * pad, max_w);
    HudRect r{width - pad - w, height - pad - field_h, w, field_h};
    if (Overlaps(r, l.menu)) {
      const HudRect up{r.x, top + pad, w, field_h};
      const int beside = width - pad - (l.menu.right() + pad);
      if (!Overlaps(up, l.menu)) {
        r = up;
      } else if (beside >= 8 * pad) {
        r = {l.menu.right() + pad, r.y, beside, field_h};
      }
    }
    if (!Overlaps(r, l.menu) && r.y >= top + pad && r.bottom() <= height) l.notice = r;
  }
  return l;
}

void DrawHud(const HudText& hud, const HudLayout& l, mjrRect viewport, const mjrContext& con) {
  const HudFont font = FontOf(con);
  // image rows (top first) -> GL's rectangles (bottom first) in the viewport
  const auto gl = [&](const HudRect& r) {
    return mjrRect{viewport.left + r.x, viewport.bottom + l.frame_height - r.bottom(), r.width,
                   r.height};
  };
  char buf[512];

  // the strip and its fields; a field's text is centred in its box
  if (!l.strip.empty()) mjr_rectangle(gl(l.strip), kPanel.r, kPanel.g, kPanel.b, kPanel.a);
  int f = 0;
  for (const HudField& field : hud.strip) {
    if (f == l.num_fields) break;
    if (field.text.empty()) continue;
    const HudRect& r = l.fields[f++];
    Rgba box, text;
    ToneColours(field.tone, &box, &text);
    if (box.a > 0) mjr_rectangle(gl(r), box.r, box.g, box.b, box.a);
    Cut(field.text, r.width - 2 * l.pad, font, buf, sizeof buf);
    mjr_label(gl(r), mjFONT_NORMAL, buf, 0, 0, 0, 0, text.r, text.g, text.b, &con);
  }

  // the menu, left-aligned: each line centred in a box exactly its own width
  if (!l.menu.empty()) {
    mjr_rectangle(gl(l.menu), kPanel.r, kPanel.g, kPanel.b, kPanel.a);
    for (int i = 0; i < l.menu_lines; ++i) {
      const int line = hud.menu_title.empty() ? i + 1 : i;
      const std::string& s = line == 0 ? hud.menu_title : hud.menu[line - 1];
      const int w = Cut(s, l.menu.width - 2 * l.pad, font, buf, sizeof buf);
      if (w == 0) continue;
      const HudRect r{l.menu.x + l.pad, l.menu.y + l.pad / 2 + i * l.menu_line_height, w,
                      l.menu_line_height};
      const Rgba& c = line == 0 ? kTitle : kText;
      mjr_label(gl(r), mjFONT_NORMAL, buf, 0, 0, 0, 0, c.r, c.g, c.b, &con);
    }
  }

  // the notice, amber like a caution
  if (!l.notice.empty()) {
    Rgba box, text;
    ToneColours(HudTone::kCaution, &box, &text);
    mjr_rectangle(gl(l.notice), box.r, box.g, box.b, box.a);
    Cut(hud.notice, l.notice.width - 2 * l.pad, font, buf, sizeof buf);
    mjr_label(gl(l.notice), mjFONT_NORMAL, buf, 0, 0, 0, 0, text.r, text.g, text.b, &con);
  }
}

}  // namespace handjog::render
