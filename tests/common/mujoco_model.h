#pragma once
// The tests' MuJoCo models: an MJCF file of models/ loaded with its model and data
// owned, a fixture on the lab cell, and MuJoCo warnings turned into test failures
// (MuJoCo's own test fixture does the same). For test targets that link MuJoCo.

#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/files.h"

namespace handjog::testing {

// models/<file> in the source tree.
inline std::string ModelPath(const std::string& file) { return kRoot + "/models/" + file; }

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// A loaded MJCF file; `load_error` holds MuJoCo's message (empty on a clean load).
struct LoadedMjcf {
  MjModelPtr model;
  MjDataPtr data;
  std::string load_error;
};

// models/<file>, with data made for it (not yet forward-computed).
inline LoadedMjcf LoadMjcf(const std::string& file) {
  LoadedMjcf out;
  char error[1024] = "";
  out.model.reset(mj_loadXML(ModelPath(file).c_str(), nullptr, error, sizeof(error)));
  out.load_error = error;
  if (out.model) out.data.reset(mj_makeData(out.model.get()));
  return out;
}

// A test on models/lab_cell.xml at its home pose, forward-computed: m_ and d_.
class LabCellTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cell_ = LoadMjcf("lab_cell.xml");
    ASSERT_NE(cell_.model, nullptr) << cell_.load_error;
    m_ = cell_.model.get();
    d_ = cell_.data.get();
    mj_forward(m_, d_);
  }

  LoadedMjcf cell_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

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

}  // namespace handjog::testing
