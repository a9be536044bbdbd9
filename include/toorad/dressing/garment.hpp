#pragma once
/// @file
/// A garment: what the method needs to know of the clothing it pulls on — one sleeve's geometry,
/// its fabric and the robot's grip on it (everything a cloth trial depends on, so everything a
/// sleeve map depends on), and the stretch limits between the two armholes that the planner puts
/// on the second arm (dressing/stretch.hpp). The default is the hospital gown the method was
/// calibrated on (cloth/sleeve.hpp, docs/cloth-simulation.md). Garments are read from JSON files
/// (io/garment_json.hpp; docs/garments.md).

#include <cmath>
#include <string>

#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/field_bounds.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/stretch.hpp"

namespace toorad {

/// A garment. The sleeve's solver settings (frame rate, substeps, iterations, gravity, tethers per
/// particle) are the simulation's, not the garment's: a garment file leaves them at
/// SleeveOptions' defaults.
struct Garment {
  std::string name = "hospital-gown";  ///< for people and file names; not part of its physics
  SleeveOptions<double> sleeve;        ///< geometry, mass, grip and fabric (the calibrated gown)
  /// How high above the limb's axis the tool pulls the armhole's top (TrajectoryPolicy::height):
  /// the opening hangs below the grip, so a narrower one is pulled lower [m]. The gown's 0.1 m is
  /// the paper's.
  double tool_height = 0.1;
  StretchLimits<double> stretch;  ///< the armholes' distance across the back (the authors' gown)
};

/// The sleeve's geometry in a garment file, each field with its bounds (core/field_bounds.hpp).
/// The integer resolution fields (particles around a ring, rings) are read on their own.
template <class S, class Visitor>
void visit_garment_sleeve_fields(S& s, Visitor&& visit) {
  visit("armhole_perimeter_m", s.armhole_perimeter, FieldBounds{0, 3, true});
  visit("cuff_perimeter_m", s.cuff_perimeter, FieldBounds{0, 3, true});
  visit("length_m", s.length, FieldBounds{0, 2, true});
  visit("mass_kg", s.mass, FieldBounds{0, 5, true});
}

/// The grip: the jaw's footprint on the armhole's rim, and the height the tool pulls at.
template <class G, class Visitor>
void visit_garment_grip_fields(G& g, Visitor&& visit) {
  visit("jaw_width_m", g.sleeve.jaw_width, FieldBounds{0, 1, true});
  visit("jaw_depth_m", g.sleeve.jaw_depth, FieldBounds{0, 0.5});
  visit("tool_height_m", g.tool_height, FieldBounds{0, 0.5, true});
}

/// The fabric (ClothOptions' material fields).
template <class C, class Visitor>
void visit_garment_fabric_fields(C& c, Visitor&& visit) {
  visit("stretch_compliance_m_per_n", c.stretch_compliance, FieldBounds{0, 1});
  visit("bending_compliance_per_n_m", c.bending_compliance, FieldBounds{0, 1e12});
  visit("tether_slack", c.tether_slack, FieldBounds{1, 2});
  visit("damping_per_s", c.damping, FieldBounds{0, 100});
  visit("static_friction", c.static_friction, FieldBounds{0, 3});
  visit("kinetic_friction", c.kinetic_friction, FieldBounds{0, 3});
  visit("thickness_m", c.thickness, FieldBounds{0, 0.05});
}

/// The stretch limits between the armholes: no cost up to `allowable_m`, a cost on the excess up
/// to `allowable_m + soft_band_m`, infeasible beyond.
template <class S, class Visitor>
void visit_garment_stretch_fields(S& s, Visitor&& visit) {
  visit("allowable_m", s.allowable, FieldBounds{0, 3, true});
  visit("soft_band_m", s.soft_band, FieldBounds{0, 1});
}

/// Checks a garment as a whole: its name, the tool height (finite, > 0), the sleeve it builds (make_sleeve's checks),
/// the cloth model's material checks on that sleeve and the stretch limits; and that the kinetic friction does not
/// exceed the static one (Coulomb's model: sliding never grips harder than sticking).
/// @throws InvalidArgument naming the field and the value.
/// Allocation: one sleeve mesh and cloth model. Complexity: O(particles).
inline void validate_garment(const Garment& g) {
  TOORAD_CHECK(!g.name.empty(), "Garment.name: must not be empty");
  TOORAD_CHECK(std::isfinite(g.tool_height) && g.tool_height > 0, "Garment.tool_height = ", g.tool_height,
               ": must be finite and > 0");
  TOORAD_CHECK(g.sleeve.cloth.kinetic_friction <= g.sleeve.cloth.static_friction,
               "Garment.sleeve.cloth.kinetic_friction = ", g.sleeve.cloth.kinetic_friction,
               ": must not exceed static_friction = ", g.sleeve.cloth.static_friction);
  const SleeveMesh<double> mesh = make_sleeve(g.sleeve);
  static_cast<void>(ClothModel<double>(mesh.mesh, g.sleeve.cloth));
  validate_stretch_limits(g.stretch);
}

/// `checks` with the garment's tool height (the trajectory policy's waypoint height) and stretch
/// limits: the person's checks a plan for this garment is made with, and its sleeve maps labelled with.
/// Allocation: none. Complexity: O(1).
inline ArmFeasibilityOptions<double> garment_checks(const Garment& g, ArmFeasibilityOptions<double> checks = {}) {
  checks.policy.height = g.tool_height;
  checks.stretch = g.stretch;
  return checks;
}

}  // namespace toorad
