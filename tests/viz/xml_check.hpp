#pragma once
// A small XML 1.0 well-formedness checker for the SVG tests (no DTDs, no CDATA): tags nest and
// match, one root element, attribute names unique and values quoted without '<', and '&' only in
// the predefined or numeric character references.
#include <cctype>
#include <set>
#include <string>
#include <vector>

namespace toorad_test {

/// How many times `what` occurs in `text`, not overlapping.
inline std::size_t count_occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

/// Empty when `xml` is well-formed, else what is wrong and at which offset.
inline std::string xml_well_formedness_error(const std::string& xml) {
  std::size_t i = 0;
  std::vector<std::string> open;
  int roots = 0;
  auto fail = [&](const std::string& what) { return what + " at offset " + std::to_string(i); };
  auto name_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; };
  auto name_char = [&](char c) {
    return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  };
  auto space = [](char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; };
  auto reference_ok = [&](std::size_t at) {
    const std::size_t end = xml.find(';', at);
    if (end == std::string::npos) return false;
    const std::string ref = xml.substr(at + 1, end - at - 1);
    if (ref == "amp" || ref == "lt" || ref == "gt" || ref == "quot" || ref == "apos") return true;
    if (ref.size() < 2 || ref[0] != '#') return false;
    for (std::size_t k = 1; k < ref.size(); ++k)
      if (!std::isdigit(static_cast<unsigned char>(ref[k]))) return false;
    return true;
  };
  auto read_name = [&]() {
    const std::size_t start = i;
    if (i >= xml.size() || !name_start(xml[i])) return std::string();
    while (i < xml.size() && name_char(xml[i])) ++i;
    return xml.substr(start, i - start);
  };
  if (xml.compare(0, 5, "<?xml") == 0) {
    i = xml.find("?>");
    if (i == std::string::npos) return "unterminated XML declaration";
    i += 2;
  }
  while (i < xml.size()) {
    if (xml[i] != '<') {
      if (xml[i] == '&' && !reference_ok(i)) return fail("bad character reference");
      if (open.empty() && !space(xml[i])) return fail("text outside the root element");
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      i = xml.find("-->", i);
      if (i == std::string::npos) return "unterminated comment";
      i += 3;
      continue;
    }
    ++i;
    const bool closing = i < xml.size() && xml[i] == '/';
    if (closing) ++i;
    const std::string name = read_name();
    if (name.empty()) return fail("bad tag name");
    if (closing) {
      while (i < xml.size() && space(xml[i])) ++i;
      if (i >= xml.size() || xml[i] != '>') return fail("bad closing tag");
      if (open.empty() || open.back() != name) return fail("</" + name + "> does not match the open element");
      open.pop_back();
      ++i;
      continue;
    }
    if (open.empty() && ++roots > 1) return fail("second root element <" + name + ">");
    std::set<std::string> attributes;
    for (;;) {
      const bool separated = i < xml.size() && space(xml[i]);
      while (i < xml.size() && space(xml[i])) ++i;
      if (i >= xml.size()) return fail("unterminated tag <" + name + ">");
      if (xml[i] == '>' || xml.compare(i, 2, "/>") == 0) break;
      if (!separated) return fail("attributes of <" + name + "> not separated by space");
      const std::string attribute = read_name();
      if (attribute.empty()) return fail("bad attribute name in <" + name + ">");
      if (!attributes.insert(attribute).second) return fail("duplicate attribute " + attribute);
      if (i >= xml.size() || xml[i] != '=') return fail("attribute " + attribute + " without '='");
      ++i;
      if (i >= xml.size() || (xml[i] != '"' && xml[i] != '\'')) return fail("unquoted attribute " + attribute);
      const char quote = xml[i++];
      for (; i < xml.size() && xml[i] != quote; ++i) {
        if (xml[i] == '<') return fail("'<' in attribute " + attribute);
        if (xml[i] == '&' && !reference_ok(i)) return fail("bad character reference in attribute " + attribute);
      }
      if (i >= xml.size()) return fail("unterminated attribute " + attribute);
      ++i;
    }
    if (xml[i] == '>') {
      open.push_back(name);
      ++i;
    } else {
      i += 2;
    }
  }
  if (!open.empty()) return "unclosed element <" + open.back() + ">";
  if (roots != 1) return "no root element";
  return {};
}

}  // namespace toorad_test
