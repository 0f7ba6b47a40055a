// Issue 16, items 1-3 at the teach module's level: the cap on one action (saving,
// loading, composing, planning), the listing that reads headers and not samples,
// the library that must exist unless it is recorded into, unknown keys, and the
// motion-only validation `play` refuses with.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "kinematics/kinematics.h"
#include "teach/action_library.h"
#include "teach/trajectory.h"
#include "teach_fixture.h"

namespace handjog::teach {
namespace {

namespace fs = std::filesystem;
using testing::Cell;
using testing::Deg;
using testing::Home;
using testing::PickAndPlace;
using testing::Robot;
using testing::ScratchDir;

// `n` samples at `period_s` holding the home pose, still.
Action Still(const std::string& name, std::size_t n, double period_s = 0.004) {
  Action a;
  a.name = name;
  a.created = "2026-12-13T07:45:12";
  a.source = "test";
  a.robot_hash = Robot().hash();
  a.cell = "lab_cell";
  a.period_s = period_s;
  a.samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    a.samples[k].t = static_cast<double>(k) * period_s;
    a.samples[k].q = Home();
  }
  return a;
}

template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::size_t FilesIn(const std::string& dir) {
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

// The line of `problems` that holds `part`, or "" (with the lines for the failure).
std::string LineWith(const std::vector<std::string>& problems, const std::string& part) {
  for (const std::string& p : problems)
    if (Has(p, part)) return p;
  return "";
}

TEST(ActionCap, IsStatedAndHoldsAtItsEdge) {
  EXPECT_EQ(ActionCapText(), "600 s and 150001 samples");
  // 600 s at the control rate is exactly the cap
  EXPECT_EQ(CapProblem(kMaxActionSamples, 600.0), "");
  EXPECT_EQ(CapProblem(kMaxActionSamples + 1, 600.004),
            "600.0 s and 150002 samples, over the cap of one action (600 s and 150001 samples)");
  // a slower period reaches the duration first
  EXPECT_NE(CapProblem(602, 601.0), "");
}

TEST(ActionCap, SaveRefusesAnActionOverItBeforeWritingAnything) {
  ActionLibrary lib(ScratchDir());
  const std::string why = ErrorOf([&] { lib.Save(Still("long", kMaxActionSamples + 1)); });
  EXPECT_EQ(why, "action \"long\" is 600.0 s and 150002 samples, over the cap of one action "
                 "(600 s and 150001 samples), not saved");
  // a period of 1 s: 602 samples are 601 s
  EXPECT_TRUE(Has(ErrorOf([&] { lib.Save(Still("slow", 602, 1.0)); }), "601.0 s and 602 samples"));
  EXPECT_EQ(FilesIn(lib.dir()), 0u);   // no file, no temp
  // right at the cap it is an action like any other
  lib.Save(Still("slow", 601, 1.0));
  EXPECT_EQ(lib.Load("slow").samples.size(), 601u);
}

TEST(ActionCap, LoadAndListRefuseAFileOverIt) {
  ActionLibrary lib(ScratchDir());
  lib.Save(Still("ok", 10));
  // a header that says 3.4 h (what "pick*1000" wrote before the cap)
  std::string text = ActionToJson(Still("huge", 3));
  text.replace(text.find("\"sample_count\": 3"), 17, "\"sample_count\": 3060001");
  text.replace(text.find("\"duration_s\": 0.008"), 19, "\"duration_s\": 12240.0");
  std::ofstream(lib.PathOf("huge")) << text;
  // an old file (no counts in its header) of 601 s at a 1 s period
  std::string old = ActionToJson(Still("old_long", 602, 1.0));
  old.erase(old.find("  \"sample_count\""), old.find("  \"samples\"") - old.find("  \"sample_count\""));
  std::ofstream(lib.PathOf("old_long")) << old;
  // a file above the byte cap (sparse: no 65 MB written)
  { std::ofstream(lib.PathOf("fat")) << ActionToJson(Still("fat", 3)); }
  fs::resize_file(lib.PathOf("fat"), kMaxActionFileBytes + (1u << 20));

  EXPECT_EQ(ErrorOf([&] { lib.Load("huge"); }),
            lib.PathOf("huge") + ": the action is 12240.0 s and 3060001 samples, over the cap of "
                                 "one action (600 s and 150001 samples)");
  EXPECT_EQ(ErrorOf([&] { lib.Load("old_long"); }),
            lib.PathOf("old_long") + ": the action is 601.0 s and 602 samples, over the cap of "
                                     "one action (600 s and 150001 samples)");
  EXPECT_EQ(ErrorOf([&] { lib.Load("fat"); }),
            lib.PathOf("fat") + ": the file is 65 MiB, over the cap of one action (64 MiB, 600 s "
                                "and 150001 samples)");
  const std::vector<LibraryEntry> l = lib.List();
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].name, "fat");
  EXPECT_FALSE(l[0].ok);
  EXPECT_TRUE(Has(l[0].problem, "over the cap")) << l[0].problem;
  EXPECT_EQ(l[1].name, "huge");
  EXPECT_FALSE(l[1].ok);
  EXPECT_TRUE(Has(l[1].problem, "over the cap")) << l[1].problem;
  EXPECT_EQ(l[2].name, "ok");
  EXPECT_TRUE(l[2].ok);
  EXPECT_EQ(l[3].name, "old_long");
  EXPECT_FALSE(l[3].ok);
  EXPECT_TRUE(Has(l[3].problem, "over the cap")) << l[3].problem;
}

