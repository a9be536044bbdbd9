#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <toorad/body/profile.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/dressing/garment.hpp>
#include <toorad/dressing/sleeve_maps.hpp>
#include <toorad/io/feasibility_dataset.hpp>
#include <toorad/io/garment_json.hpp>
#include <toorad/io/sleeve_maps.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

namespace {
const std::string kShippedMaps = std::string(TOORAD_EXAMPLES_DATA_DIR) + "/feasibility";
constexpr SubtaskKind kKinds[] = {SubtaskKind::WholeArm, SubtaskKind::Forearm, SubtaskKind::UpperArm};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  REQUIRE(out.good());
}
}  // namespace

TEST_CASE("io: the shipped sleeve maps load for the built-in profile without a note", "[io]") {
  const SleeveMapsResult loaded = load_sleeve_maps(kShippedMaps, default_profile());
  CHECK(loaded.notes.empty());
  REQUIRE(loaded.files.size() == 3);
  for (SubtaskKind kind : kKinds) {
    CAPTURE(to_string(kind));
    REQUIRE(loaded.maps.get(kind) != nullptr);
    CHECK(loaded.maps.get(kind)->fitted());
  }
  // Copies share the maps.
  const SleeveMaps copy = loaded.maps;
  CHECK(copy.get(SubtaskKind::Forearm) == loaded.maps.get(SubtaskKind::Forearm));
}

TEST_CASE("io: a profile without its own maps gets the shared ones with a note per map", "[io]") {
  Profile p = default_profile();
  p.name = "someone";
  p.body.left.forearm_length_m += 0.01;  // another body model
  const SleeveMapsResult loaded = load_sleeve_maps(kShippedMaps, p);
  CHECK(loaded.notes.size() == 3);
  CHECK(loaded.files[1] == sleeve_map_file(kShippedMaps, "50th-percentile", SubtaskKind::Forearm));
  // A name that is not a plain file name never names a file of its own.
  p.name = "../feasibility/50th-percentile";
  CHECK(load_sleeve_maps(kShippedMaps, p).files[0] ==
        sleeve_map_file(kShippedMaps, "50th-percentile", SubtaskKind::WholeArm));
}

