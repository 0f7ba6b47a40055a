#include "teleop/menu_view.h"

#include "teleop/teleop.h"

namespace handjog::teleop {

MenuView ViewOf(const Menu& menu, const TeleopConfig& options, int joint) noexcept {
  MenuView v;
  v.id = menu.current();
  for (int f = 0; f < kMenuFingers; ++f) {
    v.items[f] = menu.item(f);
    v.active[f] = ItemActive(v.items[f], options, joint);
  }
  v.page = menu.page();
  v.page_count = menu.page_count();
  return v;
}

}  // namespace handjog::teleop
