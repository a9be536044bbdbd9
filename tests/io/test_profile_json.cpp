#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <toorad/body/human_model.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/io/execution_json.hpp>
#include <toorad/io/profile_json.hpp>

using namespace toorad;
using nlohmann::json;

namespace {
const char* const kProfiles[] = {"50th-percentile",          "short-arms",     "long-arms",       "limited-shoulder",
                                 "right-forearm-amputation", "one-arm-assist", "holds-sleeve-out"};
std::string profile_path(const std::string& name) {
  return std::string(TOORAD_EXAMPLES_DATA_DIR) + "/profiles/" + name + ".json";
}
json base() {
  return json::parse(R"({"toorad_profile": 1, "name": "test",
    "arms": {"left": {"rom": {"elbow_coupling": [
      {"upper_arm_elevation_deg": -90, "elbow_min_deg": 0, "elbow_max_deg": 135},
      {"upper_arm_elevation_deg": 0, "elbow_min_deg": 20, "elbow_max_deg": 100}]}}}})");
}
}  // namespace

TEST_CASE("io: every example profile parses and builds a model", "[io]") {
  for (const char* name : kProfiles) {
    CAPTURE(name);
    const Profile p = load_profile(profile_path(name));
    REQUIRE(p.name == name);
    REQUIRE_NOTHROW(HumanModel<double>(p.body));
    REQUIRE(p.left_rom.forearm_elevation_tolerance_rad.has_value());
    REQUIRE_FALSE(p.subtask_sequences.empty());
  }
  const Profile amputation = load_profile(profile_path("right-forearm-amputation"));
  REQUIRE(amputation.body.right.forearm_length_m == 0.21);
  REQUIRE(amputation.body.left.forearm_length_m == 0.24);
  const Profile one = load_profile(profile_path("one-arm-assist"));
  REQUIRE(one.dress == std::vector<Side>{Side::Left});
  REQUIRE(one.subtask_sequences.size() == 2);
  const Profile limited = load_profile(profile_path("limited-shoulder"));
  REQUIRE(*limited.left_rom.max_upper_arm_elevation_rad == 0.0);
  REQUIRE(*limited.right_rom.min_elbow_flexion_rad == Approx(30 * toorad::kPi / 180));
}

TEST_CASE("io: a minimal profile is the 50th-percentile default", "[io]") {
  const Profile p = parse_profile(R"({"toorad_profile": 1, "name": "x"})");
  REQUIRE(p.body.left.upper_arm_length_m == BodyMeasurements<double>{}.left.upper_arm_length_m);
  REQUIRE(p.left_rom.upper == RangeOfMotion<double>{}.upper);
  REQUIRE(p.dress == std::vector<Side>{Side::Left, Side::Right});
  REQUIRE(p.subtask_sequences.size() == 2);  // whole arms; each arm split in two
  REQUIRE(to_string(p.subtask_sequences[1][1]) == "left_upper_arm");
  REQUIRE(p.wheelchair.has_value());
  REQUIRE_FALSE(parse_profile(R"({"toorad_profile": 1, "name": "x", "wheelchair": false})").wheelchair.has_value());
}

TEST_CASE("io: writing is canonical and reading it back is exact", "[io]") {
  for (const char* name : kProfiles) {
    CAPTURE(name);
    const Profile p = load_profile(profile_path(name));
    const auto canonical = write_profile(p);
    const Profile again = parse_profile(canonical.dump());
    REQUIRE(write_profile(again) == canonical);
    REQUIRE(again.left_rom.lower == p.left_rom.lower);
    REQUIRE(again.right_rom.upper == p.right_rom.upper);
    REQUIRE(again.body.right.fist_radius_m == p.body.right.fist_radius_m);
    REQUIRE(again.subtask_sequences == p.subtask_sequences);
  }
  const Profile coupled = read_profile(base());
  REQUIRE(write_profile(parse_profile(write_profile(coupled).dump())) == write_profile(coupled));
}

TEST_CASE("io: a profile's assistance is read and written only when it is not pull", "[io]") {
  const Profile pull = load_profile(profile_path("50th-percentile"));
  CHECK(pull.assistance == AssistanceChoice::Pull);
  CHECK_FALSE(write_profile(pull).contains("assistance"));  // earlier profiles' hashes stay
  const Profile held = load_profile(profile_path("holds-sleeve-out"));
  CHECK(held.assistance == AssistanceChoice::HoldOut);
  CHECK(write_profile(held)["assistance"] == "hold_out");
  CHECK(model_hash(held) == model_hash(pull));  // the same body: the same maps
  CHECK(profile_hash(held) != profile_hash(pull));
  json j = base();
  j["subtask_sequences"] = json::array({json::array({"left_forearm_held", "left_upper_arm", "right_all"})});
  const Profile named = read_profile(j);
  REQUIRE(named.subtask_sequences.size() == 1);
  CHECK(named.subtask_sequences[0][0] == Subtask{Side::Left, SubtaskKind::Forearm, Assistance::HoldOut});
  CHECK(write_profile(named)["subtask_sequences"][0][0] == "left_forearm_held");
}

