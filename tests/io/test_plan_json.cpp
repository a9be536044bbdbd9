#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <toorad/body/human_model.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/dressing/executable_plan.hpp>
#include <toorad/dressing/planner.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/io/plan_json.hpp>
#include <toorad/io/profile_json.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

namespace {

// One small plan of the left arm (the planner's tiny budget), shared by the cases below.
const Plan& small_plan() {
  static const Plan plan = [] {
    PlannerProblem p = planner_problem(default_profile());
    p.sequences = {{{Side::Left, SubtaskKind::WholeArm}}};
    PlannerOptions b = PlannerOptions::fast();
    b.grid_step = 10 * toorad::kPi / 180;
    b.seeds.k = 1;
    return plan_dressing(p, b);
  }();
  return plan;
}

}  // namespace

TEST_CASE("io: plan.json reads back what was planned", "[io]") {
  const Plan& plan = small_plan();
  INFO(plan.sequences[0].reason);
  REQUIRE(plan.feasible());
  const std::string text = write_plan(plan, {"50th-percentile", "0123456789abcdef", {}}).dump(2);
  const ExecutablePlan f = parse_plan(text);
  CHECK(f.profile == "50th-percentile");
  CHECK(f.budget == "fast");
  CHECK(f.feasible);
  REQUIRE(f.sequence.size() == 1);
  CHECK(f.sequence[0] == Subtask{Side::Left, SubtaskKind::WholeArm});
  REQUIRE(f.subtasks.size() == 1);
  const SubtaskPlan& s = plan.subtasks[0];
  const ExecutableSubtask& t = f.subtasks[0];
  CHECK((t.a.coeffs() - s.best.a.coeffs()).norm() < 1e-15);
  CHECK((t.robot.coeffs() - s.refined.config.coeffs()).norm() < 1e-15);
  REQUIRE(t.gripper_W.size() == s.gripper_goals.size());
  for (std::size_t g = 0; g < t.gripper_W.size(); ++g) {
    CHECK((t.gripper_W[g].translation() - s.gripper_goals[g].X_WG.translation()).norm() < 1e-12);
    CHECK((t.gripper_W[g].linear() - s.gripper_goals[g].X_WG.linear()).norm() < 1e-12);
  }
  REQUIRE(t.joint_path.size() == s.joint_path.size());
  CHECK(t.joint_path.size() == t.gripper_W.size());
  CHECK((t.joint_path.back() - s.joint_path.back()).norm() < 1e-15);
  CHECK(t.r_reach == 1);
  const nlohmann::json j = nlohmann::json::parse(text);
  CHECK(j["subtasks"][0]["arm_angles_deg"].size() == 4);
  CHECK(j["subtasks"][0]["robot"].contains("spine_m"));
  CHECK(j["candidates"].size() == 1);
}

