#pragma once
/// @file
/// The person's profile as JSON: measurements, per-arm range of motion, which arms the robot
/// dresses and in which order, candidate subtask sequences and the wheelchair. Strict parsing:
/// unknown keys, wrong types, missing required fields, non-finite or out-of-range numbers,
/// inconsistent ranges and absurd sizes are rejected with one InvalidArgument whose message starts
/// with the JSON path (`arms.left.rom.a3_deg.max: -5 is below min 0`).
///
/// Format (version 1; every field but `toorad_profile` and `name` is optional and defaults to the
/// 50th-percentile model; units are in the keys):
/// ```
/// { "toorad_profile": 1, "name": "short-arms",
///   "body": { "shoulder_half_width_m": 0.165, "shoulder_height_m": 1.0, ... },
///   "arms": { "left": { "upper_arm_length_m": 0.2, ..., "rom": { "a0_deg": {"min": -5, "max": 100}, ...,
///                        "max_upper_arm_elevation_deg": 0, "forearm_elevation_tolerance_deg": 30,
///                        "min_elbow_flexion_deg": 10, "upper_arm_heading_deg": {"min": 30, "max": 93},
///                        "elbow_coupling": [{"upper_arm_elevation_deg": 0, "elbow_min_deg": 20,
///                                            "elbow_max_deg": 100}] } },
///             "right": { ... } },
///   "dress": ["left", "right"],
///   "subtask_sequences": [["left_all", "right_all"], ["left_forearm", "left_upper_arm", ...]],
///   "wheelchair": true | false | { "seat_center_m": [0.1, 0, 0.45], ... } }
/// ```

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "toorad/body/human_model.hpp"
#include "toorad/body/measurements.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/check.hpp"
#include "toorad/dressing/subtask.hpp"

namespace toorad {

/// A parsed, validated profile.
struct Profile {
  std::string name;
  BodyMeasurements<double> body;
  RangeOfMotion<double> left_rom;
  RangeOfMotion<double> right_rom;
  std::vector<Side> dress = {Side::Left, Side::Right};  ///< arms the robot dresses, in order
  std::vector<std::vector<Subtask>> subtask_sequences;  ///< candidates for the planner's top level
  std::optional<WheelchairDimensions<double>> wheelchair = WheelchairDimensions<double>{};

  const RangeOfMotion<double>& rom(Side side) const noexcept { return side == Side::Left ? left_rom : right_rom; }
};

namespace detail {

/// Walks a JSON document with the current path, for error messages.
class ProfileReader {
 public:
  using json = nlohmann::json;
  ProfileReader(const json& node, std::string path) : node_(node), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InvalidArgument((path_.empty() ? std::string("profile") : path_) + ": " + message);
  }
  std::string child_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  const json& node() const noexcept { return node_; }

  /// The node must be an object whose keys are all in `allowed`.
  void expect_object(std::initializer_list<std::string_view> allowed) const {
    if (!node_.is_object()) fail("expected an object, got " + type_name(node_));
    for (const auto& item : node_.items()) {
      bool known = false;
      for (std::string_view key : allowed) known = known || item.key() == key;
      if (!known) ProfileReader(item.value(), child_path(item.key())).fail("unknown key");
    }
  }
  bool has(std::string_view key) const { return node_.contains(std::string(key)); }
  ProfileReader at(std::string_view key) const { return ProfileReader(node_.at(std::string(key)), child_path(key)); }