TEST_CASE("io: malformed profiles are rejected with the JSON path in the message", "[io]") {
  struct Case {
    const char* expected;
    std::function<void(json&)> edit;
  };
  const std::vector<Case> cases = {
      {"profile: expected an object, got array", [](json& j) { j = json::array(); }},
      {"profile: toorad_profile: missing", [](json& j) { j.erase("toorad_profile"); }},
      {"profile: name: missing", [](json& j) { j.erase("name"); }},
      {"toorad_profile: 2 must be <= 1", [](json& j) { j["toorad_profile"] = 2; }},
      {"toorad_profile: expected a number, got string", [](json& j) { j["toorad_profile"] = "1"; }},
      {"name: must not be empty", [](json& j) { j["name"] = ""; }},
      {"name: is 300 characters long", [](json& j) { j["name"] = std::string(300, 'x'); }},
      {"name: expected a string, got number", [](json& j) { j["name"] = 5; }},
      {"nmae: unknown key", [](json& j) { j["nmae"] = "typo"; }},
      {"body.height_m: unknown key", [](json& j) { j["body"]["height_m"] = 1.7; }},
      {"body: expected an object, got array", [](json& j) { j["body"] = json::array(); }},
      {"body.shoulder_height_m: -1 must be > 0", [](json& j) { j["body"]["shoulder_height_m"] = -1; }},
      {"body.shoulder_height_m: expected a number, got string",
       [](json& j) { j["body"]["shoulder_height_m"] = "tall"; }},
      {"body.shoulder_height_m: inf is not finite", [](json& j) { j["body"]["shoulder_height_m"] = INFINITY; }},
      {"body.shoulder_half_width_m: 0 must be > 0", [](json& j) { j["body"]["shoulder_half_width_m"] = 0; }},
      {"body.shoulder_half_width_m: 5 must be <= 1", [](json& j) { j["body"]["shoulder_half_width_m"] = 5; }},
      {"body.shoulder_height_m = 0.3: must exceed shoulder_above_pelvis_m",
       [](json& j) { j["body"]["shoulder_height_m"] = 0.3; }},
      {"body.chest_height_m = 0.2: must exceed waist_height_m", [](json& j) { j["body"]["chest_height_m"] = 0.2; }},
      {"body.shoulder_forward_m: -3 must be >= -2", [](json& j) { j["body"]["shoulder_forward_m"] = -3; }},
      {"body.neck_height_m: expected a number, got null", [](json& j) { j["body"]["neck_height_m"] = nullptr; }},
      {"arms: expected an object, got number", [](json& j) { j["arms"] = 3; }},
      {"arms.middle: unknown key", [](json& j) { j["arms"]["middle"] = json::object(); }},
      {"arms.left.forearm_length_m: -0.2 must be > 0", [](json& j) { j["arms"]["left"]["forearm_length_m"] = -0.2; }},
      {"arms.left.forearm_length_m: expected a number, got boolean",
       [](json& j) { j["arms"]["left"]["forearm_length_m"] = true; }},
      {"arms.right.fist_radius_m: 0.6 must be <= 0.499", [](json& j) { j["arms"]["right"]["fist_radius_m"] = 0.6; }},
      {"arms.left.upper_arm_length_m = 0.04: must exceed upper_arm_proximal_radius_m",
       [](json& j) { j["arms"]["left"]["upper_arm_length_m"] = 0.04; }},
      {"arms.left.rom: expected an object, got string", [](json& j) { j["arms"]["left"]["rom"] = "full"; }},
      {"arms.left.rom.a3_deg.max: -5 is below min 0", [](json& j) { j["arms"]["left"]["rom"]["a3_deg"]["max"] = -5; }},
      {"arms.left.rom.a0_deg.min: 120 is above max 100",
       [](json& j) { j["arms"]["left"]["rom"]["a0_deg"]["min"] = 120; }},
      {"arms.left.rom.a5_deg: unknown key", [](json& j) { j["arms"]["left"]["rom"]["a5_deg"] = json::object(); }},
      {"arms.left.rom.a1_deg.mid: unknown key", [](json& j) { j["arms"]["left"]["rom"]["a1_deg"]["mid"] = 3; }},
      {"arms.right.rom.a2_deg.min: 400 must be <= 360",
       [](json& j) { j["arms"]["right"]["rom"]["a2_deg"]["min"] = 400; }},
      {"arms.left.rom.forearm_elevation_tolerance_deg: -5 must be >= 0",
       [](json& j) { j["arms"]["left"]["rom"]["forearm_elevation_tolerance_deg"] = -5; }},
      {"arms.left.rom.max_upper_arm_elevation_deg: 120 must be <= 90",
       [](json& j) { j["arms"]["left"]["rom"]["max_upper_arm_elevation_deg"] = 120; }},
      {"arms.left.rom.upper_arm_heading_deg.max: 20 is below min 50",
       [](json& j) {
         j["arms"]["left"]["rom"]["upper_arm_heading_deg"] = {{"min", 50}, {"max", 20}};
       }},
      {"arms.left.rom.upper_arm_heading_deg.max: missing",
       [](json& j) {
         j["arms"]["left"]["rom"]["upper_arm_heading_deg"] = {{"min", 50}};
       }},
      {"arms.left.rom.elbow_coupling: has 1 elements, expected 2 to 64",
       [](json& j) { j["arms"]["left"]["rom"]["elbow_coupling"].erase(1); }},
      {"arms.left.rom.elbow_coupling[1].upper_arm_elevation_deg: elevations must increase",
       [](json& j) { j["arms"]["left"]["rom"]["elbow_coupling"][1]["upper_arm_elevation_deg"] = -90; }},
      {"arms.left.rom.elbow_coupling[0].elbow_max_deg: missing",
       [](json& j) { j["arms"]["left"]["rom"]["elbow_coupling"][0].erase("elbow_max_deg"); }},
      {"arms.left.rom.elbow_coupling[1].elbow_max_deg: 10 is below elbow_min_deg 20",
       [](json& j) { j["arms"]["left"]["rom"]["elbow_coupling"][1]["elbow_max_deg"] = 10; }},
      {"arms.left.rom.elbow_coupling[0].slope: unknown key",
       [](json& j) { j["arms"]["left"]["rom"]["elbow_coupling"][0]["slope"] = 1; }},
      {"dress: has 0 elements", [](json& j) { j["dress"] = json::array(); }},
      {"dress[1]: lists the left arm twice",
       [](json& j) {
         j["dress"] = {"left", "left"};
       }},
      {"dress[0]: 'middle' is not a side", [](json& j) { j["dress"] = {"middle"}; }},
      {"subtask_sequences[0]: must dress the right arm exactly once",
       [](json& j) { j["subtask_sequences"] = {{"left_all"}}; }},
      {"assistance: 'hold': must be pull, hold_out or either", [](json& j) { j["assistance"] = "hold"; }},
      {"assistance: expected a string, got boolean", [](json& j) { j["assistance"] = true; }},
      {"assistance: 'either': no subtask sequence has a forearm subtask",
       [](json& j) {
         j["subtask_sequences"] = json::array({json::array({"left_all", "right_all"})});
         j["assistance"] = "either";
       }},
      {"subtask_sequences[0][0]: 'left_all_held' is not a subtask",
       [](json& j) {
         j["subtask_sequences"] = json::array({json::array({"left_all_held", "right_all"})});
       }},
      {"subtask_sequences[0]: left_upper_arm comes before left_forearm",
       [](json& j) {
         j["subtask_sequences"] = {{"left_upper_arm", "left_forearm", "right_all"}};
       }},
      {"subtask_sequences[0]: must dress the left arm exactly once",
       [](json& j) {
         j["subtask_sequences"] = {{"left_all", "left_forearm", "right_all"}};
       }},
      {"subtask_sequences[0][0]: 'left_sleeve' is not a subtask",
       [](json& j) { j["subtask_sequences"] = {{"left_sleeve"}}; }},
      {"subtask_sequences[0]: dresses the right arm, which 'dress' does not list",
       [](json& j) {
         j["dress"] = {"left"};
         j["subtask_sequences"] = json::array({json::array({"left_all", "right_all"})});
       }},
      {"subtask_sequences: has 0 elements", [](json& j) { j["subtask_sequences"] = json::array(); }},
      {"subtask_sequences[1]: has 5 elements, expected 1 to 4",
       [](json& j) {
         j["subtask_sequences"] = {{"left_all", "right_all"},
                                   {"left_all", "left_all", "left_all", "left_all", "left_all"}};
       }},
      {"wheelchair: expected an object, got string", [](json& j) { j["wheelchair"] = "yes"; }},
      {"wheelchair.seat_size_m: has 2 elements, expected 3 to 3",
       [](json& j) {
         j["wheelchair"] = {{"seat_size_m", {0.4, 0.46}}};
       }},
      {"wheelchair.seat_size_m[1]: -0.46 must be >= 0",
       [](json& j) {
         j["wheelchair"] = {{"seat_size_m", {0.4, -0.46, 0.02}}};
       }},
      {"wheelchair.wheel_radius_m: 0 must be > 0",
       [](json& j) {
         j["wheelchair"] = {{"wheel_radius_m", 0}};
       }},
      {"wheelchair.tray_m: unknown key",
       [](json& j) {
         j["wheelchair"] = {{"tray_m", 0.3}};
       }},
  };
  REQUIRE(cases.size() >= 40);
  for (const Case& c : cases) {
    json j = base();
    c.edit(j);
    CAPTURE(c.expected, j.dump());
    REQUIRE_THROWS_AS(read_profile(j), InvalidArgument);
    REQUIRE_THROWS_WITH(read_profile(j), Catch::Contains(c.expected));
  }
}

