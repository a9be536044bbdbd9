// A person's own sleeve maps labelled near the failures: written where load_sleeve_maps finds
// them, reused, refused when another labelling wrote them; and the agreement of a map with
// held-out trials on hand-built cases.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <toorad/dressing/garment.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>
#include <toorad/io/feasibility_dataset.hpp>
#include <toorad/io/garment_json.hpp>
#include <toorad/io/personal_sleeve_maps.hpp>
#include <toorad/io/profile_json.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;

namespace {

LabelledConfiguration<double> labelled_row(double a0, ConfigurationLabel label) {
  LabelledConfiguration<double> row;
  row.a = ArmAngles<double>(a0, 0, 0, 0);
  row.label = label;
  return row;
}

}  // namespace

TEST_CASE("io: a sleeve map's agreement with held-out trials counts the four cases", "[io]") {
  // The map: a failure at a0 = 0, a success at a0 = 1 (radius 7.5° = 0.131 rad).
  FeasibilityDataset map_data;
  map_data.header.samples = 3;
  map_data.rows.emplace(0, labelled_row(0, ConfigurationLabel::Caught));
  map_data.rows.emplace(1, labelled_row(1, ConfigurationLabel::Success));
  map_data.rows.emplace(2, labelled_row(0.5, ConfigurationLabel::NotTrialled));  // left out of the map
  const auto map = make_sleeve_map(map_data);
  CHECK(map.size() == 2);
  FeasibilityDataset held_out;
  held_out.header.samples = 6;
  held_out.rows.emplace(0, labelled_row(0.1, ConfigurationLabel::Success));        // vetoed: a failure 0.1 away
  held_out.rows.emplace(1, labelled_row(-0.05, ConfigurationLabel::Missed));       // vetoed, rightly
  held_out.rows.emplace(2, labelled_row(1.05, ConfigurationLabel::Success));       // passes, rightly
  held_out.rows.emplace(3, labelled_row(0.5, ConfigurationLabel::SelfCollision));  // no trial: not compared
  held_out.rows.emplace(4, labelled_row(2, ConfigurationLabel::Caught));           // an empty ball passes: wrong
  held_out.rows.emplace(5, labelled_row(3, ConfigurationLabel::Success));          // empty ball: passes, rightly
  const SleeveMapAgreement all = sleeve_map_agreement(map, held_out);
  CHECK(all.rows == 5);
  CHECK(all.success_passed == 2);
  CHECK(all.success_vetoed == 1);
  CHECK(all.failure_passed == 1);
  CHECK(all.failure_vetoed == 1);
  CHECK(all.agreement() == Approx(3.0 / 5));
  const SleeveMapAgreement first = sleeve_map_agreement(map, held_out, 2);  // the first two trials
  CHECK(first.rows == 2);
  CHECK(first.agreement() == Approx(0.5));
  const SleeveMapAgreement strict = sleeve_map_agreement(map, held_out, -1, EmptyBall::Reject);
  CHECK(strict.failure_vetoed == 2);
  CHECK(strict.success_vetoed == 2);
  CHECK(SleeveMapAgreement{}.agreement() == 0);
}

TEST_CASE("io: a person's maps are labelled once and then reused", "[io][labelling]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "toorad-test-personal-maps";
  std::filesystem::remove_all(dir);
  const Profile profile = default_profile();
  PersonalMapOptions options;
  options.samples = 40;  // a few trials per map
  options.near_failures.stride = 4;
  const PersonalMapsResult first = personalize_sleeve_maps(profile, dir.string(), options);
  REQUIRE(first.labelled.size() == 3);
  CHECK(first.reused.empty());
  CHECK(first.trials > 0);
  CHECK(first.maps.notes.empty());
  for (SubtaskKind kind : {SubtaskKind::WholeArm, SubtaskKind::Forearm, SubtaskKind::UpperArm}) {
    INFO(to_string(kind));
    const std::string path = sleeve_map_file(dir.string(), profile.name, kind);
    CHECK(first.maps.files[static_cast<std::size_t>(kind)] == path);
    CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    const FeasibilityDataset d = load_feasibility_dataset(path);
    CHECK(d.header.sampler == boundary_labelling_sampler(options.near_failures));
    CHECK(d.header.model_hash == model_hash(profile));
    CHECK(d.rows.size() == 40);  // every sample has a row: a label, a check's, or not_trialled
    CHECK(first.maps.maps.get(kind) != nullptr);
  }
  // Again: nothing is labelled, the files stay as they are.
  const std::string whole = sleeve_map_file(dir.string(), profile.name, SubtaskKind::WholeArm);
  const auto written = std::filesystem::last_write_time(whole);
  const PersonalMapsResult again = personalize_sleeve_maps(profile, dir.string(), options);
  CHECK(again.labelled.empty());
  CHECK(again.reused.size() == 3);
  CHECK(again.trials == 0);
  CHECK(std::filesystem::last_write_time(whole) == written);
  // Another labelling's file is named, not overwritten or used.
  options.near_failures.stride = 5;
  const std::string message =
      toorad::test::invalid_argument_message([&] { (void)personalize_sleeve_maps(profile, dir.string(), options); });
  CHECK(message.find(whole + ": was written for") != std::string::npos);
  CHECK(message.find("stride=4") != std::string::npos);
  CHECK(message.find("stride=5") != std::string::npos);
  // Maps of the gown are not another garment's: named, not reused, before any trial.
  options.near_failures.stride = 4;
  options.garment.name = "jacket";
  options.garment.tool_height = 0.075;
  const std::string other_garment =
      toorad::test::invalid_argument_message([&] { (void)personalize_sleeve_maps(profile, dir.string(), options); });
  CHECK(other_garment.find(whole + ": was written for") != std::string::npos);
  CHECK(other_garment.find("\"garment\":\"jacket\",\"sleeve_hash\":\"" + garment_sleeve_hash(options.garment)) !=
        std::string::npos);
  options.garment = Garment{};
  Profile odd = profile;
  odd.name = "../elsewhere";
  CHECK(toorad::test::invalid_argument_message([&] {
          (void)personalize_sleeve_maps(odd, dir.string(), options);
        }).find("the profile name '../elsewhere' cannot name a map file") != std::string::npos);
  std::filesystem::remove_all(dir);
}
