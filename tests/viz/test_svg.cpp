#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/robot/robot_collision.hpp>
#include <toorad/viz/svg.hpp>
#include <toorad/viz/svg_person.hpp>
#include <toorad/viz/svg_robot.hpp>

#include "viz/xml_check.hpp"

using namespace toorad;
using toorad_test::count_occurrences;
using toorad_test::xml_well_formedness_error;

namespace {
constexpr double kDeg = toorad::kPi / 180;

std::string person_svg(const ArmAngles<double>& a, bool wheelchair = true) {
  const HumanModel<double> model;
  SvgScene scene("test person");
  if (wheelchair) add_wheelchair(scene, Wheelchair<double>());
  add_person(scene, model, a, a);
  return render_svg(scene);
}

// The text of one view's group: from its opening tag to the next view's (or the end).
std::string view_text(const std::string& svg, SvgView view) {
  const std::string open = std::string("<g data-view=\"") + to_string(view) + "\">";
  const std::size_t start = svg.find(open);
  if (start == std::string::npos) return {};
  const std::size_t next = svg.find("<g data-view=", start + open.size());
  return svg.substr(start, next == std::string::npos ? std::string::npos : next - start);
}

// Numbers in the `points` attribute of the first <polygon> in `text`.
std::vector<Vec<double, 2>> first_polygon(const std::string& text) {
  const std::size_t at = text.find("<polygon");
  const std::size_t begin = text.find("points=\"", at) + 8;
  std::istringstream is(text.substr(begin, text.find('"', begin) - begin));
  std::vector<Vec<double, 2>> points;
  double x = 0, y = 0;
  char comma = 0;
  while (is >> x >> comma >> y) points.emplace_back(x, y);
  return points;
}
}  // namespace

TEST_CASE("viz: the well-formedness checker rejects broken XML", "[viz]") {
  CHECK(xml_well_formedness_error("<a><b x=\"1\"/>t &amp; &#38;</a>").empty());
  CHECK_FALSE(xml_well_formedness_error("<a><b></a></b>").empty());
  CHECK_FALSE(xml_well_formedness_error("<a x=1/>").empty());
  CHECK_FALSE(xml_well_formedness_error("<a x=\"1\" x=\"2\"/>").empty());
  CHECK_FALSE(xml_well_formedness_error("<a>fish & chips</a>").empty());
  CHECK_FALSE(xml_well_formedness_error("<a x=\"<\"/>").empty());
  CHECK_FALSE(xml_well_formedness_error("<a/><b/>").empty());
  CHECK_FALSE(xml_well_formedness_error("<a>").empty());
}

TEST_CASE("viz: the person SVG is well formed and every view holds every body and wheelchair part", "[viz]") {
  const std::string svg = person_svg(ArmAngles<double>(60 * kDeg, 20 * kDeg, 30 * kDeg, 90 * kDeg));
  INFO(svg.substr(0, 400));
  REQUIRE(xml_well_formedness_error(svg).empty());
  for (SvgView view : {SvgView::Front, SvgView::Side, SvgView::Top}) {
    const std::string text = view_text(svg, view);
    REQUIRE_FALSE(text.empty());
    for (int i = 0; i < kBodyPartCount; ++i) {
      INFO(to_string(view) << " view, " << to_string(static_cast<BodyPart>(i)));
      CHECK(count_occurrences(text, std::string("data-part=\"") + to_string(static_cast<BodyPart>(i)) + "\"") == 1);
    }
    for (int i = 0; i < static_cast<int>(WheelchairPart::Count); ++i) {
      INFO(to_string(view) << " view, " << to_string(static_cast<WheelchairPart>(i)));
      CHECK(count_occurrences(
                text, std::string("data-part=\"wheelchair_") + to_string(static_cast<WheelchairPart>(i)) + "\"") == 1);
    }
    CHECK(count_occurrences(text, "data-part=\"scale_bar\"") == 1);
  }
  // Callouts name every body part once, in the front view only.
  CHECK(count_occurrences(svg, ">left upper arm</text>") == 1);
  CHECK(count_occurrences(svg, ">right shin</text>") == 1);
  CHECK(count_occurrences(svg, "> m</text>") == 0);
}

