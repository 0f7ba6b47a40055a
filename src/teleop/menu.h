#pragma once
// The hierarchical menu of the control guide ("Menu"): Main -> Teaching, Jog by
// joints, Linear commandment, Advanced options, Specular imitation; every sub-level
// has "back". Items are picked by tapping one of the 8 non-thumb fingers: finger
// 0..3 = left index..pinky, 4..7 = right index..pinky (gesture::TapFingerNumber).
// In every sub-level the right pinky (finger 7) is "back".
//
// Layout (finger: item):
//   main        0 Teaching  1 Jog by joints  2 Linear commandment  3 Advanced options
//               4 Specular imitation
//   teaching    0 Record  1 Play  2 Rename  3 Delete  4 Build action  7 Back
//   joint jog   0..5 Joint 1..6 (select)  7 Back
//   linear      7 Back
//   imitation   7 Back
//   options     0 Sphere modulation  1 Speed >  2 Scaling >  3 Dimensions >
//               4 Single-dimension lock  5 Plane control  6 Thumb gestures  7 Back
//   speed       0 Slow  1 Medium  2 Fast  7 Back
//   scaling     0 Precise  1 Normal  2 Big  7 Back
//   dimensions  0 TransX  1 TransY  2 TransZ  3 RotX  4 RotY  5 RotZ (toggle)  7 Back
//   action list (Play / Rename / Delete / Build): 0..3 the recorded actions of the
//               current page (4 per page), 4 Previous page, 5 Next page,
//               6 Rest (Build only), 7 Back (Build: Done)
// The action list pages through every recorded action, so each one can be chosen
// (the original's list could not). The menu only navigates and reports what was
// picked (MenuEvent); Teleop applies options and modes, the teach module the
// TeachRequests. Pure state machine: real-time safe after construction.

#include <array>
#include <cstdint>
#include <string_view>

#include "core/teach_request.h"

namespace handjog::teleop {

// the teach module's hook (core/teach_request.h): what the user asked the action
// library to do, and the recorded actions the action list pages through
using handjog::ActionCatalog;
using handjog::TeachAction;
using handjog::TeachRequest;

inline constexpr int kMenuFingers = 8;
inline constexpr int kActionsPerPage = 4;

enum class MenuId : std::uint8_t {
  kMain = 0,
  kTeaching,
  kJointJog,
  kLinear,
  kOptions,
  kImitation,
  kSpeed,
  kScaling,
  kDimensions,
  kActionList,
  kCount
};

// What an item does when its finger taps.
enum class ItemAction : std::uint8_t {
  kNone = 0,          // empty slot
  kOpen,              // go to the sub-menu `arg` (a MenuId)
  kBack,              // go to the parent menu
  kSelectJoint,       // joint jog: select joint `arg` (0..5)
  kToggleModulation,
  kSetSpeed,          // arg: SpeedOption
  kSetScaling,        // arg: ImitationScaling
  kToggleDimension,   // arg: Dimension
  kToggleSingleLock,
  kTogglePlane,
  kToggleThumbs,
  kTeach,             // arg: TeachAction (Record), or opens the action list for it
  kListEntry,         // action list: entry `arg` (0..3) of the current page
  kListPrev,
  kListNext,
  kBuildRest,
};

struct MenuItem {
  const char* label = "";   // static text; "" for an empty slot
  ItemAction action = ItemAction::kNone;
  std::int8_t arg = 0;
};

// What one tap did, for Teleop to apply.
struct MenuEvent {
  ItemAction action = ItemAction::kNone;
  std::int8_t arg = 0;
  TeachRequest teach;     // set when the tap asked the teach module for something
  bool menu_changed = false;
};

// Stable snake_case name of a menu, for scenario files, reports and overlays.
std::string_view MenuName(MenuId id) noexcept;
// Title as the screen shows it.
const char* MenuTitle(MenuId id) noexcept;
// The parent of a menu (kMain for kMain).
MenuId MenuParent(MenuId id) noexcept;
// The static items of a menu, indexed by finger (action list slots 0..3 are filled
// per page by Menu::item).
const std::array<MenuItem, kMenuFingers>& MenuItems(MenuId id) noexcept;

class Menu {
 public:
  // Starts at `start`.
  explicit Menu(MenuId start = MenuId::kMain) noexcept : current_(start) {}

  // Jumps to a menu (configure time, or a scenario's start). Real-time safe.
  void Reset(MenuId start) noexcept;
  // Plugs the recorded actions in (nullptr: none). Not owned.
  void SetCatalog(const ActionCatalog* catalog) noexcept { catalog_ = catalog; }

  // One tapped finger 0..7; anything else does nothing. Real-time safe.
  MenuEvent Tap(int finger) noexcept;

  MenuId current() const { return current_; }
  // The item finger `finger` triggers now (action list entries carry the action's
  // name as label); an empty MenuItem outside 0..7.
  MenuItem item(int finger) const noexcept;
  // The action list: what it is for, and its page (0-based) and page count (>= 1).
  TeachAction list_purpose() const { return list_purpose_; }
  int page() const noexcept;
  int page_count() const noexcept;

 private:
  int ActionCount() const noexcept { return catalog_ ? catalog_->size() : 0; }
  void Go(MenuId id, MenuEvent* e) noexcept;

  MenuId current_ = MenuId::kMain;
  TeachAction list_purpose_ = TeachAction::kNone;
  int page_ = 0;
  const ActionCatalog* catalog_ = nullptr;
};

}  // namespace handjog::teleop
