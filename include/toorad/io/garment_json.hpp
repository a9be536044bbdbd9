#pragma once
/// @file
/// Garment files (dressing/garment.hpp; docs/garments.md): strict JSON, read by the project's one
/// reader, so that unknown keys, wrong types, missing required fields and out-of-range numbers are
/// refused with one InvalidArgument naming the file, the JSON path and the value
/// (`jacket.json: fabric.static_friction: 7 must be <= 3`). Format (version 1; every field but
/// `toorad_garment` and `name` is optional and defaults to the hospital gown's value):
/// ```
/// { "toorad_garment": 1, "name": "jacket",
///   "sleeve": {"armhole_perimeter_m": 0.52, "cuff_perimeter_m": 0.3, "length_m": 0.6, "mass_kg": 0.07,
///              "particles_around": 46, "rings": 25},
///   "grip": {"jaw_width_m": 0.12, "jaw_depth_m": 0.015, "tool_height_m": 0.075},
///   "fabric": {"stretch_compliance_m_per_n": 0, "bending_compliance_per_n_m": 3e4, "tether_slack": 1,
///              "damping_per_s": 1, "static_friction": 0.2, "kinetic_friction": 0.15, "thickness_m": 0.004},
///   "stretch": {"allowable_m": 0.42, "soft_band_m": 0.04},
///   "sleeve_maps": "../feasibility/jacket" }
/// ```
/// `sleeve_maps` is the folder of the garment's shipped sleeve maps, relative to the file.

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "toorad/core/check.hpp"
#include "toorad/dressing/garment.hpp"
#include "toorad/io/json_reader.hpp"

namespace toorad {

/// Garment files larger than this are refused [bytes].
inline constexpr std::size_t kMaxGarmentFileBytes = std::size_t(1) << 16;

namespace detail {
inline constexpr auto kVisitGarmentSleeveFields = [](auto& s, auto&& visit) { visit_garment_sleeve_fields(s, visit); };
inline constexpr auto kVisitGarmentGripFields = [](auto& s, auto&& visit) { visit_garment_grip_fields(s, visit); };
inline constexpr auto kVisitGarmentFabricFields = [](auto& c, auto&& visit) { visit_garment_fabric_fields(c, visit); };
inline constexpr auto kVisitGarmentStretchFields = [](auto& s, auto&& visit) {
  visit_garment_stretch_fields(s, visit);
};
}  // namespace detail

/// Reads and validates a garment from a parsed document (`sleeve_maps` is read by
/// load_garment_file; here it is only allowed); `document` names it in messages.
/// @throws InvalidArgument "<document>: <JSON path>: <what is wrong>" for the first problem, and
///         "<document>: <what is wrong>" for a garment that is invalid as a whole
///         (validate_garment: an odd ring, a friction pair, …).
/// Allocation: the garment and one sleeve mesh to validate it. Complexity: O(file + particles).
inline Garment read_garment(const nlohmann::json& json, const std::string& document = "garment") {
  using detail::JsonReader;
  const JsonReader root(json, document);
  root.expect_object({"toorad_garment", "name", "sleeve", "grip", "fabric", "stretch", "sleeve_maps"});
  if (root.at("toorad_garment").unsigned_integer() != 1)
    root.at("toorad_garment").fail("this reader knows version 1 of the garment file");
  Garment g;
  g.name = root.at("name").string(200);
  if (root.has("sleeve")) {
    const JsonReader s = root.at("sleeve");
    s.read_fields(g.sleeve, detail::kVisitGarmentSleeveFields, {"particles_around", "rings"});
    if (s.has("particles_around")) {
      g.sleeve.around = s.at("particles_around").integer(8, 512);
      if (g.sleeve.around % 2 != 0) s.at("particles_around").fail(std::to_string(g.sleeve.around) + " must be even");
    }
    if (s.has("rings")) g.sleeve.rings = s.at("rings").integer(2, 512);
  }
  if (root.has("grip")) root.at("grip").read_fields(g, detail::kVisitGarmentGripFields);
  if (root.has("fabric")) root.at("fabric").read_fields(g.sleeve.cloth, detail::kVisitGarmentFabricFields);
  if (root.has("stretch")) root.at("stretch").read_fields(g.stretch, detail::kVisitGarmentStretchFields);
  if (root.has("sleeve_maps")) static_cast<void>(root.at("sleeve_maps").string());
  try {
    validate_garment(g);
  } catch (const InvalidArgument& e) {
    root.fail(e.what());
  }
  return g;
}

/// The canonical JSON of a garment: every field of the format but `sleeve_maps`, in a fixed order,
/// so that read_garment(write_garment(g)) == g.
/// Allocation: the document. Complexity: O(1).
inline nlohmann::ordered_json write_garment(const Garment& g) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["toorad_garment"] = 1;
  j["name"] = g.name;
  ordered_json sleeve = ordered_json::object();
  detail::write_fields(sleeve, g.sleeve, detail::kVisitGarmentSleeveFields);
  sleeve["particles_around"] = g.sleeve.around;
  sleeve["rings"] = g.sleeve.rings;
  j["sleeve"] = sleeve;
  ordered_json grip = ordered_json::object();
  detail::write_fields(grip, g, detail::kVisitGarmentGripFields);
  j["grip"] = grip;
  ordered_json fabric = ordered_json::object();
  detail::write_fields(fabric, g.sleeve.cloth, detail::kVisitGarmentFabricFields);
  j["fabric"] = fabric;
  ordered_json stretch = ordered_json::object();
  detail::write_fields(stretch, g.stretch, detail::kVisitGarmentStretchFields);
  j["stretch"] = stretch;
  return j;
}

