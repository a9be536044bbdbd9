#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/self_collision.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/core/latin_hypercube.hpp>
#include <toorad/core/version.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>
#include <toorad/io/feasibility_dataset.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/neighbors/radius_classifier.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

namespace {

FeasibilityDataset small_dataset() {
  FeasibilityDataset d;
  d.header.profile = "test";
  d.header.model_hash = "0123456789abcdef";
  d.header.side = Side::Right;
  d.header.kind = SubtaskKind::UpperArm;
  d.header.samples = 10;
  d.header.seed = 42;
  d.header.toorad = kVersion;
  LabelledConfiguration<double> row;
  row.a = ArmAngles<double>(0.1, 1.0 / 3.0, -0.05, 2.0);
  row.label = ConfigurationLabel::Caught;
  row.peak_force = 3.25;
  row.force_cost = 0.125;
  d.rows[7] = row;
  row.a = ArmAngles<double>(0.7, 0.2, 0.3, 0.4);
  row.label = ConfigurationLabel::SelfCollision;
  row.peak_force = row.force_cost = 0;
  d.rows[2] = row;
  return d;
}

std::string with_line(std::string text, int line, const std::string& replacement) {
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.replace(start, end - start, replacement);
}

}  // namespace

TEST_CASE("io: feasibility dataset round trip is exact", "[io]") {
  const FeasibilityDataset d = small_dataset();
  const std::string text = feasibility_dataset_text(d);
  CHECK(text.rfind("# toorad feasibility dataset\n# {\"toorad_feasibility\":2,\"profile\":\"test\",\"model_hash\":"
                   "\"0123456789abcdef\",\"side\":\"right\",\"subtask\":\"upper_arm\",\"samples\":10,\"seed\":42,"
                   "\"sampler\":\"latin_hypercube\",\"toorad\":",
                   0) == 0);
  const FeasibilityDataset back = parse_feasibility_dataset(text);
  CHECK(back.header == d.header);
  REQUIRE(back.rows.size() == 2);
  CHECK(back.rows.begin()->first == 2);        // index order
  CHECK(back.rows.at(7).a == d.rows.at(7).a);  // 17 digits: bit-identical
  CHECK(back.rows.at(7).label == ConfigurationLabel::Caught);
  CHECK(back.rows.at(7).peak_force == 3.25);
  CHECK(feasibility_dataset_text(back) == text);
}

TEST_CASE("io: a format-1 dataset still reads and a name with any character round-trips", "[io]") {
  const FeasibilityDataset d = small_dataset();
  const std::string text = feasibility_dataset_text(d);
  const std::size_t end = text.find('\n', 29);
  const std::string v1 = text.substr(0, 29) +
                         "# format=1 profile=test model_hash=0123456789abcdef side=right subtask=upper_arm samples=10 "
                         "seed=42 sampler=latin_hypercube toorad=" +
                         d.header.toorad + text.substr(end);
  const FeasibilityDataset old = parse_feasibility_dataset(v1, "old.csv");
  CHECK(old.header.format == 1);
  CHECK(old.header == d.header);  // the same fields: resuming or merging it with new files works
  CHECK(feasibility_dataset_text(old) == text);
  FeasibilityDataset named = d;
  named.header.profile = "Ana = María\t\"R\"\n";
  const FeasibilityDataset back = parse_feasibility_dataset(feasibility_dataset_text(named));
  CHECK(back.header.profile == named.header.profile);
}

TEST_CASE("io: a dataset of another garment names it in its header and the gown's does not", "[io]") {
  const FeasibilityDataset gown = small_dataset();
  CHECK(gown.header.default_garment());
  CHECK(feasibility_dataset_text(gown).find("garment") == std::string::npos);  // as every older file
  FeasibilityDataset jacket = gown;
  jacket.header.garment = "jacket";
  jacket.header.sleeve_hash = "00000000000000aa";
  const std::string text = feasibility_dataset_text(jacket);
  CHECK(text.find(R"("garment":"jacket","sleeve_hash":"00000000000000aa")") != std::string::npos);
  const FeasibilityDataset back = parse_feasibility_dataset(text);
  CHECK(back.header == jacket.header);
  CHECK_FALSE(back.header == gown.header);  // resuming one with the other's header is refused
  CHECK(feasibility_dataset_text(back) == text);
  // One of the pair without the other is a broken header.
  const std::string pair_second = R"(,"sleeve_hash":"00000000000000aa")";
  std::string half = text;
  half.replace(half.find(pair_second), pair_second.size(), "");
  CHECK(invalid_argument_message([&] { parse_feasibility_dataset(half, "half.csv"); }).find("sleeve_hash: missing") !=
        std::string::npos);
}

