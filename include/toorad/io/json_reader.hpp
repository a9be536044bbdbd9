#pragma once
/// @file
/// Typed, validating access to a parsed JSON document whose errors name the document and the
/// field's JSON path, for plan.json and fault files.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/subtask.hpp"

namespace toorad {

namespace detail {
/// The whole file at `path` ("<document>: cannot open '<path>'" if it cannot be read).
inline std::string read_text_file(const std::string& path, const char* document) {
  std::ifstream in(path, std::ios::binary);
  TOORAD_CHECK(in.good(), document, ": cannot open '", path, "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `text` parsed ("<document>: not valid JSON: …" if it is not).
inline nlohmann::json parse_json_text(const std::string& text, const char* document) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(std::string(document) + ": not valid JSON: " + e.what());
  }
}

/// Field access with JSON-path errors ("plan: subtasks[1].robot.x_m: missing").
class JsonReader {
 public:
  JsonReader(const nlohmann::json& node, std::string path, const char* document)
      : node_(node), path_(std::move(path)), document_(document) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidArgument(std::string(document_) + ": " + path_ + ": " + what);
  }
  JsonReader at(const std::string& key) const {
    if (!node_.is_object()) fail("must be an object");
    const auto it = node_.find(key);
    if (it == node_.end()) JsonReader(node_, path_ + "." + key, document_).fail("missing");
    return JsonReader(*it, path_.empty() ? key : path_ + "." + key, document_);
  }
  bool has(const std::string& key) const { return node_.is_object() && node_.find(key) != node_.end(); }
  JsonReader element(std::size_t i) const {
    return JsonReader(node_.at(i), path_ + "[" + std::to_string(i) + "]", document_);
  }
  std::size_t array(std::size_t min, std::size_t max) const {
    if (!node_.is_array()) fail("must be an array");
    if (node_.size() < min || node_.size() > max)
      fail("has " + std::to_string(node_.size()) + " elements, expected " + std::to_string(min) + " to " +
           std::to_string(max));
    return node_.size();
  }
  double number() const {
    if (!node_.is_number()) fail("must be a number");
    const double v = node_.get<double>();
    if (!std::isfinite(v)) fail("must be finite");
    return v;
  }
  std::string string() const {
    if (!node_.is_string()) fail("must be a string");
    return node_.get<std::string>();
  }
  bool boolean() const {
    if (!node_.is_boolean()) fail("must be true or false");
    return node_.get<bool>();
  }
  template <int N>
  Vec<double, N> vec() const {
    array(N, N);
    Vec<double, N> v;
    for (int i = 0; i < N; ++i) v[i] = element(static_cast<std::size_t>(i)).number();
    return v;
  }
  Iso3<double> pose() const {
    const Vec<double, 3> p = at("p_m").vec<3>();
    const Vec<double, 4> q = at("q_wxyz").vec<4>();
    if (std::abs(q.norm() - 1) > 1e-6)
      at("q_wxyz").fail("is not a unit quaternion (norm " + std::to_string(q.norm()) + ")");
    Iso3<double> X = Iso3<double>::Identity();
    X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    X.translation() = p;
    return X;
  }
  Subtask subtask() const {
    const std::string s = string();
    for (Side side : {Side::Left, Side::Right})
      for (SubtaskKind kind : {SubtaskKind::WholeArm, SubtaskKind::Forearm, SubtaskKind::UpperArm})
        if (s == to_string(Subtask{side, kind})) return Subtask{side, kind};
    fail("'" + s + "' is not a subtask");
  }

 private:
  const nlohmann::json& node_;
  std::string path_;
  const char* document_;
};
}  // namespace detail

}  // namespace toorad
