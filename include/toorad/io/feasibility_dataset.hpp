#pragma once
/// @file
/// The feasibility dataset: arm configurations labelled by cloth trials (dressing/
/// sleeve_labeller.hpp), as a versioned CSV that says what produced it.
///
/// Format 2 (the second line is one line in the file; it is wrapped here):
/// ```
/// # toorad feasibility dataset
/// # {"toorad_feasibility": 2, "profile": "50th-percentile", "model_hash": "3f2a…", "side": "left",
///   "subtask": "all", "samples": 2000, "seed": 1, "sampler": "latin_hypercube", "toorad": "0.1.0"}
/// index,a0_rad,a1_rad,a2_rad,a3_rad,label,peak_force_n,force_cost
/// 0,0.123…,…,success,0.71,0
/// ```
/// The header is one JSON object, read by the project's JSON reader (errors name the line and the
/// key; unknown and repeated keys are refused), so a profile's name may hold any character.
/// Maps of another garment than the hospital gown (io/garment_json.hpp) add its name and
/// garment_sleeve_hash: `"garment": "jacket", "sleeve_hash": "…"`; a header without them is the
/// gown's (as every file labelled before garments were data is). Maps of the held sleeve
/// (dressing/held_sleeve.hpp) add `"assistance": "hold_out"`; without it the trials pulled.
/// Format 1 files — the same but for a `format=1 profile=… model_hash=… …` key=value header line,
/// whose values cannot hold spaces — are still read (labelled data is hours of cloth trials); the
/// writer writes format 2, and resuming or merging treats the two headers as equal when their
/// fields are.
/// `index` is the sample's column in latin_hypercube(rom box, samples, seed) — rows may be any
/// subset of [0, samples) (a shard, or an interrupted run) and appear once each; angles are written
/// with 17 significant digits (they read back bit-identical); label is a ConfigurationLabel name;
/// the forces are 0 for configurations without a trial. Writers emit rows in index order, so one
/// run, a resumed run and merged shards give the same bytes.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/dressing/sleeve_labeller.hpp"
#include "toorad/io/garment_json.hpp"
#include "toorad/io/json_reader.hpp"
#include "toorad/neighbors/radius_classifier.hpp"