TEST_CASE("viz: random arm poses always give well-formed SVG", "[viz]") {
  Rng rng(7);
  for (int trial = 0; trial < 25; ++trial) {
    ArmAngles<double> a;
    for (int i = 0; i < 4; ++i) a[i] = rng.uniform(-toorad::kPi, toorad::kPi);
    const std::string svg = person_svg(a, trial % 2 == 0);
    INFO("trial " << trial);
    REQUIRE(xml_well_formedness_error(svg).empty());
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
  }
}

TEST_CASE("viz: parts are painted far to near in each view", "[viz]") {
  // Both arms reach straight forward: the forearms are in front of the chest (front view) and the
  // left arm is behind the chest when seen from the right (side view).
  const std::string svg = person_svg(ArmAngles<double>(0, 0, 90 * kDeg, 0), false);
  const std::string front = view_text(svg, SvgView::Front), side = view_text(svg, SvgView::Side);
  CHECK(front.find("data-part=\"chest\"") < front.find("data-part=\"left_forearm\""));
  CHECK(side.find("data-part=\"left_forearm\"") < side.find("data-part=\"chest\""));
  CHECK(side.find("data-part=\"chest\"") < side.find("data-part=\"right_forearm\""));
}

TEST_CASE("viz: projections are exact for balls and boxes", "[viz]") {
  SvgScene scene;
  scene.add_capsule({Vec<double, 3>(0.3, -0.2, 1.0), Vec<double, 3>(0.3, -0.2, 1.0), 0.1, 0.1}, "ball");
  OrientedBox<double> box = make_axis_aligned_box(Vec<double, 3>(1, 1, 1), Vec<double, 3>(0.2, 0.4, 0.6));
  scene.add_box(box, "box");
  SvgOptions options;
  options.pixels_per_meter = 100;
  const std::string svg = render_svg(scene, options);
  REQUIRE(xml_well_formedness_error(svg).empty());
  CHECK(count_occurrences(svg, "<circle data-part=\"ball\"") == 3);
  CHECK(count_occurrences(svg, " r=\"10.00\"") == 3);
  const std::array<Vec<double, 2>, 3> expected_extent = {Vec<double, 2>(40, 60), Vec<double, 2>(20, 60),
                                                         Vec<double, 2>(40, 20)};  // (y, z), (x, z), (y, x) × 100
  for (SvgView view : {SvgView::Front, SvgView::Side, SvgView::Top}) {
    const std::vector<Vec<double, 2>> hull = first_polygon(view_text(svg, view));
    REQUIRE(hull.size() == 4);
    Vec<double, 2> lo = hull[0], hi = hull[0];
    for (const auto& p : hull) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    INFO(to_string(view));
    CHECK((hi - lo).isApprox(expected_extent[static_cast<std::size_t>(view)], 1e-9));
  }
}

TEST_CASE("viz: the outline of a tapered capsule touches both discs tangentially", "[viz]") {
  Rng rng(11);
  int outlines = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec<double, 2> c0{rng.uniform(-1, 1), rng.uniform(-1, 1)}, c1{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double r0 = rng.uniform(0, 0.6), r1 = rng.uniform(0, 0.6);
    std::array<Vec<double, 2>, 4> t;
    const double d = (c1 - c0).norm();
    const bool nested = d + std::min(r0, r1) <= std::max(r0, r1);
    REQUIRE(detail::circle_hull_tangents(c0, r0, c1, r1, t) == !nested);
    if (nested) continue;
    ++outlines;
    for (int side = 0; side < 2; ++side) {
      const Vec<double, 2> a = t[side == 0 ? 0 : 3], b = t[side == 0 ? 1 : 2];
      CHECK((a - c0).norm() == Approx(r0).margin(1e-12));
      CHECK((b - c1).norm() == Approx(r1).margin(1e-12));
      const Vec<double, 2> u = (b - a).normalized();
      CHECK(u.dot(a - c0) == Approx(0).margin(1e-9));  // tangent at both ends
      CHECK(u.dot(b - c1) == Approx(0).margin(1e-9));
      // Both discs lie on one side of the tangent line (it supports the hull).
      const Vec<double, 2> n(-u.y(), u.x());
      const double s0 = n.dot(c0 - a), s1 = n.dot(c1 - a);
      CHECK(s0 * s1 >= -1e-12);
    }
  }
  CHECK(outlines > 1000);
}

