#include <catch2/catch.hpp>

#include <cstddef>
#include <string>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/control/mock_sleeve.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/viz/svg_sleeve_state.hpp>

#include "support/invalid_argument.hpp"
#include "viz/xml_check.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

TEST_CASE("viz: the executed sleeve is drawn patch by patch over the arm in front and side views", "[viz][cloth]") {
  const PlannerProblem problem = planner_problem(default_profile());
  ArmPose<double> pose;
  arm_forward_kinematics(problem.human, pose, Side::Left, ArmAngles<double>(0.3, 0.2, 0.1, 0.9),
                         ArmPoseContent::Collision);
  const SubtaskPath<double> path = subtask_path(pose, SubtaskKind::Forearm);
  MockSleeveOptions options;
  options.trial.settle_time = 0.1;  // a short settle: the picture, not the physics, is under test
  MockSleeve sleeve(options);
  sleeve.start(pose, SubtaskKind::Forearm, path.waypoints[0]);
  const MockSleeveState state = sleeve.state();
  const Subtask subtask{Side::Left, SubtaskKind::Forearm};
  const std::string svg = executed_sleeve_svg(problem.human, subtask, sleeve.sleeve(), state);
  CHECK(toorad_test::xml_well_formedness_error(svg).empty());
  CHECK(svg.find("sleeve after left_forearm: missed") != std::string::npos);  // no frames yet: no verdict
  CHECK(svg.find("data-view=\"front\"") != std::string::npos);
  CHECK(svg.find("data-view=\"side\"") != std::string::npos);
  CHECK(svg.find("data-view=\"top\"") == std::string::npos);
  std::size_t patches = 0;
  for (std::size_t at = svg.find("data-part=\"sleeve\""); at != std::string::npos;
       at = svg.find("data-part=\"sleeve\"", at + 1))
    ++patches;
  const std::size_t around = sleeve.sleeve().armhole.size();
  const auto particles = static_cast<std::size_t>(sleeve.sleeve().mesh.positions.cols());
  CHECK(patches == 2 * (particles - around));  // one patch per quad, in each of the two views
  CHECK(svg.find("data-part=\"left_forearm\"") != std::string::npos);
  MockSleeveState cut = state;
  cut.positions.conservativeResize(3, 10);
  CHECK(invalid_argument_message([&] {
          executed_sleeve_svg(problem.human, subtask, sleeve.sleeve(), cut);
        }).find("the state has 10 particles") != std::string::npos);
}
