// The URDF loader: the shipped robots' chains, their forward kinematics against the PR2's own model
// and against KDL built from the same files, and every malformed file of tests/data/urdf refused
// with its message.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <toorad/core/check.hpp>
#include <toorad/core/random.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/urdf/urdf_chain.hpp>

#include "support/kdl_from_urdf.hpp"

using namespace toorad;

namespace {

const std::string kRobots = std::string(TOORAD_EXAMPLES_DATA_DIR) + "/robots/";
const std::string kCases = std::string(TOORAD_TEST_DATA_DIR) + "/urdf/";

ChainConfig<double> random_chain_config(const RobotChain<double>& chain, JointLimitSet set, Rng& rng) {
  const ChainLimits<double> limits = chain.limits(set);
  ChainConfig<double> q(chain.size());
  for (int i = 0; i < chain.size(); ++i)
    q[i] = std::isfinite(limits.lower[i]) ? rng.uniform(limits.lower[i], limits.upper[i]) : rng.uniform(-10.0, 10.0);
  return q;
}

struct UrdfArm {
  const char* file;
  const char* base;
  const char* tool;
};

}  // namespace

TEST_CASE("urdf: the PR2 from its URDF has the built-in model's joints and limits", "[urdf]") {
  const RobotChain<double> chain = load_urdf_chain(kRobots + "pr2/pr2.urdf", "base_footprint", "r_gripper_tool_frame");
  CHECK(chain.name() == "pr2");
  REQUIRE(chain.size() == 8);
  CHECK(chain.description(0).name == "torso_lift_joint");
  CHECK(chain.joint(0).type == JointType::Prismatic);
  CHECK(chain.description(7).name == "r_wrist_roll_joint");
  const Pr2Model<double> hard(Pr2LimitSet::Hard), soft(Pr2LimitSet::Soft);
  const ChainLimits<double> urdf_hard = chain.limits(JointLimitSet::Hard),
                            urdf_soft = chain.limits(JointLimitSet::Soft);
  for (int i = 0; i < 8; ++i) {
    INFO("joint " << chain.description(i).name);
    if (i == 5 || i == 7) {  // the forearm and wrist rolls: continuous (the built-in model wraps them to ±π)
      CHECK(chain.description(i).continuous);
      continue;
    }
    CHECK(urdf_hard.lower[i] == hard.lower()[i]);
    CHECK(urdf_hard.upper[i] == hard.upper()[i]);
    CHECK(urdf_soft.lower[i] == soft.lower()[i]);
    CHECK(urdf_soft.upper[i] == soft.upper()[i]);
  }
}

TEST_CASE("urdf: the PR2 chain from its URDF gives pr2_tool_pose to 1e-12 over 10000 configurations", "[urdf]") {
  const RobotChain<double> chain = load_urdf_chain(kRobots + "pr2/pr2.urdf", "base_footprint", "r_gripper_tool_frame");
  const Pr2Model<double> model;
  Rng rng(17);
  double largest = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const ChainConfig<double> q = random_chain_config(chain, JointLimitSet::Hard, rng);
    const Vec<double, 8> q8 = q;
    largest =
        std::max(largest, (tip_pose(chain, q).matrix() - pr2_tool_pose(model, q8).matrix()).cwiseAbs().maxCoeff());
  }
  INFO("largest entry difference " << largest);
  CHECK(largest <= 1e-12);
}

