// Draws a person's profile (body, wheelchair, both arms in a given pose) as an SVG with front,
// side and top views, and reports whether the pose is inside each arm's range of motion and free
// of collisions.
//
//   show_profile [--profile P.json] [--pose a0,a1,a2,a3] [--arm left|right|both] [--out person.svg]
//
// --pose is in degrees (docs/conventions.md: abduction, horizontal adduction, forward flexion, elbow
// flexion) and applies to --arm (default both; the other arm hangs at rest). Without --profile the
// built-in 50th-percentile model is drawn. Exit code 0 on success, 2 on a bad argument or profile
// (the validation message goes to stderr), 1 when the output cannot be written.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/profile.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/self_collision.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/core/check.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/viz/svg.hpp>
#include <toorad/viz/svg_person.hpp>

#include "cli.hpp"

namespace {

struct Arguments {
  std::string profile;
  toorad::ArmAngles<double> pose_deg = toorad::ArmAngles<double>();
  bool left = true, right = true;
  std::string out = "person.svg";
};

toorad::ArmAngles<double> parse_pose(const std::string& text) {
  std::vector<double> v;
  try {
    v = toorad_examples::parse_number_list("--pose", text);
  } catch (const toorad::InvalidArgument&) {  // said below, with the whole argument
  }
  if (v.size() != 4 || !std::all_of(v.begin(), v.end(), [](double x) { return std::abs(x) <= 360; }))
    throw toorad::InvalidArgument("--pose '" + text +
                                  "': expected four finite angles a0,a1,a2,a3 in degrees (|a| <= 360)");
  return toorad::ArmAngles<double>(v[0], v[1], v[2], v[3]);
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    toorad_examples::refuse_repeat(seen, arg);
    auto next = [&] { return toorad_examples::option_value(argc, argv, i); };
    if (arg == "--profile") {
      a.profile = next();
    } else if (arg == "--pose") {
      a.pose_deg = parse_pose(next());
    } else if (arg == "--arm") {
      const std::string v = next();
      if (v != "left" && v != "right" && v != "both")
        throw toorad::InvalidArgument("--arm '" + v + "': must be left, right or both");
      a.left = v != "right";
      a.right = v != "left";
    } else if (arg == "--out") {
      a.out = next();
    } else if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: show_profile [--profile P.json] [--pose a0,a1,a2,a3] [--arm left|right|both] [--out person.svg]\n");
      std::exit(0);
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    }
  }
  return a;
}

// One line about an arm's pose: range of motion, self-collision, wheelchair.
std::string assess(const toorad::HumanModel<double>& model, const toorad::Profile& profile,
                   const toorad::Wheelchair<double>* chair, const toorad::ArmAngles<double>& a,
                   const toorad::ArmPose<double>& pose) {
  std::ostringstream os;
  os << to_string(pose.side) << " arm: ";
  const auto rom = toorad::check_range_of_motion(profile.rom(pose.side), a, pose);
  if (rom.feasible) {
    os << "inside its range of motion";
  } else {
    os << "outside its range of motion (" << to_string(rom.first_violated) << " by "
       << rom.violation * 180 / toorad::kPi << " deg)";
  }
  const auto self = toorad::check_self_collision(model, pose);
  if (self.colliding)
    os << "; " << to_string(self.arm_part) << " overlaps " << to_string(self.obstacle) << " by "
       << self.penetration * 1000 << " mm";
  if (chair) {
    const auto hit = toorad::check_wheelchair_collision(*chair, pose);
    if (hit.colliding)
      os << "; " << to_string(hit.arm_part) << " hits the wheelchair " << to_string(hit.chair_part) << " by "
         << hit.penetration * 1000 << " mm";
  }
  if (!self.colliding && !(chair && check_wheelchair_collision(*chair, pose).colliding)) os << "; no collision";
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  toorad::Profile profile;
  try {
    args = parse(argc, argv);
    profile = args.profile.empty() ? toorad::default_profile() : toorad::load_profile(args.profile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "show_profile: %s\n", e.what());
    return 2;
  }
  const toorad::HumanModel<double> model(profile.body);
  std::optional<toorad::Wheelchair<double>> chair;
  if (profile.wheelchair) chair.emplace(*profile.wheelchair);

  const toorad::ArmAngles<double> a(args.pose_deg.coeffs() * (toorad::kPi / 180));
  const toorad::ArmAngles<double> rest = toorad::ArmAngles<double>();
  toorad::ArmPose<double> left, right;
  toorad::arm_forward_kinematics(model, left, toorad::Side::Left, args.left ? a : rest);
  toorad::arm_forward_kinematics(model, right, toorad::Side::Right, args.right ? a : rest);

  std::ostringstream pose_text;
  pose_text << "pose (deg) a0 " << args.pose_deg[0] << ", a1 " << args.pose_deg[1] << ", a2 " << args.pose_deg[2]
            << ", a3 " << args.pose_deg[3] << " on "
            << (args.left && args.right ? "both arms"
                : args.left             ? "the left arm"
                                        : "the right arm")
            << (args.left && args.right ? "" : " (the other hangs at rest)");
  toorad::SvgScene scene("toorad profile: " + profile.name);
  scene.add_note(pose_text.str());
  if (chair) toorad::add_wheelchair(scene, *chair);
  toorad::add_person(scene, model, left, right);
  for (const auto* pose : {&left, &right}) {
    const bool posed = pose->side == toorad::Side::Left ? args.left : args.right;
    const std::string line = assess(model, profile, chair ? &*chair : nullptr, posed ? a : rest, *pose);
    scene.add_note(line);
    std::fprintf(stderr, "show_profile: %s\n", line.c_str());
  }
  if (!chair) scene.add_note("no wheelchair in this profile");

  std::ofstream out(args.out, std::ios::binary);
  out << toorad::render_svg(scene);
  out.close();
  if (!out) {
    std::fprintf(stderr, "show_profile: cannot write '%s'\n", args.out.c_str());
    return 1;
  }
  std::printf("wrote %s\n", args.out.c_str());
  return 0;
}
