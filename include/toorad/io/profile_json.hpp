#pragma once
/// @file
/// The person's profile as JSON: measurements, per-arm range of motion, which arms the robot
/// dresses and in which order, candidate subtask sequences and the wheelchair. Strict parsing:
/// unknown keys, wrong types, missing required fields, non-finite or out-of-range numbers,
/// inconsistent ranges and absurd sizes are rejected with one InvalidArgument that names the file,
/// the JSON path and the value (`p.json: arms.left.rom.a3_deg.max: -5 is below min 0`). The fields
/// of the body, the arms and the wheelchair are listed once, with their bounds, next to their
/// structs (visit_body_fields, visit_arm_fields, visit_wheelchair_fields).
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
///   "assistance": "pull" | "hold_out" | "either",
///   "wheelchair": true | false | { "seat_center_m": [0.1, 0, 0.45], ... } }
/// ```
/// `assistance` (default "pull"): whether the robot pulls every sleeve, the person puts each
/// forearm through a sleeve the robot holds out, or the planner compares both (assisted_sequences).
/// A subtask sequence may also name a held forearm itself ("left_forearm_held").

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "toorad/body/human_model.hpp"
#include "toorad/body/measurements.hpp"
#include "toorad/body/profile.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/io/json_reader.hpp"

namespace toorad {

namespace detail {

inline constexpr double kDegToRad = kPi / 180.0;

/// Degrees for writing, rounded to 12 significant digits so that degrees → radians → degrees is
/// exact for any value written with at most 12 digits. (strtod, not std::stod: stod throws on
/// subnormal values such as 1e-320, which are valid angles here.)
inline double canonical_degrees(double radians) {
  return std::strtod(format_number(radians / kDegToRad).c_str(), nullptr);
}

inline void read_rom(const JsonReader& r, RangeOfMotion<double>& rom) {
  r.expect_object({"a0_deg", "a1_deg", "a2_deg", "a3_deg", "max_upper_arm_elevation_deg",
                   "forearm_elevation_tolerance_deg", "min_elbow_flexion_deg", "upper_arm_heading_deg",
                   "elbow_coupling"});
  const char* names[] = {"a0_deg", "a1_deg", "a2_deg", "a3_deg"};
  for (int i = 0; i < 4; ++i) {
    if (!r.has(names[i])) continue;
    const JsonReader range = r.at(names[i]);
    range.expect_object({"min", "max"});
    double lo = rom.lower[i] / kDegToRad, hi = rom.upper[i] / kDegToRad;
    if (range.has("min")) lo = range.at("min").number({-360, 360});
    if (range.has("max")) hi = range.at("max").number({-360, 360});
    if (hi < lo) {  // blame the key the profile gave (max if both)
      if (range.has("max")) range.at("max").fail(format_number(hi) + " is below min " + format_number(lo));
      range.at("min").fail(format_number(lo) + " is above max " + format_number(hi));
    }
    rom.lower[i] = lo * kDegToRad;
    rom.upper[i] = hi * kDegToRad;
  }
  auto optional_angle = [&](const char* key, std::optional<double>& out, FieldBounds bounds) {
    if (r.has(key)) out = r.at(key).number(bounds) * kDegToRad;
  };
  optional_angle("max_upper_arm_elevation_deg", rom.max_upper_arm_elevation_rad, {-90, 90});
  optional_angle("forearm_elevation_tolerance_deg", rom.forearm_elevation_tolerance_rad, {0, 90});
  optional_angle("min_elbow_flexion_deg", rom.min_elbow_flexion_rad, {0, 180});
  if (r.has("upper_arm_heading_deg")) {
    const JsonReader h = r.at("upper_arm_heading_deg");
    h.expect_object({"min", "max"});
    const double lo = h.at("min").number({-180, 180}), hi = h.at("max").number({-180, 180});
    if (hi < lo) h.at("max").fail(format_number(hi) + " is below min " + format_number(lo));
    rom.upper_arm_heading_rad = std::make_pair(lo * kDegToRad, hi * kDegToRad);
  }
  if (r.has("elbow_coupling")) {
    const JsonReader table = r.at("elbow_coupling");
    const std::size_t n = table.array(2, 64);
    rom.elbow_coupling.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const JsonReader p = table.element(k);
      p.expect_object({"upper_arm_elevation_deg", "elbow_min_deg", "elbow_max_deg"});
      ElbowCouplingPoint<double> point;
      point.upper_arm_elevation_rad = p.at("upper_arm_elevation_deg").number({-90, 90}) * kDegToRad;
      point.elbow_min_rad = p.at("elbow_min_deg").number({0, 180}) * kDegToRad;
      point.elbow_max_rad = p.at("elbow_max_deg").number({0, 180}) * kDegToRad;
      if (point.elbow_max_rad < point.elbow_min_rad)
        p.at("elbow_max_deg")
            .fail(format_number(point.elbow_max_rad / kDegToRad) + " is below elbow_min_deg " +
                  format_number(point.elbow_min_rad / kDegToRad));
      if (k > 0 && !(point.upper_arm_elevation_rad > rom.elbow_coupling.back().upper_arm_elevation_rad))
        p.at("upper_arm_elevation_deg").fail("elevations must increase along the table");
      rom.elbow_coupling.push_back(point);
    }
  }
}

inline constexpr auto kVisitArmFields = [](auto& a, auto&& visit) { visit_arm_fields(a, visit); };
inline constexpr auto kVisitBodyFields = [](auto& m, auto&& visit) { visit_body_fields(m, visit); };
inline constexpr auto kVisitWheelchairFields = [](auto& d, auto&& visit) { visit_wheelchair_fields(d, visit); };

inline void read_arm(const JsonReader& r, ArmMeasurements<double>& a, RangeOfMotion<double>& rom) {
  r.read_fields(a, kVisitArmFields, {"rom"});
  if (r.has("rom")) read_rom(r.at("rom"), rom);
}

/// A side's name ("left" or "right"), for every file that names one.
inline Side read_side(const JsonReader& r) {
  const std::string s = r.string(16);
  const std::optional<Side> side = parse_side(s);
  if (!side) r.fail("'" + s + "' is not a side (left or right)");
  return *side;
}

/// A list of one or two distinct arms (["left", "right"]), for every file that names the arms to dress.
inline std::vector<Side> read_arms(const JsonReader& r) {
  const std::size_t n = r.array(1, 2);
  std::vector<Side> arms;
  for (std::size_t k = 0; k < n; ++k) {
    const Side side = read_side(r.element(k));
    if (std::find(arms.begin(), arms.end(), side) != arms.end())
      r.element(k).fail(std::string("lists the ") + to_string(side) + " arm twice");
    arms.push_back(side);
  }
  return arms;
}

/// A subtask's name ("left_all", …), for every file that names one (profiles and plans).
inline Subtask read_subtask(const JsonReader& r) {
  const std::string s = r.string(32);
  const std::optional<Subtask> subtask = parse_subtask(s);
  if (!subtask) r.fail("'" + s + "' is not a subtask (<left|right>_<all|forearm|upper_arm>)");
  return *subtask;
}

inline void read_wheelchair(const JsonReader& r, std::optional<WheelchairDimensions<double>>& out) {
  if (r.node().is_boolean()) {
    out = r.boolean() ? std::optional<WheelchairDimensions<double>>(WheelchairDimensions<double>{}) : std::nullopt;
    return;
  }
  WheelchairDimensions<double> d;
  r.read_fields(d, kVisitWheelchairFields);
  out = d;
}

}  // namespace detail

