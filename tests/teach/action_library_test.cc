#include "teach/action_library.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "teach_fixture.h"

namespace handjog::teach {
namespace {

using testing::PickAndPlace;
using testing::ScratchDir;

Action Small(const std::string& name, int n = 50) {
  Action a;
  a.name = name;
  a.created = "2026-12-13T07:45:12";
  a.source = "test";
  a.robot_hash = 0x0123456789abcdefULL;
  a.cell = "lab_cell";
  a.period_s = 0.004;
  for (int k = 0; k < n; ++k) {
    ActionSample s;
    s.t = k * 0.004;
    s.q << 0.001 * k, -0.5, 0.25, 0.0, 1.5, 1e-7 * k;
    s.qd << 0.25, 0, 0, 0, 0, 2.5e-5;
    s.gripper = k > n / 2 ? 1.0 : 0.0;
    a.samples.push_back(s);
  }
  return a;
}

std::string Expect(const std::string& text) {
  try {
    ActionFromJson(text, "x.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ActionName, AcceptsTheDocumentedAlphabetOnly) {
  EXPECT_EQ(NameProblem("2026-12-13_07-45-12"), "");
  EXPECT_EQ(NameProblem("pick.v2_A-b"), "");
  EXPECT_EQ(NameProblem(std::string(64, 'a')), "");
  EXPECT_EQ(NameProblem(std::string(65, 'a')), "is longer than 64 characters");
  EXPECT_EQ(NameProblem(""), "is empty");
  EXPECT_EQ(NameProblem(".hidden"), "starts with a dot");
  EXPECT_EQ(NameProblem("a/b"), "has a character outside [A-Za-z0-9_.-]");
  EXPECT_EQ(NameProblem("a b"), "has a character outside [A-Za-z0-9_.-]");
  EXPECT_EQ(NameProblem("rest:1"), "has a character outside [A-Za-z0-9_.-]");
}

TEST(ActionName, FromTimeIsDateAndTime) {
  // 2026-12-13 07:45:12 UTC
  EXPECT_EQ(NameFromTime(1797147912), "2026-12-13_07-45-12");
  EXPECT_EQ(IsoFromTime(1797147912), "2026-12-13T07:45:12");
}

TEST(ActionFormat, RoundTripsEverySampleAndField) {
  const Action a = Small("wave");
  const std::string text = ActionToJson(a);
  EXPECT_NE(text.find("\"format\": \"handjog-action\""), std::string::npos);
  EXPECT_NE(text.find("\"version\": 1"), std::string::npos);
  EXPECT_NE(text.find("\"robot_hash\": \"0123456789abcdef\""), std::string::npos);
  const Action b = ActionFromJson(text, "wave.json");
  EXPECT_EQ(b.name, "wave");
  EXPECT_EQ(b.created, a.created);
  EXPECT_EQ(b.source, "test");
  EXPECT_EQ(b.cell, "lab_cell");
  EXPECT_EQ(b.robot_hash, a.robot_hash);
  EXPECT_DOUBLE_EQ(b.period_s, 0.004);
  ASSERT_EQ(b.samples.size(), a.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_NEAR(b.samples[k].t, a.samples[k].t, 1e-9);
    EXPECT_LT((b.samples[k].q - a.samples[k].q).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((b.samples[k].qd - a.samples[k].qd).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(b.samples[k].gripper, a.samples[k].gripper);
  }
}

TEST(ActionFormat, NamesEachKindOfMistake) {
  std::string good = ActionToJson(Small("w", 3));
  auto with = [&good](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_EQ(Expect("{\"format\": "), Expect("{\"format\": "));
  EXPECT_NE(Expect(good.substr(0, good.size() / 2)).find("x.json: not valid JSON"), std::string::npos);
  EXPECT_EQ(Expect(with("handjog-action", "other")), "x.json: \"format\" is not \"handjog-action\"");
  EXPECT_EQ(Expect(with("\"version\": 1", "\"version\": 2")),
            "x.json: unsupported version 2 (this build reads 1)");
  // a misspelt key is named as unknown; a missing one as missing
  EXPECT_EQ(Expect(with("\"cell\"", "\"kell\"")),
            "x.json: unknown key 'kell' (valid: format, version, name, created, source, "
            "robot_hash, cell, period_s, sample_count, duration_s, samples)");
  EXPECT_EQ(Expect(with("\"cell\": \"lab_cell\",", "")), "x.json: missing \"cell\"");
  EXPECT_EQ(Expect(with("\"period_s\": 0.004", "\"period_s\": \"fast\"")),
            "x.json: \"period_s\" has the wrong type");
  EXPECT_EQ(Expect(with("\"robot_hash\": \"0123456789abcdef\"", "\"robot_hash\": \"xyz\"")),
            "x.json: \"robot_hash\" is not 16 lowercase hex digits");
  EXPECT_EQ(Expect(with("[0.004000,", "[0.005000,")),
            "x.json: sample 2: t is not 1 * period_s");
  EXPECT_EQ(Expect(with("[0.004000,", "[0.004000, 7,")),
            "x.json: sample 2 is not 14 numbers [t, q1..q6, qd1..qd6, gripper]");
  EXPECT_EQ(Expect(with("\"name\": \"w\"", "\"name\": \"a b\"")),
            "x.json: \"name\" has a character outside [A-Za-z0-9_.-]");
}

TEST(ActionLibrary, SavesListsRenamesDeletes) {
  ActionLibrary lib(ScratchDir());
  lib.Save(Small("b_wave"));
  lib.Save(Small("a_pick"));
  EXPECT_THROW(lib.Save(Small("a_pick")), InputError);
  std::vector<LibraryEntry> l = lib.List();
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].name, "a_pick");
  EXPECT_TRUE(l[0].ok);
  EXPECT_EQ(l[0].samples, 50u);
  lib.Rename("a_pick", "c_pick");
  EXPECT_FALSE(lib.Exists("a_pick"));
  EXPECT_EQ(lib.Load("c_pick").name, "c_pick");
  try {
    lib.Rename("b_wave", "c_pick");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "an action named \"c_pick\" already exists in " + lib.dir());
  }
  lib.Delete("b_wave");
  try {
    lib.Load("b_wave");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "no action named \"b_wave\" in " + lib.dir());
  }
  lib.Refresh();
  ASSERT_EQ(lib.size(), 1);
  EXPECT_STREQ(lib.name(0), "c_pick");
  EXPECT_STREQ(lib.name(1), "");
  EXPECT_THROW(lib.Delete("../x"), InputError);
}

TEST(ActionLibrary, ListsACorruptFileWithItsReasonAndKeepsTheRest) {
  ActionLibrary lib(ScratchDir());
  lib.Save(Small("good"));
  std::ofstream(lib.PathOf("broken")) << "{\"format\": \"handjog-action\", \"vers";
  std::ofstream(lib.dir() + "/.good.json.tmp-1") << "half";
  const std::vector<LibraryEntry> l = lib.List();
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].name, "broken");
  EXPECT_FALSE(l[0].ok);
  EXPECT_NE(l[0].problem.find("not valid JSON"), std::string::npos) << l[0].problem;
  EXPECT_TRUE(l[1].ok);
  lib.Refresh();
  ASSERT_EQ(lib.size(), 1);
  EXPECT_STREQ(lib.name(0), "good");
  EXPECT_EQ(lib.RemoveStaleTemps(), 1);
}

TEST(ActionLibrary, HoldsFarMoreThanThirtyActions) {
  ActionLibrary lib(ScratchDir());
  for (int i = 0; i < 120; ++i) lib.Save(Small("a" + std::to_string(1000 + i), 2));
  lib.Refresh();
  EXPECT_EQ(lib.size(), 120);
  EXPECT_STREQ(lib.name(119), "a1119");
}

// Every file of the library loads, and the expected set is there.
void ExpectConsistent(const ActionLibrary& lib, const std::vector<std::string>& must_load) {
  for (const LibraryEntry& e : lib.List()) EXPECT_TRUE(e.ok) << e.name << ": " << e.problem;
  for (const std::string& n : must_load) EXPECT_NO_THROW(lib.Load(n)) << n;
}

// A forked child that runs `work` forever once it has signalled that it is ready
// (its library opened: opening parses every file, which takes longer and longer as
// the directory fills), so the kill timer starts where the writes do.
template <typename Work>
pid_t ForkReady(Work work) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    work([fd = fds[1]] {
      const char ready = 'r';
      if (::write(fd, &ready, 1) != 1) ::_exit(3);
      ::close(fd);
    });
    ::_exit(0);
  }
  ::close(fds[1]);
  char got = 0;
  if (pid > 0 && ::read(fds[0], &got, 1) != 1) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ::close(fds[0]);
    return -1;
  }
  ::close(fds[0]);
  return pid;
}

