#pragma once
/// @file
/// The executor's files: fault plans (JSON) read for the mock PR2, and the execution report (JSON)
/// and per-tick trace (CSV) written after a run.
///
/// Fault file, format 1:
/// ```
/// { "toorad_faults": 1,
///   "faults": [ {"kind": "ft_spike", "start_s": 4.0, "end_s": 4.2, "magnitude": 30}, ... ] }
/// ```
/// `kind` is a FaultKind name (capacitive_dropout, capacitive_noise, capacitive_bias,
/// capacitive_stuck, ft_spike, ft_dropout, ft_saturation, missed_ticks, jitter, emergency_stop,
/// communication_failure); `end_s` may be omitted (the fault lasts), `magnitude` too (0).
///
/// Report, format 1: `{"toorad_execution": 1, "plan_profile", "motion", "seed", "success",
/// "stop_reason", "duration_s", "peak_force_n", "max_consecutive_ticks_over_limit",
/// "min_distance_m", "max_distance_m", "subtasks": [{"name", the same fields, "trigger_s",
/// "tracking_s", "goals_reached", "goal_count", "ticks", "path_m", "peak_true_force_n",
/// "min_true_distance_m", "retreat_m", "recoveries"}]}` — distances are the capacitive readings
/// while tracking (null if none); the force counts are the mock's ground truth (distances to the
/// nearest surface of the person or wheelchair); retreat_m is how far the gripper backed away after
/// its stop; recoveries lists the executor's attempts to get past an IK failure, in order, each
/// `{"t_s", "goal", "recovered_by" (ik_solution, replan or none), "joint_change_rad",
/// "replanned_goals"}` (control/executor.hpp). With the cloth in the loop, each subtask also has `"cloth":
/// {"outcome" (success, caught, missed), "passed_hand", "encircled_at_hand", "reached_goal",
/// "stalled", "touched_arm", "final_rim_progress_m", "max_extra_lag_m", "final_extra_lag_m",
/// "peak_tool_force_n", "force_cost"}` (the sleeve trials' signals, cloth/sleeve_outcome.hpp), and
/// the run `"arms"` and `"arms_dressed"`. The trace's phase is "retreating" on the ticks of a
/// retreat and "reconfiguring" on those of a recovery; its cloth_force_n and rim_progress_m are
/// empty without the cloth.

#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "toorad/body/subtask.hpp"
#include "toorad/cloth/sleeve_outcome.hpp"
#include "toorad/control/dressing_run.hpp"
#include "toorad/control/fault_plan.hpp"
#include "toorad/control/plan_execution.hpp"
#include "toorad/core/check.hpp"
#include "toorad/io/json_reader.hpp"