TEST_CASE("io: a dataset of the held sleeve says so in its header and a pull's does not", "[io]") {
  FeasibilityDataset pull = small_dataset();
  pull.header.kind = SubtaskKind::Forearm;
  CHECK(feasibility_dataset_text(pull).find("assistance") == std::string::npos);  // as every older file
  FeasibilityDataset held = pull;
  held.header.assistance = Assistance::HoldOut;
  const std::string text = feasibility_dataset_text(held);
  CHECK(text.find(R"("assistance":"hold_out")") != std::string::npos);
  const FeasibilityDataset back = parse_feasibility_dataset(text);
  CHECK(back.header == held.header);
  CHECK_FALSE(back.header == pull.header);  // resuming one with the other's header is refused
  auto message = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return invalid_argument_message([&] { parse_feasibility_dataset(t, "h.csv"); });
  };
  CHECK(message(R"("hold_out")", R"("pull")").find("h.csv:2: assistance: must be hold_out") != std::string::npos);
  CHECK(message(R"("hold_out")", R"("push")").find("h.csv:2: assistance: must be hold_out") != std::string::npos);
  CHECK(message(R"("subtask":"forearm")", R"("subtask":"all")")
            .find("h.csv:2: assistance: hold_out is for the forearm subtask only") != std::string::npos);
}

TEST_CASE("io: malformed feasibility datasets name the line and the problem", "[io]") {
  const std::string text = feasibility_dataset_text(small_dataset());
  auto message = [](const std::string& t) {
    return invalid_argument_message([&] { parse_feasibility_dataset(t, "d.csv"); });
  };
  CHECK(message(with_line(text, 1, "# something else")).find("d.csv:1: expected '# toorad feasibility dataset'") !=
        std::string::npos);
  CHECK(message(with_line(text, 2, "# {\"toorad_feasibility\": 2, \"profile\": \"x\"}"))
            .find("d.csv:2: model_hash: missing") != std::string::npos);
  const std::string header2 = text.substr(29, text.find('\n', 29) - 29);
  std::string bad_side = header2;
  bad_side.replace(bad_side.find("\"right\""), 7, "\"up\"");
  CHECK(message(with_line(text, 2, bad_side)).find("d.csv:2: side: must be left or right") != std::string::npos);
  std::string extra = header2;
  extra.replace(extra.size() - 1, 1, ",\"colour\":\"red\"}");
  CHECK(message(with_line(text, 2, extra)).find("d.csv:2: colour") != std::string::npos);
  std::string twice = header2;
  twice.replace(twice.size() - 1, 1, ",\"seed\":43}");
  CHECK(message(with_line(text, 2, twice)).find("d.csv:2: seed: duplicate key") != std::string::npos);
  // Format 1 (key=value) files are still read, and their errors still name the line.
  CHECK(message(with_line(text, 2, "# format=1 profile=x")).find("d.csv:2: header has no 'model_hash'") !=
        std::string::npos);
  CHECK(message(with_line(text, 4, "2,0.7,0.2,0.3,0.4,self_collision,0")).find("d.csv:4: 7 columns, expected 8") !=
        std::string::npos);
  CHECK(message(with_line(text, 4, "10,0.7,0.2,0.3,0.4,success,0,0")).find("d.csv:4: index '10' is not in [0, 10)") !=
        std::string::npos);
  CHECK(message(with_line(text, 4, "2,0.7,nan,0.3,0.4,success,0,0"))
            .find("d.csv:4: a1_rad 'nan' is not a finite number") != std::string::npos);
  CHECK(message(with_line(text, 4, "2,0.7,0.2,0.3,0.4,good,0,0")).find("d.csv:4: label 'good' is not one of") !=
        std::string::npos);
  CHECK(message(with_line(text, 5, "2,0.7,0.2,0.3,0.4,success,0,0")).find("d.csv:5: index 2 appears twice") !=
        std::string::npos);
  // A last line cut off mid-write: an error, or dropped on request (resuming).
  const std::string cut = text.substr(0, text.size() - 5);
  CHECK(message(cut).find("the last line has no newline") != std::string::npos);
  std::size_t complete = 0;
  const FeasibilityDataset partial = parse_feasibility_dataset(cut, "d.csv", true, &complete);
  CHECK(partial.rows.size() == 1);
  CHECK(complete == text.rfind('\n', text.size() - 2) + 1);
}

