#pragma once
/// @file
/// Progress reporting. Library code never prints: long-running functions take a ProgressCallback
/// and call it at sensible points (e.g. once per optimizer iteration); programs decide what to draw.

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <string_view>

namespace toorad {

/// One progress report. `done` of `total` units of work of `stage`; `best` is the best objective
/// value so far where that means something (NaN otherwise). Strings are views valid only during the
/// call.
struct ProgressEvent {
  std::string_view stage;
  std::string_view detail;
  std::int64_t done = 0;
  std::int64_t total = 0;
  double best = std::numeric_limits<double>::quiet_NaN();
  double elapsed_seconds = 0.0;
};

/// Receives progress reports. It is called from the thread that runs the reporting algorithm,
/// never concurrently for one algorithm run. An empty callback means "no reports".
using ProgressCallback = std::function<void(const ProgressEvent&)>;

/// Calls `callback` with `event` if the callback is set. Allocation: none.
inline void report_progress(const ProgressCallback& callback, const ProgressEvent& event) {
  if (callback) callback(event);
}

namespace detail {
/// Seconds on the steady clock since t0: the elapsed time of a progress report.
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace detail

}  // namespace toorad