/// Reads and validates a profile from a parsed JSON document; `document` names it in messages
/// (the file's path, or "profile").
/// @throws InvalidArgument "<document>: <JSON path>: <what is wrong>" for the first problem.
inline Profile read_profile(const nlohmann::json& json, const std::string& document = "profile") {
  using detail::JsonReader;
  const JsonReader root(json, document);
  root.expect_object(
      {"toorad_profile", "name", "body", "arms", "dress", "subtask_sequences", "assistance", "wheelchair"});
  static_cast<void>(root.at("toorad_profile").number({1, 1}));
  Profile p;
  p.name = root.at("name").string(200);
  if (root.has("body")) root.at("body").read_fields(p.body, detail::kVisitBodyFields);
  if (root.has("arms")) {
    const JsonReader arms = root.at("arms");
    arms.expect_object({"left", "right"});
    if (arms.has("left")) detail::read_arm(arms.at("left"), p.body.left, p.left_rom);
    if (arms.has("right")) detail::read_arm(arms.at("right"), p.body.right, p.right_rom);
  }
  if (root.has("dress")) p.dress = detail::read_arms(root.at("dress"));
  if (root.has("subtask_sequences")) {
    const JsonReader list = root.at("subtask_sequences");
    const std::size_t n = list.array(1, 16);
    for (std::size_t k = 0; k < n; ++k) {
      const JsonReader seq = list.element(k);
      const std::size_t m = seq.array(1, 4);
      std::vector<Subtask> subtasks;
      for (std::size_t i = 0; i < m; ++i) subtasks.push_back(detail::read_subtask(seq.element(i)));
      const std::string error = subtask_sequence_error(subtasks, p.dress);
      if (!error.empty()) seq.fail(error);
      p.subtask_sequences.push_back(std::move(subtasks));
    }
  } else {
    p.subtask_sequences = default_subtask_sequences(p.dress);
  }
  if (root.has("assistance")) {
    const JsonReader assistance = root.at("assistance");
    const std::string name = assistance.string(32);
    const std::optional<AssistanceChoice> choice = parse_assistance_choice(name);
    if (!choice) assistance.fail("'" + name + "': must be pull, hold_out or either");
    p.assistance = *choice;
    if (p.assistance != AssistanceChoice::Pull &&
        assisted_sequences(p.subtask_sequences, AssistanceChoice::HoldOut).empty())
      assistance.fail("'" + name +
                      "': no subtask sequence has a forearm subtask to hold the sleeve out for (list a sequence "
                      "with <arm>_forearm, <arm>_upper_arm)");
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
    root.fail(message);
  }
  return p;
}

