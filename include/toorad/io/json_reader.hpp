#pragma once
/// @file
/// The one JSON reader of every toorad file (profiles, plans, fault files): typed, validating
/// access to a parsed document whose errors name the document (the file's path, or what the text
/// is), the field's JSON path and the value found, e.g.
/// `plans/p.json: subtasks[1].robot.x_m: expected a number, got string`.

#include <cfenv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "toorad/core/check.hpp"
#include "toorad/core/field_bounds.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

namespace detail {

/// The largest file a reader accepts (a plan of the paper's budget is about 100 kB).
inline constexpr std::size_t kMaxJsonBytes = std::size_t(1) << 24;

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

/// A number for a message: %.12g.
inline std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", v);
  return buffer;
}

/// 64-bit FNV-1a of a byte string (the files' and profiles' hashes).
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

/// The whole file at `path`, read in chunks and refused as soon as it passes `max_bytes` (so an
/// endless stream such as /dev/zero ends in an error, not in exhausted memory).
/// @throws InvalidArgument "<document>: cannot open '<path>'" if it cannot be read, or
///   "<path>: more than the M bytes allowed".
inline std::string read_text_file(const std::string& path, std::string_view document,
                                  std::size_t max_bytes = kMaxJsonBytes) {
  std::ifstream in(path, std::ios::binary);
  TOORAD_CHECK(in.good(), document, ": cannot open '", path, "'");
  std::string text;
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    TOORAD_CHECK(text.size() <= max_bytes, path, ": more than the ", max_bytes, " bytes allowed");
  }
  TOORAD_CHECK(!in.bad(), document, ": cannot read '", path, "'");
  return text;
}

/// Follows nlohmann's parser events to know the JSON path of the node being parsed and the keys
/// already seen in each open object, so that a repeated key is refused (nlohmann alone lets the
/// last one win, silently).
class DuplicateKeyGuard {
 public:
  using json = nlohmann::json;

  /// The parser callback: throws InvalidArgument "<document>: <path>: duplicate key" for the second
  /// occurrence of a key in one object; keeps every value.
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        enter_element();
        open_.push_back({true, -1, {}, {}});
        break;
      case json::parse_event_t::array_start:
        enter_element();
        open_.push_back({false, -1, {}, {}});
        break;
      case json::parse_event_t::key: {
        Open& o = open_.back();
        o.key = parsed.get<std::string>();
        if (!o.keys.insert(o.key).second)
          throw InvalidArgument(document_ + ": " + path() + ": duplicate key (a key may appear once in an object)");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        open_.pop_back();
        break;
      case json::parse_event_t::value:
        enter_element();
        break;
    }
    return true;
  }

  explicit DuplicateKeyGuard(std::string document) : document_(std::move(document)) {}

 private:
  struct Open {
    bool object = false;
    int index = -1;                        // arrays: the element being parsed
    std::string key;                       // objects: the member being parsed
    std::unordered_set<std::string> keys;  // objects: the keys seen so far (O(1) each: no quadratic file)
  };
  void enter_element() {
    if (!open_.empty() && !open_.back().object) ++open_.back().index;
  }
  std::string path() const {
    std::string p;
    for (const Open& o : open_) {
      if (o.object) {
        p += (p.empty() ? "" : ".") + o.key;
      } else if (o.index >= 0) {
        p += "[" + std::to_string(o.index) + "]";
      }
    }
    return p;
  }

  std::string document_;
  std::vector<Open> open_;
};

/// `text` parsed, with floating-point traps held (NonStopFloatingPoint) and repeated keys refused.
/// @throws InvalidArgument "<document>: not valid JSON: …" (with nlohmann's position),
///   "<document>: <path>: duplicate key …", or "<document>: N bytes is larger than the M bytes
///   allowed".
inline nlohmann::json parse_json_text(std::string_view text, const std::string& document,
                                      std::size_t max_bytes = kMaxJsonBytes) {
  TOORAD_CHECK(text.size() <= max_bytes, document, ": ", text.size(), " bytes is larger than the ", max_bytes,
               " bytes allowed");
  try {
    const NonStopFloatingPoint quiet;
    DuplicateKeyGuard guard(document);
    return nlohmann::json::parse(text.begin(), text.end(), std::ref(guard));
  } catch (const nlohmann::json::exception& e) {  // parse errors, number overflow (1e999), …
    throw InvalidArgument(document + ": not valid JSON: " + e.what());
  }
}

/// A node of a parsed document with its JSON path. Every accessor checks the node's type (and
/// bounds) and throws InvalidArgument "<document>: <path>: <what is wrong>" otherwise. A reader
/// refers to its node: the parsed document must outlive it.
class JsonReader {
 public:
  using json = nlohmann::json;

