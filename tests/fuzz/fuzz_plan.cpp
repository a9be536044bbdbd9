// libFuzzer target for the plan reader: any input must either parse into a plan that keeps the
// reader's promises or be rejected with toorad::InvalidArgument — never crash, hang, leak or trip a
// sanitizer.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <toorad/io/plan_json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const toorad::ExecutablePlan p = toorad::parse_plan(std::string(reinterpret_cast<const char*>(data), size));
    // What parse_plan promises the executor: subtasks follow the sequence, a feasible plan has one
    // finite joint vector per goal, every pose and base pose is finite.
    if (p.subtasks.size() != p.sequence.size()) __builtin_trap();
    for (const toorad::ExecutableSubtask& s : p.subtasks) {
      if (s.gripper_W.empty() || s.joint_path.size() > s.gripper_W.size()) __builtin_trap();
      if (p.feasible && s.joint_path.size() != s.gripper_W.size()) __builtin_trap();
      if (!s.robot.allFinite() || !s.a.allFinite()) __builtin_trap();
      for (const auto& X : s.gripper_W)
        if (!X.matrix().allFinite()) __builtin_trap();
      for (const auto& q : s.joint_path)
        if (!q.allFinite()) __builtin_trap();
    }
  } catch (const toorad::InvalidArgument&) {}
  return 0;
}
