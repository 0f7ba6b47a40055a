#pragma once
// ActionLibrary: a directory of actions, one NAME.json per action (action.h). The
// file's stem is the action's name. Every write is atomic: the text goes to a
// hidden temp file in the same directory, is fsync'ed, then linked or renamed into
// place and the directory fsync'ed, so a reader (or a crash at any instant) sees
// the old state or the new one, never half a file. Hidden files (".*") are never
// actions: leftover temp files of a killed writer are invisible and swept by
// RemoveStaleTemps. A file that does not parse is listed as corrupt with its reason;
// the others stay usable. No cap on the number of actions.
// Not real-time: every call touches the file system, except the name list
// (size/name), which is real-time safe between Refresh calls.

#include <string>
#include <vector>

#include "teach/action.h"

namespace handjog::teach {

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
  // Opens (creating it and its parents if needed) the directory. Throws InputError
  // when it cannot be created or is not a directory.
  explicit ActionLibrary(std::string dir);

  const std::string& dir() const { return dir_; }
  std::string PathOf(const std::string& name) const;

  // Every *.json of the directory, sorted by name, corrupt ones included.
  std::vector<LibraryEntry> List() const;
  bool Exists(const std::string& name) const;
  // Loads one action; throws InputError naming the file and problem (or "no action
  // named X in DIR").
  Action Load(const std::string& name) const;
  // Saves `action` under action.name; refuses (InputError) an invalid name or an
  // existing one unless `overwrite`.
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