TEST(ActionLibraryCrash, KilledWhileSavingLeavesEveryEarlierActionLoadable) {
  const std::string dir = ScratchDir();
  std::mt19937 rng(7);
  const Action big = PickAndPlace(0.004, nullptr);   // ~1 MB of text per save
  ActionLibrary lib(dir);
  lib.Save(Small("before"));
  std::size_t saved = 1;
  int killed_mid_write = 0;
  // seeded kill times; keep going until kills have landed inside writes (how often
  // they do depends on the machine's speed, never on luck of the seed alone)
  for (int round = 0; round < 60 && (round < 12 || killed_mid_write < 3); ++round) {
    // the child records one demonstration after another until it is killed
    const pid_t pid = ForkReady([&](auto ready) {
      ActionLibrary child(dir);
      ready();
      Action a = big;
      for (int i = 0;; ++i) {
        a.name = "rec" + std::to_string(round) + "_" + std::to_string(i);
        child.Save(a);
      }
    });
    ASSERT_GT(pid, 0);
    std::uniform_int_distribution<int> us(5000, 250000);
    ::usleep(static_cast<useconds_t>(us(rng)));
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFSIGNALED(st));
    // a temp file left behind means the kill hit a write in progress
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string()[0] == '.') ++killed_mid_write;
    ExpectConsistent(lib, {"before"});
    for (const LibraryEntry& e : lib.List()) {
      if (e.name == "before") continue;
      // a complete recording: every sample is there
      EXPECT_EQ(e.samples, big.samples.size()) << e.name;
      // checked: away with it, so every round opens and checks a library of the
      // same size (kept, 60 rounds grew it to ~400 MB and 5 minutes of parsing)
      lib.Delete(e.name);
      ++saved;
    }
    lib.RemoveStaleTemps();
  }
  std::printf("[ figures ] %zu actions saved before SIGKILLs, %d kills inside a write\n",
              saved, killed_mid_write);
  EXPECT_GT(killed_mid_write, 0) << "no kill landed inside a write; the test proved nothing";
}