TEST_CASE("viz: SVG text is escaped and the output is deterministic", "[viz]") {
  SvgScene scene("a<b & \"c\" 'd'");
  scene.add_capsule({Vec<double, 3>(0, 0, 1), Vec<double, 3>(0, 0.3, 1), 0.05, 0.02}, "arm", "x > y & z");
  scene.add_polyline({Vec<double, 3>(0.5, 0, 1), Vec<double, 3>(0.5, 0.2, 1.1), Vec<double, 3>(0.4, 0.3, 1.2)}, "path",
                     "gripper path");
  scene.add_note("note <1>");
  const std::string svg = render_svg(scene);
  REQUIRE(xml_well_formedness_error(svg).empty());
  CHECK(svg.find("a&lt;b &amp; &quot;c&quot; &apos;d&apos;") != std::string::npos);
  CHECK(svg.find("x &gt; y &amp; z") != std::string::npos);
  CHECK(svg.find("note &lt;1&gt;") != std::string::npos);
  CHECK(count_occurrences(svg, "<polyline data-part=\"path\"") == 3);
  CHECK(render_svg(scene) == svg);
  SvgOptions front_only;
  front_only.views = {true, false, false};
  const std::string one = render_svg(scene, front_only);
  CHECK(xml_well_formedness_error(one).empty());
  CHECK(count_occurrences(one, "data-view=") == 1);
  // A title from a hostile profile name: control characters and broken UTF-8, which XML 1.0 does
  // not allow, are spelt out; the document stays well formed.
  SvgScene hostile(std::string("name\x01\x1b[0m\xff end", 14));
  hostile.add_capsule({Vec<double, 3>(0, 0, 1), Vec<double, 3>(0, 0.3, 1), 0.05, 0.02}, "arm");
  const std::string text = render_svg(hostile);
  CHECK(xml_well_formedness_error(text).empty());
  CHECK(text.find("name\\x01\\x1b[0m\\xff end") != std::string::npos);
  CHECK(text.find('\x01') == std::string::npos);
}

TEST_CASE("viz: bad SVG input names the field and the value", "[viz]") {
  SvgScene scene;
  const double nan = std::nan("");
  CHECK_THROWS_WITH(scene.add_capsule({Vec<double, 3>(nan, 0, 0), Vec<double, 3>::Zero(), 0.1, 0.1}, "upper"),
                    Catch::Contains("'upper'") && Catch::Contains("must be finite"));
  CHECK_THROWS_WITH(scene.add_capsule({Vec<double, 3>::Zero(), Vec<double, 3>::Zero(), -0.1, 0.1}, "c"),
                    Catch::Contains("radii (-0.1, 0.1)"));
  CHECK_THROWS_WITH(scene.add_polyline({}, "empty"), Catch::Contains("'empty'"));
  CHECK_THROWS_WITH(scene.add_cylinder({Vec<double, 3>::Zero(), Vec<double, 3>::Zero(), 0.1, 0.1}, "wheel"),
                    Catch::Contains("wheel.axis"));
  SvgStyle style;
  style.fill_opacity = 2;
  CHECK_THROWS_WITH(scene.add_capsule({}, "c", "", style), Catch::Contains("style.fill_opacity = 2"));
  SvgOptions options;
  options.pixels_per_meter = 0;
  CHECK_THROWS_WITH(render_svg(scene, options), Catch::Contains("SvgOptions.pixels_per_meter = 0"));
  options = {};
  options.views = {false, false, false};
  CHECK_THROWS_WITH(render_svg(scene, options), Catch::Contains("SvgOptions.views"));
  ArmPose<double> left, right;
  arm_forward_kinematics(HumanModel<double>(), left, Side::Left, ArmAngles<double>());
  arm_forward_kinematics(HumanModel<double>(), right, Side::Right, ArmAngles<double>());
  CHECK_THROWS_WITH(add_person(scene, HumanModel<double>(), right, left), Catch::Contains("`left` pose is a right"));
  CHECK(xml_well_formedness_error(render_svg(SvgScene())).empty());  // an empty scene still renders
}

