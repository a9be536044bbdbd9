#include <catch2/catch.hpp>

#include <limits>

#include <toorad/control/fault_plan.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

TEST_CASE("control: a fault is active in its half-open window", "[control]") {
  FaultPlan p;
  p.add({FaultKind::FtSpike, 2.0, 2.5, 30}).add({FaultKind::EmergencyStop, 4.0});
  REQUIRE(p.size() == 2);
  CHECK(p.active(FaultKind::FtSpike, 1.99) == nullptr);
  REQUIRE(p.active(FaultKind::FtSpike, 2.0) != nullptr);
  CHECK(p.active(FaultKind::FtSpike, 2.0)->magnitude == 30);
  CHECK(p.active(FaultKind::FtSpike, 2.5) == nullptr);
  CHECK(p.active(FaultKind::EmergencyStop, 1e9) != nullptr);
  CHECK(p.active(FaultKind::FtDropout, 2.2) == nullptr);
}

TEST_CASE("control: fault names round-trip", "[control]") {
  for (int i = 0; i < kFaultKindCount; ++i) {
    const auto k = static_cast<FaultKind>(i);
    CHECK(parse_fault_kind(to_string(k)) == k);
  }
  CHECK(invalid_argument_message([] { parse_fault_kind("gremlins"); }).find("'gremlins'") != std::string::npos);
}

TEST_CASE("control: bad faults name their field", "[control]") {
  FaultPlan p;
  CHECK(invalid_argument_message([&] {
          p.add({FaultKind::FtSpike, -1, 2, 30});
        }).find("fault ft_spike.start_s = -1") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          p.add({FaultKind::FtDropout, 3, 2, 0});
        }).find("end_s = 2: must be > start_s = 3") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          p.add({FaultKind::CapacitiveNoise, 1, 2, 0});
        }).find("capacitive_noise.magnitude = 0") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          p.add({FaultKind::Jitter, 1, 2, 0.05});
        }).find("must be < 0.025 s") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          p.add({FaultKind::FtSpike, 1, 2, std::numeric_limits<double>::infinity()});
        }).find("magnitude = inf: must be finite") != std::string::npos);
  for (int i = 0; i < FaultPlan::kCapacity; ++i) p.add({FaultKind::EmergencyStop, 1.0 * i});
  CHECK(invalid_argument_message([&] {
          p.add({FaultKind::EmergencyStop, 0});
        }).find("more than 32 faults") != std::string::npos);
}
