#include "teleop/menu.h"

#include <algorithm>

#include "teleop/teleop_config.h"

namespace handjog::teleop {
namespace {

using Items = std::array<MenuItem, kMenuFingers>;

constexpr std::int8_t Arg(MenuId id) { return static_cast<std::int8_t>(id); }
constexpr std::int8_t Arg(TeachAction a) { return static_cast<std::int8_t>(a); }
constexpr std::int8_t Arg(SpeedOption s) { return static_cast<std::int8_t>(s); }
constexpr std::int8_t Arg(ImitationScaling s) { return static_cast<std::int8_t>(s); }
constexpr std::int8_t Arg(Dimension d) { return static_cast<std::int8_t>(d); }

constexpr MenuItem kEmpty{};
constexpr MenuItem kBackItem{"Back", ItemAction::kBack, 0};

constexpr Items kMainItems{{
    {"Teaching", ItemAction::kOpen, Arg(MenuId::kTeaching)},
    {"Jog by joints", ItemAction::kOpen, Arg(MenuId::kJointJog)},
    {"Linear commandment", ItemAction::kOpen, Arg(MenuId::kLinear)},
    {"Advanced options", ItemAction::kOpen, Arg(MenuId::kOptions)},
    {"Specular imitation", ItemAction::kOpen, Arg(MenuId::kImitation)},
    kEmpty, kEmpty, kEmpty}};

constexpr Items kTeachingItems{{
    {"Record", ItemAction::kTeach, Arg(TeachAction::kRecord)},
    {"Play", ItemAction::kTeach, Arg(TeachAction::kPlay)},
    {"Rename", ItemAction::kTeach, Arg(TeachAction::kRename)},
    {"Delete", ItemAction::kTeach, Arg(TeachAction::kDelete)},
    {"Build action", ItemAction::kTeach, Arg(TeachAction::kBuildStart)},
    kEmpty, kEmpty, kBackItem}};

constexpr Items kJointItems{{
    {"Joint 1", ItemAction::kSelectJoint, 0},
    {"Joint 2", ItemAction::kSelectJoint, 1},
    {"Joint 3", ItemAction::kSelectJoint, 2},
    {"Joint 4", ItemAction::kSelectJoint, 3},
    {"Joint 5", ItemAction::kSelectJoint, 4},
    {"Joint 6", ItemAction::kSelectJoint, 5},
    kEmpty, kBackItem}};

constexpr Items kBackOnly{{kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kBackItem}};

constexpr Items kOptionsItems{{
    {"Sphere modulation", ItemAction::kToggleModulation, 0},
    {"Speed >", ItemAction::kOpen, Arg(MenuId::kSpeed)},
    {"Scaling >", ItemAction::kOpen, Arg(MenuId::kScaling)},
    {"Dimensions >", ItemAction::kOpen, Arg(MenuId::kDimensions)},
    {"Single-dimension lock", ItemAction::kToggleSingleLock, 0},
    {"Plane control", ItemAction::kTogglePlane, 0},
    {"Thumb gestures", ItemAction::kToggleThumbs, 0},
    kBackItem}};

constexpr Items kSpeedItems{{
    {"Slow", ItemAction::kSetSpeed, Arg(SpeedOption::kSlow)},
    {"Medium", ItemAction::kSetSpeed, Arg(SpeedOption::kMedium)},
    {"Fast", ItemAction::kSetSpeed, Arg(SpeedOption::kFast)},
    kEmpty, kEmpty, kEmpty, kEmpty, kBackItem}};

constexpr Items kScalingItems{{
    {"Precise", ItemAction::kSetScaling, Arg(ImitationScaling::kPrecise)},
    {"Normal", ItemAction::kSetScaling, Arg(ImitationScaling::kNormal)},
    {"Big", ItemAction::kSetScaling, Arg(ImitationScaling::kBig)},
    kEmpty, kEmpty, kEmpty, kEmpty, kBackItem}};

constexpr Items kDimensionItems{{
    {"TransX", ItemAction::kToggleDimension, Arg(Dimension::kTransX)},
    {"TransY", ItemAction::kToggleDimension, Arg(Dimension::kTransY)},
    {"TransZ", ItemAction::kToggleDimension, Arg(Dimension::kTransZ)},
    {"RotX", ItemAction::kToggleDimension, Arg(Dimension::kRotX)},
    {"RotY", ItemAction::kToggleDimension, Arg(Dimension::kRotY)},
    {"RotZ", ItemAction::kToggleDimension, Arg(Dimension::kRotZ)},
    kEmpty, kBackItem}};

// the entries' slots are filled per page; these are the fixed slots
constexpr Items kListItems{{
    {"", ItemAction::kListEntry, 0},
    {"", ItemAction::kListEntry, 1},
    {"", ItemAction::kListEntry, 2},
    {"", ItemAction::kListEntry, 3},
    {"Previous page", ItemAction::kListPrev, 0},
    {"Next page", ItemAction::kListNext, 0},
    {"Rest", ItemAction::kBuildRest, 0},
    kBackItem}};

}  // namespace

std::string_view MenuName(MenuId id) noexcept {
  switch (id) {
    case MenuId::kMain: return "main";
    case MenuId::kTeaching: return "teaching";
    case MenuId::kJointJog: return "joint";
    case MenuId::kLinear: return "linear";
    case MenuId::kOptions: return "options";
    case MenuId::kImitation: return "imitation";
    case MenuId::kSpeed: return "speed";
    case MenuId::kScaling: return "scaling";
    case MenuId::kDimensions: return "dimensions";
    case MenuId::kActionList: return "action_list";
    case MenuId::kCount: break;
  }
  return "unknown";
}

const char* MenuTitle(MenuId id) noexcept {
  switch (id) {
    case MenuId::kMain: return "Main menu";
    case MenuId::kTeaching: return "Teaching mode";
    case MenuId::kJointJog: return "Jog by joints";
    case MenuId::kLinear: return "Linear commandment";
    case MenuId::kOptions: return "Advanced options";
    case MenuId::kImitation: return "Specular imitation";
    case MenuId::kSpeed: return "Advanced options > Speed";
    case MenuId::kScaling: return "Advanced options > Scaling";
    case MenuId::kDimensions: return "Advanced options > Dimensions";
    case MenuId::kActionList: return "Teaching mode > Actions";
    case MenuId::kCount: break;
  }
  return "?";
}

MenuId MenuParent(MenuId id) noexcept {
  switch (id) {
    case MenuId::kSpeed:
    case MenuId::kScaling:
    case MenuId::kDimensions: return MenuId::kOptions;
    case MenuId::kActionList: return MenuId::kTeaching;
    default: return MenuId::kMain;
  }
}

const std::array<MenuItem, kMenuFingers>& MenuItems(MenuId id) noexcept {
  switch (id) {
    case MenuId::kMain: return kMainItems;
    case MenuId::kTeaching: return kTeachingItems;
    case MenuId::kJointJog: return kJointItems;
    case MenuId::kOptions: return kOptionsItems;
    case MenuId::kSpeed: return kSpeedItems;
    case MenuId::kScaling: return kScalingItems;
    case MenuId::kDimensions: return kDimensionItems;
    case MenuId::kActionList: return kListItems;
    default: return kBackOnly;
  }
}

void Menu::Reset(MenuId start) noexcept {
  current_ = start;
  list_purpose_ = TeachAction::kNone;
  page_ = 0;
}

int Menu::page() const noexcept { return std::min(page_, page_count() - 1); }

int Menu::page_count() const noexcept {
  return std::max(1, (ActionCount() + kActionsPerPage - 1) / kActionsPerPage);
}

MenuItem Menu::item(int finger) const noexcept {
  if (finger < 0 || finger >= kMenuFingers) return MenuItem{};
  MenuItem it = MenuItems(current_)[finger];
  if (current_ != MenuId::kActionList) return it;
  const bool build = list_purpose_ == TeachAction::kBuildAdd;
  switch (it.action) {
    case ItemAction::kListEntry: {
      // an entry slot shows the action of this page, or nothing
      const int index = page() * kActionsPerPage + it.arg;
      if (index >= ActionCount()) return MenuItem{};
      it.label = catalog_->name(index);
      return it;
    }
    case ItemAction::kListPrev: return page() > 0 ? it : MenuItem{};
    case ItemAction::kListNext: return page() + 1 < page_count() ? it : MenuItem{};
    case ItemAction::kBuildRest: return build ? it : MenuItem{};
    case ItemAction::kBack:
      if (build) it.label = "Done";
      return it;
    default: return it;
  }
}

void Menu::Go(MenuId id, MenuEvent* e) noexcept {
  if (id != current_) e->menu_changed = true;
  current_ = id;
}

MenuEvent Menu::Tap(int finger) noexcept {
  MenuEvent e;
  // the catalog may have shrunk (a deleted action) since the page was chosen
  page_ = page();
  const MenuItem it = item(finger);
  e.action = it.action;
  e.arg = it.arg;
  switch (it.action) {
    case ItemAction::kNone: break;
    case ItemAction::kOpen: Go(static_cast<MenuId>(it.arg), &e); break;
    case ItemAction::kBack:
      // leaving the builder finishes the built action
      if (current_ == MenuId::kActionList && list_purpose_ == TeachAction::kBuildAdd)
        e.teach = {TeachAction::kBuildDone, -1};
      if (current_ == MenuId::kActionList) list_purpose_ = TeachAction::kNone;
      Go(MenuParent(current_), &e);
      break;
    case ItemAction::kTeach: {
      const auto a = static_cast<TeachAction>(it.arg);
      if (a == TeachAction::kRecord) {
        e.teach = {a, -1};
        break;
      }
      // play, rename, delete and build choose from the paged list
      if (a == TeachAction::kBuildStart) e.teach = {a, -1};
      list_purpose_ = a == TeachAction::kBuildStart ? TeachAction::kBuildAdd : a;
      page_ = 0;
      Go(MenuId::kActionList, &e);
      break;
    }
    case ItemAction::kListEntry: {
      e.teach = {list_purpose_, page_ * kActionsPerPage + it.arg};
      // one pick for play/rename/delete; the builder keeps adding
      if (list_purpose_ != TeachAction::kBuildAdd) {
        list_purpose_ = TeachAction::kNone;
        Go(MenuId::kTeaching, &e);
      }
      break;
    }
    case ItemAction::kListPrev: --page_; break;
    case ItemAction::kListNext: ++page_; break;
    case ItemAction::kBuildRest: e.teach = {TeachAction::kBuildRest, -1}; break;
    default: break;  // options and joints: Teleop applies them
  }
  return e;
}

}  // namespace handjog::teleop
