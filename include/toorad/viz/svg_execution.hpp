#pragma once
/// @file
/// An SVG plot of executed subtasks over time: per subtask, the capacitive distance (reading and
/// ground truth, with the 5 cm target) and the force on the tool (reading and ground truth, with the
/// force limit), the trigger, each recovery from an IK failure (with what recovered) and the end
/// marked.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "toorad/body/subtask.hpp"
#include "toorad/control/dressing_run.hpp"
#include "toorad/control/executor.hpp"
#include "toorad/core/check.hpp"
#include "toorad/viz/svg.hpp"

namespace toorad {

/// One subtask's trace to plot.
struct ExecutionPlotRow {
  Subtask subtask;
  const std::vector<TickRecord>* trace = nullptr;
  SubtaskResult report;
};

/// What the plot draws against.
struct ExecutionPlotOptions {
  double distance_target_m = 0.05;
  double force_limit_n = 15;
  double distance_max_m = 0.12;  ///< top of the distance axis
  double force_max_n = 20;       ///< top of the force axis (larger values are clipped to it)
};

namespace detail {
inline void execution_panel(SvgWriter& w, double x0, double y0, double width, double height, double t_max, double v_max,
                            const char* title, const std::vector<TickRecord>& trace,
                            double (*reading)(const TickRecord&), double (*truth)(const TickRecord&), double line,
                            const char* unit, double unit_scale, const SubtaskResult& report) {
  auto X = [&](double t) { return x0 + width * t / t_max; };
  auto Y = [&](double v) { return y0 + height * (1 - std::clamp(v, 0.0, v_max) / v_max); };
  w.raw("<rect")
      .attr("x", x0)
      .attr("y", y0)
      .attr("width", width)
      .attr("height", height)
      .attr("fill", "#fafafa")
      .attr("stroke", "#999")
      .raw("/>\n");
  w.raw("<text").attr("x", x0).attr("y", y0 - 4).attr("font-size", 11.0).raw(">").text(title).raw("</text>\n");
  for (int k = 0; k <= 4; ++k) {
    const double v = v_max * k / 4;
    w.raw("<text").attr("x", x0 - 4).attr("y", Y(v) + 3).attr("font-size", 9.0).attr("text-anchor", "end").raw(">");
    w.num(v * unit_scale).raw(" ").text(unit).raw("</text>\n");
  }
  w.raw("<text")
      .attr("x", x0 + width)
      .attr("y", y0 + height + 12)
      .attr("font-size", 9.0)
      .attr("text-anchor", "end")
      .raw(">");
  w.num(t_max).raw(" s</text>\n");
  w.raw("<line")
      .attr("x1", x0)
      .attr("y1", Y(line))
      .attr("x2", x0 + width)
      .attr("y2", Y(line))
      .attr("stroke", "#555")
      .attr("stroke-dasharray", "4 3")
      .raw("/>\n");
  // A vertical line across the panel at time t (dashed if `dash` is given).
  auto marker = [&](double t, const char* colour, const char* dash) {
    SvgWriter& out = w.raw("<line").attr("x1", X(t)).attr("y1", y0).attr("x2", X(t)).attr("y2", y0 + height);
    out.attr("stroke", colour);
    if (dash != nullptr) out.attr("stroke-dasharray", dash);
    out.raw("/>\n");
  };
  if (std::isfinite(report.trigger_s)) marker(report.trigger_s, "#2a7", "2 2");
  for (const ExecutorRecovery& a : report.recoveries) {
    if (a.by == RecoveryKind::None) continue;
    marker(a.t_s, "#e80", "3 2");
    w.raw("<text").attr("x", X(a.t_s) + 2).attr("y", y0 + 10).attr("font-size", 8.0).attr("fill", "#b60").raw(">");
    w.text(to_string(a.by)).raw("</text>\n");
  }
  marker(report.duration_s, report.success ? "#2a7" : "#c33", nullptr);
  // Polylines, broken where a value is missing (an invalid reading).
  auto series = [&](double (*value)(const TickRecord&), const char* colour, double stroke_width) {
    bool open = false;
    for (const TickRecord& r : trace) {
      const double v = value(r);
      if (!std::isfinite(v)) {
        if (open) w.raw("\"/>\n");
        open = false;
        continue;
      }
      if (!open) {
        w.raw("<polyline")
            .attr("fill", "none")
            .attr("stroke", colour)
            .attr("stroke-width", stroke_width)
            .raw(" points=\"");
        open = true;
      } else {
        w.raw(" ");
      }
      w.point(Vec<double, 2>(X(r.t_s), Y(v)));
    }
    if (open) w.raw("\"/>\n");
  };
  series(truth, "#999", 1.0);
  series(reading, "#1f5fbf", 1.2);
}
}  // namespace detail

/// The plot (see the file comment): one row per subtask, distance left, force right.
/// @throws InvalidArgument if a row has no trace.
/// Allocation: the text. Complexity: O(ticks).
inline std::string execution_plot_svg(const std::vector<ExecutionPlotRow>& rows,
                                      const ExecutionPlotOptions& options = {}) {
  constexpr double kWidth = 960, kRow = 190, kPanelW = 400, kPanelH = 140, kLeft = 60, kGap = 80, kTop = 40;
  detail::SvgWriter w;
  w.raw("<svg xmlns=\"http://www.w3.org/2000/svg\"")
      .attr("width", kWidth)
      .attr("height", kTop + kRow * static_cast<double>(rows.size()) + 20)
      .attr("font-family", "sans-serif")
      .raw(">\n");
  w.raw("<text")
      .attr("x", kLeft)
      .attr("y", 18.0)
      .attr("font-size", 13.0)
      .raw(
          ">Mock PR2 run. Blue: reading, grey: ground truth; dashed: target, limit; green: trigger, end; orange: "
          "IK recovery</text>\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ExecutionPlotRow& row = rows[i];
    TOORAD_CHECK(row.trace != nullptr, "execution_plot_svg: row ", i, " has no trace");
    double t_max = 1;
    for (const TickRecord& r : *row.trace) t_max = std::max(t_max, r.t_s);
    t_max = std::ceil(t_max);
    const double y0 = kTop + kRow * static_cast<double>(i) + 20;
    const std::string title = to_string(row.subtask) + ": " + (row.report.success ? "success" : "stopped") + " (" +
                              to_string(row.report.status) + ")";
    detail::execution_panel(
        w, kLeft, y0, kPanelW, kPanelH, t_max, options.distance_max_m, (title + " — distance").c_str(), *row.trace,
        [](const TickRecord& r) { return r.capacitive_m; }, [](const TickRecord& r) { return r.true_distance_m; },
        options.distance_target_m, "cm", 100, row.report);
    detail::execution_panel(
        w, kLeft + kPanelW + kGap, y0, kPanelW, kPanelH, t_max, options.force_max_n, "force", *row.trace,
        [](const TickRecord& r) { return r.force_n; }, [](const TickRecord& r) { return r.true_force_n; },
        options.force_limit_n, "N", 1, row.report);
  }
  w.raw("</svg>\n");
  return w.str();
}

}  // namespace toorad