/// Hash of what a cloth trial of the garment depends on — its sleeve, grip (with the tool height
/// the pull follows) and fabric, not its name or stretch limits — 16 hex digits: garments with the
/// same hash share their sleeve maps.
inline std::string garment_sleeve_hash(const Garment& g) {
  const nlohmann::ordered_json j = write_garment(g);
  const nlohmann::ordered_json cloth{{"sleeve", j["sleeve"]}, {"grip", j["grip"]}, {"fabric", j["fabric"]}};
  return detail::hex64(detail::fnv1a(cloth.dump()));
}

/// garment_sleeve_hash of the hospital gown (Garment{}), computed once.
inline const std::string& hospital_gown_sleeve_hash() {
  static const std::string hash = garment_sleeve_hash(Garment{});
  return hash;
}

/// A garment read from its file.
struct GarmentFile {
  Garment garment;
  std::string path;
  std::string file_hash;    ///< FNV-1a of the file's bytes, 16 hex digits (plan.json records it)
  std::string sleeve_maps;  ///< the `sleeve_maps` folder resolved against the file's folder; empty if none
};

/// Parses garment text; `document` names it in messages.
/// @throws InvalidArgument for malformed JSON (with the parser's position) or an invalid garment.
inline Garment parse_garment(std::string_view text, const std::string& document = "garment") {
  return read_garment(detail::parse_json_text(text, document, kMaxGarmentFileBytes), document);
}

/// Reads a garment file (at most kMaxGarmentFileBytes); messages name the file.
/// @throws InvalidArgument if the file cannot be read or is not a valid garment.
/// Allocation: the file's text and the garment. Complexity: O(file + particles).
inline GarmentFile load_garment_file(const std::string& path) {
  const std::string text = detail::read_text_file(path, "garment file", kMaxGarmentFileBytes);
  const nlohmann::json json = detail::parse_json_text(text, path, kMaxGarmentFileBytes);
  GarmentFile f;
  f.garment = read_garment(json, path);
  f.path = path;
  f.file_hash = detail::hex64(detail::fnv1a(text));
  if (json.contains("sleeve_maps"))
    f.sleeve_maps = (std::filesystem::path(path).parent_path() / json["sleeve_maps"].get<std::string>())
                        .lexically_normal()
                        .string();
  return f;
}

}  // namespace toorad
