#include "teleop/menu.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "teleop/teleop_config.h"

namespace handjog::teleop {
namespace {

// a catalog of n actions named "a0", "a1", ...
class FakeCatalog final : public ActionCatalog {
 public:
  explicit FakeCatalog(int n) {
    for (int i = 0; i < n; ++i) names_.push_back("a" + std::to_string(i));
  }
  int size() const noexcept override { return static_cast<int>(names_.size()); }
  const char* name(int i) const noexcept override { return names_[i].c_str(); }
  void Remove(int i) { names_.erase(names_.begin() + i); }

 private:
  std::vector<std::string> names_;
};

constexpr int kBack = 7;

TEST(MenuTest, MainMenuLayout) {
  Menu m;
  EXPECT_EQ(m.current(), MenuId::kMain);
  EXPECT_STREQ(m.item(0).label, "Teaching");
  EXPECT_STREQ(m.item(1).label, "Jog by joints");
  EXPECT_STREQ(m.item(2).label, "Linear commandment");
  EXPECT_STREQ(m.item(3).label, "Advanced options");
  EXPECT_STREQ(m.item(4).label, "Specular imitation");
  for (int f = 5; f < 8; ++f) EXPECT_EQ(m.item(f).action, ItemAction::kNone);
  EXPECT_EQ(m.item(-1).action, ItemAction::kNone);
  EXPECT_EQ(m.item(8).action, ItemAction::kNone);
}

TEST(MenuTest, EveryMainItemOpensItsLevelAndBackReturns) {
  const MenuId levels[] = {MenuId::kTeaching, MenuId::kJointJog, MenuId::kLinear,
                           MenuId::kOptions, MenuId::kImitation};
  for (int f = 0; f < 5; ++f) {
    Menu m;
    const MenuEvent open = m.Tap(f);
    EXPECT_TRUE(open.menu_changed);
    EXPECT_EQ(open.action, ItemAction::kOpen);
    EXPECT_EQ(m.current(), levels[f]);
    EXPECT_STREQ(m.item(kBack).label, "Back");
    const MenuEvent back = m.Tap(kBack);
    EXPECT_EQ(back.action, ItemAction::kBack);
    EXPECT_TRUE(back.menu_changed);
    EXPECT_EQ(m.current(), MenuId::kMain);
  }
}

TEST(MenuTest, OptionSubMenusGoBackToOptions) {
  Menu m(MenuId::kOptions);
  const MenuId subs[] = {MenuId::kSpeed, MenuId::kScaling, MenuId::kDimensions};
  for (int k = 0; k < 3; ++k) {
    m.Tap(1 + k);
    EXPECT_EQ(m.current(), subs[k]);
    m.Tap(kBack);
    EXPECT_EQ(m.current(), MenuId::kOptions);
  }
  m.Tap(kBack);
  EXPECT_EQ(m.current(), MenuId::kMain);
}

TEST(MenuTest, EmptySlotsDoNothing) {
  Menu m(MenuId::kLinear);
  for (int f = 0; f < 7; ++f) {
    const MenuEvent e = m.Tap(f);
    EXPECT_EQ(e.action, ItemAction::kNone);
    EXPECT_FALSE(e.menu_changed);
    EXPECT_EQ(m.current(), MenuId::kLinear);
  }
  EXPECT_EQ(m.Tap(-1).action, ItemAction::kNone);
  EXPECT_EQ(m.Tap(9).action, ItemAction::kNone);
}

TEST(MenuTest, OptionItemsReportTheirArguments) {
  Menu m(MenuId::kSpeed);
  MenuEvent e = m.Tap(2);
  EXPECT_EQ(e.action, ItemAction::kSetSpeed);
  EXPECT_EQ(e.arg, static_cast<int>(SpeedOption::kFast));
  EXPECT_EQ(m.current(), MenuId::kSpeed);
  m.Reset(MenuId::kDimensions);
  e = m.Tap(5);
  EXPECT_EQ(e.action, ItemAction::kToggleDimension);
  EXPECT_EQ(e.arg, static_cast<int>(Dimension::kRotZ));
  m.Reset(MenuId::kJointJog);
  e = m.Tap(3);
  EXPECT_EQ(e.action, ItemAction::kSelectJoint);
  EXPECT_EQ(e.arg, 3);
}

TEST(MenuTest, RecordAsksTheTeachModuleAndStays) {
  Menu m(MenuId::kTeaching);
  const MenuEvent e = m.Tap(0);
  EXPECT_EQ(e.teach.action, TeachAction::kRecord);
  EXPECT_EQ(e.teach.index, -1);
  EXPECT_EQ(m.current(), MenuId::kTeaching);
}

TEST(MenuTest, EveryRecordedActionCanBeChosenAcrossPages) {
  FakeCatalog catalog(10);  // pages: 0-3, 4-7, 8-9
  for (int wanted = 0; wanted < 10; ++wanted) {
    Menu m(MenuId::kTeaching);
    m.SetCatalog(&catalog);
    m.Tap(1);  // Play
    ASSERT_EQ(m.current(), MenuId::kActionList);
    EXPECT_EQ(m.list_purpose(), TeachAction::kPlay);
    EXPECT_EQ(m.page_count(), 3);
    for (int p = 0; p < wanted / kActionsPerPage; ++p) m.Tap(5);  // Next page
    EXPECT_EQ(m.page(), wanted / kActionsPerPage);
    const int slot = wanted % kActionsPerPage;
    EXPECT_STREQ(m.item(slot).label, ("a" + std::to_string(wanted)).c_str());
    const MenuEvent e = m.Tap(slot);
    EXPECT_EQ(e.teach.action, TeachAction::kPlay);
    EXPECT_EQ(e.teach.index, wanted);
    EXPECT_EQ(m.current(), MenuId::kTeaching);
  }
}

TEST(MenuTest, ListPagingBoundsAndEmptySlots) {
  FakeCatalog catalog(5);
  Menu m(MenuId::kTeaching);
  m.SetCatalog(&catalog);
  m.Tap(3);  // Delete
  EXPECT_EQ(m.list_purpose(), TeachAction::kDelete);
  // first page: no previous page, no rest outside the builder
  EXPECT_EQ(m.item(4).action, ItemAction::kNone);
  EXPECT_EQ(m.item(5).action, ItemAction::kListNext);
  EXPECT_EQ(m.item(6).action, ItemAction::kNone);
  EXPECT_EQ(m.Tap(4).action, ItemAction::kNone);
  EXPECT_EQ(m.page(), 0);
  m.Tap(5);
  EXPECT_EQ(m.page(), 1);
  EXPECT_EQ(m.item(5).action, ItemAction::kNone);  // last page
  EXPECT_STREQ(m.item(0).label, "a4");
  EXPECT_EQ(m.item(1).action, ItemAction::kNone);  // no fifth action on this page
  EXPECT_EQ(m.Tap(1).teach.action, TeachAction::kNone);
  m.Tap(4);
  EXPECT_EQ(m.page(), 0);
  // deleting shrinks the catalog: a page that no longer exists clamps
  m.Tap(5);
  catalog.Remove(4);
  EXPECT_EQ(m.page(), 0);
  EXPECT_STREQ(m.item(0).label, "a0");
}

TEST(MenuTest, RenameAndDeletePickOneAction) {
  FakeCatalog catalog(3);
  Menu m(MenuId::kTeaching);
  m.SetCatalog(&catalog);
  m.Tap(2);
  MenuEvent e = m.Tap(2);
  EXPECT_EQ(e.teach.action, TeachAction::kRename);
  EXPECT_EQ(e.teach.index, 2);
  m.Tap(3);
  e = m.Tap(0);
  EXPECT_EQ(e.teach.action, TeachAction::kDelete);
  EXPECT_EQ(e.teach.index, 0);
  EXPECT_EQ(m.current(), MenuId::kTeaching);
}

TEST(MenuTest, BuildAddsRestsAndFinishesOnDone) {
  FakeCatalog catalog(6);
  Menu m(MenuId::kTeaching);
  m.SetCatalog(&catalog);
  MenuEvent e = m.Tap(4);
  EXPECT_EQ(e.teach.action, TeachAction::kBuildStart);
  EXPECT_EQ(m.current(), MenuId::kActionList);
  EXPECT_EQ(m.list_purpose(), TeachAction::kBuildAdd);
  EXPECT_STREQ(m.item(7).label, "Done");
  EXPECT_STREQ(m.item(6).label, "Rest");
  e = m.Tap(1);
  EXPECT_EQ(e.teach.action, TeachAction::kBuildAdd);
  EXPECT_EQ(e.teach.index, 1);
  EXPECT_EQ(m.current(), MenuId::kActionList);  // the builder keeps adding
  e = m.Tap(6);
  EXPECT_EQ(e.teach.action, TeachAction::kBuildRest);
  m.Tap(5);
  e = m.Tap(1);
  EXPECT_EQ(e.teach.index, 5);
  e = m.Tap(1);  // repeats are allowed
  EXPECT_EQ(e.teach.index, 5);
  e = m.Tap(7);
  EXPECT_EQ(e.teach.action, TeachAction::kBuildDone);
  EXPECT_EQ(m.current(), MenuId::kTeaching);
}

TEST(MenuTest, ListWithoutCatalogIsEmptyButLeavable) {
  Menu m(MenuId::kTeaching);
  m.Tap(1);
  EXPECT_EQ(m.page_count(), 1);
  for (int f = 0; f < 7; ++f) EXPECT_EQ(m.item(f).action, ItemAction::kNone);
  m.Tap(7);
  EXPECT_EQ(m.current(), MenuId::kTeaching);
}

TEST(MenuTest, NamesAndParents) {
  EXPECT_EQ(MenuName(MenuId::kMain), "main");
  EXPECT_EQ(MenuName(MenuId::kJointJog), "joint");
  EXPECT_EQ(MenuName(MenuId::kActionList), "action_list");
  EXPECT_EQ(MenuParent(MenuId::kScaling), MenuId::kOptions);
  EXPECT_EQ(MenuParent(MenuId::kActionList), MenuId::kTeaching);
  EXPECT_EQ(MenuParent(MenuId::kImitation), MenuId::kMain);
  EXPECT_EQ(MenuParent(MenuId::kMain), MenuId::kMain);
}

}  // namespace
}  // namespace handjog::teleop