/// Parses JSON text (at most 1 MiB) into a validated profile; `document` names it in messages.
/// @throws InvalidArgument for malformed JSON (with nlohmann's position) or an invalid profile.
inline Profile parse_profile(std::string_view text, const std::string& document = "profile") {
  return read_profile(detail::parse_json_text(text, document, std::size_t(1) << 20), document);
}

/// Reads a profile file; messages name the file.
/// @throws InvalidArgument if the file cannot be read or is not a valid profile.
inline Profile load_profile(const std::string& path) {
  return parse_profile(detail::read_text_file(path, "profile", std::size_t(1) << 20), path);
}

/// The canonical JSON of a profile: every field written (defaults included; `assistance` only when
/// it is not "pull", so that the hashes of profiles written before it existed stay), in a fixed
/// order; angles in degrees rounded to 12 significant digits, so write(read(write(p))) == write(p).
inline nlohmann::ordered_json write_profile(const Profile& p) {
  using detail::canonical_degrees;
  using nlohmann::ordered_json;
  auto arm = [&](const ArmMeasurements<double>& a, const RangeOfMotion<double>& rom) {
    ordered_json j = ordered_json::object();
    detail::write_fields(j, a, detail::kVisitArmFields);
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
  ordered_json j;
  j["toorad_profile"] = 1;
  j["name"] = p.name;
  ordered_json body = ordered_json::object();
  detail::write_fields(body, p.body, detail::kVisitBodyFields);
  j["body"] = body;
  j["arms"] = ordered_json{{"left", arm(p.body.left, p.left_rom)}, {"right", arm(p.body.right, p.right_rom)}};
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
  if (p.assistance != AssistanceChoice::Pull) j["assistance"] = to_string(p.assistance);  // "pull" unwritten
  if (!p.wheelchair) {
    j["wheelchair"] = false;
  } else {
    ordered_json wheelchair = ordered_json::object();
    detail::write_fields(wheelchair, *p.wheelchair, detail::kVisitWheelchairFields);
    j["wheelchair"] = wheelchair;
  }
  return j;
}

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