TEST_CASE("io: a profile's own map is preferred and a wrong one is named", "[io]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "toorad-test-sleeve-maps";
  std::filesystem::create_directories(dir);
  for (SubtaskKind kind : kKinds)
    std::filesystem::copy_file(sleeve_map_file(kShippedMaps, "50th-percentile", kind),
                               sleeve_map_file(dir.string(), "50th-percentile", kind),
                               std::filesystem::copy_options::overwrite_existing);
  Profile p = default_profile();
  p.name = "mine";
  // "mine"'s forearm file holds the upper-arm subtask: named, not used.
  std::filesystem::copy_file(sleeve_map_file(kShippedMaps, "50th-percentile", SubtaskKind::UpperArm),
                             sleeve_map_file(dir.string(), "mine", SubtaskKind::Forearm),
                             std::filesystem::copy_options::overwrite_existing);
  const std::string message = invalid_argument_message([&] { load_sleeve_maps(dir.string(), p); });
  CHECK(message.find(sleeve_map_file(dir.string(), "mine", SubtaskKind::Forearm) +
                     ": holds the upper_arm subtask, expected forearm") != std::string::npos);
  std::filesystem::remove(sleeve_map_file(dir.string(), "mine", SubtaskKind::Forearm));
  std::filesystem::copy_file(sleeve_map_file(kShippedMaps, "50th-percentile", SubtaskKind::Forearm),
                             sleeve_map_file(dir.string(), "mine", SubtaskKind::Forearm));
  const SleeveMapsResult loaded = load_sleeve_maps(dir.string(), p);
  CHECK(loaded.files[1] == sleeve_map_file(dir.string(), "mine", SubtaskKind::Forearm));
  CHECK(loaded.files[0] == sleeve_map_file(dir.string(), "50th-percentile", SubtaskKind::WholeArm));
  CHECK(invalid_argument_message([&] { load_sleeve_maps((dir / "missing").string(), p); }).find("cannot open") !=
        std::string::npos);
  // A map cut at a line end parses as a shorter dataset: refused, not used with holes in it.
  const std::string forearm = sleeve_map_file(dir.string(), "mine", SubtaskKind::Forearm);
  FeasibilityDataset d = load_feasibility_dataset(forearm);
  const std::size_t full = d.rows.size();
  d.rows.erase(std::prev(d.rows.end()));
  write_text(forearm, feasibility_dataset_text(d));
  CHECK(
      invalid_argument_message([&] {
        load_sleeve_maps(dir.string(), p);
      }).find(forearm + ": holds " + std::to_string(full - 1) + " of its sample's " + std::to_string(full) + " rows") !=
      std::string::npos);
  // A map labelled on the right arm under a left file name: refused.
  d = load_feasibility_dataset(sleeve_map_file(kShippedMaps, "50th-percentile", SubtaskKind::Forearm));
  d.header.side = Side::Right;
  write_text(forearm, feasibility_dataset_text(d));
  CHECK(invalid_argument_message([&] {
          load_sleeve_maps(dir.string(), p);
        }).find(forearm + ": holds labels of the right arm") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("io: maps labelled with another garment's sleeve are refused naming both garments", "[io]") {
  Garment jacket;
  jacket.name = "jacket";
  jacket.tool_height = 0.06;
  const std::string message =
      invalid_argument_message([&] { load_sleeve_maps(kShippedMaps, default_profile(), jacket); });
  CHECK(message.find(sleeve_map_file(kShippedMaps, "50th-percentile", SubtaskKind::WholeArm) +
                     ": was labelled with the sleeve of garment 'hospital-gown'") != std::string::npos);
  CHECK(message.find("not of 'jacket' (" + garment_sleeve_hash(jacket) + ")") != std::string::npos);
  // Another name for the same sleeve (a garment that differs in its stretch limits only) shares them.
  Garment renamed;
  renamed.name = "gown-with-a-tight-back";
  renamed.stretch.allowable = 0.4;
  CHECK(load_sleeve_maps(kShippedMaps, default_profile(), renamed).files.size() == 3);
}

TEST_CASE("io: a profile that holds a sleeve out loads the held map and refuses a pull's in its place", "[io]") {
  Profile p = default_profile();
  p.assistance = AssistanceChoice::Either;
  CHECK(profile_holds_sleeve_out(p));
  CHECK_FALSE(profile_holds_sleeve_out(default_profile()));
  const SleeveMapsResult loaded = load_sleeve_maps(kShippedMaps, p);
  REQUIRE(loaded.files.size() == 4);
  CHECK(loaded.files[3] == kShippedMaps + "/50th-percentile-left-forearm_held.csv");
  REQUIRE(loaded.maps.get(SubtaskKind::Forearm, Assistance::HoldOut) != nullptr);
  CHECK(loaded.maps.get(SubtaskKind::Forearm, Assistance::HoldOut) != loaded.maps.get(SubtaskKind::Forearm));
  CHECK(loaded.maps.get(SubtaskKind::UpperArm, Assistance::HoldOut) == nullptr);  // only the forearm is held

  // A folder whose held file holds a pull's trials, and one without a held file.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "toorad-test-held-maps";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (SubtaskKind kind : kKinds)
    std::filesystem::copy_file(sleeve_map_file(kShippedMaps, "50th-percentile", kind),
                               sleeve_map_file(dir.string(), "50th-percentile", kind));
  CHECK(invalid_argument_message([&] {
          load_sleeve_maps(dir.string(), p);
        }).find("50th-percentile-left-forearm_held.csv: no map of the held sleeve") != std::string::npos);
  std::filesystem::copy_file(
      sleeve_map_file(kShippedMaps, "50th-percentile", SubtaskKind::Forearm),
      sleeve_map_file(dir.string(), "50th-percentile", SubtaskKind::Forearm, Assistance::HoldOut));
  CHECK(invalid_argument_message([&] {
          load_sleeve_maps(dir.string(), p);
        }).find("forearm_held.csv: holds pull trials, expected hold_out trials") != std::string::npos);
  std::filesystem::remove_all(dir);
}
