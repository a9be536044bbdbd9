#include <catch2/catch.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include <toorad/body/human_model.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/core/types.hpp>
#include <toorad/viz/svg_execution.hpp>

#include "support/invalid_argument.hpp"
#include "viz/xml_check.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

TEST_CASE("viz: the execution plot is well-formed SVG with a line per series", "[viz]") {
  std::vector<TickRecord> trace(40);
  for (std::size_t k = 0; k < trace.size(); ++k) {
    TickRecord& r = trace[k];
    r.t_s = 0.05 * static_cast<double>(k);
    r.capacitive_valid = k < 10 || k >= 20;  // a dropout breaks the reading's line
    r.capacitive_m = r.capacitive_valid ? 0.05 : kNaN;
    r.ft_valid = true;
    r.force_n = 1.0;
    r.true_distance_m = 0.05;
    r.true_force_n = 1.0;
  }
  SubtaskResult report;
  report.success = false;
  report.status = ExecutorStatus::ForceLimit;
  report.duration_s = 1.95;
  report.trigger_s = 0.5;
  const std::string svg = execution_plot_svg({{{Side::Left, SubtaskKind::Forearm}, &trace, report}});
  CHECK(toorad_test::xml_well_formedness_error(svg).empty());
  CHECK(svg.find("left_forearm: stopped (force_limit)") != std::string::npos);
  std::size_t polylines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  CHECK(polylines == 5);  // true distance, the reading in two pieces, true and read force
  CHECK(svg.find("ik_solution") == std::string::npos);
  // A recovery is marked in both panels, with what recovered; an attempt that found nothing is not.
  report.recoveries = {{0.8, 3, RecoveryKind::IkSolution, 0.6, 0}, {1.2, 5, RecoveryKind::None, 0, 0}};
  const std::string marked = execution_plot_svg({{{Side::Left, SubtaskKind::Forearm}, &trace, report}});
  CHECK(toorad_test::xml_well_formedness_error(marked).empty());
  std::size_t labels = 0;
  for (std::size_t at = marked.find(">ik_solution<"); at != std::string::npos;
       at = marked.find(">ik_solution<", at + 1))
    ++labels;
  CHECK(labels == 2);
  CHECK(marked.find(">none<") == std::string::npos);
  CHECK(invalid_argument_message([] {
          execution_plot_svg({{{Side::Left, SubtaskKind::Forearm}, nullptr, {}}});
        }).find("row 0 has no trace") != std::string::npos);
}