  /// The root of `document`, named `name` in messages.
  JsonReader(const json& document, std::string name) : node_(document), document_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidArgument(document_ + ": " + (path_.empty() ? std::string() : path_ + ": ") + what);
  }
  const json& node() const noexcept { return node_; }

  /// The node must be an object whose keys are all in `allowed`.
  void expect_object(std::initializer_list<std::string_view> allowed) const {
    expect_keys([&](const std::string& key) {
      for (std::string_view k : allowed)
        if (key == k) return true;
      return false;
    });
  }
  /// The node must be an object.
  void expect_object() const {
    if (!node_.is_object()) fail("expected an object, got " + type_name());
  }
  bool has(std::string_view key) const { return node_.is_object() && node_.contains(std::string(key)); }
  /// The member `key` ("<path>.<key>: missing" if there is none).
  JsonReader at(std::string_view key) const {
    expect_object();
    const auto it = node_.find(std::string(key));
    if (it == node_.end()) child(node_, child_path(key)).fail("missing");
    return child(*it, child_path(key));
  }
  /// Element `i` of an array (check its size with array() first).
  JsonReader element(std::size_t i) const { return child(node_.at(i), path_ + "[" + std::to_string(i) + "]"); }
  /// The size of an array of [min_size, max_size] elements.
  std::size_t array(std::size_t min_size, std::size_t max_size) const {
    if (!node_.is_array()) fail("expected an array, got " + type_name());
    if (node_.size() < min_size || node_.size() > max_size)
      fail("has " + std::to_string(node_.size()) + " elements, expected " + std::to_string(min_size) + " to " +
           std::to_string(max_size));
    return node_.size();
  }

  /// A finite number within `bounds`.
  double number(FieldBounds bounds = {-kInf, kInf}) const {
    if (!node_.is_number()) fail("expected a number, got " + type_name());
    const double v = node_.get<double>();
    if (!std::isfinite(v)) fail(format_number(v) + " is not finite");
    if (bounds.lo_open ? !(v > bounds.lo) : !(v >= bounds.lo))
      fail(format_number(v) + (bounds.lo_open ? " must be > " : " must be >= ") + format_number(bounds.lo));
    if (!(v <= bounds.hi)) fail(format_number(v) + " must be <= " + format_number(bounds.hi));
    return v;
  }
  /// A non-negative whole number: an unsigned JSON integer as it is, or a whole floating-point
  /// number up to 2^53 (beyond it a double no longer holds every integer).
  std::uint64_t unsigned_integer() const {
    if (node_.is_number_unsigned()) return node_.get<std::uint64_t>();
    const double v = number({0, 9007199254740992.0});
    if (v != std::floor(v)) fail(format_number(v) + " is not a whole number");
    return static_cast<std::uint64_t>(v);
  }
  /// A whole number in [lo, hi] (an int: counts, sizes).
  int integer(int lo, int hi) const {
    const double v = number({double(lo), double(hi)});
    if (v != std::floor(v)) fail(format_number(v) + " is not a whole number");
    return static_cast<int>(v);
  }
  /// A non-empty string of at most `max_length` bytes.
  std::string string(std::size_t max_length = 4096) const {
    if (!node_.is_string()) fail("expected a string, got " + type_name());
    std::string s = node_.get<std::string>();
    if (s.empty()) fail("must not be empty");
    if (s.size() > max_length)
      fail("is " + std::to_string(s.size()) + " characters long, at most " + std::to_string(max_length) + " allowed");
    return s;
  }
  bool boolean() const {
    if (!node_.is_boolean()) fail("expected true or false, got " + type_name());
    return node_.get<bool>();
  }
  /// An array of N finite numbers, each within `bounds`.
  template <int N>
  Vec<double, N> vec(FieldBounds bounds = {-kInf, kInf}) const {
    array(N, N);
    Vec<double, N> v;
    for (int i = 0; i < N; ++i) v[i] = element(static_cast<std::size_t>(i)).number(bounds);
    return v;
  }
  /// A pose {"p_m": [x, y, z], "q_wxyz": [w, x, y, z]} with a unit quaternion (±1e-6).
  Iso3<double> pose() const {
    expect_object({"p_m", "q_wxyz"});
    const Vec<double, 3> p = at("p_m").vec<3>();
    const Vec<double, 4> q = at("q_wxyz").vec<4>();
    if (std::abs(q.norm() - 1) > 1e-6)
      at("q_wxyz").fail("is not a unit quaternion (norm " + format_number(q.norm()) + ")");
    Iso3<double> X = Iso3<double>::Identity();
    X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    X.translation() = p;
    return X;
  }

  /// Reads the fields that `visit_fields` lists (core/field_bounds.hpp) from this object: only
  /// those keys, plus `extra_keys`, are allowed; each field present replaces the value in
  /// `object`, numbers and 3-vectors checked against the field's bounds.
  template <class Object, class VisitFields>
  void read_fields(Object& object, VisitFields&& visit_fields,
                   std::initializer_list<std::string_view> extra_keys = {}) const {
    expect_keys([&](const std::string& key) {
      bool known = false;
      for (std::string_view k : extra_keys) known = known || key == k;
      visit_fields(object, [&](std::string_view k, const auto&, FieldBounds) { known = known || key == k; });
      return known;
    });
    visit_fields(object, [&](std::string_view key, auto& field, FieldBounds bounds) {
      if (!has(key)) return;
      using Field = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<Field, double>) field = at(key).number(bounds);
      else field = at(key).vec<Field::RowsAtCompileTime>(bounds);
    });
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  JsonReader(const json& node, std::string path, std::string document)
      : node_(node), path_(std::move(path)), document_(std::move(document)) {}
  JsonReader child(const json& node, std::string path) const { return JsonReader(node, std::move(path), document_); }
  std::string child_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  std::string type_name() const { return node_.is_null() ? "null" : node_.type_name(); }
  /// The node must be an object, and `known(key)` true for each of its keys ("unknown key").
  template <class Known>
  void expect_keys(Known&& known) const {
    expect_object();
    for (const auto& item : node_.items())
      if (!known(item.key())) child(item.value(), child_path(item.key())).fail("unknown key");
  }

  const json& node_;
  std::string path_;
  std::string document_;
};

/// Writes the fields that `visit_fields` lists into the JSON object `out`, in their order.
template <class Json, class Object, class VisitFields>
void write_fields(Json& out, const Object& object, VisitFields&& visit_fields) {
  visit_fields(object, [&](std::string_view key, const auto& field, FieldBounds) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<Field, double>) {
      out[std::string(key)] = field;
    } else {
      Json list = Json::array();
      for (int i = 0; i < Field::RowsAtCompileTime; ++i) list.push_back(field[i]);
      out[std::string(key)] = list;
    }
  });
}

}  // namespace detail

}  // namespace toorad