namespace toorad {

/// Reads a fault file (see the file comment; a key it does not list is refused); `document` names
/// the text in messages (the file's path).
/// @throws InvalidArgument "<document>: <JSON path>: <what is wrong>".
inline FaultPlan parse_fault_plan(const std::string& text, const std::string& document = "faults") {
  const nlohmann::json json = detail::parse_json_text(text, document);
  const detail::JsonReader root(json, document);
  root.expect_object({"toorad_faults", "faults"});
  if (root.at("toorad_faults").number() != 1) root.at("toorad_faults").fail("only format 1 is known");
  const detail::JsonReader list = root.at("faults");
  const std::size_t n = list.array(0, FaultPlan::kCapacity);
  FaultPlan plan;
  for (std::size_t i = 0; i < n; ++i) {
    const detail::JsonReader item = list.element(i);
    item.expect_object({"kind", "start_s", "end_s", "magnitude"});
    Fault f;
    const std::string kind = item.at("kind").string();
    try {
      f.kind = parse_fault_kind(kind);
    } catch (const InvalidArgument& e) {
      item.at("kind").fail(e.what());
    }
    f.start_s = item.at("start_s").number();
    if (item.has("end_s")) f.end_s = item.at("end_s").number();
    if (item.has("magnitude")) f.magnitude = item.at("magnitude").number();
    try {
      plan.add(f);
    } catch (const InvalidArgument& e) {
      item.fail(e.what());
    }
  }
  return plan;
}

/// Reads a fault file from disk (see parse_fault_plan; at most 1 MiB, far beyond 32 faults);
/// messages name the file.
inline FaultPlan load_fault_plan(const std::string& path) {
  return parse_fault_plan(detail::read_text_file(path, "faults", std::size_t(1) << 20), path);
}

/// What the report records besides the runs.
struct ExecutionInfo {
  std::string plan_profile;  ///< the plan's profile name
  std::string motion;        ///< the person's motion
  std::uint64_t seed = 0;
};

namespace detail {
inline nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

/// A sleeve verdict's signals (see the file comment).
inline nlohmann::ordered_json sleeve_verdict_json(const SleeveVerdict<double>& v) {
  return nlohmann::ordered_json{{"outcome", to_string(v.outcome)},
                                {"passed_hand", v.passed_hand},
                                {"encircled_at_hand", v.encircled_at_hand},
                                {"reached_goal", v.reached_goal},
                                {"stalled", v.stalled},
                                {"touched_arm", v.touched_arm},
                                {"final_rim_progress_m", v.final_rim_progress},
                                {"max_extra_lag_m", v.max_extra_lag},
                                {"final_extra_lag_m", v.final_extra_lag},
                                {"peak_tool_force_n", v.peak_tool_force},
                                {"force_cost", v.force_cost}};
}
}  // namespace detail

/// The report's JSON (see the file comment): `report` as it is, with `info`; a run without
/// subtasks has the stop reason "no_subtasks".
/// Allocation: the document. Complexity: O(subtasks).
inline nlohmann::ordered_json write_execution_report(const ExecutionResult& report, const ExecutionInfo& info) {
  using nlohmann::ordered_json;
  ordered_json subtasks = ordered_json::array();
  for (const ExecutedSubtask& run : report.subtasks) {
    const SubtaskResult& r = run.report;
    ordered_json recoveries = ordered_json::array();
    for (const ExecutorRecovery& a : r.recoveries)
      recoveries.push_back(ordered_json{{"t_s", a.t_s},
                                        {"goal", a.goal},
                                        {"recovered_by", to_string(a.by)},
                                        {"joint_change_rad", a.joint_change_rad},
                                        {"replanned_goals", a.replanned_goals}});
    subtasks.push_back(ordered_json{{"name", to_string(run.subtask)},
                                    {"success", r.success},
                                    {"stop_reason", to_string(r.status)},
                                    {"duration_s", r.duration_s},
                                    {"trigger_s", detail::number_or_null(r.trigger_s)},
                                    {"tracking_s", r.tracking_s},
                                    {"peak_force_n", r.peak_force_n},
                                    {"peak_true_force_n", detail::number_or_null(r.peak_true_force_n)},
                                    {"max_consecutive_ticks_over_limit", r.max_consecutive_ticks_over_limit},
                                    {"min_distance_m", detail::number_or_null(r.min_distance_m)},
                                    {"max_distance_m", detail::number_or_null(r.max_distance_m)},
                                    {"min_true_distance_m", detail::number_or_null(r.min_true_distance_m)},
                                    {"goals_reached", r.goals_reached},
                                    {"goal_count", r.goal_count},
                                    {"ticks", r.ticks},
                                    {"path_m", detail::number_or_null(r.path_m)},
                                    {"retreat_m", r.retreat_m},
                                    {"recoveries", recoveries}});
    if (run.cloth) subtasks.back()["cloth"] = detail::sleeve_verdict_json(run.cloth->verdict);
  }
  ordered_json j;
  j["toorad_execution"] = 1;
  j["plan_profile"] = info.plan_profile;
  j["motion"] = info.motion;
  j["seed"] = info.seed;
  j["success"] = report.success;
  j["stop_reason"] = report.subtasks.empty() ? "no_subtasks" : to_string(report.status);
  j["duration_s"] = report.duration_s;
  j["peak_force_n"] = report.peak_force_n;
  j["max_consecutive_ticks_over_limit"] = report.max_consecutive_ticks_over_limit;
  j["min_distance_m"] = detail::number_or_null(report.min_distance_m);
  j["max_distance_m"] = detail::number_or_null(report.max_distance_m);
  if (report.arms_dressed) {
    j["arms"] = report.arms;
    j["arms_dressed"] = *report.arms_dressed;
  }
  j["subtasks"] = subtasks;
  return j;
}

/// The CSV header of write_trace_csv.
inline constexpr const char* kTraceCsvHeader =
    "subtask,t_s,phase,goal,stop_reason,stale,capacitive_valid,capacitive_m,ft_valid,force_n,true_distance_m,"
    "true_force_n,command_rad_s,x_m,y_m,z_m,cloth_force_n,rim_progress_m,nearest_part";

/// Appends a subtask's trace as CSV rows (NaN readings as empty fields).
/// Allocation: the stream's. Complexity: O(ticks).
inline void write_trace_csv(std::ostream& out, const Subtask& subtask, const std::vector<TickRecord>& trace) {
  auto number = [&out](double v) {
    if (std::isfinite(v)) out << v;
  };
  out << std::setprecision(9);
  for (const TickRecord& r : trace) {
    out << to_string(subtask) << ',' << r.t_s << ',' << (r.retreating ? "retreating" : to_string(r.phase)) << ','
        << r.goal << ',' << to_string(r.status) << ',' << (r.stale ? 1 : 0) << ',' << (r.capacitive_valid ? 1 : 0)
        << ',';
    number(r.capacitive_m);
    out << ',' << (r.ft_valid ? 1 : 0) << ',';
    number(r.force_n);
    out << ',' << r.true_distance_m << ',' << r.true_force_n << ',' << r.command_norm << ',' << r.p_WS.x() << ','
        << r.p_WS.y() << ',' << r.p_WS.z() << ',';
    number(r.cloth_force_n);
    out << ',';
    number(r.rim_progress_m);
    out << ',' << r.nearest << '\n';
  }
}

}  // namespace toorad
