#pragma once
/// @file
/// Runs one subtask of a plan on any hardware: the control loop of ros2_control's controller
/// manager on a simulated clock (read → executor → write, at the nominal rate, with a clock fault
/// plan's jitter on the period) over a HardwareComponent, a per-tick trace, and a report; a
/// simulation's ground truth (GroundTruthSource, e.g. the mock PR2's) judges the run where the
/// controller could not see.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "toorad/control/executor.hpp"
#include "toorad/control/fault_plan.hpp"
#include "toorad/control/hardware_component.hpp"
#include "toorad/control/hardware_interface.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/random.hpp"

namespace toorad {

/// The runner's clock and budget.
struct RunOptions {
  double max_duration_s = 120;  ///< the subtask stops with Timeout after this [s]
  int ticks_after_stop = 0;     ///< keep ticking this long after a stop (to watch the hold)
  std::uint64_t seed = 1;       ///< the jitter stream
  /// The simulated clock's faults: Jitter moves each tick's time (other kinds are the hardware's
  /// and are ignored here).
  FaultPlan clock_faults;
};

/// @throws InvalidArgument naming the field unless 0 < max_duration_s < 1e6 and
///         0 ≤ ticks_after_stop ≤ 100000.
inline void validate_run_options(const RunOptions& o) {
  TOORAD_CHECK(std::isfinite(o.max_duration_s) && o.max_duration_s > 0 && o.max_duration_s < 1e6,
               "RunOptions.max_duration_s = ", o.max_duration_s, ": must be finite, > 0 and < 1e6");
  TOORAD_CHECK(o.ticks_after_stop >= 0 && o.ticks_after_stop <= 100000,
               "RunOptions.ticks_after_stop = ", o.ticks_after_stop, ": must be in [0, 100000]");
}

/// One tick of a run.
struct TickRecord {
  double t_s = 0;
  ExecutorPhase phase = ExecutorPhase::Idle;
  ExecutorStatus status = ExecutorStatus::None;
  int goal = 0;
  bool read_ok = true;
  bool stale = false;
  bool stopped_this_tick = false;
  bool retreating = false;  ///< the executor commanded a retreat step (after a stop)
  bool capacitive_valid = false;
  double capacitive_m = kNaN;  ///< reading (NaN if invalid)
  bool ft_valid = false;
  double force_n = kNaN;                                 ///< |F| read (NaN if invalid)
  double true_distance_m = kNaN;                         ///< electrode → nearest surface, ground truth (NaN: none)
  double true_force_n = kNaN;                            ///< |F| on the tool, ground truth (NaN: none)
  double command_norm = 0;                               ///< max |joint velocity| commanded [rad/s]
  Vec<double, 3> p_WS = Vec<double, 3>::Constant(kNaN);  ///< electrode in W (ground truth; NaN: none)
  double cloth_force_n = kNaN;   ///< |F| of a simulated sleeve on the tool (ground truth; NaN: none)
  double rim_progress_m = kNaN;  ///< the sleeve's opening along the arm (ground truth; NaN: none)
  const char* nearest = "";      ///< the part of the nearest surface (ground truth; "": none)
};

/// The outcome of one subtask.
struct SubtaskResult {
  bool success = false;
  ExecutorStatus status = ExecutorStatus::None;
  double duration_s = 0;         ///< start → end
  double trigger_s = kNaN;       ///< when the start trigger fired (NaN if never)
  double tracking_s = 0;         ///< trigger → end
  double peak_force_n = 0;       ///< largest valid |F| read
  double peak_true_force_n = 0;  ///< largest |F| on the tool (ground truth; NaN without one)
  /// Longest run of consecutive ticks with |F| above the executor's force limit (the ticks watched
  /// after the end included): the ground truth's |F|, or without one the valid readings'.
  int max_consecutive_ticks_over_limit = 0;
  double min_distance_m = kNaN;  ///< smallest / largest valid capacitive reading while tracking
  double max_distance_m = kNaN;
  double min_true_distance_m = kNaN;  ///< electrode → nearest surface while tracking (ground truth)
  int ticks = 0;
  int goals_reached = 0;
  int goal_count = 0;
  double path_m = 0;                         ///< electrode path length (ground truth; NaN without one)
  double retreat_m = 0;                      ///< how far the gripper was commanded to back away after the stop
  std::vector<ExecutorRecovery> recoveries;  ///< the executor's recovery attempts, in order
};

/// Runs the subtask the executor's goals describe on `hardware` (unconfigured, set up for the
/// subtask): configures and activates it, ticks at the executor's rate until the executor stops
/// (and its retreat ends), succeeds or runs out of time, then deactivates and cleans it up (or,
/// after a read or write error, sends it to error()), so it ends unconfigured unless its error
/// handling failed.
/// `truth`, if given, is asked for the ground truth after every write. `trace` (if given) gets one
/// record per tick; its capacity is reserved before the loop, so the loop itself never allocates.
/// @throws InvalidArgument from validate_run_options, or if the executor has no goals or the
///         hardware refuses to configure or activate.
inline SubtaskResult run_subtask(HardwareComponent& hardware, DressingExecutor& executor, const RunOptions& options,
                                 std::vector<TickRecord>* trace = nullptr, const GroundTruthSource* truth = nullptr) {
  validate_run_options(options);
  TOORAD_CHECK(executor.phase() == ExecutorPhase::WaitingForTrigger || executor.phase() == ExecutorPhase::Holding,
               "run_subtask: start() the executor first");
  TOORAD_CHECK(hardware.configure() == CallbackReturn::Success, "run_subtask: the hardware did not configure (",
               to_string(hardware.state()), ")");
  TOORAD_CHECK(hardware.activate() == CallbackReturn::Success, "run_subtask: the hardware did not activate");
  const double rate = executor.options().rate_hz;
  const std::int64_t nominal_ns = static_cast<std::int64_t>(std::llround(1e9 / rate));
  const std::int64_t max_ticks = static_cast<std::int64_t>(std::ceil(options.max_duration_s * rate));
  if (trace) {
    trace->clear();
    trace->reserve(static_cast<std::size_t>(max_ticks + 1 + options.ticks_after_stop + executor.max_retreat_ticks()));
  }
  const FaultPlan& faults = options.clock_faults;
  const double limit = executor.options().force_limit_n;
  Rng jitter_rng(options.seed, 3);
  SubtaskResult report;
  report.goal_count = executor.goal_count();
  State state;
  Command command;
  Time previous{0};
  int over = 0;
  bool hardware_error = false;
  std::int64_t end_tick = -1;  // the tick the subtask ended in (-1: running)
  for (std::int64_t k = 0; end_tick < 0 || k <= end_tick + options.ticks_after_stop || executor.retreating(); ++k) {
    std::int64_t t_ns = k * nominal_ns;
    const double u = jitter_rng.uniform(-1, 1);  // drawn every tick: faults never shift the stream
    if (const Fault* f = faults.active(FaultKind::Jitter, static_cast<double>(t_ns) * 1e-9))
      t_ns += static_cast<std::int64_t>(std::llround(u * f->magnitude * 1e9));
    const Time now{std::max(t_ns, previous.ns)};
    const Duration period{now.ns - previous.ns};
    previous = now;
    TickRecord record;
    record.t_s = now.seconds();
    const ReturnType read = hardware.read(now, period, state);
    record.read_ok = read == ReturnType::Ok;
    ExecutorTick tick;
    if (read != ReturnType::Ok) {
      const bool was_running =
          executor.phase() == ExecutorPhase::WaitingForTrigger || executor.phase() == ExecutorPhase::Tracking ||
          executor.phase() == ExecutorPhase::Reconfiguring || executor.phase() == ExecutorPhase::Holding;
      executor.stop(ExecutorStatus::HardwareError);
      command.arm_velocity.setZero();
      tick.phase = executor.phase();
      tick.status = executor.status();
      tick.goal = executor.goal();
      tick.stopped_this_tick = was_running;
    } else {
      const ExecutorPhase before = executor.phase();
      tick = executor.update(now, period, state, command);
      const bool moved_on = tick.phase == ExecutorPhase::Tracking || tick.phase == ExecutorPhase::Done;
      if (((before == ExecutorPhase::WaitingForTrigger && moved_on) || before == ExecutorPhase::Holding) &&
          std::isnan(report.trigger_s))
        report.trigger_s = record.t_s;  // tracking began (a held sleeve: the hold began)
    }
    if (k == max_ticks && executor.phase() != ExecutorPhase::Done && executor.phase() != ExecutorPhase::Stopped) {
      executor.stop(ExecutorStatus::Timeout);
      command.arm_velocity.setZero();
      tick.stopped_this_tick = true;
      tick.phase = executor.phase();
      tick.status = executor.status();
    }
    if (read != ReturnType::Ok || hardware.write(now, period, command) != ReturnType::Ok) {
      hardware_error = true;
      executor.stop(ExecutorStatus::HardwareError);
    }

    const GroundTruth g = truth ? truth->ground_truth() : GroundTruth{};
    record.phase = tick.phase;
    record.status = tick.status;
    record.goal = tick.goal;
    record.stale = tick.stale;
    record.stopped_this_tick = tick.stopped_this_tick;
    record.retreating = tick.retreating;
    record.capacitive_valid = read == ReturnType::Ok && state.capacitive.valid;
    record.capacitive_m = record.capacitive_valid ? state.capacitive.distance_m : kNaN;
    record.ft_valid = read == ReturnType::Ok && state.ft.valid;
    record.force_n = record.ft_valid ? state.ft.force.norm() : kNaN;
    record.true_distance_m = g.distance_m;
    record.true_force_n = g.force_n;
    record.command_norm = command.arm_velocity.cwiseAbs().maxCoeff();
    record.p_WS = g.p_WS;
    record.cloth_force_n = g.cloth_force_n;
    record.rim_progress_m = g.rim_progress_m;
    record.nearest = g.nearest;
    if (trace) trace->push_back(record);

    // The ticks after the end only watch the hold: they count toward the force limit, not the rest.
    const double judged_force_n = truth ? g.force_n : record.ft_valid ? record.force_n : 0.0;
    over = judged_force_n > limit ? over + 1 : 0;
    report.max_consecutive_ticks_over_limit = std::max(report.max_consecutive_ticks_over_limit, over);
    if (end_tick >= 0) continue;
    ++report.ticks;
    report.duration_s = record.t_s;
    if (truth) report.peak_true_force_n = std::max(report.peak_true_force_n, g.force_n);
    if (record.ft_valid) report.peak_force_n = std::max(report.peak_force_n, record.force_n);
    if (!std::isnan(report.trigger_s)) {
      if (record.capacitive_valid) {
        report.min_distance_m = std::isnan(report.min_distance_m)
                                    ? record.capacitive_m
                                    : std::min(report.min_distance_m, record.capacitive_m);
        report.max_distance_m = std::isnan(report.max_distance_m)
                                    ? record.capacitive_m
                                    : std::max(report.max_distance_m, record.capacitive_m);
      }
      if (truth)
        report.min_true_distance_m =
            std::isnan(report.min_true_distance_m) ? g.distance_m : std::min(report.min_true_distance_m, g.distance_m);
    }
    if (executor.phase() == ExecutorPhase::Done || executor.phase() == ExecutorPhase::Stopped) end_tick = k;
  }
  report.success = executor.phase() == ExecutorPhase::Done;
  report.status = executor.status();
  report.goals_reached = executor.goal() + (report.success ? 1 : 0);
  report.tracking_s = std::isnan(report.trigger_s) ? 0 : report.duration_s - report.trigger_s;
  report.path_m = truth ? truth->ground_truth().path_travelled_m : kNaN;
  report.retreat_m = executor.retreat_m();
  if (executor.recovery_count() > 0) report.recoveries.reserve(static_cast<std::size_t>(executor.recovery_count()));
  for (int i = 0; i < executor.recovery_count(); ++i) report.recoveries.push_back(executor.recovery(i));
  if (!truth) report.peak_true_force_n = kNaN;
  if (hardware_error) {
    hardware.error();  // as ros2_control does after a read/write Error
  } else {
    hardware.deactivate();
    hardware.cleanup();
  }
  return report;
}

}  // namespace toorad
