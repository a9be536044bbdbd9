// The plan pictures: the built-in PR2 as its primitives, any other robot as its posed collision
// geometry, at the first (faint) and the last goal of a subtask.
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include <toorad/body/subtask.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/dressing/plan.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/robot/chain_robot.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/viz/svg.hpp>
#include <toorad/viz/svg_plan.hpp>

#include "robot/robot_test_support.hpp"
#include "viz/xml_check.hpp"

using namespace toorad;
using toorad_test::count_occurrences;
using toorad_test::xml_well_formedness_error;

namespace {

/// A right-arm subtask planned by hand: two goals, two arm configurations.
SubtaskPlan hand_made_plan() {
  SubtaskPlan s;
  s.subtask = Subtask{Side::Right, SubtaskKind::WholeArm};
  s.best.a = ArmAngles<double>(1.0, 0.7, 1.4, 1.0);
  s.refined.config = RobotBasePose<double>(0.9, -0.4, 2.6, 0.2);
  s.refined.score.manipulability = 0.3;
  ChainConfig<double> q(7);
  q << -0.6, 0.3, -1.2, -1.1, 0.4, -0.9, 0.2;
  s.joint_path = {q, q};
  s.joint_path[1][0] += 0.3;
  for (int g = 0; g < 2; ++g) {
    Iso3<double> X = Iso3<double>::Identity();
    X.translation() = Vec<double, 3>(0.5, -0.3 + 0.1 * g, 0.9);
    s.tool_goals.push_back(X);
    s.gripper_goals.push_back(RobotGoal<double>{X, false});
  }
  return s;
}

}  // namespace

TEST_CASE("viz: plan pictures draw any robot's posed geometry", "[viz]") {
  PlannerProblem p;
  p.wheelchair.emplace();
  const SubtaskPlan s = hand_made_plan();

  // The built-in PR2: its primitives, the caption's spine.
  const std::string builtin = render_svg(subtask_plan_scene(p, s));
  REQUIRE(xml_well_formedness_error(builtin).empty());
  CHECK(builtin.find("PR2 base at (0.90 m, -0.40 m) facing 149°, spine 0.200 m") != std::string::npos);
  CHECK(count_occurrences(builtin, "data-part=\"robot_right_all_") == 0);

  // The same robot as a ChainRobot: every shape at both goals, the last one labelled.
  p.chain_robot = std::make_shared<const ChainRobot>(test::pr2_as_chain_robot(p.robot));
  const SvgScene scene = subtask_plan_scene(p, s);
  const int shapes = p.chain_robot->collision().size();
  int first = 0, last = 0;
  for (const auto& shape : scene.shapes()) {
    first += shape.name.rfind("robot_right_all_first_", 0) == 0;
    last += shape.name.rfind("robot_right_all_last_", 0) == 0;
  }
  CHECK(first == shapes);
  CHECK(last == shapes);
  const std::string svg = render_svg(scene);
  REQUIRE(xml_well_formedness_error(svg).empty());
  CHECK(svg.find("pr2 base at (0.90 m, -0.40 m) facing 149°, lift 0.200 m; reaches 2 of 2 goals") != std::string::npos);
  CHECK(count_occurrences(svg, ">pr2</text>") >= 1);

  // On a fixed mount the caption says so.
  RobotMounting fixed;
  fixed.type = RobotMount::Fixed;
  p.chain_robot = std::make_shared<const ChainRobot>(test::pr2_as_chain_robot(p.robot, fixed));
  CHECK(render_svg(subtask_plan_scene(p, s)).find("pr2 on its fixed mount") != std::string::npos);
}