TEST_CASE("io: plan.json validation names the field", "[io]") {
  const nlohmann::ordered_json good = write_plan(small_plan(), {"p", "0123456789abcdef", {}});
  auto message = [](const nlohmann::ordered_json& j) {
    return invalid_argument_message([&] { parse_plan(j.dump()); });
  };
  nlohmann::ordered_json j = good;
  j["subtasks"][0].erase("robot");
  CHECK(message(j).find("plan: subtasks[0].robot: missing") != std::string::npos);
  j = good;
  j["subtasks"][0]["goals"][1]["gripper_W"]["q_wxyz"] = {1, 1, 0, 0};
  CHECK(message(j).find("plan: subtasks[0].goals[1].gripper_W.q_wxyz: is not a unit quaternion") != std::string::npos);
  j = good;
  j["toorad_plan"] = 2;
  CHECK(message(j).find("plan: toorad_plan: only format 1 is known") != std::string::npos);
  j = good;
  j["subtasks"][0]["joint_path"][0] = {1, 2, 3};
  CHECK(message(j).find("plan: subtasks[0].joint_path[0]: has 3 elements, expected 7 to 7") != std::string::npos);
  j = good;
  j["sequence"][0] = "left_elbow";
  CHECK(message(j).find("plan: sequence[0]: 'left_elbow' is not a subtask") != std::string::npos);
  CHECK(invalid_argument_message([] { parse_plan("{"); }).find("plan: not valid JSON") != std::string::npos);
  // A key the format does not have is refused where it is, at every level the reader walks (a
  // misspelt field would otherwise be ignored and the value meant for it lost).
  j = good;
  j["seconds_total"] = 1;
  CHECK(message(j).find("plan: seconds_total: unknown key") != std::string::npos);
  j = good;
  j["subtasks"][0]["arm_angle_rad"] = {0, 0, 0, 0};
  CHECK(message(j).find("plan: subtasks[0].arm_angle_rad: unknown key") != std::string::npos);
  j = good;
  j["subtasks"][0]["robot"]["z_m"] = 0.1;
  CHECK(message(j).find("plan: subtasks[0].robot.z_m: unknown key") != std::string::npos);
  j = good;
  j["subtasks"][0]["goals"][0]["gripper"] = j["subtasks"][0]["goals"][0]["gripper_W"];
  CHECK(message(j).find("plan: subtasks[0].goals[0].gripper: unknown key") != std::string::npos);
  j = good;
  j["subtasks"][0]["goals"][2]["gripper_W"]["q_xyzw"] = {0, 0, 0, 1};
  CHECK(message(j).find("plan: subtasks[0].goals[2].gripper_W.q_xyzw: unknown key") != std::string::npos);
  // An informational array is bounded by what it describes (one JLWKI value per joint vector).
  j = good;
  j["subtasks"][0]["jlwki"].push_back(0.5);
  CHECK(message(j).find("plan: subtasks[0].jlwki: has ") != std::string::npos);
  // The fields that repeat a subtask's name agree with it.
  j = good;
  j["subtasks"][0]["arm"] = j["subtasks"][0]["arm"] == "left" ? "right" : "left";
  CHECK(message(j).find("plan: subtasks[0].arm: is '") != std::string::npos);
  j = good;
  j["subtasks"][0]["subtask"] = "forearm_and_more";
  CHECK(message(j).find("plan: subtasks[0].subtask: is 'forearm_and_more' but name is") != std::string::npos);
  // The arms to dress: each once, each a side; without the record, none (the profile's).
  j = good;
  j["dress"] = {"left", "left"};
  CHECK(message(j).find("plan: dress[1]: lists the left arm twice") != std::string::npos);
  j = good;
  j["dress"] = {"middle"};
  CHECK(message(j).find("plan: dress[0]: 'middle' is not a side") != std::string::npos);
  j = good;
  j["dress"] = {"right"};
  CHECK(parse_plan(j.dump()).dress == std::vector<Side>{Side::Right});
  j.erase("dress");
  CHECK(parse_plan(j.dump()).dress.empty());
}

TEST_CASE("io: plan.json records the garment it was made for", "[io]") {
  const nlohmann::ordered_json builtin = write_plan(small_plan(), {"p", "0123456789abcdef", {}});
  CHECK(builtin["garment"]["name"] == "hospital-gown");
  CHECK(builtin["garment"]["file_hash"].is_null());
  CHECK(parse_plan(builtin.dump()).garment.builtin_gown());
  nlohmann::ordered_json old = builtin;  // a plan from before garments were data: the gown's
  old.erase("garment");
  CHECK(parse_plan(old.dump()).garment.builtin_gown());
  PlanFileInfo info{"p", "0123456789abcdef", {}};
  info.garment = {"jacket", "00000000000000ab"};
  const ExecutablePlan jacket = parse_plan(write_plan(small_plan(), info).dump());
  CHECK(jacket.garment.name == "jacket");
  CHECK(jacket.garment.file_hash == "00000000000000ab");
  nlohmann::ordered_json bad = builtin;
  bad["garment"]["colour"] = "red";
  CHECK(invalid_argument_message([&] { parse_plan(bad.dump(), "plan.json"); }) ==
        "plan.json: garment.colour: unknown key");
}

