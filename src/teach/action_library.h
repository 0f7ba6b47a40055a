#pragma once
// ActionLibrary: a directory of actions, one NAME.json per action (action.h). The
// file's stem is the action's name. Every write is atomic: the text goes to a
// hidden temp file in the same directory, is fsync'ed, then linked or renamed into
// place and the directory fsync'ed, so a reader (or a crash at any instant) sees
// the old state or the new one, never half a file. Hidden files (".*") are never
// actions: leftover temp files of a killed writer are invisible and swept by
// RemoveStaleTemps. A file whose header does not parse is listed as corrupt with its
// reason; the others stay usable. Listing reads each file's header only
// (ReadActionHeader): samples that do not parse are found when the action is
// loaded. No cap on the number of actions; each one is capped (action.h), and a
// file above the cap is refused on listing and loading, before it is read whole.
// Not real-time: every call touches the file system, except the name list
// (size/name), which is real-time safe between Refresh calls.

#include <string>
#include <vector>

#include "teach/action.h"

namespace handjog::teach {

// Whether opening a library may create its folder: only where actions are recorded
// (the teaching mode); everywhere else a library that does not exist is an error.
enum class LibraryOpen { kExisting, kCreate };

struct LibraryEntry {
  std::string name;       // the file's stem
  std::string path;
  bool ok = false;
  std::string problem;    // why it does not load (when !ok)
  double duration_s = 0.0;
  std::size_t samples = 0;
};

class ActionLibrary {
 public:
  // Opens the directory. kExisting: throws InputError when it does not exist or is
  // not a directory. kCreate: creates it and its parents if needed, throws
  // EnvironmentError when that fails, InputError when it is not a directory.
  explicit ActionLibrary(std::string dir, LibraryOpen open = LibraryOpen::kExisting);

  const std::string& dir() const { return dir_; }
  std::string PathOf(const std::string& name) const;

  // Every *.json of the directory, sorted by name, corrupt ones included.
  std::vector<LibraryEntry> List() const;
  bool Exists(const std::string& name) const;
  // Loads one action; throws InputError naming the file and problem (or "no action
  // named X in DIR").
  Action Load(const std::string& name) const;
  // Saves `action` under action.name; refuses (InputError) an invalid name, an
  // action over the cap, or an existing name unless `overwrite`. A write the file
  // system refuses throws EnvironmentError (nothing is left behind).
  void Save(const Action& action, bool overwrite = false) const;
  // Renames OLD to NEW (NEW must not exist). One rename(2): at every instant exactly
  // one of the two files exists; the stored "name" field is then rewritten atomically.
  void Rename(const std::string& old_name, const std::string& new_name) const;
  void Delete(const std::string& name) const;
  // Removes leftover hidden temp files of killed writers; returns how many.
  int RemoveStaleTemps() const;

  // The names of the loadable actions, sorted, as of the last Refresh (the menu's list).
  void Refresh();
  int size() const noexcept { return static_cast<int>(names_.size()); }
  // name `index` (0 <= index < size()), "" otherwise
  const char* name(int index) const noexcept;
  const std::vector<std::string>& names() const { return names_; }

 private:
  // Writes `text` atomically to final `path`; no_replace: fail if it exists.
  void WriteAtomic(const std::string& path, const std::string& text, bool no_replace) const;
  void SyncDir() const;

  std::string dir_;
  std::vector<std::string> names_;
};

// The default library of a cell: actions/<cell name>/ under the current directory.
std::string DefaultLibraryDir(const std::string& cell_name);

}  // namespace handjog::teach