TEST_CASE("io: merging shards checks headers and agreeing rows", "[io]") {
  const FeasibilityDataset all = small_dataset();
  FeasibilityDataset a = all, b = all;
  a.rows.erase(7);
  b.rows.erase(2);
  CHECK(feasibility_dataset_text(merge_feasibility_datasets({b, a})) == feasibility_dataset_text(all));
  CHECK(feasibility_dataset_text(merge_feasibility_datasets({all, a})) == feasibility_dataset_text(all));
  FeasibilityDataset other = b;
  other.header.seed = 43;
  CHECK(invalid_argument_message([&] {
          merge_feasibility_datasets({a, other});
        }).find("shard 1 has a different header") != std::string::npos);
  FeasibilityDataset conflict = all;
  conflict.rows[2].label = ConfigurationLabel::Success;
  CHECK(invalid_argument_message([&] {
          merge_feasibility_datasets({all, conflict});
        }).find("index 2 differs") != std::string::npos);
}

TEST_CASE("io: a dataset file is prepared for appending and resumes where it stopped", "[io]") {
  const FeasibilityDataset d = small_dataset();
  const std::string path = (std::filesystem::temp_directory_path() / "toorad-test-prepare.csv").string();
  std::filesystem::remove(path);
  std::vector<bool> done = prepare_feasibility_dataset(path, d.header);  // new: the header only
  CHECK(std::count(done.begin(), done.end(), true) == 0);
  CHECK(load_feasibility_dataset(path).rows.empty());
  std::string text = feasibility_dataset_text(d);
  text += "9,0.1,0.2";  // a row cut off mid-write
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  done = prepare_feasibility_dataset(path, d.header);
  for (const auto& entry : d.rows) CHECK(done[static_cast<std::size_t>(entry.first)]);
  CHECK(std::count(done.begin(), done.end(), true) == static_cast<long>(d.rows.size()));
  CHECK(feasibility_dataset_text(load_feasibility_dataset(path)) == feasibility_dataset_text(d));  // cut line gone
  FeasibilityDatasetHeader other = d.header;
  other.seed += 1;
  CHECK(invalid_argument_message([&] { prepare_feasibility_dataset(path, other); }).find("was written for") !=
        std::string::npos);
  std::filesystem::remove(path);
}

TEST_CASE("io: the sleeve map is trained on the simulated rows only", "[io]") {
  const FeasibilityDataset d = small_dataset();
  const RadiusNeighborsClassifier<double, 4> map = make_sleeve_map(d);
  CHECK(map.classes() == std::vector<int>{int(SleeveOutcome::Caught)});
  CHECK(map.count_neighbors(d.rows.at(7).a.coeffs()) == 1);
  CHECK(map.count_neighbors(d.rows.at(2).a.coeffs()) == 0);  // the self-colliding row is not a training point
  FeasibilityDataset none = d;
  none.rows.erase(7);
  CHECK(invalid_argument_message([&] { make_sleeve_map(none); }).find("no simulated configuration") !=
        std::string::npos);
}

TEST_CASE("io: the built-in profile is the shipped 50th-percentile file", "[io]") {
  const Profile builtin = default_profile();
  const Profile file = load_profile(std::string(TOORAD_EXAMPLES_DATA_DIR) + "/profiles/50th-percentile.json");
  CHECK(profile_hash(builtin) == profile_hash(file));
  CHECK(model_hash(builtin) == model_hash(file));
  Profile renamed = builtin;
  renamed.name = "someone";
  CHECK(model_hash(renamed) == model_hash(builtin));  // the name does not change the model
  CHECK(profile_hash(renamed) != profile_hash(builtin));
  Profile longer = builtin;
  longer.body.left.forearm_length_m += 0.01;
  CHECK(model_hash(longer) != model_hash(builtin));
  CHECK(model_hash(builtin).size() == 16);
}