  /// A finite number in [lo, hi] (or (lo, hi] when lo_open).
  double number(double lo, double hi, bool lo_open = false) const {
    if (!node_.is_number()) fail("expected a number, got " + type_name(node_));
    const double v = node_.get<double>();
    if (!std::isfinite(v)) fail(format(v) + " is not finite");
    if (lo_open ? !(v > lo) : !(v >= lo)) fail(format(v) + (lo_open ? " must be > " : " must be >= ") + format(lo));
    if (!(v <= hi)) fail(format(v) + " must be <= " + format(hi));
    return v;
  }
  /// Replaces `value` by the number at `key` if present.
  void optional_number(std::string_view key, double& value, double lo, double hi, bool lo_open = false) const {
    if (has(key)) value = at(key).number(lo, hi, lo_open);
  }
  std::string string(std::size_t max_length) const {
    if (!node_.is_string()) fail("expected a string, got " + type_name(node_));
    const std::string s = node_.get<std::string>();
    if (s.empty()) fail("must not be empty");
    if (s.size() > max_length)
      fail("is " + std::to_string(s.size()) + " characters long, at most " + std::to_string(max_length) + " allowed");
    return s;
  }
  const json& array(std::size_t min_size, std::size_t max_size) const {
    if (!node_.is_array()) fail("expected an array, got " + type_name(node_));
    if (node_.size() < min_size || node_.size() > max_size)
      fail("has " + std::to_string(node_.size()) + " elements, expected " + std::to_string(min_size) + " to " +
           std::to_string(max_size));
    return node_;
  }
  ProfileReader element(std::size_t i) const {
    return ProfileReader(node_.at(i), path_ + "[" + std::to_string(i) + "]");
  }
  /// A 3-vector [x, y, z] with each entry in [lo, hi].
  Vec<double, 3> vector3(double lo, double hi) const {
    array(3, 3);
    return Vec<double, 3>(element(0).number(lo, hi), element(1).number(lo, hi), element(2).number(lo, hi));
  }

  static std::string format(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.12g", v);
    return buffer;
  }
  static std::string type_name(const json& j) { return j.is_null() ? "null" : j.type_name(); }

 private:
  const json& node_;
  std::string path_;
};

inline constexpr double kDegToRad = M_PI / 180.0;

/// Runs a scope in non-stop floating-point mode and restores the caller's environment (trap mask
/// and flags) afterwards: nlohmann parses numbers with strtod, which raises FE_OVERFLOW on inputs
/// like 1e999, and a caller that traps overflow must get an InvalidArgument, not SIGFPE.
class NonStopFloatingPoint {
 public:
  NonStopFloatingPoint() noexcept { std::feholdexcept(&saved_); }
  ~NonStopFloatingPoint() { std::fesetenv(&saved_); }
  NonStopFloatingPoint(const NonStopFloatingPoint&) = delete;
  NonStopFloatingPoint& operator=(const NonStopFloatingPoint&) = delete;

 private:
  std::fenv_t saved_;
};

/// Degrees for writing, rounded to 12 significant digits so that degrees → radians → degrees is
/// exact for any value written with at most 12 digits. (strtod, not std::stod: stod throws on
/// subnormal values such as 1e-320, which are valid angles here.)
inline double canonical_degrees(double radians) {
  return std::strtod(ProfileReader::format(radians / kDegToRad).c_str(), nullptr);
}

inline void read_rom(const ProfileReader& r, RangeOfMotion<double>& rom) {
  r.expect_object({"a0_deg", "a1_deg", "a2_deg", "a3_deg", "max_upper_arm_elevation_deg",
                   "forearm_elevation_tolerance_deg", "min_elbow_flexion_deg", "upper_arm_heading_deg",
                   "elbow_coupling"});
  const char* names[] = {"a0_deg", "a1_deg", "a2_deg", "a3_deg"};
  for (int i = 0; i < 4; ++i) {
    if (!r.has(names[i])) continue;
    const ProfileReader range = r.at(names[i]);
    range.expect_object({"min", "max"});
    double lo = rom.lower[i] / kDegToRad, hi = rom.upper[i] / kDegToRad;
    range.optional_number("min", lo, -360, 360);
    range.optional_number("max", hi, -360, 360);
    if (hi < lo) {  // blame the key the profile gave (max if both)
      if (range.has("max"))
        range.at("max").fail(ProfileReader::format(hi) + " is below min " + ProfileReader::format(lo));
      range.at("min").fail(ProfileReader::format(lo) + " is above max " + ProfileReader::format(hi));
    }
    rom.lower[i] = lo * kDegToRad;
    rom.upper[i] = hi * kDegToRad;
  }
  auto optional_angle = [&](const char* key, std::optional<double>& out, double lo, double hi) {
    if (r.has(key)) out = r.at(key).number(lo, hi) * kDegToRad;
  };
  optional_angle("max_upper_arm_elevation_deg", rom.max_upper_arm_elevation_rad, -90, 90);
  optional_angle("forearm_elevation_tolerance_deg", rom.forearm_elevation_tolerance_rad, 0, 90);
  optional_angle("min_elbow_flexion_deg", rom.min_elbow_flexion_rad, 0, 180);
  if (r.has("upper_arm_heading_deg")) {
    const ProfileReader h = r.at("upper_arm_heading_deg");
    h.expect_object({"min", "max"});
    if (!h.has("min") || !h.has("max")) h.fail("needs both min and max");
    const double lo = h.at("min").number(-180, 180), hi = h.at("max").number(-180, 180);
    if (hi < lo) h.at("max").fail(ProfileReader::format(hi) + " is below min " + ProfileReader::format(lo));
    rom.upper_arm_heading_rad = std::make_pair(lo * kDegToRad, hi * kDegToRad);
  }
  if (r.has("elbow_coupling")) {
    const ProfileReader table = r.at("elbow_coupling");
    const auto& points = table.array(2, 64);
    rom.elbow_coupling.clear();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const ProfileReader p = table.element(k);
      p.expect_object({"upper_arm_elevation_deg", "elbow_min_deg", "elbow_max_deg"});
      for (const char* key : {"upper_arm_elevation_deg", "elbow_min_deg", "elbow_max_deg"})
        if (!p.has(key)) p.fail(std::string("missing required key '") + key + "'");
      ElbowCouplingPoint<double> point;
      point.upper_arm_elevation_rad = p.at("upper_arm_elevation_deg").number(-90, 90) * kDegToRad;
      point.elbow_min_rad = p.at("elbow_min_deg").number(0, 180) * kDegToRad;
      point.elbow_max_rad = p.at("elbow_max_deg").number(0, 180) * kDegToRad;
      if (point.elbow_max_rad < point.elbow_min_rad)
        p.at("elbow_max_deg")
            .fail(ProfileReader::format(point.elbow_max_rad / kDegToRad) + " is below elbow_min_deg " +
                  ProfileReader::format(point.elbow_min_rad / kDegToRad));
      if (k > 0 && !(point.upper_arm_elevation_rad > rom.elbow_coupling.back().upper_arm_elevation_rad))
        p.at("upper_arm_elevation_deg").fail("elevations must increase along the table");
      rom.elbow_coupling.push_back(point);
    }
  }
}

