#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <string>

#include <toorad/body/profile.hpp>
#include <toorad/control/plan_validation.hpp>
#include <toorad/control/pr2_arm.hpp>
#include <toorad/io/json_reader.hpp>
#include <toorad/io/plan_json.hpp>
#include <toorad/io/profile_json.hpp>

using namespace toorad;

namespace {
const char* const kProfiles[] = {"50th-percentile",          "limited-shoulder", "long-arms",       "one-arm-assist",
                                 "right-forearm-amputation", "short-arms",       "holds-sleeve-out"};

nlohmann::json golden_json(const std::string& profile) {
  const std::string path = std::string(TOORAD_TEST_DATA_DIR) + "/golden/plan-" + profile + "-fast.json";
  return nlohmann::json::parse(detail::read_text_file(path, "plan"));
}
Profile shipped_profile(const std::string& name) {
  return load_profile(std::string(TOORAD_EXAMPLES_DATA_DIR) + "/profiles/" + name + ".json");
}
// The message validate_executable_plan throws for the plan `j` and profile ("" if it passes).
std::string check(const nlohmann::json& j, const Profile& profile) {
  const ExecutablePlan plan = parse_plan(j.dump(), "edited.json");
  try {
    validate_executable_plan(plan, profile, Pr2Arm(), "edited.json");
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("control: every shipped profile's plan passes its own checks", "[control]") {
  for (const char* name : kProfiles) {
    CAPTURE(name);
    const std::string message = check(golden_json(name), shipped_profile(name));
    INFO(message);
    CHECK(message.empty());
  }
}

TEST_CASE("control: a hand-edited plan is refused before the robot moves", "[control]") {
  const Profile profile = shipped_profile("50th-percentile");
  const nlohmann::json good = golden_json("50th-percentile");
  auto refused = [&](const nlohmann::json& j, const std::string& expected) {
    const std::string message = check(j, profile);
    INFO(message);
    CHECK(message.find("edited.json: ") == 0);
    CHECK(message.find(expected) != std::string::npos);
  };
  SECTION("a joint far outside its limits") {
    nlohmann::json j = good;
    j["subtasks"][1]["joint_path"][5] = {1e300, 1e300, 1e300, 1e300, 1e300, 1e300, 1e300};
    refused(j, "subtasks[1].joint_path[5][0]: 1e+300 is outside r_shoulder_pan_joint's limits");
  }
  SECTION("a joint just outside its limits, in the second subtask (found before the first runs)") {
    nlohmann::json j = good;
    j["subtasks"][1]["joint_path"][0][1] = 1.45;  // r_shoulder_lift_joint: [-0.5236, 1.3963]
    refused(j, "subtasks[1].joint_path[0][1]: 1.45 is outside r_shoulder_lift_joint's limits");
  }
  SECTION("the arms to dress edited: the sequence dresses another arm") {
    nlohmann::json j = good;
    j["dress"] = {"right"};
    refused(j, "sequence: ");
  }
  SECTION("a plan without the arms to dress is the profile's, and must dress them both") {
    nlohmann::json j = good;
    j.erase("dress");
    CHECK(check(j, profile).empty());
    j["sequence"] = {"right_all"};
    j["subtasks"].erase(0);
    refused(j, "sequence: must dress the left arm exactly once");
  }
  SECTION("the base turned: the joints no longer reach the goals") {
    nlohmann::json j = good;
    j["subtasks"][0]["robot"]["theta_rad"] = j["subtasks"][0]["robot"]["theta_rad"].get<double>() + 1;
    refused(j, "subtasks[0].joint_path[0]: from the plan's base pose its tool link is");
  }
  SECTION("a goal moved by a millimetre") {
    nlohmann::json j = good;
    j["subtasks"][0]["goals"][3]["gripper_W"]["p_m"][2] =
        j["subtasks"][0]["goals"][3]["gripper_W"]["p_m"][2].get<double>() + 1e-3;
    refused(j, "subtasks[0].joint_path[3]: from the plan's base pose its tool link is 1");
  }
  SECTION("the spine above its travel") {
    nlohmann::json j = good;
    j["subtasks"][0]["robot"]["spine_m"] = 0.5;
    refused(j, "subtasks[0].robot.spine_m: 0.5 is outside torso_lift_joint's range");
  }
  SECTION("arm angles outside the range of motion") {
    nlohmann::json j = good;
    j["subtasks"][0]["arm_angles_rad"][3] = 2.6;  // elbow flexion 149°: the box ends at 135°
    refused(j, "subtasks[0].arm_angles_rad: (");
    refused(j, "outside the left arm's range of motion (box");
  }
  SECTION("arm angles changed within the range: the goals are another pose's path") {
    nlohmann::json j = good;
    j["subtasks"][0]["arm_angles_rad"][0] = j["subtasks"][0]["arm_angles_rad"][0].get<double>() - 0.01;
    refused(j, "subtasks[0].goals[0].gripper_W: the sleeve is");
  }
  SECTION("the two arms' subtasks swapped: a right subtask holding a left path") {
    nlohmann::json j = good;
    j["sequence"] = {"right_all", "left_all"};
    j["subtasks"][0]["name"] = "right_all";  // renamed consistently (the reader checks arm against name)
    j["subtasks"][0]["arm"] = "right";
    j["subtasks"][1]["name"] = "left_all";
    j["subtasks"][1]["arm"] = "left";
    refused(j, "subtasks[0].");
  }
  SECTION("an arm dressed twice") {
    nlohmann::json j = good;
    j["sequence"] = {"left_all", "left_all"};
    j["subtasks"][1]["name"] = "left_all";
    j["subtasks"][1]["arm"] = "left";
    refused(j, "sequence: must dress the left arm exactly once");
  }
  SECTION("a plan for two arms, executed for a person who needs one") {
    const std::string message = check(good, shipped_profile("one-arm-assist"));
    CHECK(message.find("edited.json: dress[1]: is the right arm, which profile 'one-arm-assist' leaves to the "
                       "person") == 0);
  }
}

TEST_CASE("control: plan checks refuse bad tolerances", "[control]") {
  const ExecutablePlan plan = parse_plan(golden_json("50th-percentile").dump(), "plan.json");
  PlanCheckOptions o;
  o.position_tolerance_m = -1;
  CHECK_THROWS_WITH(validate_executable_plan(plan, default_profile(), Pr2Arm(), "plan.json", o),
                    Catch::Contains("PlanCheckOptions.position_tolerance_m = -1"));
  o = {};
  o.rotation_tolerance_rad = std::nan("");
  CHECK_THROWS_WITH(validate_executable_plan(plan, default_profile(), Pr2Arm(), "plan.json", o),
                    Catch::Contains("PlanCheckOptions.rotation_tolerance_rad = nan"));
}
