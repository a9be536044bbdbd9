// libFuzzer target for the fault-file reader: any input must either parse into a fault plan within
// its capacity or be rejected with toorad::InvalidArgument — never crash, hang, leak or trip a
// sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include <toorad/io/execution_json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const toorad::FaultPlan plan = toorad::parse_fault_plan(std::string(reinterpret_cast<const char*>(data), size));
    if (plan.size() < 0 || plan.size() > toorad::FaultPlan::kCapacity) __builtin_trap();
    // Asking the plan about any time is safe.
    for (double t : {0.0, 1.0, 1e9})
      for (int k = 0; k < toorad::kFaultKindCount; ++k) (void)plan.active(static_cast<toorad::FaultKind>(k), t);
  } catch (const toorad::InvalidArgument&) {}
  return 0;
}