TEST(ActionCap, ABuildStopsAtTheCapInsteadOfComposingHours) {
  const Action pick = PickAndPlace(0.004, nullptr);
  ASSERT_GT(pick.duration_s() * 1000, 3600.0);   // "pick*1000" is hours
  const auto t0 = std::chrono::steady_clock::now();
  const std::string why = ErrorOf([&] {
    Compose(ParseBuildSpec("pick*1000"), [&](const std::string&) { return pick; }, Robot(),
            PlanningLimits(Robot(), Cell()), 0.004);
  });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(Has(why, "build refused at item 1: it would be at least ")) << why;
  EXPECT_TRUE(Has(why, "over the cap of one action (600 s and 150001 samples)")) << why;
  // a rest that alone passes the cap is refused before its samples exist
  EXPECT_TRUE(Has(ErrorOf([&] { ParseBuildSpec("pick,rest:601"); }),
                  "a rest needs seconds in (0, 600]"));
  const std::string rest = ErrorOf([&] {
    Compose(ParseBuildSpec("pick,rest:600"), [&](const std::string&) { return pick; }, Robot(),
            PlanningLimits(Robot(), Cell()), 0.004);
  });
  EXPECT_TRUE(Has(rest, "build refused at item 2")) << rest;
  std::printf("[ figures ] pick (%.2f s) * 1000 refused after %.3f s of composing\n",
              pick.duration_s(), s);
}

