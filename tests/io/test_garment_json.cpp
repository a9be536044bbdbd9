#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include <toorad/dressing/garment.hpp>
#include <toorad/io/garment_json.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

namespace {
std::string garment_path(const std::string& name) {
  return std::string(TOORAD_EXAMPLES_DATA_DIR) + "/garments/" + name + ".json";
}
/// The message that refuses garment text `text` ("no exception" if it reads).
std::string garment_error(const std::string& text) {
  return invalid_argument_message([&] { parse_garment(text, "g.json"); });
}
}  // namespace

TEST_CASE("io: the shipped gown file is the built-in gown field for field", "[io]") {
  const GarmentFile gown = load_garment_file(garment_path("hospital-gown"));
  CHECK(write_garment(gown.garment).dump() == write_garment(Garment{}).dump());
  CHECK(garment_sleeve_hash(gown.garment) == hospital_gown_sleeve_hash());
  CHECK(gown.sleeve_maps ==
        std::filesystem::path(std::string(TOORAD_EXAMPLES_DATA_DIR) + "/feasibility").lexically_normal().string());
  CHECK(gown.file_hash.size() == 16);
}

TEST_CASE("io: the shipped jacket reads and differs from the gown and round-trips", "[io]") {
  const GarmentFile jacket = load_garment_file(garment_path("jacket"));
  const Garment& g = jacket.garment;
  CHECK(g.name == "jacket");
  CHECK(g.sleeve.armhole_perimeter < Garment{}.sleeve.armhole_perimeter);
  CHECK(g.sleeve.length > Garment{}.sleeve.length);
  CHECK(g.sleeve.cloth.bending_compliance < Garment{}.sleeve.cloth.bending_compliance);  // stiffer
  CHECK(g.stretch.hard_limit() < Garment{}.stretch.hard_limit());
  CHECK(garment_sleeve_hash(g) != hospital_gown_sleeve_hash());
  const Garment again = read_garment(nlohmann::json::parse(write_garment(g).dump()), "again");
  CHECK(write_garment(again).dump() == write_garment(g).dump());
  CHECK(again.sleeve.cloth.kinetic_friction == g.sleeve.cloth.kinetic_friction);
}

TEST_CASE("io: a minimal garment file is the gown under another name", "[io]") {
  const Garment g = parse_garment(R"({"toorad_garment": 1, "name": "plain"})");
  CHECK(g.name == "plain");
  // The name and the stretch limits are not the sleeve's physics: the same maps serve.
  CHECK(garment_sleeve_hash(g) == hospital_gown_sleeve_hash());
  const Garment tight = parse_garment(R"({"toorad_garment": 1, "name": "t", "stretch": {"allowable_m": 0.4}})");
  CHECK(tight.stretch.allowable == 0.4);
  CHECK(garment_sleeve_hash(tight) == hospital_gown_sleeve_hash());
  // The tool height changes every trial's path: another hash.
  const Garment low = parse_garment(R"({"toorad_garment": 1, "name": "l", "grip": {"tool_height_m": 0.05}})");
  CHECK(low.tool_height == 0.05);
  CHECK(garment_sleeve_hash(low) != hospital_gown_sleeve_hash());
}

TEST_CASE("io: malformed garment files are refused naming the file and the field and the value", "[io]") {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {R"({"name": "x"})", "g.json: toorad_garment: missing"},
      {R"({"toorad_garment": 2, "name": "x"})", "g.json: toorad_garment: this reader knows version 1"},
      {R"({"toorad_garment": 1})", "g.json: name: missing"},
      {R"({"toorad_garment": 1, "name": ""})", "g.json: name: must not be empty"},
      {R"({"toorad_garment": 1, "name": "x", "colour": "red"})", "g.json: colour: unknown key"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve": {"length": 0.5}})", "g.json: sleeve.length: unknown key"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve": {"length_m": "long"}})",
       "g.json: sleeve.length_m: expected a number, got string"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve": {"length_m": 0}})", "g.json: sleeve.length_m: 0 must be > 0"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve": {"armhole_perimeter_m": 9}})",
       "g.json: sleeve.armhole_perimeter_m: 9 must be <= 3"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve": {"particles_around": 45}})",
       "g.json: sleeve.particles_around: 45 must be even"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve": {"rings": 2.5}})",
       "g.json: sleeve.rings: 2.5 is not a whole number"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve": {"rings": 1}})", "g.json: sleeve.rings: 1 must be >= 2"},
      {R"({"toorad_garment": 1, "name": "x", "fabric": {"static_friction": 7}})",
       "g.json: fabric.static_friction: 7 must be <= 3"},
      {R"({"toorad_garment": 1, "name": "x", "fabric": {"tether_slack": 0.9}})",
       "g.json: fabric.tether_slack: 0.9 must be >= 1"},
      {R"({"toorad_garment": 1, "name": "x", "fabric": {"kinetic_friction": 0.5}})",
       "g.json: Garment.sleeve.cloth.kinetic_friction = 0.5: must not exceed static_friction = 0.1"},
      {R"({"toorad_garment": 1, "name": "x", "grip": {"tool_height_m": -0.1}})",
       "g.json: grip.tool_height_m: -0.1 must be > 0"},
      {R"({"toorad_garment": 1, "name": "x", "stretch": {"soft_band_m": -1}})",
       "g.json: stretch.soft_band_m: -1 must be >= 0"},
      {R"({"toorad_garment": 1, "name": "x", "sleeve_maps": 3})", "g.json: sleeve_maps: expected a string, got number"},
      {R"({"toorad_garment": 1, "name": "x", "name": "y"})", "g.json: name: duplicate key"},
      {R"({"toorad_garment": 1, "name": "x",)", "g.json: not valid JSON"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    CHECK_THAT(garment_error(c.text), Catch::Contains(c.expected));
  }
  CHECK_THAT(invalid_argument_message([] { load_garment_file("/nonexistent/g.json"); }),
             Catch::Contains("cannot open '/nonexistent/g.json'"));
  CHECK_THAT(invalid_argument_message([] { load_garment_file("/dev/zero"); }), Catch::Contains("bytes allowed"));
}
