#include "core/data_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"

namespace handjog {
namespace {

namespace fs = std::filesystem;

// a fresh, empty folder for one test, removed afterwards
class TempTree {
 public:
  explicit TempTree(const std::string& name)
      : root_(::handjog::testing::TempDir(name)) {}
  ~TempTree() { fs::remove_all(root_); }
  const fs::path& root() const { return root_; }
  fs::path Dir(const std::string& relative) const {
    fs::create_directories(root_ / relative);
    return root_ / relative;
  }
  fs::path File(const std::string& relative, const std::string& text) const {
    fs::create_directories((root_ / relative).parent_path());
    std::ofstream(root_ / relative) << text;
    return root_ / relative;
  }

 private:
  fs::path root_;
};

// sets (or unsets, for null) an environment variable for one scope
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// runs one scope in another current directory
class ScopedCwd {
 public:
  explicit ScopedCwd(const fs::path& dir) : old_(fs::current_path()) { fs::current_path(dir); }
  ~ScopedCwd() { fs::current_path(old_); }

 private:
  fs::path old_;
};

TEST(FindDataDir, EnvironmentWinsEvenWhenMissing) {
  TempTree t("env");
  const fs::path exe = t.Dir("p/bin");
  t.Dir("p/share/handjog");
  const std::string wanted = (t.root() / "nowhere").string();
  const DataDir d = FindDataDir(wanted.c_str(), exe);
  EXPECT_EQ(d.origin, DataOrigin::kEnvironment);
  EXPECT_EQ(d.path, t.root() / "nowhere");
}

TEST(FindDataDir, EmptyEnvironmentIsUnset) {
  TempTree t("env_empty");
  const fs::path exe = t.Dir("p/bin");
  t.Dir("p/share/handjog");
  const DataDir d = FindDataDir("", exe);
  EXPECT_EQ(d.origin, DataOrigin::kInstalled);
  EXPECT_EQ(d.path, t.root() / "p/share/handjog");
}

TEST(FindDataDir, InstalledLayoutBesideTheBinary) {
  TempTree t("installed");
  const fs::path exe = t.Dir("p/bin");
  t.Dir("p/share/handjog");
  const DataDir d = FindDataDir(nullptr, exe);
  EXPECT_EQ(d.origin, DataOrigin::kInstalled);
  EXPECT_EQ(d.path, t.root() / "p/share/handjog");  // normalised: no "bin/.."
}

TEST(FindDataDir, BuildTreeMarkerNamesTheCheckout) {
  TempTree t("marker");
  const fs::path exe = t.Dir("build/bin");
  const fs::path checkout = t.Dir("checkout");
  t.File("build/bin/handjog-data-dir.txt", checkout.string() + "\n");
  const DataDir d = FindDataDir(nullptr, exe);
  EXPECT_EQ(d.origin, DataOrigin::kBuildTree);
  EXPECT_EQ(d.path, checkout);
}

TEST(FindDataDir, InstalledLayoutBeatsAMarker) {
  TempTree t("both");
  const fs::path exe = t.Dir("p/bin");
  t.Dir("p/share/handjog");
  t.File("p/bin/handjog-data-dir.txt", t.Dir("checkout").string() + "\n");
  EXPECT_EQ(FindDataDir(nullptr, exe).origin, DataOrigin::kInstalled);
}

TEST(FindDataDir, MarkerNamingAMissingFolderFindsNothing) {
  TempTree t("stale_marker");
  const fs::path exe = t.Dir("build/bin");
  t.File("build/bin/handjog-data-dir.txt", (t.root() / "moved_away").string() + "\n");
  const DataDir d = FindDataDir(nullptr, exe);
  EXPECT_EQ(d.origin, DataOrigin::kNone);
  EXPECT_TRUE(d.path.empty());
}

TEST(FindDataDir, NothingBesideTheBinaryFindsNothing) {
  TempTree t("nothing");
  EXPECT_EQ(FindDataDir(nullptr, t.Dir("bin")).origin, DataOrigin::kNone);
  EXPECT_EQ(FindDataDir(nullptr, fs::path()).origin, DataOrigin::kNone);
}

TEST(FindDataDir, ThisTestBinaryFindsItsCheckoutThroughTheMarker) {
  const ScopedEnv unset(kDataDirEnv, nullptr);
  const DataDir d = FindDataDir();
  EXPECT_EQ(d.origin, DataOrigin::kBuildTree);
  EXPECT_EQ(d.path, fs::path(::handjog::testing::kRoot).lexically_normal());
}

TEST(InDataDir, JoinsTheDataFolder) {
  TempTree t("in_data_dir");
  const ScopedEnv data(kDataDirEnv, t.root().c_str());
  EXPECT_EQ(InDataDir("models/lab_cell.xml"), (t.root() / "models/lab_cell.xml").string());
}

TEST(ResolveDataPath, CurrentDirectoryThenBesideThenDataFolder) {
  TempTree t("resolve");
  const fs::path cwd = t.Dir("cwd");
  const fs::path data = t.Dir("data");
  const std::string from = t.File("scenarios/s.yaml", "").string();
  t.File("data/models/m.xml", "data");
  t.File("scenarios/models/m.xml", "beside");
  t.File("cwd/models/m.xml", "cwd");
  const ScopedEnv env(kDataDirEnv, data.c_str());
  const ScopedCwd in(cwd);
  // each place in turn, the earlier one removed
  EXPECT_EQ(ResolveDataPath("models/m.xml", from, 3), "models/m.xml");
  fs::remove(cwd / "models/m.xml");
  EXPECT_EQ(ResolveDataPath("models/m.xml", from, 3), (t.root() / "scenarios/models/m.xml").string());
  fs::remove(t.root() / "scenarios/models/m.xml");
  EXPECT_EQ(ResolveDataPath("models/m.xml", from, 3), (data / "models/m.xml").string());
  // no from_file: the current directory, then the data folder
  EXPECT_EQ(ResolveDataPath("./models/../models/m.xml"), (data / "models/m.xml").string());
}

TEST(ResolveDataPath, AbsolutePathMustExist) {
  TempTree t("absolute");
  const std::string there = t.File("a.xml", "").string();
  EXPECT_EQ(ResolveDataPath(there, "s.yaml", 4), there);
  const std::string missing = (t.root() / "b.xml").string();
  try {
    ResolveDataPath(missing, "s.yaml", 4);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.yaml:4: file '" + missing + "' does not exist");
  }
}

TEST(ResolveDataPath, NotFoundNamesEveryPlaceItLooked) {
  TempTree t("not_found");
  const fs::path data = t.Dir("data");
  const ScopedEnv env(kDataDirEnv, data.c_str());
  const ScopedCwd in(t.Dir("cwd"));
  try {
    ResolveDataPath("models/none.xml", "dir/s.yaml", 7);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "dir/s.yaml:7: file 'models/none.xml' not found (looked in the current directory, "
              "beside dir/s.yaml and in " + data.string() + ")");
  }
  try {
    ResolveDataPath("models/none.xml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "file 'models/none.xml' not found (looked in the current directory and in " +
                  data.string() + ")");
  }
}

}  // namespace
}  // namespace handjog
