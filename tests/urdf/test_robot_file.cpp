// Robot files: the shipped ones load with their chains, mounts and collision geometry (the PR2's
// primitives equal the built-in model's, the Panda's meshes, the Gen3's capsules), FCL answers on
// the posed geometry, and every malformed file is refused naming its field.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <toorad/core/check.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/robot/robot_collision.hpp>
#include <toorad/urdf/robot_file.hpp>

using namespace toorad;

namespace {

const std::string kRobotFiles = std::string(TOORAD_EXAMPLES_DATA_DIR) + "/robots/";

fcl::CollisionObjectd robot_file_test_sphere(const Vec<double, 3>& p_W, double radius) {
  Iso3<double> X = Iso3<double>::Identity();
  X.translation() = p_W;
  return fcl::CollisionObjectd(std::make_shared<fcl::Sphered>(radius), X);
}

/// Writes `text` as a robot file in the test's build folder and returns its path.
std::string write_robot_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(TOORAD_TEST_BINARY_DIR) + "/" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("urdf: the shipped robot files load with their chains and mounts", "[urdf][robot_file]") {
  const RobotDescription pr2 = load_robot_file(kRobotFiles + "pr2.json");
  CHECK(pr2.name == "pr2");
  CHECK(pr2.chain.size() == 8);
  CHECK(pr2.mount.type == RobotMount::Mobile);
  CHECK(pr2.lift_joint == 0);
  CHECK(pr2.limit_set == JointLimitSet::Soft);
  CHECK(pr2.X_GT_right.isApprox(pr2_grasp_right(), 0));
  CHECK(pr2.file_hash.size() == 16);
  CHECK(load_robot_file(kRobotFiles + "pr2.json").file_hash == pr2.file_hash);

  const RobotDescription mobile = load_robot_file(kRobotFiles + "panda-mobile.json");
  CHECK(mobile.mount.type == RobotMount::Mobile);
  CHECK(mobile.lift_joint == -1);
  CHECK(mobile.mount.height_m == 0.60);
  // The Panda's grasp is the PR2's in the Panda's tool frame (its z the approach, the PR2's x).
  CHECK((mobile.X_GT_right.linear() * Vec<double, 3>::UnitY()).isApprox(-Vec<double, 3>::UnitZ(), 1e-12));
  const RobotDescription stand = load_robot_file(kRobotFiles + "panda-stand.json");
  CHECK(stand.mount.type == RobotMount::Stand);
  CHECK(stand.file_hash != mobile.file_hash);

  const RobotDescription gen3 = load_robot_file(kRobotFiles + "gen3-wheelchair.json");
  CHECK(gen3.mount.type == RobotMount::Fixed);
  CHECK(gen3.mount.X_WB.translation().isApprox(Vec<double, 3>(0.25, -0.34, 0.60)));
  CHECK(gen3.limit_set == JointLimitSet::Hard);
}

TEST_CASE("urdf: the PR2's robot file primitives are the built-in model's", "[urdf][robot_file]") {
  const RobotDescription pr2 = load_robot_file(kRobotFiles + "pr2.json");
  const Pr2Model<double> model;
  REQUIRE(pr2.primitives.size() == static_cast<std::size_t>(Pr2Model<double>::kPrimitives));
  for (std::size_t k = 0; k < pr2.primitives.size(); ++k) {
    const RobotPrimitive& p = pr2.primitives[k];
    const auto& q = model.primitives()[k];
    INFO("primitive " << k << " (" << q.name << ") on " << p.link);
    const ChainLink<double>& link = pr2.chain.links()[static_cast<std::size_t>(pr2.chain.find_link(p.link))];
    CHECK(link.frame == q.link);
    CHECK(link.X_FL.matrix().isIdentity(0));
    CHECK((p.kind == RobotPrimitive::Kind::Box) == (q.kind == Pr2CollisionPrimitive<double>::Kind::Box));
    CHECK(p.p0 == q.p0);
    CHECK(p.p1 == q.p1);
    CHECK(p.radius == q.radius);
  }
}

TEST_CASE("urdf: collision geometry from the robot files: meshes and primitives through FCL", "[urdf][robot_file]") {
  const RobotDescription panda = load_robot_file(kRobotFiles + "panda-mobile.json");
  const std::vector<RobotShape> panda_shapes = robot_collision_shapes(panda);
  CHECK(panda_shapes.size() == 11);  // links 0-7, the hand and two fingers
  for (const RobotShape& s : panda_shapes) {
    CHECK(s.kind == RobotShape::Kind::Mesh);
    CHECK(s.mesh->triangles.size() > 10);
  }
  const RobotCollisionModel panda_model(panda.chain, panda_shapes);
  RobotCollisionData panda_data(panda_model);
  RobotChainData<double> frames(panda.chain);
  ChainConfig<double> q = ChainConfig<double>::Zero(7);
  q[3] = -1.5;
  q[5] = 1.5;
  forward_kinematics(panda.chain, frames, q);
  pose_robot_collision(panda_model, panda_data, frames, Iso3<double>::Identity());
  CHECK(robot_self_collision(panda_model, panda_data).first == -1);
  // A 2 cm sphere at the tool point touches the fingers; 0.5 m above the robot it is clear.
  const Vec<double, 3> p_tool = frames.p_BT;
  CHECK(robot_collides(panda_model, panda_data, robot_file_test_sphere(p_tool, 0.02)));
  const double far =
      robot_obstacle_distance(panda_model, panda_data, robot_file_test_sphere(Vec<double, 3>(0, 0, 1.8), 0.02));
  CHECK(far > 0.3);
  CHECK(far < 1.2);

  const RobotDescription gen3 = load_robot_file(kRobotFiles + "gen3-wheelchair.json");
  const std::vector<RobotShape> gen3_shapes = robot_collision_shapes(gen3);
  CHECK(gen3_shapes.size() == 9);
  const RobotCollisionModel gen3_model(gen3.chain, gen3_shapes);
  RobotCollisionData gen3_data(gen3_model);
  RobotChainData<double> gen3_frames(gen3.chain);
  ChainConfig<double> q7 = ChainConfig<double>::Zero(7);
  forward_kinematics(gen3.chain, gen3_frames, q7);
  pose_robot_collision(gen3_model, gen3_data, gen3_frames, gen3.mount.X_WB);
  CHECK(robot_self_collision(gen3_model, gen3_data).first == -1);
  // Straight up: a sphere 0.3 m beside the base's axis at the base's height is 0.3 - 0.05 - 0.05 away.
  const Vec<double, 3> p_beside = gen3.mount.X_WB * Vec<double, 3>(0.3, 0, 0.08);
  CHECK(robot_obstacle_distance(gen3_model, gen3_data, robot_file_test_sphere(p_beside, 0.05)) ==
        Approx(0.2).margin(1e-6));
  // FCL's answers against toorad's own capsule distances, over random configurations: the
  // self-collision verdict of every tested pair, and the distance to a sphere.
  auto posed = [&](const RobotPrimitive& p, const RobotChainData<double>& f) {
    const ChainLink<double>& link = gen3.chain.links()[static_cast<std::size_t>(gen3.chain.find_link(p.link))];
    const Iso3<double> X_WL = gen3.mount.X_WB * f.X_BF(link.frame) * link.X_FL;
    return make_tapered_capsule(Vec<double, 3>(X_WL * p.p0), Vec<double, 3>(X_WL * p.p1), p.radius, p.radius);
  };
  Rng rng(31);
  const ChainLimits<double> limits = gen3.chain.limits(gen3.limit_set);
  int colliding = 0, pairs = 0;
  double worst_distance_error = 0;
  const Vec<double, 3> p_probe = gen3.mount.X_WB * Vec<double, 3>(0.3, 0.2, 0.5);
  for (int trial = 0; trial < 300; ++trial) {
    q7 = limits.sample(rng);
    forward_kinematics(gen3.chain, gen3_frames, q7);
    pose_robot_collision(gen3_model, gen3_data, gen3_frames, gen3.mount.X_WB);
    for (const auto& [a, b] : gen3_model.self_pairs()) {
      const double d = capsule_capsule_distance(posed(gen3.primitives[static_cast<std::size_t>(a)], gen3_frames),
                                                posed(gen3.primitives[static_cast<std::size_t>(b)], gen3_frames));
      if (std::fabs(d) < 1e-6) continue;  // touching: either answer
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      const bool fcl_says = fcl::collide(&gen3_data.objects[static_cast<std::size_t>(a)],
                                         &gen3_data.objects[static_cast<std::size_t>(b)], request, result) > 0;
      REQUIRE(fcl_says == (d < 0));
      colliding += d < 0;
      ++pairs;
    }
    double own = std::numeric_limits<double>::infinity();
    const TaperedCapsule<double> probe = make_tapered_capsule(p_probe, p_probe, 0.05, 0.05);
    for (const RobotPrimitive& p : gen3.primitives)
      own = std::min(own, std::max(0.0, capsule_capsule_distance(posed(p, gen3_frames), probe)));
    const double fcl_distance = robot_obstacle_distance(gen3_model, gen3_data, robot_file_test_sphere(p_probe, 0.05));
    worst_distance_error = std::max(worst_distance_error, std::fabs(fcl_distance - own));
  }
  INFO(pairs << " pairs tested, " << colliding << " colliding; distance error " << worst_distance_error);
  CHECK(colliding > 0);
  CHECK(worst_distance_error < 1e-6);

  // The PR2's URDF names meshes that are not shipped: asking for them says which.
  RobotDescription pr2_urdf = load_robot_file(kRobotFiles + "pr2.json");
  pr2_urdf.urdf_collision = true;
  CHECK_THROWS_WITH(robot_collision_shapes(pr2_urdf),
                    Catch::Contains("collision 0: mesh 'package://") && Catch::Contains("not found"));
}

TEST_CASE("urdf: a mesh that is not one is refused naming the link and the file", "[urdf][robot_file]") {
  const std::string folder = std::string(TOORAD_TEST_BINARY_DIR) + "/bad-mesh";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/garbage.obj") << "v 0 0 nonsense\nf 1 2 9\n\x01\x02";
  std::ofstream(folder + "/empty.stl") << "";
  const std::string xml = R"(<robot name="m"><link name="base"/>
    <link name="l1"><collision><geometry><mesh filename="package://meshes/garbage.obj"/></geometry></collision></link>
    <link name="l2"><collision><geometry><mesh filename="empty.stl"/></geometry></collision></link>
    <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/></joint>
    <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/></joint></robot>)";
  const std::string urdf = folder + "/m.urdf";
  const RobotChain<double> chain = parse_urdf_chain(xml, urdf, "base", "l2");
  // package://meshes/garbage.obj resolves to meshes/garbage.obj, else garbage.obj, beside the URDF.
  CHECK_THROWS_WITH(parse_urdf_collision(xml, urdf, chain),
                    Catch::Contains("link 'l1' collision 0: cannot read mesh") && Catch::Contains("garbage.obj"));
  std::filesystem::remove(folder + "/garbage.obj");
  CHECK_THROWS_WITH(parse_urdf_collision(xml, urdf, chain),
                    Catch::Contains("link 'l1' collision 0: mesh 'package://meshes/garbage.obj' not found"));
  std::filesystem::create_directories(folder + "/meshes");
  std::ofstream(folder + "/meshes/garbage.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  CHECK_THROWS_WITH(parse_urdf_collision(xml, urdf, chain),
                    Catch::Contains("link 'l2' collision 0: cannot read mesh") && Catch::Contains("empty.stl"));
}