inline void read_arm(const ProfileReader& r, ArmMeasurements<double>& a, RangeOfMotion<double>& rom) {
  r.expect_object({"upper_arm_length_m", "forearm_length_m", "hand_length_m", "upper_arm_proximal_radius_m",
                   "upper_arm_distal_radius_m", "forearm_proximal_radius_m", "forearm_distal_radius_m",
                   "hand_proximal_radius_m", "fist_radius_m", "rom"});
  r.optional_number("upper_arm_length_m", a.upper_arm_length_m, 0, 2, true);
  r.optional_number("forearm_length_m", a.forearm_length_m, 0, 2, true);
  r.optional_number("hand_length_m", a.hand_length_m, 0, 2, true);
  r.optional_number("upper_arm_proximal_radius_m", a.upper_arm_proximal_radius_m, 0, 0.499, true);
  r.optional_number("upper_arm_distal_radius_m", a.upper_arm_distal_radius_m, 0, 0.499, true);
  r.optional_number("forearm_proximal_radius_m", a.forearm_proximal_radius_m, 0, 0.499, true);
  r.optional_number("forearm_distal_radius_m", a.forearm_distal_radius_m, 0, 0.499, true);
  r.optional_number("hand_proximal_radius_m", a.hand_proximal_radius_m, 0, 0.499, true);
  r.optional_number("fist_radius_m", a.fist_radius_m, 0, 0.499, true);
  if (r.has("rom")) read_rom(r.at("rom"), rom);
}

