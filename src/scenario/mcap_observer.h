#pragma once
// McapObserver: a loop observer that writes one run as an MCAP log Foxglove opens
// without configuration (issue 19): JSON messages with `jsonschema` schemas,
// Foxglove's well-known ones where one fits, every message on the simulated clock
// (log_time = publish_time = the twin's time, ns). Outside the control cycle like
// the recorder, and off the loop's thread (McapRunInfo::threaded): after each cycle
// OnCycle copies what the messages need (the twin's poses and joint arrays, the
// step's result, the raw hands, the stack's clearances, the monitors' verdicts)
// into one slot of a ring of snapshots made at construction, and returns; the log's
// own thread formats each snapshot into one reused buffer, in order, and the writer
// chunks and compresses them. A full ring makes OnCycle wait: nothing is dropped,
// and the file is byte for byte the one the same run writes unthreaded.
//
// Channels (the README's table says the same):
//   /robot_description  {data}: the URDF text, once at t = 0
//   /joint_states       every cycle: joint_1..joint_6 and finger_left, the twin's
//                       qpos, qvel and actuator forces (N m, N)
//   /tf                 foxglove.FrameTransforms, every cycle: world -> base_link,
//                       each link to its URDF parent (link_1..link_6, tool0,
//                       gripper_base, finger_left, finger_right, tcp), from MuJoCo's
//                       body and site poses
//   /scene              foxglove.SceneUpdate at t = 0 and every 1 / scene_rate_hz on
//                       the grid from t = 0 (at the first cycle at or after each): table,
//                       cabinet, cube and back wall as cubes in their MJCF colours,
//                       the virtual walls as translucent cubes tinted by the nearest
//                       robot geom's distance (ClearanceView::TintFor)
//   /hands              every cycle: palms (position, normal) and fingertips, raw
//                       (sensor frame) and placed in the robot's world as the mapping
//                       sees them (HandView's placement)
//   /hands/markers      the same as spheres (foxglove.SceneUpdate), at /scene's times
//   /gestures, /menu, /mode  at t = 0 and on change
//   /command            every cycle: teleop's request and the command after safety
//   /safety             every cycle: status codes, the active constraint, the
//                       filter's clearances and each wall's ground-truth clearance
//   /expectations       each monitor at t = 0 and whenever its verdict changes (with
//                       its first failure instant); one final verdict each at the end

#include <array>
#include <atomic>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/spsc_ring.h"
#include "hand/hand_source.h"
#include "log/mcap_writer.h"
#include "scenario/closed_loop.h"
#include "scenario/monitors.h"
#include "scenario/monitors_safety.h"

namespace handjog::scenario {

// A hand source that passes another source's frames through and keeps the newest,
// so that an observer logs the raw hands the cycle saw. Poll is real-time safe.
class FrameTap final : public hand::HandSource {
 public:
  explicit FrameTap(hand::HandSource& inner) : inner_(inner) {}
  bool Poll(TimeNs now, HandFrame* out) noexcept override {
    if (!inner_.Poll(now, out)) return false;
    latest_ = *out;
    has_ = true;
    return true;
  }
  // The newest frame polled (a default HandFrame, no hands, before any).
  const HandFrame& latest() const { return latest_; }
  bool has_frame() const { return has_; }

 private:
  hand::HandSource& inner_;
  HandFrame latest_{};
  bool has_ = false;
};

// What the log needs besides the twin and the stack.
struct McapRunInfo {
  std::string name;          // the run's name (scenario name), in the metadata
  std::string robot_urdf;    // path of the URDF sent on /robot_description
  double wall_margin_m = 0.05;   // the walls' tint band (safety config's wall_margin)
  double scene_rate_hz = 20.0;   // /scene after t = 0 (> 0)
  std::string file;          // the scenario file, for messages (may be empty)
  // Format and write on a thread of the log's own (false: in OnCycle, on the
  // loop's thread; the bytes are the same).
  bool threaded = true;
  int queue_slots = 128;     // snapshots the ring holds (>= 1): 0.5 s of cycles
};

class McapObserver final : public LoopObserver {
 public:
  // Opens `path` (written as path.tmp, renamed by Finish), resolves the joints,
  // actuators, bodies and sites it logs in the twin's model, reads the URDF, writes
  // the schemas and channels. Throws InputError naming the URDF when it cannot be
  // read or the model lacks a frame, and what McapWriter throws.
  McapObserver(const std::string& path, const log::McapOptions& options,
               const backend::SimBackend& twin, const stack::ControlStack& stack,
               const McapRunInfo& info);
  ~McapObserver() override;

  // The raw hands come from this tap (not owned; null: /hands has no raw frame).
  void set_frame_tap(const FrameTap* tap) { tap_ = tap; }
  // The monitors judged on /expectations (not owned; they must precede this
  // observer in the loop's list), each with its name (the expectation's kind).
  void set_monitors(std::vector<const Monitor*> monitors, std::vector<std::string> names);

  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) override;
  void OnPhysicsStep(const backend::SimBackend& twin) override;