namespace toorad {

/// What produced a dataset (its second line).
struct FeasibilityDatasetHeader {
  int format = 2;          ///< as read (1 or 2); written as 2; not part of equality
  std::string profile;     ///< profile name
  std::string model_hash;  ///< model_hash() of the profile
  Side side = Side::Left;
  SubtaskKind kind = SubtaskKind::WholeArm;
  int samples = 0;         ///< size of the sample the indices refer to
  std::uint64_t seed = 0;  ///< its seed
  std::string sampler = "latin_hypercube";
  std::string toorad;                                     ///< version that wrote it
  std::string garment = Garment{}.name;                   ///< the garment whose sleeve was trialled
  std::string sleeve_hash = hospital_gown_sleeve_hash();  ///< garment_sleeve_hash() of it
  /// How the trials put the sleeve on (written only for HoldOut: `"assistance": "hold_out"`).
  Assistance assistance = Assistance::Pull;
  /// Whether the garment is the hospital gown (a header that does not name its garment).
  bool default_garment() const { return garment == Garment{}.name && sleeve_hash == hospital_gown_sleeve_hash(); }
  bool operator==(const FeasibilityDatasetHeader& o) const {
    return profile == o.profile && model_hash == o.model_hash && side == o.side && kind == o.kind &&
           samples == o.samples && seed == o.seed && sampler == o.sampler && toorad == o.toorad &&
           garment == o.garment && sleeve_hash == o.sleeve_hash && assistance == o.assistance;
  }
  bool operator!=(const FeasibilityDatasetHeader& o) const { return !(*this == o); }
};

/// A dataset: its header and rows keyed by sample index (so: in index order).
struct FeasibilityDataset {
  FeasibilityDatasetHeader header;
  std::map<int, LabelledConfiguration<double>> rows;
};

/// The header's JSON line (format 2), without the leading "# " and the newline. One line whatever
/// the names hold: JSON escapes control characters.
inline std::string feasibility_dataset_header_line(const FeasibilityDatasetHeader& h) {
  nlohmann::ordered_json j = {{"toorad_feasibility", 2},
                              {"profile", h.profile},
                              {"model_hash", h.model_hash},
                              {"side", to_string(h.side)},
                              {"subtask", to_string(h.kind)},
                              {"samples", h.samples},
                              {"seed", h.seed},
                              {"sampler", h.sampler},
                              {"toorad", h.toorad}};
  if (!h.default_garment()) {
    j["garment"] = h.garment;
    j["sleeve_hash"] = h.sleeve_hash;
  }
  if (h.assistance != Assistance::Pull) j["assistance"] = to_string(h.assistance);
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// The three header lines (with newlines).
inline std::string feasibility_dataset_header(const FeasibilityDatasetHeader& h) {
  return "# toorad feasibility dataset\n# " + feasibility_dataset_header_line(h) +
         "\nindex,a0_rad,a1_rad,a2_rad,a3_rad,label,peak_force_n,force_cost\n";
}

/// One data line (with its newline).
inline std::string feasibility_dataset_row(int index, const LabelledConfiguration<double>& row) {
  char text[256];
  std::snprintf(text, sizeof text, "%d,%.17g,%.17g,%.17g,%.17g,%s,%.6g,%.6g\n", index, row.a[0], row.a[1], row.a[2],
                row.a[3], to_string(row.label), row.peak_force, row.force_cost);
  return text;
}

/// The whole file's text: header, then the rows in index order.
inline std::string feasibility_dataset_text(const FeasibilityDataset& d) {
  std::string text = feasibility_dataset_header(d.header);
  for (const auto& [index, row] : d.rows) text += feasibility_dataset_row(index, row);
  return text;
}

namespace detail {
inline bool parse_int64(const std::string& s, long long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && end == s.c_str() + s.size();
}
inline bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}
/// A format-1 header line (key=value fields) without its "# "; `fail` throws with the line.
template <class Fail>
FeasibilityDatasetHeader parse_feasibility_header_v1(const std::string& text, const Fail& fail) {
  FeasibilityDatasetHeader h;
  std::istringstream fields(text);
  std::string field;
  std::map<std::string, std::string> kv;
  while (fields >> field) {
    const std::size_t eq = field.find('=');
    if (eq == std::string::npos) fail("header field '" + field + "' is not key=value");
    if (!kv.emplace(field.substr(0, eq), field.substr(eq + 1)).second)
      fail("header key '" + field.substr(0, eq) + "' twice");
  }
  const char* keys[] = {"format", "profile", "model_hash", "side", "subtask", "samples", "seed", "sampler", "toorad"};
  for (const char* k : keys)
    if (!kv.count(k)) fail(std::string("header has no '") + k + "'");
  if (kv.size() != std::size(keys)) fail("header has an unknown key");
  long long number = 0;
  if (!detail::parse_int64(kv["format"], number) || number != 1) fail("format=" + kv["format"] + ": only 1 is known");
  h.format = 1;
  h.profile = kv["profile"];
  h.model_hash = kv["model_hash"];
  const std::optional<Side> side = parse_side(kv["side"]);
  if (!side) fail("side=" + kv["side"] + ": must be left or right");
  h.side = *side;
  const std::optional<SubtaskKind> kind = parse_subtask_kind(kv["subtask"]);
  if (!kind) fail("subtask=" + kv["subtask"] + ": must be all, forearm or upper_arm");
  h.kind = *kind;
  if (!detail::parse_int64(kv["samples"], number) || number < 1 || number > 100000000)
    fail("samples=" + kv["samples"] + ": must be an integer in [1, 1e8]");
  h.samples = static_cast<int>(number);
  char* end = nullptr;
  errno = 0;
  h.seed = std::strtoull(kv["seed"].c_str(), &end, 10);
  if (kv["seed"].empty() || kv["seed"][0] == '-' || errno != 0 || *end != '\0')
    fail("seed=" + kv["seed"] + ": must be an unsigned integer");
  h.sampler = kv["sampler"];
  h.toorad = kv["toorad"];
  return h;
}

/// A format-2 header line (one JSON object) without its "# "; `document` names the file and line.
inline FeasibilityDatasetHeader parse_feasibility_header_json(const std::string& text, const std::string& document) {
  const nlohmann::json json = parse_json_text(text, document, 1 << 16);
  const JsonReader root(json, document);
  root.expect_object({"toorad_feasibility", "profile", "model_hash", "side", "subtask", "samples", "seed", "sampler",
                      "toorad", "garment", "sleeve_hash", "assistance"});
  if (root.at("toorad_feasibility").number() != 2) root.at("toorad_feasibility").fail("only format 2 is JSON");
  FeasibilityDatasetHeader h;
  h.format = 2;
  h.profile = root.at("profile").string();
  h.model_hash = root.at("model_hash").string();
  const JsonReader side = root.at("side");
  const std::optional<Side> parsed_side = parse_side(side.string());
  if (!parsed_side) side.fail("must be left or right");
  h.side = *parsed_side;
  const JsonReader subtask = root.at("subtask");
  const std::optional<SubtaskKind> kind = parse_subtask_kind(subtask.string());
  if (!kind) subtask.fail("must be all, forearm or upper_arm");
  h.kind = *kind;
  h.samples = root.at("samples").integer(1, 100000000);
  h.seed = root.at("seed").unsigned_integer();
  h.sampler = root.at("sampler").string();
  h.toorad = root.at("toorad").string();
  if (root.has("garment") || root.has("sleeve_hash")) {
    h.garment = root.at("garment").string(200);
    h.sleeve_hash = root.at("sleeve_hash").string(64);
  }
  if (root.has("assistance")) {
    const JsonReader assistance = root.at("assistance");
    const std::optional<Assistance> parsed = parse_assistance(assistance.string());
    if (!parsed || *parsed == Assistance::Pull) assistance.fail("must be hold_out (a pull's header does not name it)");
    if (h.kind != SubtaskKind::Forearm) assistance.fail("hold_out is for the forearm subtask only");
    h.assistance = *parsed;
  }
  return h;
}
}  // namespace detail

/// Parses a dataset's text. With `allow_partial_last_line`, a last line without its newline (a run
/// killed while writing) is ignored, and `complete_bytes` (if given) receives the length of the
/// text up to it; otherwise such a line is an error.
/// @throws InvalidArgument naming `source`, the line number and what is wrong (bad header keys or
///         values, wrong column count, a non-finite or unparsable number, an unknown label, an index
///         outside [0, samples) or given twice).
inline FeasibilityDataset parse_feasibility_dataset(const std::string& text, const std::string& source = "dataset",
                                                    bool allow_partial_last_line = false,
                                                    std::size_t* complete_bytes = nullptr) {
  FeasibilityDataset d;
  std::size_t pos = 0;
  int line_number = 0;
  auto fail = [&](const std::string& what) {
    throw InvalidArgument(source + ":" + std::to_string(line_number) + ": " + what);
  };
  auto next_line = [&](std::string& line) {
    if (pos >= text.size()) return false;
    const std::size_t end = text.find('\n', pos);
    ++line_number;
    if (end == std::string::npos) {
      if (allow_partial_last_line) {
        pos = text.size();
        return false;
      }
      fail("the last line has no newline (truncated file?)");
    }
    line = text.substr(pos, end - pos);
    pos = end + 1;
    if (complete_bytes) *complete_bytes = pos;
    return true;
  };
  if (complete_bytes) *complete_bytes = 0;
  std::string line;
  if (!next_line(line) || line != "# toorad feasibility dataset") fail("expected '# toorad feasibility dataset'");
  if (!next_line(line) || line.rfind("# ", 0) != 0) fail("expected the '# {\"toorad_feasibility\": 2, …}' line");
  if (line.rfind("# {", 0) == 0) {
    d.header = detail::parse_feasibility_header_json(line.substr(2), source + ":" + std::to_string(line_number));
  } else {
    d.header = detail::parse_feasibility_header_v1(line.substr(2), fail);
  }
  if (!next_line(line) || line != "index,a0_rad,a1_rad,a2_rad,a3_rad,label,peak_force_n,force_cost")
    fail("expected the column line 'index,a0_rad,a1_rad,a2_rad,a3_rad,label,peak_force_n,force_cost'");
  while (next_line(line)) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (cells.size() != 8) fail(std::to_string(cells.size()) + " columns, expected 8");
    long long index = 0;
    if (!detail::parse_int64(cells[0], index) || index < 0 || index >= d.header.samples)
      fail("index '" + cells[0] + "' is not in [0, " + std::to_string(d.header.samples) + ")");
    LabelledConfiguration<double> row;
    const char* names[] = {"a0_rad", "a1_rad", "a2_rad", "a3_rad"};
    for (int k = 0; k < 4; ++k)
      if (!detail::parse_double(cells[static_cast<std::size_t>(k) + 1], row.a[k]))
        fail(std::string(names[k]) + " '" + cells[static_cast<std::size_t>(k) + 1] + "' is not a finite number");
    const auto label = parse_configuration_label(cells[5]);
    if (!label)
      fail("label '" + cells[5] +
           "' is not one of success, caught, missed, range_of_motion, self_collision, wheelchair, tool_path");
    row.label = *label;
    if (!detail::parse_double(cells[6], row.peak_force)) fail("peak_force_n '" + cells[6] + "' is not a finite number");
    if (!detail::parse_double(cells[7], row.force_cost)) fail("force_cost '" + cells[7] + "' is not a finite number");
    if (!d.rows.emplace(static_cast<int>(index), row).second) fail("index " + cells[0] + " appears twice");
  }
  return d;
}