// The "name" field stored inside an action file, read raw (Load overrides it with
// the file's stem).
std::string StoredName(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::string key = "\"name\": \"";
  const std::size_t at = s.find(key);
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size();
  return s.substr(from, s.find('"', from) - from);
}

TEST(ActionLibraryCrash, KilledWhileRenamingLeavesExactlyOneName) {
  const std::string dir = ScratchDir();
  std::mt19937 rng(11);
  ActionLibrary lib(dir);
  const Action big = PickAndPlace(0.004, nullptr);   // ~1 MB: a rename takes a while
  Action other = big;
  other.name = "other";
  lib.Save(other);
  Action a = big;
  a.name = "x0";
  lib.Save(a);
  // a kill inside a Rename leaves the file under its new name with the old name
  // stored in it (between rename(2) and the rewrite) or a temp file of the rewrite;
  // keep going until kills have landed there (how often depends on the machine)
  int mid_rename = 0, rounds = 0;
  for (; rounds < 60 && (rounds < 12 || mid_rename < 3); ++rounds) {
    // the child renames x0 <-> x1 back and forth until it is killed
    const pid_t pid = ForkReady([&](auto ready) {
      ActionLibrary child(dir);
      ready();
      for (;;) {
        const bool at0 = child.Exists("x0");
        child.Rename(at0 ? "x0" : "x1", at0 ? "x1" : "x0");
      }
    });
    ASSERT_GT(pid, 0);
    std::uniform_int_distribution<int> us(5000, 400000);
    ::usleep(static_cast<useconds_t>(us(rng)));
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFSIGNALED(st));
    // exactly one of the two names, every file loads, the other action untouched
    ExpectConsistent(lib, {"other"});
    const bool x0 = lib.Exists("x0"), x1 = lib.Exists("x1");
    ASSERT_NE(x0, x1) << "round " << rounds;
    const std::string now = x0 ? "x0" : "x1";
    const Action got = lib.Load(now);
    EXPECT_EQ(got.name, now);   // the file's stem wins over a stale stored name
    EXPECT_EQ(got.samples.size(), big.samples.size());
    EXPECT_LT((got.samples.back().q - big.samples.back().q).cwiseAbs().maxCoeff(), 1e-7);
    bool temp_left = false;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      temp_left |= e.path().filename().string()[0] == '.';
    if (temp_left || StoredName(lib.PathOf(now)) != now) ++mid_rename;
    EXPECT_EQ(lib.List().size(), 2u);
    lib.RemoveStaleTemps();
  }
  std::printf("[ figures ] %d SIGKILLs during renames, %d inside a Rename's rename-and-rewrite\n",
              rounds, mid_rename);
  EXPECT_GT(mid_rename, 0) << "no kill landed inside a rename; the test proved nothing";
}

}  // namespace
}  // namespace handjog::teach
