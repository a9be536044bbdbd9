// The sleeve outcome map: well-formed SVG, one cell per trial with its colour, collisions crossed,
// the success centroid where the successes are.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <toorad/viz/svg_sleeve_map.hpp>

#include "viz/xml_check.hpp"

using namespace toorad;
using toorad_test::count_occurrences;
using toorad_test::xml_well_formedness_error;

TEST_CASE("viz: the sleeve map draws every trial and the centroid", "[viz]") {
  std::vector<SleeveMapCell> cells;
  for (int i = -2; i <= 2; ++i) {
    for (int j = 0; j <= 4; ++j) {
      const double y = 0.05 * i, z = 0.05 * j;
      const SleeveOutcome o = (i == 0 || i == 1) && j >= 2 ? SleeveOutcome::Success
                              : i == -1 && j == 2          ? SleeveOutcome::Caught
                                                           : SleeveOutcome::Missed;
      cells.push_back({y, z, o, j <= 1});
    }
  }
  const SleeveMapCentroid c = sleeve_success_centroid(cells);
  REQUIRE(c.found);
  CHECK(c.y_m == Approx(0.025));
  CHECK(c.z_m == Approx(0.15));
  const std::string svg = sleeve_map_svg(cells, 0.05, 0.05, "angle 0 < & >");
  CHECK(xml_well_formedness_error(svg).empty());
  CHECK(count_occurrences(svg, "fill=\"#2e9d45\" stroke") == 6);   // successes
  CHECK(count_occurrences(svg, "fill=\"#f2c744\" stroke") == 1);   // caught
  CHECK(count_occurrences(svg, "fill=\"#d8433a\" stroke") == 18);  // missed
  CHECK(count_occurrences(svg, "tool-arm collision</title>") == 10);
  CHECK(count_occurrences(svg, "<circle") == 1);
  CHECK(svg.find("angle 0 &lt; &amp; &gt;") != std::string::npos);
  CHECK_FALSE(sleeve_success_centroid({{0, 0, SleeveOutcome::Missed, false}}).found);
}