/// Reads a dataset file (see parse_feasibility_dataset).
/// @throws InvalidArgument if it cannot be read or is malformed.
inline FeasibilityDataset load_feasibility_dataset(const std::string& path, bool allow_partial_last_line = false,
                                                   std::size_t* complete_bytes = nullptr) {
  std::ifstream in(path, std::ios::binary);
  TOORAD_CHECK(in.good(), "feasibility dataset: cannot open '", path, "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_feasibility_dataset(text.str(), path, allow_partial_last_line, complete_bytes);
}

/// Joins shards of one sample: every header must be equal, and an index in two shards must carry
/// the same row.
/// @throws InvalidArgument naming the first mismatching shard or index.
inline FeasibilityDataset merge_feasibility_datasets(const std::vector<FeasibilityDataset>& shards) {
  TOORAD_CHECK(!shards.empty(), "merge_feasibility_datasets: no shards");
  FeasibilityDataset merged;
  merged.header = shards.front().header;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    TOORAD_CHECK(shards[s].header == merged.header, "merge_feasibility_datasets: shard ", s,
                 " has a different header: '", feasibility_dataset_header_line(shards[s].header), "'");
    for (const auto& [index, row] : shards[s].rows) {
      const auto [it, inserted] = merged.rows.emplace(index, row);
      TOORAD_CHECK(inserted || feasibility_dataset_row(index, it->second) == feasibility_dataset_row(index, row),
                   "merge_feasibility_datasets: index ", index, " differs between shards");
    }
  }
  return merged;
}