inline void read_body(const ProfileReader& r, BodyMeasurements<double>& m) {
  r.expect_object({"shoulder_half_width_m",   "shoulder_height_m",     "shoulder_forward_m", "shoulder_above_pelvis_m",
                   "pelvis_radius_m",         "waist_height_m",        "waist_forward_m",    "waist_radius_m",
                   "chest_height_m",          "chest_radius_m",        "neck_height_m",      "neck_radius_m",
                   "head_top_height_m",       "head_radius_m",         "hip_half_width_m",   "thigh_length_m",
                   "thigh_proximal_radius_m", "thigh_distal_radius_m", "shin_length_m",      "shin_distal_radius_m"});
  r.optional_number("shoulder_half_width_m", m.shoulder_half_width_m, 0, 1, true);
  r.optional_number("shoulder_height_m", m.shoulder_height_m, 0, 3, true);
  r.optional_number("shoulder_forward_m", m.shoulder_forward_m, -2, 2);
  r.optional_number("shoulder_above_pelvis_m", m.shoulder_above_pelvis_m, 0, 2, true);
  r.optional_number("pelvis_radius_m", m.pelvis_radius_m, 0, 0.5, true);
  r.optional_number("waist_height_m", m.waist_height_m, 0, 2, true);
  r.optional_number("waist_forward_m", m.waist_forward_m, -0.5, 0.5);
  r.optional_number("waist_radius_m", m.waist_radius_m, 0, 0.5, true);
  r.optional_number("chest_height_m", m.chest_height_m, 0, 2, true);
  r.optional_number("chest_radius_m", m.chest_radius_m, 0, 0.5, true);
  r.optional_number("neck_height_m", m.neck_height_m, 0, 2, true);
  r.optional_number("neck_radius_m", m.neck_radius_m, 0, 0.5, true);
  r.optional_number("head_top_height_m", m.head_top_height_m, 0, 2, true);
  r.optional_number("head_radius_m", m.head_radius_m, 0, 0.5, true);
  r.optional_number("hip_half_width_m", m.hip_half_width_m, 0, 1, true);
  r.optional_number("thigh_length_m", m.thigh_length_m, 0, 2, true);
  r.optional_number("thigh_proximal_radius_m", m.thigh_proximal_radius_m, 0, 0.5, true);
  r.optional_number("thigh_distal_radius_m", m.thigh_distal_radius_m, 0, 0.5, true);
  r.optional_number("shin_length_m", m.shin_length_m, 0, 2, true);
  r.optional_number("shin_distal_radius_m", m.shin_distal_radius_m, 0, 0.5, true);
}

inline Side read_side(const ProfileReader& r) {
  const std::string s = r.string(16);
  if (s == "left") return Side::Left;
  if (s == "right") return Side::Right;
  r.fail("'" + s + "' is not a side (left or right)");
}

inline Subtask read_subtask(const ProfileReader& r) {
  const std::string s = r.string(32);
  for (Side side : {Side::Left, Side::Right})
    for (SubtaskKind kind : {SubtaskKind::WholeArm, SubtaskKind::Forearm, SubtaskKind::UpperArm})
      if (s == to_string(Subtask{side, kind})) return Subtask{side, kind};
  r.fail("'" + s + "' is not a subtask (<left|right>_<all|forearm|upper_arm>)");
}

/// Every dressed arm exactly once, whole or as forearm then upper arm; nothing else.
inline void check_sequence(const ProfileReader& r, const std::vector<Subtask>& seq, const std::vector<Side>& dress) {
  for (Side side : {Side::Left, Side::Right}) {
    int whole = 0, forearm = -1, upper = -1, count = 0;
    for (std::size_t k = 0; k < seq.size(); ++k) {
      if (seq[k].side != side) continue;
      ++count;
      if (seq[k].kind == SubtaskKind::WholeArm) ++whole;
      if (seq[k].kind == SubtaskKind::Forearm) forearm = int(k);
      if (seq[k].kind == SubtaskKind::UpperArm) upper = int(k);
    }
    const bool dressed = std::find(dress.begin(), dress.end(), side) != dress.end();
    const std::string arm = to_string(side);
    if (!dressed && count > 0) r.fail("dresses the " + arm + " arm, which 'dress' does not list");
    if (!dressed) continue;
    const bool split = whole == 0 && forearm >= 0 && upper >= 0 && count == 2;
    if (!(whole == 1 && count == 1) && !split)
      r.fail("must dress the " + arm + " arm exactly once: " + arm + "_all, or " + arm + "_forearm then " + arm +
             "_upper_arm");
    if (split && upper < forearm) r.fail(arm + "_upper_arm comes before " + arm + "_forearm");
  }
}

inline std::vector<std::vector<Subtask>> default_sequences(const std::vector<Side>& dress) {
  std::vector<Subtask> whole, split;
  for (Side side : dress) {
    whole.push_back({side, SubtaskKind::WholeArm});
    split.push_back({side, SubtaskKind::Forearm});
    split.push_back({side, SubtaskKind::UpperArm});
  }
  return {whole, split};
}

