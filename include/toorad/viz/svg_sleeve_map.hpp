#pragma once
/// @file
/// A map of sleeve trial outcomes over tool start offsets (Y, Z), as in the paper's Fig. 3: one
/// cell per trial, green success, yellow caught, red missed, tool–arm collisions crossed out, the
/// success centroid marked, the arm's axis at Z = 0 drawn.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "toorad/cloth/sleeve_outcome.hpp"
#include "toorad/viz/svg.hpp"

namespace toorad {

/// One trial of a map.
struct SleeveMapCell {
  double y_m = 0;  ///< lateral tool offset [m]
  double z_m = 0;  ///< tool offset above the arm axis [m]
  SleeveOutcome outcome = SleeveOutcome::Missed;
  bool tool_arm_collision = false;
};

/// Centroid (Y, Z) of the successful cells; `found` false if there is none.
struct SleeveMapCentroid {
  bool found = false;
  double y_m = 0, z_m = 0;
};

/// Allocation: none. Complexity: O(cells).
inline SleeveMapCentroid sleeve_success_centroid(const std::vector<SleeveMapCell>& cells) noexcept {
  SleeveMapCentroid c;
  int n = 0;
  for (const SleeveMapCell& cell : cells) {
    if (cell.outcome != SleeveOutcome::Success) continue;
    c.y_m += cell.y_m;
    c.z_m += cell.z_m;
    ++n;
  }
  if (n > 0) {
    c.found = true;
    c.y_m /= n;
    c.z_m /= n;
  }
  return c;
}

/// The SVG document of a map. `cell_y_m`, `cell_z_m`: the grid steps (cell sizes) [m].
/// Allocation: the string. Complexity: O(cells).
inline std::string sleeve_map_svg(const std::vector<SleeveMapCell>& cells, double cell_y_m, double cell_z_m,
                                  const std::string& title) {
  double y0 = 0, y1 = 0, z0 = 0, z1 = 0;
  if (!cells.empty()) {
    y0 = y1 = cells.front().y_m;
    z0 = z1 = cells.front().z_m;
  }
  for (const SleeveMapCell& c : cells) {
    y0 = std::min(y0, c.y_m);
    y1 = std::max(y1, c.y_m);
    z0 = std::min(z0, c.z_m);
    z1 = std::max(z1, c.z_m);
  }
  const double scale = 1000;  // px per m
  const double margin = 60, legend = 150;
  const double w = (y1 - y0 + cell_y_m) * scale, h = (z1 - z0 + cell_z_m) * scale;
  auto px = [&](double y) { return margin + (y - y0 + cell_y_m / 2) * scale; };
  auto py = [&](double z) { return margin + (z1 - z + cell_z_m / 2) * scale; };
  std::string out;
  char buffer[512];
  auto add = [&](const char* format, auto... values) {
    std::snprintf(buffer, sizeof(buffer), format, values...);
    out += buffer;
  };
  add("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" "
      "font-size=\"12\">\n",
      w + 2 * margin + legend, h + 2 * margin);
  add("<text x=\"%.1f\" y=\"24\" font-size=\"15\">", margin);
  detail::svg_text(out, title);
  out += "</text>\n";
  for (const SleeveMapCell& c : cells) {
    const char* fill = c.outcome == SleeveOutcome::Success  ? "#2e9d45"
                       : c.outcome == SleeveOutcome::Caught ? "#f2c744"
                                                            : "#d8433a";
    const double x = px(c.y_m) - cell_y_m * scale / 2, y = py(c.z_m) - cell_z_m * scale / 2;
    add("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" stroke=\"white\" stroke-width=\"1\">"
        "<title>Y %.3f m, Z %.3f m: %s%s</title></rect>\n",
        x, y, cell_y_m * scale, cell_z_m * scale, fill, c.y_m, c.z_m, to_string(c.outcome),
        c.tool_arm_collision ? ", tool-arm collision" : "");
    if (c.tool_arm_collision) {
      add("<path d=\"M%.1f %.1fL%.1f %.1fM%.1f %.1fL%.1f %.1f\" stroke=\"black\" stroke-width=\"1.5\"/>\n", x + 3,
          y + 3, x + cell_y_m * scale - 3, y + cell_z_m * scale - 3, x + cell_y_m * scale - 3, y + 3, x + 3,
          y + cell_z_m * scale - 3);
    }
  }
  // The arm's axis (Z = 0) and the centroid of success.
  if (z0 <= 0 && 0 <= z1) {
    add("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#1f4e9c\" stroke-width=\"2\" "
        "stroke-dasharray=\"6 4\"/>\n",
        margin, py(0), margin + w, py(0));
  }
  const SleeveMapCentroid centroid = sleeve_success_centroid(cells);
  if (centroid.found) {
    const double cx = px(centroid.y_m), cy = py(centroid.z_m);
    add("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"7\" fill=\"none\" stroke=\"black\" stroke-width=\"2.5\"/>"
        "<path d=\"M%.1f %.1fH%.1fM%.1f %.1fV%.1f\" stroke=\"black\" stroke-width=\"2.5\"/>\n",
        cx, cy, cx - 11, cy, cx + 11, cx, cy - 11, cy + 11);
  }
  // Axes: ticks every 0.1 m.
  for (double y = std::ceil(y0 * 10 - 1e-9) / 10; y <= y1 + 1e-9; y += 0.1) {
    add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.1f</text>\n", px(y), margin + h + 16, y);
  }
  for (double z = std::ceil(z0 * 10 - 1e-9) / 10; z <= z1 + 1e-9; z += 0.1) {
    add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.1f</text>\n", margin - 6, py(z) + 4, z);
  }
  add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">Y: lateral tool offset [m]</text>\n", margin + w / 2,
      margin + h + 36);
  add("<text transform=\"translate(16 %.1f) rotate(-90)\" text-anchor=\"middle\">Z: tool height above the arm axis "
      "[m]</text>\n",
      margin + h / 2);
  const double lx = margin + w + 20;
  const char* names[] = {"success", "caught", "missed"};
  const char* fills[] = {"#2e9d45", "#f2c744", "#d8433a"};
  for (int i = 0; i < 3; ++i) {
    add("<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"14\" fill=\"%s\"/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
        lx, margin + 22.0 * i, fills[i], lx + 20, margin + 22.0 * i + 12, names[i]);
  }
  add("<text x=\"%.1f\" y=\"%.1f\">X = tool-arm collision</text>\n", lx, margin + 22.0 * 3 + 12);
  add("<text x=\"%.1f\" y=\"%.1f\">(+) = success centroid</text>\n", lx, margin + 22.0 * 4 + 12);
  add("<text x=\"%.1f\" y=\"%.1f\">- - arm axis</text>\n", lx, margin + 22.0 * 5 + 12);
  out += "</svg>\n";
  return out;
}

}  // namespace toorad
