#include <catch2/catch.hpp>

#include <cmath>

#include <toorad/control/person_motion.hpp>
#include <toorad/core/types.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

namespace {
PersonMotionOptions of(PersonMotionKind kind) {
  PersonMotionOptions o;
  o.kind = kind;
  return o;
}
}  // namespace

TEST_CASE("control: a still person does not move", "[control]") {
  const PersonMotion m(of(PersonMotionKind::Still), 3);
  for (double t : {0.0, 1.0, 17.3, 299.0}) CHECK(m.rotation(t).norm() == 0);
}

TEST_CASE("control: person motion is a function of the seed and time", "[control]") {
  for (PersonMotionKind k :
       {PersonMotionKind::Drift, PersonMotionKind::Tremor, PersonMotionKind::Jerks, PersonMotionKind::Step}) {
    const PersonMotion a(of(k), 11), b(of(k), 11), c(of(k), 12);
    bool differs = false;
    for (int i = 0; i < 2000; ++i) {
      const double t = 0.05 * i;
      CHECK(a.rotation(t) == b.rotation(t));
      differs = differs || a.rotation(t) != c.rotation(t);
    }
    CHECK(differs);
  }
}

TEST_CASE("control: tremor oscillates at its frequency within its amplitude", "[control]") {
  PersonMotionOptions o = of(PersonMotionKind::Tremor);
  o.tremor_frequency_hz = 5;
  const PersonMotion m(o, 5);
  double peak = 0;
  int sign_changes = 0;
  double previous = 0;
  // 2 s at 1 kHz: 5 Hz gives 20 sign changes of any fixed component.
  for (int i = 0; i <= 2000; ++i) {
    const Vec<double, 3> w = m.rotation(i * 1e-3);
    peak = std::max(peak, w.norm());
    const double x = w.x() != 0 ? w.x() : w.y();
    if (i > 0 && (x > 0) != (previous > 0)) ++sign_changes;
    previous = x;
  }
  CHECK(peak <= o.tremor_amplitude_rad + 1e-15);
  CHECK(peak > 0.99 * o.tremor_amplitude_rad);
  CHECK(std::abs(sign_changes - 20) <= 1);
}

TEST_CASE("control: jerks are out-and-back bumps at Poisson times", "[control]") {
  PersonMotionOptions o = of(PersonMotionKind::Jerks);
  o.jerk_rate_hz = 0.5;
  o.horizon_s = 200;
  const PersonMotion m(o, 9);
  // About rate x horizon = 100 jerks.
  CHECK(m.jerk_count() > 70);
  CHECK(m.jerk_count() < 130);
  for (int i = 0; i + 1 < m.jerk_count(); ++i) CHECK(m.jerk_start(i) < m.jerk_start(i + 1));
  // Zero before the first jerk and back to zero after it ends (if the next starts later).
  CHECK(m.rotation(0.999 * m.jerk_start(0)).norm() == 0);
  const double mid = m.jerk_start(0) + o.jerk_duration_s / 2;
  CHECK(m.rotation(mid).norm() >= 0.5 * o.jerk_amplitude_rad * 0.99);
  CHECK(m.rotation(mid).norm() <= 2 * o.jerk_amplitude_rad);
  if (m.jerk_start(1) > m.jerk_start(0) + o.jerk_duration_s)
    CHECK(m.rotation(m.jerk_start(0) + o.jerk_duration_s + 1e-9).norm() == 0);
}

TEST_CASE("control: a step reaches its amplitude and stays", "[control]") {
  PersonMotionOptions o = of(PersonMotionKind::Step);
  const PersonMotion m(o, 2);
  CHECK(m.rotation(o.step_time_s - 0.01).norm() == 0);
  CHECK(m.rotation(o.step_time_s + o.step_duration_s).norm() == Approx(o.step_amplitude_rad));
  CHECK(m.rotation(o.step_time_s + 100).norm() == Approx(o.step_amplitude_rad));
  CHECK(m.rotation(o.step_time_s + o.step_duration_s / 2).norm() == Approx(o.step_amplitude_rad / 2));
}

TEST_CASE("control: bad person motion options name their field", "[control]") {
  PersonMotionOptions o;
  o.tremor_frequency_hz = 0;
  CHECK(invalid_argument_message([&] { PersonMotion(o, 1); }).find("tremor_frequency_hz = 0") != std::string::npos);
  o = PersonMotionOptions{};
  o.jerk_amplitude_rad = std::nan("");
  CHECK(invalid_argument_message([&] { validate_person_motion_options(o); }).find("jerk_amplitude_rad") !=
        std::string::npos);
  o = of(PersonMotionKind::Jerks);
  o.jerk_rate_hz = 100;
  CHECK(invalid_argument_message([&] { PersonMotion(o, 1); }).find("more than 256 jerks") != std::string::npos);
  CHECK(parse_person_motion_kind("tremor") == PersonMotionKind::Tremor);
  CHECK(invalid_argument_message([] { parse_person_motion_kind("dance"); }).find("'dance'") != std::string::npos);
}