inline void read_wheelchair(const ProfileReader& r, std::optional<WheelchairDimensions<double>>& out) {
  if (r.node().is_boolean()) {
    out = r.node().get<bool>() ? std::optional<WheelchairDimensions<double>>(WheelchairDimensions<double>{})
                               : std::nullopt;
    return;
  }
  r.expect_object({"seat_center_m", "seat_size_m", "backrest_center_m", "backrest_size_m", "armrest_center_m",
                   "armrest_size_m", "caster_center_m", "caster_size_m", "wheel_center_m", "wheel_radius_m",
                   "wheel_width_m"});
  WheelchairDimensions<double> d;
  const std::pair<const char*, Vec<double, 3>*> centers[] = {{"seat_center_m", &d.seat_center_m},
                                                             {"backrest_center_m", &d.backrest_center_m},
                                                             {"armrest_center_m", &d.armrest_center_m},
                                                             {"caster_center_m", &d.caster_center_m},
                                                             {"wheel_center_m", &d.wheel_center_m}};
  const std::pair<const char*, Vec<double, 3>*> sizes[] = {{"seat_size_m", &d.seat_size_m},
                                                           {"backrest_size_m", &d.backrest_size_m},
                                                           {"armrest_size_m", &d.armrest_size_m},
                                                           {"caster_size_m", &d.caster_size_m}};
  for (const auto& [key, v] : centers)
    if (r.has(key)) *v = r.at(key).vector3(-3, 3);
  for (const auto& [key, v] : sizes)
    if (r.has(key)) *v = r.at(key).vector3(0, 3);
  r.optional_number("wheel_radius_m", d.wheel_radius_m, 0, 1.5, true);
  r.optional_number("wheel_width_m", d.wheel_width_m, 0, 1, true);
  out = d;
}

}  // namespace detail

/// Reads and validates a profile from a parsed JSON document.
/// @throws InvalidArgument whose message starts with the JSON path of the first problem.
inline Profile read_profile(const nlohmann::json& document) {
  using detail::ProfileReader;
  const ProfileReader root(document, "");
  root.expect_object({"toorad_profile", "name", "body", "arms", "dress", "subtask_sequences", "wheelchair"});
  for (const char* key : {"toorad_profile", "name"})
    if (!root.has(key)) root.fail(std::string("missing required key '") + key + "'");
  const double version = root.at("toorad_profile").number(1, 1);
  static_cast<void>(version);
  Profile p;
  p.name = root.at("name").string(200);
  if (root.has("body")) detail::read_body(root.at("body"), p.body);
  if (root.has("arms")) {
    const ProfileReader arms = root.at("arms");
    arms.expect_object({"left", "right"});
    if (arms.has("left")) detail::read_arm(arms.at("left"), p.body.left, p.left_rom);
    if (arms.has("right")) detail::read_arm(arms.at("right"), p.body.right, p.right_rom);
  }
  if (root.has("dress")) {
    const ProfileReader dress = root.at("dress");
    dress.array(1, 2);
    p.dress.clear();
    for (std::size_t k = 0; k < dress.node().size(); ++k) {
      const Side side = detail::read_side(dress.element(k));
      if (std::find(p.dress.begin(), p.dress.end(), side) != p.dress.end())
        dress.element(k).fail(std::string("lists the ") + to_string(side) + " arm twice");
      p.dress.push_back(side);
    }
  }
  if (root.has("subtask_sequences")) {
    const ProfileReader list = root.at("subtask_sequences");
    list.array(1, 16);
    for (std::size_t k = 0; k < list.node().size(); ++k) {
      const ProfileReader seq = list.element(k);
      seq.array(1, 4);
      std::vector<Subtask> subtasks;
      for (std::size_t i = 0; i < seq.node().size(); ++i) subtasks.push_back(detail::read_subtask(seq.element(i)));
      detail::check_sequence(seq, subtasks, p.dress);
      p.subtask_sequences.push_back(std::move(subtasks));
    }
  } else {
    p.subtask_sequences = detail::default_sequences(p.dress);
  }
  if (root.has("wheelchair")) detail::read_wheelchair(root.at("wheelchair"), p.wheelchair);
  // Cross-field checks of the models themselves (e.g. a radius larger than its segment).
  try {
    const HumanModel<double> model(p.body);
    static_cast<void>(model);
    validate_range_of_motion(p.left_rom, "arms.left.rom");
    validate_range_of_motion(p.right_rom, "arms.right.rom");
    if (p.wheelchair) static_cast<void>(Wheelchair<double>(*p.wheelchair));
  } catch (const InvalidArgument& e) {
    // The models name their own fields; translate those names into JSON paths.
    std::string message = e.what();
    for (const auto& [from, to] : {std::pair<const char*, const char*>{"BodyMeasurements.left.", "arms.left."},
                                   {"BodyMeasurements.right.", "arms.right."},
                                   {"BodyMeasurements.", "body."}}) {
      const std::size_t at = message.find(from);
      if (at != std::string::npos) message.replace(at, std::string_view(from).size(), to);
    }
    throw InvalidArgument(message);
  }
  return p;
}

