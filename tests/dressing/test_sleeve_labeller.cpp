#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/self_collision.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/cloth/xpbd_cloth.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>

#include "body/body_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::deg;
using A = ArmAngles<double>;

namespace {

RangeOfMotion<double> forearm_window() {
  RangeOfMotion<double> rom;
  rom.forearm_elevation_tolerance_rad = deg(30);
  return rom;
}

}  // namespace

TEST_CASE("dressing: configurations ruled out by a check get that label without a trial", "[dressing]") {
  const SleeveLabeller<double> labeller(HumanModel<double>{}, forearm_window(), Wheelchair<double>{}, Side::Left,
                                        SubtaskKind::WholeArm);
  ClothData<double> data(labeller.cloth_model());
  const LabelledConfiguration<double> rom = labeller.label(A(0, 0, 0, 0), data);  // forearm hanging: outside the window
  CHECK(rom.label == ConfigurationLabel::RangeOfMotion);
  CHECK(rom.peak_force == 0);
  CHECK_FALSE(simulated(rom.label));
  const LabelledConfiguration<double> self = labeller.label(A(0, deg(100), 0, deg(90)), data);
  CHECK(self.label == ConfigurationLabel::SelfCollision);
  CHECK(toorad::test::invalid_argument_message([&] {
          (void)labeller.label(A(0, std::nan(""), 0, 0), data);
        }).find("a = (0, nan, 0, 0): must be finite") != std::string::npos);
}

TEST_CASE("dressing: a sleeve goes onto an arm held straight out in front", "[dressing]") {
  const A forward(0, 0, deg(90), 0);
  for (SubtaskKind kind : {SubtaskKind::WholeArm, SubtaskKind::Forearm}) {
    INFO(to_string(kind));
    const SleeveLabeller<double> labeller(HumanModel<double>{}, forearm_window(), std::nullopt, Side::Left, kind);
    ClothData<double> data(labeller.cloth_model());
    const LabelledConfiguration<double> first = labeller.label(forward, data);
    CHECK(first.label == ConfigurationLabel::Success);
    CHECK(first.peak_force > 0);
    CHECK(first.peak_force < 15);
    if (kind == SubtaskKind::Forearm) {  // deterministic: the same data reused gives the same bits
      const LabelledConfiguration<double> again = labeller.label(forward, data);
      CHECK(again.label == first.label);
      CHECK(again.peak_force == first.peak_force);
      CHECK(again.force_cost == first.force_cost);
    }
  }
  CHECK(parse_configuration_label("tool_path") == ConfigurationLabel::ToolPath);
  CHECK_FALSE(parse_configuration_label("good").has_value());
  for (int i = 0; i < kConfigurationLabelCount; ++i)
    CHECK(parse_configuration_label(to_string(static_cast<ConfigurationLabel>(i))) ==
          static_cast<ConfigurationLabel>(i));
}