TEST_CASE("io: text-level failures such as invalid JSON or oversize text or a missing file", "[io]") {
  REQUIRE_THROWS_WITH(parse_profile("{\"toorad_profile\": 1,"), Catch::StartsWith("profile: not valid JSON"));
  REQUIRE_THROWS_WITH(parse_profile(R"({"toorad_profile": 1, "name": "x", "body": {"shoulder_height_m": 1e999}})"),
                      Catch::StartsWith("profile: not valid JSON") && Catch::Contains("1e999"));
  REQUIRE_THROWS_WITH(parse_profile(std::string((1u << 20) + 1, ' ')),
                      Catch::Contains("larger than the 1048576 bytes allowed"));
  // An endless file is refused once it passes the limit, not read to the end.
  REQUIRE_THROWS_WITH(load_profile("/dev/zero"), Catch::Equals("/dev/zero: more than the 1048576 bytes allowed"));
  REQUIRE_THROWS_WITH(load_profile("/nonexistent/profile.json"),
                      Catch::Contains("cannot open '/nonexistent/profile.json'"));
  // A file's errors name the file.
  const std::string path = (std::filesystem::temp_directory_path() / "toorad-test-array-profile.json").string();
  std::ofstream(path) << "[1, 2]";
  REQUIRE_THROWS_WITH(load_profile(path), Catch::StartsWith(path + ": expected an object, got array"));
  std::filesystem::remove(path);
}