/// Prepares the file at `path` to receive rows of a dataset with `header` (append-only writing,
/// for labelling that may be interrupted and resumed): a new file gets the header; an existing one
/// must have the same header, and a last line cut off mid-write is dropped from it.
/// @return per index in [0, header.samples), whether the file already holds its row.
/// @throws InvalidArgument if an existing file is malformed or was written for another header;
///         std::runtime_error if the file cannot be written.
inline std::vector<bool> prepare_feasibility_dataset(const std::string& path, const FeasibilityDatasetHeader& header) {
  std::vector<bool> done(static_cast<std::size_t>(header.samples), false);
  if (std::filesystem::exists(path)) {
    std::size_t complete = 0;
    const FeasibilityDataset existing = load_feasibility_dataset(path, true, &complete);
    TOORAD_CHECK(existing.header == header, "'", path, "' was written for '",
                 feasibility_dataset_header_line(existing.header), "', not for '",
                 feasibility_dataset_header_line(header), "'");
    if (complete < std::filesystem::file_size(path)) std::filesystem::resize_file(path, complete);
    for (const auto& entry : existing.rows) done[static_cast<std::size_t>(entry.first)] = true;
  } else {
    std::ofstream out(path, std::ios::binary);
    out << feasibility_dataset_header(header);
    if (!out.good()) throw std::runtime_error("cannot write '" + path + "'");
  }
  return done;
}