TEST_CASE("urdf: the Panda and the Gen3 give KDL's forward kinematics to 1e-12 over 10000 configurations",
          "[urdf][kdl]") {
  for (const UrdfArm& arm : {UrdfArm{"panda/panda.urdf", "panda_link0", "panda_grasptarget"},
                             UrdfArm{"gen3/GEN3_URDF_V12.urdf", "base_link", "EndEffector_Link"}}) {
    INFO(arm.file);
    const RobotChain<double> chain = load_urdf_chain(kRobots + arm.file, arm.base, arm.tool);
    REQUIRE(chain.size() == 7);
    const KDL::Chain kdl = test::kdl_chain(kRobots + arm.file, arm.base, arm.tool);
    REQUIRE(kdl.getNrOfJoints() == 7);
    KDL::ChainFkSolverPos_recursive fk(kdl);
    KDL::JntArray q_kdl(7);
    KDL::Frame X_kdl;
    Rng rng(29);
    double largest = 0;
    for (int trial = 0; trial < 10000; ++trial) {
      const ChainConfig<double> q = random_chain_config(chain, JointLimitSet::Hard, rng);
      for (int i = 0; i < 7; ++i) q_kdl(static_cast<unsigned>(i)) = q[i];
      REQUIRE(fk.JntToCart(q_kdl, X_kdl) >= 0);
      const Iso3<double> X = tip_pose(chain, q);
      for (int r = 0; r < 3; ++r) {
        largest = std::max(largest, std::fabs(X.translation()[r] - X_kdl.p(r)));
        for (int c = 0; c < 3; ++c) largest = std::max(largest, std::fabs(X.linear()(r, c) - X_kdl.M(r, c)));
      }
    }
    INFO("largest entry difference " << largest);
    CHECK(largest <= 1e-12);
  }
}

TEST_CASE("urdf: Kinova's 100 rad limits read as continuous and the Panda's safety limits as soft", "[urdf]") {
  const RobotChain<double> gen3 = load_urdf_chain(kRobots + "gen3/GEN3_URDF_V12.urdf", "base_link", "EndEffector_Link");
  for (int i = 0; i < 7; ++i) CHECK(gen3.description(i).continuous == (i % 2 == 0));
  CHECK(gen3.description(1).upper == 2.41);
  UrdfChainOptions literal;
  literal.continuous_limit_rad = 1000;  // taken at their word, the odd actuators stop at ±100 rad
  const RobotChain<double> gen3_literal =
      load_urdf_chain(kRobots + "gen3/GEN3_URDF_V12.urdf", "base_link", "EndEffector_Link", literal);
  CHECK_FALSE(gen3_literal.description(0).continuous);
  CHECK(gen3_literal.description(0).upper == 100);

  const RobotChain<double> panda = load_urdf_chain(kRobots + "panda/panda.urdf", "panda_link0", "panda_grasptarget");
  CHECK(panda.description(3).lower == -3.1416);
  CHECK(panda.description(3).upper == 0);
  CHECK(panda.description(3).soft_lower == -3.0718);
  CHECK(panda.description(3).soft_upper == -0.0698);
  CHECK(panda.description(0).max_velocity == 2.175);
  CHECK(panda.description(0).max_effort == 87);
  // Straight up at q = 0 but for the flange, which points down: the grasp target folds two fixed
  // joints, 0.107 m flange → hand and 0.105 m hand → target.
  CHECK(tip_pose(panda, ChainConfig<double>::Zero(7)).translation().z() ==
        Approx(0.333 + 0.316 + 0.384 - 0.107 - 0.105).margin(1e-12));
}

TEST_CASE("urdf: every malformed file and chain request of the case list is refused with its message", "[urdf]") {
  std::ifstream list(kCases + "cases.txt");
  REQUIRE(list.good());
  int cases = 0;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    for (std::size_t start = 0;;) {
      const std::size_t bar = line.find('|', start);
      fields.push_back(line.substr(start, bar - start));
      if (bar == std::string::npos) break;
      start = bar + 1;
    }
    REQUIRE(fields.size() == 4);
    INFO(line);
    CHECK_THROWS_WITH(load_urdf_chain(kCases + fields[0], fields[1], fields[2]),
                      Catch::Contains(fields[0]) && Catch::Contains(fields[3]));
    ++cases;
  }
  CHECK(cases >= 30);
  // A folder is not a file.
  CHECK_THROWS_WITH(load_urdf_chain(kCases, "base", "tool"), Catch::Contains("urdf: cannot"));
  // The loader says nothing on stderr of its own: urdfdom's messages go into the exception.
  CHECK_THROWS_WITH(parse_urdf_chain("<robot name='x'><link name='a'/><link name='a'/></robot>", "inline", "a", "a"),
                    Catch::Equals("inline: not a valid URDF document: link 'a' is not unique."));
}
