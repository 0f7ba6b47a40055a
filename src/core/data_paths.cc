#include "core/data_paths.h"

#include <cstdlib>
#include <fstream>
#include <system_error>

#include "core/errors.h"

namespace handjog {
namespace fs = std::filesystem;
namespace {

bool IsDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

fs::path Normal(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

// the first line of the build tree's marker, without trailing blanks; empty if none
std::string ReadMarker(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return "";
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
    line.pop_back();
  return line;
}

}  // namespace

DataDir FindDataDir(const char* env_value, const fs::path& exe_dir) {
  // an explicit folder wins, and is never second-guessed
  if (env_value != nullptr && env_value[0] != '\0')
    return {Normal(env_value), DataOrigin::kEnvironment};
  if (exe_dir.empty()) return {};
  // the installed layout: PREFIX/bin/handjog and PREFIX/share/handjog
  const fs::path installed = exe_dir / kInstalledDataDir;
  if (IsDir(installed)) return {Normal(installed), DataOrigin::kInstalled};
  // the build tree: the checkout named beside the binary
  const std::string checkout = ReadMarker(exe_dir / kBuildTreeMarker);
  if (!checkout.empty() && IsDir(checkout)) return {Normal(checkout), DataOrigin::kBuildTree};
  return {};
}

DataDir FindDataDir() { return FindDataDir(std::getenv(kDataDirEnv), ExecutableDir()); }

fs::path ExecutableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path();
}

std::string InDataDir(const std::string& relative) {
  const DataDir data = FindDataDir();
  if (data.origin == DataOrigin::kNone) return relative;
  return (data.path / relative).string();
}

std::string ResolveDataPath(const std::string& name, const std::string& from_file, int line) {
  const fs::path p(name);
  if (p.is_absolute()) {
    if (Exists(p)) return p.string();
    throw InputError(from_file, line, "file '" + name + "' does not exist");
  }
  // the current directory, then beside the file that names it
  if (Exists(p)) return p.lexically_normal().string();
  if (!from_file.empty()) {
    const fs::path beside = fs::path(from_file).parent_path() / p;
    if (Exists(beside)) return beside.lexically_normal().string();
  }
  // then the data folder
  const DataDir data = FindDataDir();
  if (data.origin != DataOrigin::kNone && Exists(data.path / p))
    return (data.path / p).lexically_normal().string();
  std::string looked = "the current directory";
  if (!from_file.empty()) looked += ", beside " + from_file;
  if (data.origin != DataOrigin::kNone)
    looked += " and in " + data.path.string();
  else
    looked += std::string("; no data folder: set ") + kDataDirEnv;
  throw InputError(from_file, line, "file '" + name + "' not found (looked in " + looked + ")");
}

}  // namespace handjog
