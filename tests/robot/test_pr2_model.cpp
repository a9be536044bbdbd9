#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/serial_chain.hpp>

#include "robot/robot_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using toorad::test::naive_pr2_tool_pose;
using toorad::test::random_pr2_config;
using toorad::test::rotation_distance;

TEST_CASE("robot: PR2 tool pose at zero is the URDF's", "[robot]") {
  const Pr2Model<double> model;
  const Iso3<double> X = pr2_tool_pose(model, Vec<double, 8>::Zero().eval());
  CHECK((X.translation() - Vec<double, 3>(0.951, -0.188, 0.790675)).norm() < 1e-15);
  CHECK(X.linear().isIdentity(1e-15));
}

TEST_CASE("robot: PR2 tool pose agrees with a naive product of the URDF transforms", "[robot]") {
  const Pr2Model<double> model;
  Rng rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    Vec<double, 8> q = random_pr2_config(model, rng);
    if (trial % 3 == 0) q.tail<7>() *= 3;  // far outside the limits too: FK does not care
    const Iso3<double> X = pr2_tool_pose(model, q);
    const Eigen::Matrix4d T = naive_pr2_tool_pose(q);
    INFO("trial " << trial);
    CHECK((X.matrix() - T).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("robot: the PR2's written-out kinematics equal the generic chain's link by link", "[robot]") {
  const Pr2Model<double> model;
  Rng rng(4);
  for (int trial = 0; trial < 2000; ++trial) {
    Vec<double, 8> q = random_pr2_config(model, rng);
    if (trial % 3 == 0) q.tail<7>() *= 3;
    SerialChainData<double, 8> fast, generic;
    pr2_forward_kinematics(model, fast, q);
    forward_kinematics(model.chain(), generic, q);
    INFO("trial " << trial);
    for (int i = 0; i < 8; ++i) {
      CHECK((fast.R_BL[static_cast<std::size_t>(i)] - generic.R_BL[static_cast<std::size_t>(i)]).cwiseAbs().maxCoeff() <
            1e-15);
      CHECK((fast.p_BL[static_cast<std::size_t>(i)] - generic.p_BL[static_cast<std::size_t>(i)]).cwiseAbs().maxCoeff() <
            1e-15);
    }
    CHECK((fast.R_BT - generic.R_BT).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((fast.p_BT - generic.p_BT).cwiseAbs().maxCoeff() < 1e-15);
    const Iso3<double> X = pr2_tool_pose(model, q);
    CHECK(X.linear() == fast.R_BT);
    CHECK(X.translation() == fast.p_BT);
    CHECK(X.matrix().row(3) == Eigen::RowVector4d(0, 0, 0, 1));
  }
}

TEST_CASE("robot: PR2 Jacobian matches finite differences of the tool pose", "[robot]") {
  const Pr2Model<double> model;
  Rng rng(5);
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec<double, 8> q = random_pr2_config(model, rng);
    const Mat<double, 6, 8> J = pr2_jacobian(model, q);
    for (int i = 0; i < 8; ++i) {
      Vec<double, 8> qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Iso3<double> Xp = pr2_tool_pose(model, qp), Xm = pr2_tool_pose(model, qm);
      const Vec<double, 3> v = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
      const Vec<double, 3> w = dR.axis() * dR.angle() / (2 * h);
      INFO("trial " << trial << " joint " << i);
      CHECK((J.block<3, 1>(0, i) - v).norm() < 1e-8);
      CHECK((J.block<3, 1>(3, i) - w).norm() < 1e-8);
    }
  }
  // The torso is prismatic along z: pure vertical velocity, no rotation.
  const Mat<double, 6, 8> J0 = pr2_jacobian(model, Vec<double, 8>::Zero().eval());
  CHECK((J0.col(0) - (Vec<double, 6>() << 0, 0, 1, 0, 0, 0).finished()).norm() == 0);
}

TEST_CASE("robot: PR2 limit sets and continuous joints", "[robot]") {
  const Pr2Model<double> hard, soft(Pr2LimitSet::Soft);
  CHECK(hard.limit_set() == Pr2LimitSet::Hard);
  CHECK(hard.lower()[4] == -2.3213);
  CHECK(hard.upper()[4] == 0.0);
  CHECK(soft.lower()[4] == -2.1213);
  CHECK(soft.upper()[4] == -0.15);
  CHECK(soft.lower()[0] == 0.0115);
  CHECK(hard.continuous()[5]);
  CHECK(hard.continuous()[7]);
  CHECK_FALSE(hard.continuous()[6]);
  for (int i = 0; i < 8; ++i) {
    if (hard.continuous()[static_cast<std::size_t>(i)]) continue;
    CHECK(soft.lower()[i] > hard.lower()[i]);
    CHECK(soft.upper()[i] < hard.upper()[i]);
  }
  Vec<double, 8> q = Vec<double, 8>::Zero();
  CHECK(hard.within_limits(q));        // elbow and wrist flex at their hard upper limit 0
  CHECK_FALSE(soft.within_limits(q));  // but outside the soft ones
  q[5] = 100;                          // continuous: never out of limits
  q[4] = -1;
  q[6] = -1;
  q[0] = 0.1;
  CHECK(soft.within_limits(q));

  Vec<double, 8> lo = hard.lower(), hi = hard.upper();
  lo[2] = -0.2;
  const Pr2Model<double> custom(lo, hi);
  CHECK(custom.limit_set() == Pr2LimitSet::Custom);
  CHECK(custom.lower()[2] == -0.2);
  lo[3] = 1;
  CHECK_THROWS_WITH(Pr2Model<double>(lo, hi), Catch::Contains("joint 3 (r_upper_arm_roll_joint)"));
  CHECK_THROWS_WITH(Pr2Model<double>(Pr2LimitSet::Custom), Catch::Contains("Pr2Model(lower, upper)"));
}

TEST_CASE("robot: PR2 collision primitives are well formed", "[robot]") {
  const Pr2Model<double> model;
  int arm = 0;
  for (const auto& p : model.primitives()) {
    INFO(p.name);
    CHECK(std::string(p.name).size() > 0);
    CHECK(p.link >= -1);
    CHECK(p.link < 8);
    CHECK(p.p0.allFinite());
    CHECK(p.p1.allFinite());
    if (p.kind == Pr2CollisionPrimitive<double>::Kind::Box) {
      CHECK((p.p1 - p.p0).minCoeff() > 0);
    } else {
      CHECK(p.radius > 0);
    }
    arm += p.link >= 1;
  }
  CHECK(arm == 8);  // 3 capsules, 3 spheres, 2 boxes on the arm (docs/robot.md)
}

TEST_CASE("robot: a general serial chain with an oblique axis and prismatic and fixed joints", "[robot]") {
  using J = ChainJoint<double>;
  Iso3<double> o1 = Iso3<double>::Identity(), o2 = Iso3<double>::Identity(), o3 = Iso3<double>::Identity();
  o1.translation() = Vec<double, 3>(0.1, 0.2, 0.3);
  o2.linear() = Eigen::AngleAxisd(0.7, Vec<double, 3>(1, 2, 3).normalized()).toRotationMatrix();
  o2.translation() = Vec<double, 3>(0.4, 0, -0.1);
  o3.translation() = Vec<double, 3>(0, 0.25, 0);
  const Vec<double, 3> oblique = Vec<double, 3>(1, -1, 2);
  const SerialChain<double, 4> chain(
      {J{JointType::Revolute, o1, oblique, "a"}, J{JointType::Prismatic, o2, Vec<double, 3>::UnitY(), "b"},
       J{JointType::Fixed, o3, Vec<double, 3>::UnitX(), "c"}, J{JointType::Revolute, o1, Vec<double, 3>::UnitZ(), "d"}},
      o3);
  Rng rng(9);
  SerialChainData<double, 4> data;
  for (int trial = 0; trial < 200; ++trial) {
    Vec<double, 4> q;
    for (int i = 0; i < 4; ++i) q[i] = rng.uniform(-3, 3);
    forward_kinematics(chain, data, q);
    const Iso3<double> naive = o1 * Eigen::AngleAxisd(q[0], oblique.normalized()) * o2 *
                               Eigen::Translation3d(q[1] * Vec<double, 3>::UnitY()) * o3 * o1 *
                               Eigen::AngleAxisd(q[3], Vec<double, 3>::UnitZ()) * o3;
    CHECK((data.X_BT().matrix() - naive.matrix()).cwiseAbs().maxCoeff() < 1e-13);
    Mat<double, 6, 4> Jq;
    geometric_jacobian(chain, data, Jq);
    CHECK(Jq.col(2).norm() == 0);  // fixed joint
    const double h = 1e-6;
    for (int i = 0; i < 4; ++i) {
      Vec<double, 4> qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      SerialChainData<double, 4> dp, dm;
      forward_kinematics(chain, dp, qp);
      forward_kinematics(chain, dm, qm);
      const Eigen::AngleAxisd dR(dp.R_BT * dm.R_BT.transpose());
      CHECK((Jq.block<3, 1>(0, i) - (dp.p_BT - dm.p_BT) / (2 * h)).norm() < 1e-8);
      CHECK((Jq.block<3, 1>(3, i) - dR.axis() * dR.angle() / (2 * h)).norm() < 1e-8);
    }
  }
  CHECK_THROWS_WITH((SerialChain<double, 1>({J{JointType::Revolute, o1, Vec<double, 3>::Zero(), "knee"}}, o1)),
                    Catch::Contains("joint 0 (knee).axis = (0, 0, 0)"));
  Iso3<double> sheared = Iso3<double>::Identity();
  sheared.linear()(0, 1) = 0.5;
  CHECK_THROWS_WITH((SerialChain<double, 1>({J{JointType::Revolute, sheared, Vec<double, 3>::UnitX(), "hip"}}, o1)),
                    Catch::Contains("joint 0 (hip).origin"));
}

TEST_CASE("robot: PR2 forward kinematics and Jacobian allocate nothing", "[robot][alloc]") {
  const Pr2Model<double> model;
  Rng rng(1);
  const Vec<double, 8> q = random_pr2_config(model, rng);
  SerialChainData<double, 8> data;
  double sink = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 100; ++i) {
      sink += pr2_tool_pose(model, q).translation().x();
      sink += pr2_jacobian(model, q)(2, 3);
      pr2_forward_kinematics(model, data, q);
      sink += data.p_BL[4].z();
      forward_kinematics(model.chain(), data, q);  // the generic chain (its own sincos of every joint)
      sink += data.p_BT.y();
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(std::isfinite(sink));
  CHECK(rotation_distance(pr2_tool_pose(model, q).linear(), naive_pr2_tool_pose(q).block<3, 3>(0, 0)) < 1e-12);
}
