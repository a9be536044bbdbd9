// RobotChain: the run-time chain gives SerialChain's poses and Jacobians to the last bit, and
// refuses joints and limits that make no chain.
#include <catch2/catch.hpp>

#include <limits>
#include <string>
#include <vector>

#include <toorad/core/check.hpp>
#include <toorad/core/random.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/robot/serial_chain.hpp>

#include "robot/robot_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;

TEST_CASE("robot: a RobotChain of the PR2's joints gives SerialChain's poses and Jacobians bit for bit",
          "[robot][chain]") {
  const Pr2Model<double> model;
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  REQUIRE(chain.size() == 8);
  RobotChainData<double> data(chain);
  SerialChainData<double, 8> reference;
  ChainJacobian<double> J;
  Mat<double, 6, 8> J_reference;
  Rng rng(5);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec<double, 8> q = test::random_pr2_config(model, rng);
    forward_kinematics(chain, data, q);
    forward_kinematics(model.chain(), reference, q);
    REQUIRE(data.R_BT == reference.R_BT);
    REQUIRE(data.p_BT == reference.p_BT);
    for (int i = 0; i < 8; ++i)
      REQUIRE(data.p_BL[static_cast<std::size_t>(i)] == reference.p_BL[static_cast<std::size_t>(i)]);
    REQUIRE(tip_pose(chain, q).matrix() == data.X_BT().matrix());
    geometric_jacobian(chain, data, J);
    geometric_jacobian(model.chain(), reference, J_reference);
    REQUIRE(J == J_reference);
  }
}

TEST_CASE("robot: RobotChain limits and names", "[robot][chain]") {
  const Pr2Model<double> model(Pr2LimitSet::Soft);
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  CHECK(chain.find_joint("r_elbow_flex_joint") == 4);
  CHECK(chain.find_joint("l_elbow_flex_joint") == -1);
  const ChainLimits<double> limits = chain.limits(JointLimitSet::Hard);
  CHECK(limits.lower[4] == model.lower()[4]);
  CHECK(limits.upper[5] == std::numeric_limits<double>::infinity());
  Vec<double, 8> q = Vec<double, 8>::Zero();
  q[0] = 0.1;
  q[4] = -1;
  q[6] = -1;
  CHECK(limits.contains(q));
  q[5] = 1e6;  // a continuous joint has no limit
  CHECK(limits.contains(q));
  q[4] = 0.5;
  CHECK_FALSE(limits.contains(q));
  q[4] = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(limits.contains(q));
}

TEST_CASE("robot: RobotChain refuses what is not a chain", "[robot][chain]") {
  const Pr2Model<double> model;
  const RobotChain<double> good = test::pr2_robot_chain(model);
  auto build = [&](auto edit) {
    std::vector<ChainJoint<double>> joints;
    std::vector<RobotJointDescription<double>> descriptions;
    for (int i = 0; i < good.size(); ++i) {
      joints.push_back(good.joint(i));
      descriptions.push_back(good.description(i));
    }
    Iso3<double> tip = good.tip();
    edit(joints, descriptions, tip);
    return RobotChain<double>("pr2", "base_footprint", "r_gripper_tool_frame", joints, descriptions, tip);
  };
  using Joints = std::vector<ChainJoint<double>>;
  using Descriptions = std::vector<RobotJointDescription<double>>;
  CHECK_THROWS_WITH(build([](Joints& j, Descriptions& d, Iso3<double>&) {
                      j.clear();
                      d.clear();
                    }),
                    Catch::Contains("has no movable joint"));
  CHECK_THROWS_WITH(build([](Joints&, Descriptions& d, Iso3<double>&) { d.pop_back(); }),
                    Catch::Contains("8 joints but 7 descriptions"));
  CHECK_THROWS_WITH(build([](Joints& j, Descriptions&, Iso3<double>&) { j[2].type = JointType::Fixed; }),
                    Catch::Contains("joint 'r_shoulder_lift_joint': a fixed joint is not a joint of the chain"));
  CHECK_THROWS_WITH(build([](Joints& j, Descriptions&, Iso3<double>&) { j[3].axis.setZero(); }),
                    Catch::Contains("joint 'r_upper_arm_roll_joint'.axis = (0, 0, 0): must be finite and non-zero"));
  CHECK_THROWS_WITH(
      build([](Joints& j, Descriptions&, Iso3<double>&) { j[1].origin.translation().x() = std::nan(""); }),
      Catch::Contains("joint 'r_shoulder_pan_joint'.origin: must be a finite rigid transform"));
  CHECK_THROWS_WITH(
      build([](Joints&, Descriptions& d, Iso3<double>&) { std::swap(d[4].lower, d[4].upper); }),
      Catch::Contains("joint 'r_elbow_flex_joint': limits [") && Catch::Contains("must be finite with lower <= upper"));
  CHECK_THROWS_WITH(build([](Joints&, Descriptions& d, Iso3<double>&) { d[4].soft_lower = -3; }),
                    Catch::Contains("soft limits [-3, ") && Catch::Contains("in order"));
  CHECK_THROWS_WITH(build([](Joints&, Descriptions& d, Iso3<double>&) { d[5].upper = 3; }),
                    Catch::Contains("joint 'r_forearm_roll_joint': a continuous joint has infinite limits"));
  CHECK_THROWS_WITH(build([](Joints&, Descriptions& d, Iso3<double>&) { d[0].continuous = true; }),
                    Catch::Contains("only a revolute joint can be continuous"));
  CHECK_THROWS_WITH(build([](Joints&, Descriptions& d, Iso3<double>&) { d[1].max_velocity = -1; }),
                    Catch::Contains("max_velocity = -1: must be finite and >= 0"));
  CHECK_THROWS_WITH(build([](Joints&, Descriptions&, Iso3<double>& tip) { tip.linear() *= 2; }),
                    Catch::Contains("r_gripper_tool_frame tip: must be a finite rigid transform"));
  CHECK_THROWS_WITH(build([](Joints& j, Descriptions& d, Iso3<double>&) {
                      while (j.size() <= static_cast<std::size_t>(kMaxChainJoints)) {
                        j.push_back(j.back());
                        d.push_back(d.back());
                      }
                    }),
                    Catch::Contains("movable joints, more than 12"));
}

TEST_CASE("robot: RobotChain kinematics allocate nothing", "[robot][chain][alloc]") {
  const Pr2Model<double> model;
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  RobotChainData<double> data(chain);
  ChainJacobian<double> J;
  ChainConfig<double> q = ChainConfig<double>::Constant(8, -0.3);
  double sum = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 50; ++i) {
      q[1] += 0.01;
      forward_kinematics(chain, data, q);
      geometric_jacobian(chain, data, J);
      sum += J(0, 1) + tip_pose(chain, q).translation().x();
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(std::isfinite(sum));
}