  // Waits for the log's thread to write every snapshot, then writes the final
  // verdicts at `end` (one per result, in the monitors' order), the run's metadata,
  // and closes the file. Throws EnvironmentError when a write or the rename fails
  // (OnCycle throws it too, at the first cycle after the thread met it).
  void Finish(TimeNs end, const std::vector<ExpectationResult>& results);

  const std::string& path() const { return path_; }
  // Messages written, after Finish (before it, what the log's thread wrote so far
  // is not read from this thread).
  std::uint64_t message_count() const { return finished_ ? writer_.message_count() : 0; }

 private:
  // one frame of /tf: a MuJoCo body or site, and the frame it hangs from
  struct TfFrame {
    std::string child;
    int parent = -1;     // index into frames_ (-1: world)
    int body = -1;       // MuJoCo body id, or
    int site = -1;       // MuJoCo site id
  };
  // one entity of /scene: a cell geom drawn as a cube
  struct SceneGeom {
    std::string id;
    int geom = -1;
    int wall = -1;       // index into the ground truth's walls, -1: an obstacle
    double size[3] = {0, 0, 0};   // m, full extents
    float rgba[4] = {0, 0, 0, 1};
  };

  // What one cycle's messages (or a verdict's change between cycles) are made of,
  // copied on the loop's thread: every slot is sized at construction.
  struct Snapshot {
    enum class Kind : std::uint8_t { kCycle, kVerdicts };
    Kind kind = Kind::kCycle;
    bool first = false;           // the run's first cycle
    TimeNs now = 0;
    std::vector<mjtNum> arrays;   // the twin's arrays the messages read (kShadowed)
    stack::StepResult step;
    HandFrame frame{};            // the newest raw frame (none: no hands)
    Vector3d origin_center = Vector3d::Zero();   // teleop's engage origin
    double zone_clearance = 0.0, self_clearance = 0.0;   // the safety filter's
    std::vector<char> failing;                   // per monitor
    std::vector<std::optional<TimeNs>> first_failure;
  };

  // the loop's side
  Snapshot& Acquire();   // the next free slot (waits while the ring is full)
  void Publish();        // hands the acquired slot to the log's thread (or writes it)
  void TakeVerdicts(Snapshot& s);
  void ThrowIfFailed();
  void StopThread() noexcept;
  // the log's side
  void ThreadMain() noexcept;
  void Write(const Snapshot& s);   // one snapshot's messages
  void WriteJointStates(TimeNs now, const mjData* d);
  void WriteTf(TimeNs now, const mjData* d);
  void WriteScene(TimeNs now, const mjData* d);
  void WriteHands(TimeNs now, const Snapshot& s, const mjData* d, bool markers);
  void WriteEvents(TimeNs now, const stack::StepResult& step, bool first);
  void WriteCommand(TimeNs now, const stack::StepResult& step);
  void WriteSafety(TimeNs now, const Snapshot& s);
  void WriteVerdicts(TimeNs now, const Snapshot& s, bool all);
  void Put(std::uint16_t channel, TimeNs now);

  std::string path_;
  log::McapWriter writer_;
  const stack::ControlStack& stack_;
  McapRunInfo info_;
  SafetyGroundTruth truth_;
  const FrameTap* tap_ = nullptr;
  std::vector<const Monitor*> monitors_;
  std::vector<std::string> monitor_names_;
  // the loop's side: whether each monitor failed in the last snapshot published
  std::vector<char> published_failing_;
  // the log's side: each monitor's verdict in its last message
  std::vector<char> monitor_failing_;
  std::vector<char> monitor_reported_;   // has had its first message

  // model ids
  std::array<int, 7> qpos_{}, dof_{}, actuator_{};   // joint_1..6, finger_left
  std::vector<TfFrame> frames_;
  std::vector<SceneGeom> scene_;
  int tcp_site_ = -1;

  // channels, in the order of the list above
  std::uint16_t ch_robot_ = 0, ch_joints_ = 0, ch_tf_ = 0, ch_scene_ = 0, ch_hands_ = 0,
                ch_hand_markers_ = 0, ch_gestures_ = 0, ch_menu_ = 0, ch_mode_ = 0,
                ch_command_ = 0, ch_safety_ = 0, ch_expect_ = 0;

  // the snapshots, handed from the loop to the log's thread by the ring
  std::vector<Snapshot> slots_;
  SpscRing ring_;
  std::size_t acquired_ = 0;             // the loop's slot between Acquire and Publish
  std::atomic<bool> failed_{false};      // the log's thread met an error_
  std::exception_ptr error_;
  std::thread thread_;
  bool started_ = false;                 // the loop's side: a cycle was published
  bool finished_ = false;
  const mjModel* model_ = nullptr;       // the twin's (it outlives the log)
  mjData* shadow_ = nullptr;             // the log's copy of the twin's arrays

  // what the on-change channels said last
  std::string last_gestures_, last_menu_, last_mode_;
  TimeNs next_scene_ = 0;
  TimeNs scene_period_ = 0;
  Vector3d anchor_ = Vector3d::Zero();
  bool was_engaged_ = false;

  std::string buf_;        // the message being formatted, reused
  std::string body_;       // an on-change message's body, reused
  std::string robot_text_;
  std::array<double, 16> wall_distance_{};
  std::array<int, 16> wall_geom_{};
};

}  // namespace handjog::scenario