TEST_CASE("io: a key repeated in one object is refused with its JSON path", "[io]") {
  // nlohmann alone keeps the last of two equal keys; every toorad reader refuses the second.
  REQUIRE_THROWS_WITH(parse_profile(R"({"toorad_profile": 1, "name": "x", "name": "y"})"),
                      Catch::Equals("profile: name: duplicate key (a key may appear once in an object)"));
  REQUIRE_THROWS_WITH(
      parse_profile(R"({"toorad_profile": 1, "name": "x", "arms": {"left": {"rom": {}, "rom": {"a1_deg": {}}}}})"),
      Catch::StartsWith("profile: arms.left.rom: duplicate key"));
  REQUIRE_THROWS_WITH(parse_profile(R"({"toorad_profile": 1, "name": "x",
    "subtask_sequences": [["left_all", "right_all"], [{"a": 1, "a": 2}]]})"),
                      Catch::StartsWith("profile: subtask_sequences[1][0].a: duplicate key"));
  REQUIRE_THROWS_WITH(parse_fault_plan(R"({"toorad_faults": 1, "faults": [{"kind": "ft_spike", "kind": "jitter"}]})"),
                      Catch::StartsWith("faults: faults[0].kind: duplicate key"));
  // Equal keys in different objects, and equal values, are fine.
  REQUIRE(parse_profile(R"({"toorad_profile": 1, "name": "x", "arms": {"left": {"rom": {}}, "right": {"rom": {}}}})")
              .name == "x");
}

TEST_CASE("io: extreme but valid numbers survive the canonical round trip", "[io]") {
  // A subnormal angle once made the canonical writer throw (std::stod rejects subnormals).
  const Profile p = parse_profile(R"({"toorad_profile": 1, "name": "x",
    "arms": {"left": {"rom": {"min_elbow_flexion_deg": 1e-320, "a1_deg": {"min": -1e-300, "max": 359.999999999}}}}})");
  const auto canonical = write_profile(p);
  REQUIRE(write_profile(parse_profile(canonical.dump())) == canonical);
  REQUIRE(*p.left_rom.min_elbow_flexion_rad >= 0);
}