TEST_CASE("urdf: malformed robot files are refused naming the field", "[urdf][robot_file]") {
  // The URDF by its absolute path (a robot file's folder joined with an absolute path is that path).
  const std::string good = R"({"toorad_robot": 1, "name": "g", "urdf": ")" + kRobotFiles + R"(gen3/GEN3_URDF_V12.urdf",
    "base_link": "base_link", "tool_link": "EndEffector_Link", "limits": "hard",
    "mount": {"type": "fixed", "pose": {"p_m": [0, 0, 0], "q_wxyz": [1, 0, 0, 0]}}, "collision": "urdf"})";
  struct Case {
    const char* name;
    std::string from, to;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"version", "\"toorad_robot\": 1", "\"toorad_robot\": 2", "toorad_robot: this reader knows version 1"},
      {"unknown-key", "\"name\": \"g\"", "\"name\": \"g\", \"colour\": 1", "colour: unknown key"},
      {"no-urdf", "\"urdf\":", "\"urdf_file\":", "urdf_file: unknown key"},
      {"urdf-missing", "GEN3_URDF_V12.urdf", "none.urdf", "urdf: cannot open"},
      {"limits", "\"limits\": \"hard\"", "\"limits\": \"medium\"", "limits: 'medium': must be hard or soft"},
      {"mount-type", "\"type\": \"fixed\"", "\"type\": \"floating\"", "mount.type: 'floating': must be mobile"},
      {"fixed-no-pose", "\"pose\": {\"p_m\": [0, 0, 0], \"q_wxyz\": [1, 0, 0, 0]}", "\"height_m\": 1",
       "mount.pose: missing"},
      {"quaternion", "\"q_wxyz\": [1, 0, 0, 0]", "\"q_wxyz\": [1, 1, 0, 0]",
       "mount.pose.q_wxyz: is not a unit quaternion"},
      {"stand-lift", "\"type\": \"fixed\", \"pose\": {\"p_m\": [0, 0, 0], \"q_wxyz\": [1, 0, 0, 0]}",
       "\"type\": \"stand\", \"height_m\": 0.5, \"lift_joint\": \"Actuator1\"",
       "mount.lift_joint: only a mobile mount has a lift joint"},
      {"lift-not-prismatic", "\"type\": \"fixed\", \"pose\": {\"p_m\": [0, 0, 0], \"q_wxyz\": [1, 0, 0, 0]}",
       "\"type\": \"mobile\", \"height_m\": 0.5, \"lift_joint\": \"Actuator1\"",
       "mount.lift_joint: 'Actuator1' must be the chain's first joint, and prismatic"},
      {"height", "\"type\": \"fixed\", \"pose\": {\"p_m\": [0, 0, 0], \"q_wxyz\": [1, 0, 0, 0]}",
       "\"type\": \"mobile\", \"height_m\": -1", "mount.height_m: -1 must be >= 0"},
      {"short-arm", "\"tool_link\": \"EndEffector_Link\"", "\"tool_link\": \"ForeArm_Link\"",
       "tool_link: the chain base_link -> ForeArm_Link has 4 arm joints"},
      {"collision-word", "\"collision\": \"urdf\"", "\"collision\": \"meshes\"",
       "collision: 'meshes': must be \"urdf\" or a list of primitives"},
      {"collision-link", "\"collision\": \"urdf\"",
       "\"collision\": [{\"link\": \"wing\", \"p0_m\": [0, 0, 0], \"p1_m\": [0, 0, 1], \"radius_m\": 0.1}]",
       "collision[0].link: 'wing' is not a link of robot 'GEN3_URDF_V12'"},
      {"collision-radius", "\"collision\": \"urdf\"",
       "\"collision\": [{\"link\": \"base_link\", \"p0_m\": [0, 0, 0], \"p1_m\": [0, 0, 1], \"radius_m\": 0}]",
       "collision[0].radius_m: 0 must be > 0"},
      {"collision-box", "\"collision\": \"urdf\"",
       "\"collision\": [{\"link\": \"base_link\", \"min_m\": [0, 0, 0], \"max_m\": [1, 0, 1]}]",
       "collision[0].max_m: must exceed min_m"},
      {"collision-both", "\"collision\": \"urdf\"",
       "\"collision\": [{\"link\": \"base_link\", \"min_m\": [0, 0, 0], \"max_m\": [1, 1, 1], \"radius_m\": 1}]",
       "collision[0]: a box (min_m, max_m) or a capsule"},
      {"allowed-link", "\"collision\": \"urdf\"",
       "\"collision\": \"urdf\", \"allowed_collisions\": [[\"base_link\", \"wing\"]]",
       "allowed_collisions[0][1]: 'wing' is not a link of robot"},
      {"allowed-triple", "\"collision\": \"urdf\"",
       "\"collision\": \"urdf\", \"allowed_collisions\": [[\"base_link\", \"Shoulder_Link\", \"x\"]]",
       "allowed_collisions[0]: has 3 elements, expected 2 to 2"},
      {"duplicate-key", "\"name\": \"g\"", "\"name\": \"g\", \"name\": \"h\"", "name: duplicate key"},
      {"not-json", "{", "[", "not valid JSON"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const std::size_t at = text.find(c.from);
    REQUIRE(at != std::string::npos);
    text.replace(at, c.from.size(), c.to);
    INFO(c.name << ": " << text);
    const std::string path = write_robot_file(std::string("robot-file-") + c.name, text);
    CHECK_THROWS_WITH(load_robot_file(path), Catch::Contains(path) && Catch::Contains(c.message));
  }
  CHECK_NOTHROW(load_robot_file(write_robot_file("robot-file-good", good)));
}
