#pragma once
// MenuView: the menu as the screen shows it (the overlay of frames, videos and the
// live window), projected from the menu's state where the view is needed, outside
// the control cycle's work.

#include <array>

#include "teleop/menu.h"
#include "teleop/teleop_config.h"

namespace handjog::teleop {

// Where the user is and which finger triggers what.
struct MenuView {
  MenuId id = MenuId::kMain;
  std::array<MenuItem, kMenuFingers> items{};  // by finger 0..7 (action list: the page's names)
  std::array<bool, kMenuFingers> active{};     // item shows as "on" (ItemActive)
  int page = 0;                                // action list page, 0-based
  int page_count = 1;
};

// The view of `menu` under the options in force and the selected joint (0..5).
// Pure; real-time safe (the action list's labels are the catalog's names, valid
// while the catalog is unchanged).
MenuView ViewOf(const Menu& menu, const TeleopConfig& options, int joint) noexcept;

}  // namespace handjog::teleop
