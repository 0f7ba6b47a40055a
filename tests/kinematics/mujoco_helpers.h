#pragma once
// Test-only helpers: load an MJCF file with MuJoCo, owning the model and data, and
// turn MuJoCo warnings into test failures (MuJoCo's own test fixture does the same).

#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace handjog::kinematics::testing {

inline std::string ModelPath(const std::string& file) {
  return std::string(HANDJOG_SOURCE_DIR) + "/models/" + file;
}

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// A loaded MJCF file; `load_error` holds MuJoCo's message (empty on a clean load).
struct LoadedMjcf {
  std::unique_ptr<mjModel, MjModelDeleter> model;
  std::unique_ptr<mjData, MjDataDeleter> data;
  std::string load_error;
};

inline LoadedMjcf LoadMjcf(const std::string& file) {
  LoadedMjcf out;
  char error[1024] = "";
  out.model.reset(mj_loadXML(ModelPath(file).c_str(), nullptr, error, sizeof(error)));
  out.load_error = error;
  if (out.model) out.data.reset(mj_makeData(out.model.get()));
  return out;
}

// every MuJoCo warning printed while one of these is alive fails the current test
class FailOnMujocoWarning {
 public:
  FailOnMujocoWarning() : previous_(mju_user_warning) { mju_user_warning = &Fail; }
  ~FailOnMujocoWarning() { mju_user_warning = previous_; }
  FailOnMujocoWarning(const FailOnMujocoWarning&) = delete;
  FailOnMujocoWarning& operator=(const FailOnMujocoWarning&) = delete;

 private:
  static void Fail(const char* message) { ADD_FAILURE() << "MuJoCo warning: " << message; }
  void (*previous_)(const char*);
};

// id of a named object, failing the test when it is missing
inline int IdOf(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  EXPECT_GE(id, 0) << "no MuJoCo object named " << name;
  return id;
}

}  // namespace handjog::kinematics::testing
