#pragma once
// A collision world holding every capsule of the default person at rest, named by body part: the
// obstacles of robot-score and robot-search tests.

#include <toorad/body/human_model.hpp>
#include <toorad/geometry/collision_world.hpp>

namespace toorad::test {

inline CollisionWorld<double> person_world() {
  const HumanModel<double> person;
  CollisionWorld<double> world;
  for (int i = 0; i < kBodyPartCount; ++i)
    world.add(CollisionShape<double>::of(person.rest_capsule(static_cast<BodyPart>(i))),
              to_string(static_cast<BodyPart>(i)));
  return world;
}

}  // namespace toorad::test
