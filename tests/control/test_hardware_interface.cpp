#include <catch2/catch.hpp>

#include <set>
#include <string>

#include <toorad/control/hardware_interface.hpp>
#include <toorad/core/types.hpp>
#include <toorad/robot/pr2_model.hpp>

using namespace toorad;

TEST_CASE("control: interface names are unique and follow joint/interface", "[control]") {
  std::set<std::string> names;
  for (const char* n : kStateInterfaces) names.insert(n);
  for (const char* n : kCommandInterfaces) CHECK(std::string(n).find("/velocity") != std::string::npos);
  CHECK(names.size() == kStateInterfaces.size());
  for (const std::string& n : names) CHECK(n.find('/') != std::string::npos);
  // The joints appear in the robot model's order.
  const Pr2Model<double> robot;
  for (int i = 0; i < 8; ++i) {
    const std::string joint = robot.chain().joint(i).name;
    CHECK(std::string(kStateInterfaces[static_cast<std::size_t>(i)]) == joint + "/position");
    CHECK(std::string(kStateInterfaces[static_cast<std::size_t>(8 + i)]) == joint + "/velocity");
    if (i > 0) CHECK(std::string(kCommandInterfaces[static_cast<std::size_t>(i - 1)]) == joint + "/velocity");
  }
}

TEST_CASE("control: pack_state writes every field where the name table says", "[control]") {
  State s;
  for (int i = 0; i < 8; ++i) {
    s.position[i] = 1 + i;
    s.velocity[i] = 10 + i;
  }
  s.capacitive = {0.05, true, Time{7}};
  s.ft.force = Vec<double, 3>(1, 2, 3);
  s.ft.torque = Vec<double, 3>(4, 5, 6);
  s.ft.valid = true;
  s.ft.stamp = Time{8};
  s.emergency_stop = true;
  s.sequence = 42;
  s.stamp = Time{9};
  const auto v = pack_state(s);
  auto at = [&](const std::string& name) {
    for (std::size_t i = 0; i < kStateInterfaces.size(); ++i)
      if (name == kStateInterfaces[i]) return v[i];
    FAIL("no interface " << name);
    return 0.0;
  };
  CHECK(at("r_elbow_flex_joint/position") == 5);
  CHECK(at("r_wrist_roll_joint/velocity") == 17);
  CHECK(at("gripper_capacitive/distance") == 0.05);
  CHECK(at("gripper_capacitive/valid") == 1);
  CHECK(at("ft_sensor/force.y") == 2);
  CHECK(at("ft_sensor/torque.z") == 6);
  CHECK(at("ft_sensor/saturated") == 0);
  CHECK(at("safety/emergency_stop") == 1);
  CHECK(at("state/sequence") == 42);
  CHECK(at("state/stamp_ns") == 9);
  CHECK(at("gripper_capacitive/stamp_ns") == 7);
  CHECK(at("ft_sensor/stamp_ns") == 8);
  Command c;
  c.arm_velocity << 1, 2, 3, 4, 5, 6, 7;
  CHECK(pack_command(c)[3] == 4);
}

TEST_CASE("control: durations convert seconds to the nearest nanosecond", "[control]") {
  CHECK(Duration::from_seconds(0.05).ns == 50000000);
  CHECK(Duration::from_seconds(-0.0000000014).ns == -1);
  CHECK(Time{1500000000}.seconds() == 1.5);
}
