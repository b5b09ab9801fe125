#pragma once
// The real-time boundary, shaped like a ros2_control hardware interface: each cycle the loop calls
// hardware.read(), then the controller's update (interpolator + kinematics), then hardware.write().
// The loop knows nothing of the planner or of CAN. Every call must be allocation- and lock-free.
#include <cstdint>
#include <span>

namespace nurbsd::hal {

struct CycleContext {
  std::int64_t cycle = 0;         // 0, 1, 2, ... (missed cycles are skipped, not replayed)
  std::int64_t wake_time_ns = 0;  // the scheduled wake-up, CLOCK_MONOTONIC
  double period_s = 0.001;
};

// Joint-space values exchanged every cycle, in machine-file units (mm or deg).
struct JointIo {
  std::span<const double> actual;  // measured by the drives
  std::span<double> target;        // to command this cycle; holds the last target on entry
  // Every drive is in Operation enabled and follows `target`. While false the hardware holds the
  // drives where they are (target = actual) and the controller should not advance.
  bool enabled = false;
  // A fault stop is in progress (see the hardware's fault report): targets are ignored, unless
  // stopping_on_path.
  bool faulted = false;
  // Set by the controller each cycle: it follows a path whose planner can still bring it to rest
  // (the jerk-limited abort). A fault the planner survives then stops the machine along the path.
  bool path_stop_possible = false;
  // Set by the hardware: a fault stop along the path runs. The drives still enabled follow `target`;
  // the controller brings the path to rest and then sets path_stopped.
  bool stopping_on_path = false;
  bool path_stopped = false;
};

class CycleHardware {
 public:
  virtual ~CycleHardware() = default;
  virtual void read(const CycleContext& context) noexcept = 0;
  virtual void write(const CycleContext& context) noexcept = 0;
  virtual JointIo& joints() noexcept = 0;
};

class CycleCallback {
 public:
  virtual ~CycleCallback() = default;
  virtual void update(const CycleContext& context, JointIo& joints) noexcept = 0;
};

}  // namespace nurbsd::hal
