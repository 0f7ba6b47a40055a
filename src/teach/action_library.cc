#include "teach/action_library.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace handjog::teach {

namespace fs = std::filesystem;

namespace {

std::string Errno() { return std::strerror(errno); }

bool ReadAll(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

// Refuses a file above the cap before a byte of it is read.
void CheckFileSize(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > kMaxActionFileBytes)
    throw InputError(path, 0, "the file is " + std::to_string(bytes >> 20) +
                                  " MiB, over the cap of one action (" +
                                  std::to_string(kMaxActionFileBytes >> 20) + " MiB, " +
                                  ActionCapText() + ")");
}

}  // namespace

ActionLibrary::ActionLibrary(std::string dir, LibraryOpen open) : dir_(std::move(dir)) {
  if (dir_.empty()) throw InputError("the action library directory is empty");
  std::error_code ec;
  if (open == LibraryOpen::kCreate && !fs::exists(dir_, ec)) {
    fs::create_directories(dir_, ec);
    if (ec)
      throw EnvironmentError(dir_ + ": cannot create the action library directory: " +
                             ec.message());
  }
  if (!fs::exists(dir_, ec)) throw InputError(dir_, 0, "no such action library (folder)");
  if (!fs::is_directory(dir_, ec))
    throw InputError(dir_, 0, "is not a folder, so not an action library");
  Refresh();
}

std::string ActionLibrary::PathOf(const std::string& name) const {
  return (fs::path(dir_) / (name + ".json")).string();
}

std::vector<LibraryEntry> ActionLibrary::List() const {
  std::vector<LibraryEntry> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const fs::path p = e.path();
    const std::string file = p.filename().string();
    if (file.empty() || file[0] == '.' || p.extension() != ".json") continue;
    LibraryEntry le;
    le.name = p.stem().string();
    le.path = p.string();
    const std::string why = NameProblem(le.name);
    std::ifstream in;
    if (!why.empty()) {
      le.problem = "the file name " + why;
    } else if (in.open(le.path, std::ios::binary), !in) {
      le.problem = "cannot be read";
    } else {
      try {
        CheckFileSize(le.path);
        // the header only; an older file without the counts in it is read whole
        const ActionHeader h = ReadActionHeader(in, le.path);
        if (h.counted) {
          le.samples = h.sample_count;
          le.duration_s = h.duration_s;
        } else {
          std::string text;
          if (!ReadAll(le.path, &text)) throw InputError(le.path, 0, "cannot be read");
          const Action a = ActionFromJson(text, le.path);
          le.samples = a.samples.size();
          le.duration_s = a.duration_s();
        }
        le.ok = true;
      } catch (const InputError& err) {
        le.problem = err.what();
        const std::string prefix = le.path + ": ";
        if (le.problem.rfind(prefix, 0) == 0) le.problem.erase(0, prefix.size());
      }
    }
    out.push_back(std::move(le));
  }
  std::sort(out.begin(), out.end(),
            [](const LibraryEntry& a, const LibraryEntry& b) { return a.name < b.name; });
  return out;
}

bool ActionLibrary::Exists(const std::string& name) const {
  std::error_code ec;
  return fs::exists(PathOf(name), ec);
}

Action ActionLibrary::Load(const std::string& name) const {
  CheckName(name);
  const std::string path = PathOf(name);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError("no action named \"" + name + "\" in " + dir_);
  CheckFileSize(path);
  std::string text;
  if (!ReadAll(path, &text)) throw InputError(path, 0, "cannot be read");
  Action a = ActionFromJson(text, path);
  a.name = name;   // the file's stem is authoritative (see Rename)
  return a;
}

void ActionLibrary::SyncDir() const {
  const int fd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw EnvironmentError(dir_ + ": cannot open the library directory: " + Errno());
  ::fsync(fd);
  ::close(fd);
}

void ActionLibrary::WriteAtomic(const std::string& path, const std::string& text,
                                bool no_replace) const {
  // hidden temp file in the same directory (same file system, so link/rename are atomic)
  const fs::path final_path(path);
  const std::string tmp = (final_path.parent_path() /
                           ("." + final_path.filename().string() + ".tmp-" +
                            std::to_string(::getpid()))).string();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw EnvironmentError(path + ": cannot write: " + Errno());
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = Errno();
      ::close(fd);
      ::unlink(tmp.c_str());
      throw EnvironmentError(path + ": cannot write: " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw EnvironmentError(path + ": cannot write: " + Errno());
  }
  if (no_replace) {
    // link(2) fails when the target exists: an atomic "create if absent"
    if (::link(tmp.c_str(), path.c_str()) != 0) {
      const int err = errno;
      ::unlink(tmp.c_str());
      if (err == EEXIST) throw InputError("an action named \"" + final_path.stem().string() +
                                          "\" already exists in " + dir_);
      throw EnvironmentError(path + ": cannot write: " + std::strerror(err));
    }
    ::unlink(tmp.c_str());
  } else if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = Errno();
    ::unlink(tmp.c_str());
    throw EnvironmentError(path + ": cannot write: " + why);
  }
  SyncDir();
}

void ActionLibrary::Save(const Action& action, bool overwrite) const {
  CheckName(action.name);
  if (action.samples.empty()) throw InputError("action \"" + action.name + "\" has no samples");
  const std::string over = CapProblem(action.samples.size(), action.duration_s());
  if (!over.empty()) throw InputError("action \"" + action.name + "\" is " + over + ", not saved");
  WriteAtomic(PathOf(action.name), ActionToJson(action), !overwrite);
}

void ActionLibrary::Rename(const std::string& old_name, const std::string& new_name) const {
  CheckName(old_name);
  CheckName(new_name);
  if (old_name == new_name) return;
  Action a = Load(old_name);
  const std::string from = PathOf(old_name);
  const std::string to = PathOf(new_name);
  // renameat2(RENAME_NOREPLACE) is not everywhere; link + unlink would leave both
  // names after a crash, so check, then rename(2) (one atomic step)
  if (Exists(new_name))
    throw InputError("an action named \"" + new_name + "\" already exists in " + dir_);
  if (::rename(from.c_str(), to.c_str()) != 0)
    throw EnvironmentError(from + ": cannot rename: " + Errno());
  SyncDir();
  // the stored name follows (a crash before this leaves the old name inside, which
  // loading ignores: the file's stem is authoritative)
  a.name = new_name;
  WriteAtomic(to, ActionToJson(a), false);
}

void ActionLibrary::Delete(const std::string& name) const {
  CheckName(name);
  const std::string path = PathOf(name);
  if (::unlink(path.c_str()) != 0) {
    if (errno == ENOENT) throw InputError("no action named \"" + name + "\" in " + dir_);
    throw EnvironmentError(path + ": cannot delete: " + Errno());
  }
  SyncDir();
}

int ActionLibrary::RemoveStaleTemps() const {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string file = e.path().filename().string();
    if (file.size() > 1 && file[0] == '.' && file.find(".json.tmp-") != std::string::npos) {
      std::error_code rec;
      if (fs::remove(e.path(), rec)) ++n;
    }
  }
  return n;
}

void ActionLibrary::Refresh() {
  names_.clear();
  for (const LibraryEntry& e : List())
    if (e.ok) names_.push_back(e.name);
}

const char* ActionLibrary::name(int index) const noexcept {
  if (index < 0 || index >= size()) return "";
  return names_[static_cast<std::size_t>(index)].c_str();
}

std::string DefaultLibraryDir(const std::string& cell_name) {
  return (fs::path("actions") / (cell_name.empty() ? std::string("default") : cell_name)).string();
}

}  // namespace handjog::teach