/// The sleeve map of a dataset: a fixed-radius classifier (uniform weights, no outlier label) over
/// its simulated rows, labelled int(SleeveOutcome); the authors' radius is 7.5°.
/// @throws InvalidArgument if the dataset has no simulated row or radius ≤ 0.
inline RadiusNeighborsClassifier<double, 4> make_sleeve_map(const FeasibilityDataset& d,
                                                            double radius = 7.5 * kPi / 180) {
  std::vector<int> labels;
  for (const auto& entry : d.rows)
    if (simulated(entry.second.label)) labels.push_back(static_cast<int>(entry.second.label));
  TOORAD_CHECK(!labels.empty(), "make_sleeve_map: the dataset (", d.header.profile, ", ", to_string(d.header.kind),
               ") has no simulated configuration");
  Eigen::Matrix<double, 4, Eigen::Dynamic> points(4, static_cast<Eigen::Index>(labels.size()));
  Eigen::Index col = 0;
  for (const auto& entry : d.rows)
    if (simulated(entry.second.label)) points.col(col++) = entry.second.a.coeffs();
  RadiusNeighborsClassifier<double, 4> map(radius, Weights::Uniform, std::nullopt);
  map.fit(points, labels);
  return map;
}

/// How often a sleeve map's answer agrees with cloth trials: over the trialled rows of a held-out
/// dataset, whether the map passes the configuration (RadiusNeighborsClassifier::passes_veto with
/// the success label and `empty_ball`) against whether its trial succeeded.
struct SleeveMapAgreement {
  int rows = 0;            ///< trialled rows compared
  int success_passed = 0;  ///< trial Success, map passes
  int success_vetoed = 0;  ///< trial Success, map vetoes
  int failure_passed = 0;  ///< trial Caught or Missed, map passes
  int failure_vetoed = 0;  ///< trial Caught or Missed, map vetoes
  /// Fraction of rows where the two agree (0 without rows).
  double agreement() const noexcept {
    return rows > 0 ? static_cast<double>(success_passed + failure_vetoed) / rows : 0.0;
  }
};

/// Compares `map` with the first `max_rows` trialled rows (in index order; all if < 0) of
/// `held_out` (see SleeveMapAgreement).
/// Allocation: none. Complexity: one veto query per row.
inline SleeveMapAgreement sleeve_map_agreement(const RadiusNeighborsClassifier<double, 4>& map,
                                               const FeasibilityDataset& held_out, int max_rows = -1,
                                               EmptyBall empty_ball = EmptyBall::Pass) {
  SleeveMapAgreement a;
  for (const auto& [index, row] : held_out.rows) {
    if (!simulated(row.label)) continue;
    if (max_rows >= 0 && a.rows >= max_rows) break;
    ++a.rows;
    const bool passes = map.passes_veto(row.a.coeffs(), static_cast<int>(ConfigurationLabel::Success), empty_ball);
    const bool success = row.label == ConfigurationLabel::Success;
    (success ? (passes ? a.success_passed : a.success_vetoed) : (passes ? a.failure_passed : a.failure_vetoed)) += 1;
  }
  return a;
}

}  // namespace toorad