TEST_CASE("viz: the PR2 is drawn with every collision primitive in every view", "[viz]") {
  const Pr2Model<double> pr2;
  SvgScene scene("robot");
  Vec<double, 7> arm;
  arm << -0.3, 0.2, -1.4, -1.2, 0.3, -0.8, 0.1;
  add_pr2(scene, pr2, RobotBasePose<double>(0.55, 0.85, -1.9, 0.25), arm);
  const std::string svg = render_svg(scene);
  REQUIRE(xml_well_formedness_error(svg).empty());
  for (SvgView view : {SvgView::Front, SvgView::Side, SvgView::Top})
    for (const auto& p : pr2.primitives())
      CHECK(count_occurrences(view_text(svg, view), std::string("data-part=\"pr2_") + p.name + "\"") == 1);
  CHECK(count_occurrences(svg, ">PR2 gripper</text>") == 1);
  CHECK_THROWS_WITH(add_pr2(scene, pr2, RobotBasePose<double>(std::nan(""), 0, 0, 0), arm), Catch::Contains("add_pr2"));
}

TEST_CASE("viz: any robot's collision shapes are drawn posed in every view", "[viz]") {
  // One revolute joint about z; the link carries one shape of each kind.
  std::vector<ChainJoint<double>> joints(1);
  std::vector<RobotJointDescription<double>> descriptions(1);
  descriptions[0].name = "j";
  descriptions[0].lower = descriptions[0].soft_lower = -1;
  descriptions[0].upper = descriptions[0].soft_upper = 1;
  const RobotChain<double> chain(
      "arm", "base", "link", joints, descriptions, Iso3<double>::Identity(),
      {{"base", "", -1, Iso3<double>::Identity()}, {"link", "base", 0, Iso3<double>::Identity()}});
  auto tetrahedron = std::make_shared<TriangleMesh>();
  tetrahedron->vertices = {Vec<double, 3>(0, 0, 0), Vec<double, 3>(0.1, 0, 0), Vec<double, 3>(0, 0.1, 0),
                           Vec<double, 3>(0, 0, 0.1)};
  tetrahedron->triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  std::vector<RobotShape> shapes = {
      box_shape("base", Vec<double, 3>(-0.2, -0.2, 0), Vec<double, 3>(0.2, 0.2, 0.3)),
      capsule_shape("link", Vec<double, 3>(0, 0, 0.3), Vec<double, 3>(0.5, 0, 0.3), 0.05)};
  RobotShape sphere, cylinder, mesh;
  sphere.link = cylinder.link = mesh.link = "link";
  sphere.kind = RobotShape::Kind::Sphere;
  sphere.size = Vec<double, 3>(0.06, 0, 0);
  sphere.X_LS.translation() = Vec<double, 3>(0.5, 0, 0.3);
  cylinder.kind = RobotShape::Kind::Cylinder;
  cylinder.size = Vec<double, 3>(0.04, 0.2, 0);
  mesh.kind = RobotShape::Kind::Mesh;
  mesh.mesh = tetrahedron;
  mesh.X_LS.translation() = Vec<double, 3>(0.6, 0, 0.3);
  shapes.insert(shapes.end(), {sphere, cylinder, mesh});
  const RobotCollisionModel model(chain, shapes);
  RobotCollisionData data(model);
  RobotChainData<double> frames(chain);
  forward_kinematics(chain, frames, ChainConfig<double>::Constant(1, 0.5));
  Iso3<double> X_WB = Iso3<double>::Identity();
  X_WB.translation() = Vec<double, 3>(1, -0.5, 0);
  pose_robot_collision(model, data, frames, X_WB);
  SvgScene scene("any robot");
  add_robot_shapes(scene, model, data, "robot_", "the arm");
  REQUIRE(scene.shapes().size() == 5);
  // The mesh's outline is its posed vertices; the capsule's ends are posed by the joint.
  CHECK(scene.shapes()[4].points.size() == 4);
  CHECK(scene.shapes()[4].points[0].isApprox(X_WB * frames.X_BT() * Vec<double, 3>(0.6, 0, 0.3), 1e-12));
  const std::string svg = render_svg(scene);
  REQUIRE(xml_well_formedness_error(svg).empty());
  for (SvgView view : {SvgView::Front, SvgView::Side, SvgView::Top})
    for (const char* part : {"robot_base_0", "robot_link_1", "robot_link_2", "robot_link_3", "robot_link_4"})
      CHECK(count_occurrences(view_text(svg, view), std::string("data-part=\"") + part + "\"") == 1);
  CHECK(count_occurrences(svg, ">the arm</text>") == 1);
}