TEST_CASE("io: plan.json records the robot it was made for", "[io]") {
  const nlohmann::ordered_json builtin = write_plan(small_plan(), {"p", "0123456789abcdef", {}});
  CHECK(builtin["robot"]["name"] == "pr2");
  CHECK(builtin["robot"]["file_hash"].is_null());
  CHECK(builtin["robot"]["mount"]["type"] == "mobile");
  CHECK(builtin["robot"]["joints"].size() == 7);
  CHECK(builtin["robot"]["joints"][0] == "r_shoulder_pan_joint");
  // base_W is base_footprint for the PR2.
  const RobotBasePose<double> c = small_plan().subtasks[0].refined.config;
  const std::vector<double> p_m = builtin["subtasks"][0]["base_W"]["p_m"];
  CHECK(p_m[0] == c[0]);
  CHECK(p_m[1] == c[1]);
  CHECK(p_m[2] == 0);
  const ExecutablePlan read = parse_plan(builtin.dump());
  CHECK(read.robot.builtin_pr2());
  CHECK(read.robot.joints == PlanRobot::builtin_pr2_joints());
  // A plan written before plans named their robot is the built-in PR2's.
  nlohmann::ordered_json old = builtin;
  old.erase("robot");
  for (auto& s : old["subtasks"]) s.erase("base_W");
  CHECK(parse_plan(old.dump()).robot.builtin_pr2());

  // Another robot: its name, hash, mount and joints; joint vectors of its joint count.
  PlanRobot six;
  six.name = "six-joint";
  six.file_hash = "00000000000000ff";
  six.mount.type = RobotMount::Fixed;
  six.mount.X_WB.translation() = Vec<double, 3>(0.25, -0.34, 0.6);
  six.joints = {"j1", "j2", "j3", "j4", "j5", "j6"};
  nlohmann::ordered_json j = write_plan(small_plan(), {"p", "0123456789abcdef", six});
  CHECK(j["robot"]["mount"]["pose"]["p_m"][2] == 0.6);
  CHECK(j["subtasks"][0]["base_W"]["p_m"][0] == 0.25);  // a fixed robot's base is its mount
  for (auto& s : j["subtasks"])
    for (auto& q : s["joint_path"]) q.erase(q.size() - 1);
  const ExecutablePlan other = parse_plan(j.dump());
  CHECK_FALSE(other.robot.builtin_pr2());
  CHECK(other.robot.name == "six-joint");
  CHECK(other.robot.mount.type == RobotMount::Fixed);
  CHECK(other.robot.mount.X_WB.translation().isApprox(Vec<double, 3>(0.25, -0.34, 0.6)));
  REQUIRE_FALSE(other.subtasks.empty());
  CHECK(other.subtasks[0].joint_path[0].size() == 6);

  auto message = [](const nlohmann::ordered_json& bad) {
    return invalid_argument_message([&] { parse_plan(bad.dump()); });
  };
  nlohmann::ordered_json bad = j;
  bad["subtasks"][0]["joint_path"][0].push_back(0.0);
  CHECK(message(bad).find("plan: subtasks[0].joint_path[0]: has 7 elements, expected 6 to 6") != std::string::npos);
  bad = builtin;
  bad["robot"]["joints"][6] = "r_gripper_joint";
  CHECK(message(bad).find("plan: robot.joints: are not the built-in PR2's right-arm joints") != std::string::npos);
  bad = j;
  bad["robot"]["mount"]["type"] = "ceiling";
  CHECK(message(bad).find("plan: robot.mount.type: 'ceiling': must be mobile, stand or fixed") != std::string::npos);
  bad = j;
  bad["robot"]["joints"] = {"a", "b"};
  CHECK(message(bad).find("plan: robot.joints: has 2 elements") != std::string::npos);
  bad = j;
  bad["robot"]["file_hash"] = "";
  CHECK(message(bad).find("plan: robot.file_hash: must not be empty") != std::string::npos);
}
