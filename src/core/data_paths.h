#pragma once
// Where handjog's data lives at run time: the folder holding models/, scenarios/ and
// traces/. No path is compiled in; the data folder is, in this order:
//   1. $HANDJOG_DATA, when set and not empty (used as given, even if it is missing,
//      so a wrong value fails loudly instead of falling back);
//   2. <executable dir>/../share/handjog, the installed layout (`make install`);
//   3. the folder named in <executable dir>/handjog-data-dir.txt, a one-line file
//      CMake writes into the build tree's bin/ at configure time (never installed),
//      so a binary in the build tree uses its checkout.
// Every function here reads the environment or the file system: configure-time
// only, never from a control cycle. All are thread-safe (nothing is cached).

#include <filesystem>
#include <string>

namespace handjog {

// The environment variable that names the data folder.
inline constexpr const char* kDataDirEnv = "HANDJOG_DATA";
// The build tree's marker beside the binaries: one line, the checkout's path.
inline constexpr const char* kBuildTreeMarker = "handjog-data-dir.txt";
// The data folder relative to the executable's folder, once installed.
inline constexpr const char* kInstalledDataDir = "../share/handjog";

// How the data folder was found.
enum class DataOrigin { kNone, kEnvironment, kInstalled, kBuildTree };

struct DataDir {
  std::filesystem::path path;  // absolute and normalised; empty when origin is kNone
  DataOrigin origin = DataOrigin::kNone;
};

// The rules above for a given environment value (null: unset) and executable folder.
DataDir FindDataDir(const char* env_value, const std::filesystem::path& exe_dir);

// The rules above for this process ($HANDJOG_DATA, /proc/self/exe).
DataDir FindDataDir();

// The folder of the running executable (/proc/self/exe resolved); empty if unknown.
std::filesystem::path ExecutableDir();

// `relative` inside this process's data folder; `relative` itself when there is no
// data folder (so the current directory is the last resort). Does not check that
// the file exists.
std::string InDataDir(const std::string& relative);

// Resolves a file named on the command line or inside `from_file` (at `line`; 0:
// no line): an absolute path as given; a relative one in the current directory,
// then beside from_file (when not empty), then in the data folder. Throws
// InputError naming from_file and line, and every place it looked, when none
// holds it.
std::string ResolveDataPath(const std::string& name, const std::string& from_file = "",
                            int line = 0);

}  // namespace handjog