TEST(ActionCap, ABlendPastTheCapIsNotPlanned) {
  Vector6d far = Home();
  far[1] = 1e308;
  const std::string why = ErrorOf(
      [&] { JointBlend(Robot(), Home(), far, 0.0, PlanningLimits(Robot(), Cell()), 0.004); });
  EXPECT_TRUE(Has(why, "would be over the cap of one action")) << why;
  far[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(Has(ErrorOf([&] {
                    JointBlend(Robot(), Home(), far, 0.0, PlanningLimits(Robot(), Cell()), 0.004);
                  }),
                  "a pose that is not finite"));
}

// A valid header, then samples that are not JSON at all: what a listing must never
// need to read.
std::string HeaderThenGarbage(std::size_t garbage_bytes) {
  std::string text = ActionToJson(Still("garbage", 200));
  text.erase(text.find("\"samples\": [") + 12);
  text += "[0.000000, this is not JSON";
  text += std::string(garbage_bytes, '#');
  return text;
}

TEST(ActionList, ReadsTheHeaderAndNotTheSamples) {
  ActionLibrary lib(ScratchDir());
  std::ofstream(lib.PathOf("garbage")) << HeaderThenGarbage(1000);
  const std::vector<LibraryEntry> l = lib.List();
  ASSERT_EQ(l.size(), 1u);
  EXPECT_TRUE(l[0].ok) << l[0].problem;
  EXPECT_EQ(l[0].samples, 200u);
  EXPECT_DOUBLE_EQ(l[0].duration_s, 199 * 0.004);
  // loading reads the samples, and finds them bad
  EXPECT_TRUE(Has(ErrorOf([&] { lib.Load("garbage"); }), "garbage.json: not valid JSON"));
}

TEST(ActionList, StopsReadingAtTheSamplesKey) {
  // 8 MB of garbage after the header: the header reader's stream stops at the key
  const std::string text = HeaderThenGarbage(8u << 20);
  const std::size_t header = text.find("\"samples\"") + 9;
  std::istringstream in(text);
  const ActionHeader h = ReadActionHeader(in, "g.json");
  EXPECT_TRUE(h.counted);
  EXPECT_EQ(h.sample_count, 200u);
  EXPECT_EQ(h.meta.name, "garbage");
  EXPECT_EQ(h.meta.robot_hash, Robot().hash());
  const auto consumed = static_cast<std::size_t>(in.tellg());
  EXPECT_GE(consumed, header);
  EXPECT_LE(consumed, header + 16);
  std::printf("[ figures ] header read: %zu of %zu bytes\n", consumed, text.size());
}

TEST(ActionList, AFileWithoutCountsInItsHeaderIsStillListedAndLoaded) {
  // the format before sample_count/duration_s: backward compatible
  ActionLibrary lib(ScratchDir());
  std::string old = ActionToJson(Still("old", 25));
  old.erase(old.find("  \"sample_count\""), old.find("  \"samples\"") - old.find("  \"sample_count\""));
  ASSERT_FALSE(Has(old, "duration_s"));
  std::ofstream(lib.PathOf("old")) << old;
  std::istringstream in(old);
  EXPECT_FALSE(ReadActionHeader(in, "old.json").counted);
  const std::vector<LibraryEntry> l = lib.List();
  ASSERT_EQ(l.size(), 1u);
  EXPECT_TRUE(l[0].ok) << l[0].problem;
  EXPECT_EQ(l[0].samples, 25u);
  EXPECT_EQ(lib.Load("old").samples.size(), 25u);
}

TEST(ActionFormat, TheHeaderMustAgreeWithTheSamples) {
  std::string text = ActionToJson(Still("w", 3));
  text.replace(text.find("\"sample_count\": 3"), 17, "\"sample_count\": 5");
  EXPECT_EQ(ErrorOf([&] { ActionFromJson(text, "w.json"); }),
            "w.json: \"duration_s\" is not (sample_count - 1) * period_s");
  text.replace(text.find("\"duration_s\": 0.008"), 19, "\"duration_s\": 0.016");
  EXPECT_EQ(ErrorOf([&] { ActionFromJson(text, "w.json"); }),
            "w.json: \"sample_count\" is 5 but the file has 3 samples");
  std::string one = ActionToJson(Still("w", 3));
  one.erase(one.find("  \"duration_s\""), one.find("  \"samples\"") - one.find("  \"duration_s\""));
  EXPECT_EQ(ErrorOf([&] { ActionFromJson(one, "w.json"); }),
            "w.json: \"sample_count\" and \"duration_s\" go together, one is missing");
}

TEST(ActionFormat, AnUnknownKeyIsNamedWithTheValidOnes) {
  std::string text = ActionToJson(Still("w", 3));
  text.insert(text.find("  \"cell\""), "  \"foo\": 1,\n");
  const std::string expect =
      "w.json: unknown key 'foo' (valid: format, version, name, created, source, robot_hash, "
      "cell, period_s, sample_count, duration_s, samples)";
  EXPECT_EQ(ErrorOf([&] { ActionFromJson(text, "w.json"); }), expect);
  std::istringstream in(text);
  EXPECT_EQ(ErrorOf([&] { ReadActionHeader(in, "w.json"); }), expect);
  // and after the samples, where only a whole read sees it
  std::string late = ActionToJson(Still("w", 3));
  late.insert(late.rfind('}'), ", \"bar\": []");
  EXPECT_TRUE(Has(ErrorOf([&] { ActionFromJson(late, "w.json"); }), "unknown key 'bar'"));
}

TEST(ActionFormat, ANumberPastADoubleIsBadInputNotACrash) {
  std::string text = ActionToJson(Still("w", 3));
  text.replace(text.find("[0.004000, 0,"), 13, "[0.004000, 1e400,");
  std::string why;
  try {
    ActionFromJson(text, "w.json");
  } catch (const InputError& e) {
    why = e.what();
  } catch (const std::exception& e) {
    why = std::string("not an InputError: ") + e.what();
  }
  EXPECT_EQ(why, "w.json: not valid JSON ([json.exception.out_of_range.406] number overflow "
                 "parsing '1e400')");
}

TEST(ActionLibraryOpen, ALibraryThatDoesNotExistIsAnErrorUnlessRecordedInto) {
  const std::string dir = ScratchDir() + "/no/such/lib";
  EXPECT_EQ(ErrorOf([&] { ActionLibrary lib(dir); }),
            dir + ": no such action library (folder)");
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_THROW(ActionLibrary(dir, LibraryOpen::kExisting), InputError);
  ActionLibrary rec(dir, LibraryOpen::kCreate);
  EXPECT_TRUE(fs::is_directory(dir));
  rec.Save(Still("a", 3));
  EXPECT_EQ(ActionLibrary(dir).List().size(), 1u);
  // a file is not a library, whatever the mode
  EXPECT_THROW(ActionLibrary(rec.PathOf("a")), InputError);
  EXPECT_THROW(ActionLibrary(rec.PathOf("a"), LibraryOpen::kCreate), InputError);
  // a folder that cannot be made is the environment's failure
  EXPECT_THROW(ActionLibrary("/proc/handjog-no/lib", LibraryOpen::kCreate), EnvironmentError);
}

TEST(ActionLibraryOpen, AWriteTheFileSystemRefusesIsAnEnvironmentError) {
  ActionLibrary lib(ScratchDir());
  // the temp file's name taken by a folder: open(2) fails as a full disk would
  const fs::path blocker = fs::path(lib.dir()) / (".x.json.tmp-" + std::to_string(::getpid()));
  fs::create_directory(blocker);
  EXPECT_THROW(lib.Save(Still("x", 3)), EnvironmentError);
  EXPECT_FALSE(lib.Exists("x"));
}

TEST(ValidateMotion, RefusesWhatNoRobotCanFollowAndLeavesTheWallsToTheFilter) {
  auto with = [](int joint, double q, double qd) {
    Action a = Still("bad", 5);
    a.samples[2].q[joint] = q;
    a.samples[2].qd[joint] = qd;
    return ValidateAction(a, Robot(), Cell(), Validation::kMotion);
  };
  // the tester's three files: joint 2 at 5 rad, 1250 rad/s, 1e308 (a jump to a
  // position is also a speed, at the sample before it)
  std::vector<std::string> p = with(1, 5.0, 0.0);
  EXPECT_EQ(LineWith(p, "outside"), "sample 3 (t=0.00800 s): joint 2 at 5 rad is outside its limits");
  EXPECT_NE(LineWith(p, "sample 2 (t=0.00400 s): joint 2 speed"), "");
  p = with(1, Home()[1], 1250.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.front(), "sample 3 (t=0.00800 s): joint 2 speed 1250 rad/s is over its limit");
  p = with(0, 1e308, 0.0);
  EXPECT_EQ(LineWith(p, "outside"),
            "sample 3 (t=0.00800 s): joint 1 at 1e+308 rad is outside its limits");
  EXPECT_TRUE(with(1, Home()[1], 0.0).empty());
  // through the table: the full validation says so, the motion-only one does not
  Action dive = Still("dive", 2);
  dive.samples[0].q = dive.samples[1].q = Deg(0, 70, 30, 0, 60, 0);
  ASSERT_LT(kinematics::TcpPose(Robot(), dive.samples[1].q).translation().z(), 0.22);
  bool wall = false;
  for (const std::string& line : ValidateAction(dive, Robot(), Cell()))
    wall |= Has(line, "wall table");
  EXPECT_TRUE(wall);
  EXPECT_TRUE(ValidateAction(dive, Robot(), Cell(), Validation::kMotion).empty());
}

}  // namespace
}  // namespace handjog::teach