/// Parses JSON text (at most 1 MiB) into a validated profile.
/// @throws InvalidArgument for malformed JSON (with nlohmann's position) or an invalid profile.
inline Profile parse_profile(std::string_view text) {
  TOORAD_CHECK(text.size() <= (1u << 20), "profile: ", text.size(), " bytes is larger than the 1 MiB allowed");
  nlohmann::json document;
  try {
    const detail::NonStopFloatingPoint quiet;
    document = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {  // parse errors, number overflow (1e999), …
    throw InvalidArgument(std::string("profile: not valid JSON: ") + e.what());
  }
  return read_profile(document);
}

/// Reads a profile file.
/// @throws InvalidArgument if the file cannot be read or is not a valid profile.
inline Profile load_profile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  TOORAD_CHECK(in.good(), "profile: cannot open '", path, "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_profile(text.str());
}

/// The canonical JSON of a profile: every field written (defaults included), in a fixed order;
/// angles in degrees rounded to 12 significant digits, so write(read(write(p))) == write(p).
inline nlohmann::ordered_json write_profile(const Profile& p) {
  using detail::canonical_degrees;
  using nlohmann::ordered_json;
  auto vec3 = [](const Vec<double, 3>& v) { return ordered_json::array({v.x(), v.y(), v.z()}); };
  auto arm = [&](const ArmMeasurements<double>& a, const RangeOfMotion<double>& rom) {
    ordered_json j;
    j["upper_arm_length_m"] = a.upper_arm_length_m;
    j["forearm_length_m"] = a.forearm_length_m;
    j["hand_length_m"] = a.hand_length_m;
    j["upper_arm_proximal_radius_m"] = a.upper_arm_proximal_radius_m;
    j["upper_arm_distal_radius_m"] = a.upper_arm_distal_radius_m;
    j["forearm_proximal_radius_m"] = a.forearm_proximal_radius_m;
    j["forearm_distal_radius_m"] = a.forearm_distal_radius_m;
    j["hand_proximal_radius_m"] = a.hand_proximal_radius_m;
    j["fist_radius_m"] = a.fist_radius_m;
    ordered_json r;
    const char* names[] = {"a0_deg", "a1_deg", "a2_deg", "a3_deg"};
    for (int i = 0; i < 4; ++i)
      r[names[i]] = ordered_json{{"min", canonical_degrees(rom.lower[i])}, {"max", canonical_degrees(rom.upper[i])}};
    if (rom.max_upper_arm_elevation_rad)
      r["max_upper_arm_elevation_deg"] = canonical_degrees(*rom.max_upper_arm_elevation_rad);
    if (rom.forearm_elevation_tolerance_rad)
      r["forearm_elevation_tolerance_deg"] = canonical_degrees(*rom.forearm_elevation_tolerance_rad);
    if (rom.min_elbow_flexion_rad) r["min_elbow_flexion_deg"] = canonical_degrees(*rom.min_elbow_flexion_rad);
    if (rom.upper_arm_heading_rad)
      r["upper_arm_heading_deg"] = ordered_json{{"min", canonical_degrees(rom.upper_arm_heading_rad->first)},
                                                {"max", canonical_degrees(rom.upper_arm_heading_rad->second)}};
    if (!rom.elbow_coupling.empty()) {
      ordered_json table = ordered_json::array();
      for (const auto& point : rom.elbow_coupling)
        table.push_back(ordered_json{{"upper_arm_elevation_deg", canonical_degrees(point.upper_arm_elevation_rad)},
                                     {"elbow_min_deg", canonical_degrees(point.elbow_min_rad)},
                                     {"elbow_max_deg", canonical_degrees(point.elbow_max_rad)}});
      r["elbow_coupling"] = table;
    }
    j["rom"] = r;
    return j;
  };
  const BodyMeasurements<double>& m = p.body;
  ordered_json j;
  j["toorad_profile"] = 1;
  j["name"] = p.name;
  j["body"] = ordered_json{{"shoulder_half_width_m", m.shoulder_half_width_m},
                           {"shoulder_height_m", m.shoulder_height_m},
                           {"shoulder_forward_m", m.shoulder_forward_m},
                           {"shoulder_above_pelvis_m", m.shoulder_above_pelvis_m},
                           {"pelvis_radius_m", m.pelvis_radius_m},
                           {"waist_height_m", m.waist_height_m},
                           {"waist_forward_m", m.waist_forward_m},
                           {"waist_radius_m", m.waist_radius_m},
                           {"chest_height_m", m.chest_height_m},
                           {"chest_radius_m", m.chest_radius_m},
                           {"neck_height_m", m.neck_height_m},
                           {"neck_radius_m", m.neck_radius_m},
                           {"head_top_height_m", m.head_top_height_m},
                           {"head_radius_m", m.head_radius_m},
                           {"hip_half_width_m", m.hip_half_width_m},
                           {"thigh_length_m", m.thigh_length_m},
                           {"thigh_proximal_radius_m", m.thigh_proximal_radius_m},
                           {"thigh_distal_radius_m", m.thigh_distal_radius_m},
                           {"shin_length_m", m.shin_length_m},
                           {"shin_distal_radius_m", m.shin_distal_radius_m}};
  j["arms"] = ordered_json{{"left", arm(m.left, p.left_rom)}, {"right", arm(m.right, p.right_rom)}};
  ordered_json dress = ordered_json::array();
  for (Side side : p.dress) dress.push_back(to_string(side));
  j["dress"] = dress;
  ordered_json sequences = ordered_json::array();
  for (const auto& seq : p.subtask_sequences) {
    ordered_json s = ordered_json::array();
    for (const Subtask& t : seq) s.push_back(to_string(t));
    sequences.push_back(s);
  }
  j["subtask_sequences"] = sequences;
  if (!p.wheelchair) {
    j["wheelchair"] = false;
  } else {
    const WheelchairDimensions<double>& d = *p.wheelchair;
    j["wheelchair"] = ordered_json{{"seat_center_m", vec3(d.seat_center_m)},
                                   {"seat_size_m", vec3(d.seat_size_m)},
                                   {"backrest_center_m", vec3(d.backrest_center_m)},
                                   {"backrest_size_m", vec3(d.backrest_size_m)},
                                   {"armrest_center_m", vec3(d.armrest_center_m)},
                                   {"armrest_size_m", vec3(d.armrest_size_m)},
                                   {"caster_center_m", vec3(d.caster_center_m)},
                                   {"caster_size_m", vec3(d.caster_size_m)},
                                   {"wheel_center_m", vec3(d.wheel_center_m)},
                                   {"wheel_radius_m", d.wheel_radius_m},
                                   {"wheel_width_m", d.wheel_width_m}};
  }
  return j;
}

/// The built-in profile: the 50th-percentile model with the authors' forearm window (±30° of
/// horizontal) on both arms, dressing left then right — the same as
/// examples/data/profiles/50th-percentile.json.
inline Profile default_profile() {
  Profile p;
  p.name = "50th-percentile";
  p.left_rom.forearm_elevation_tolerance_rad = 30 * M_PI / 180;
  p.right_rom.forearm_elevation_tolerance_rad = 30 * M_PI / 180;
  p.subtask_sequences = detail::default_sequences(p.dress);
  return p;
}

namespace detail {
/// 64-bit FNV-1a of a byte string.
inline std::uint64_t fnv1a(std::string_view bytes) noexcept {
  std::uint64_t h = 14695981039346656037ULL;
  for (char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}
/// 16 lowercase hex digits.
inline std::string hex64(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}
}  // namespace detail

/// Hash of the whole canonical profile (write_profile), 16 hex digits: two profiles with the same
/// hash plan the same.
inline std::string profile_hash(const Profile& p) { return detail::hex64(detail::fnv1a(write_profile(p).dump())); }

/// Hash of what a sleeve map depends on — the body, both arms (measurements and range of motion)
/// and the wheelchair, not the name or the subtask sequences — 16 hex digits.
inline std::string model_hash(const Profile& p) {
  const nlohmann::ordered_json j = write_profile(p);
  const nlohmann::ordered_json model{{"body", j["body"]}, {"arms", j["arms"]}, {"wheelchair", j["wheelchair"]}};
  return detail::hex64(detail::fnv1a(model.dump()));
}

}  // namespace toorad
