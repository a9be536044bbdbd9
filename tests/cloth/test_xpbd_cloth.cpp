// Oracles for the XPBD cloth (T1–T7 of docs/validation.md): inextensibility, the
// catenary, stiffness independent of the substep count, non-penetration after every substep,
// conservation laws, bitwise determinism, Coulomb friction; plus forces against statics, input
// validation and the allocation guard.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include <toorad/cloth/cloth_mesh.hpp>
#include <toorad/cloth/sleeve.hpp>
#include <toorad/cloth/xpbd_cloth.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/stretch.hpp>
#include <toorad/geometry/capsule.hpp>

#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;

namespace {

constexpr double kG = 9.81;

/// 1 m × 1 m sheet, 32 × 32, horizontal at z = 0, the row y = 0 gripped (T1's scene).
ClothMesh<double> swinging_sheet(int columns = 32) {
  auto mesh = make_grid_mesh<double>({-0.5, 0, 0}, {1, 0, 0}, {0, 1, 0}, columns, columns, 0.1);
  for (int i = 0; i < columns; ++i) mesh.gripped.push_back(i);
  return mesh;
}

struct StrainRecord {
  double max_strain = 0;   // over the last second
  double mean_strain = 0;  // the largest mean |strain| over the last second
};

StrainRecord hang(const ClothMesh<double>& mesh, ClothOptions<double> parameters, double seconds) {
  ClothModel<double> model(mesh, parameters);
  ClothData<double> data(model);
  StrainRecord record;
  const int frames = static_cast<int>(std::lround(seconds / parameters.frame_dt));
  const int last_second = frames - static_cast<int>(std::lround(1 / parameters.frame_dt));
  for (int f = 0; f < frames; ++f) {
    step(model, data, data.X_WT);
    if (f < last_second) continue;
    record.max_strain = std::max(record.max_strain, max_edge_strain(model, data));
    record.mean_strain = std::max(record.mean_strain, mean_edge_strain(model, data));
  }
  return record;
}

/// A chain of `nodes` particles joined by extra edges, equal masses.
ClothMesh<double> chain(const std::vector<Vec<double, 3>>& points, double node_mass) {
  ClothMesh<double> mesh;
  mesh.positions.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) mesh.positions.col(static_cast<Eigen::Index>(i)) = points[i];
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    mesh.edges.push_back({static_cast<int>(i), static_cast<int>(i + 1)});
  mesh.particle_masses.assign(points.size(), node_mass);
  return mesh;
}

double catenary_parameter(double span, double length) {  // solves 2a sinh(S/2a) = L (Newton)
  double a = 0.3;
  for (int k = 0; k < 100; ++k) {
    const double u = span / (2 * a);
    const double f = 2 * a * std::sinh(u) - length;
    const double df = 2 * std::sinh(u) - 2 * u * std::cosh(u);
    a -= f / df;
  }
  return a;
}

struct CatenaryError {
  double max_deviation = 0;  // max |z − z_catenary(x)| over the nodes [m]
  double sag = 0;            // depth of the lowest node [m]
};

/// T2: chain of `nodes` equal masses, length 1 m, ends gripped 0.8 m apart, 10 s with damping.
CatenaryError catenary(int nodes, int substeps) {
  const double span = 0.8, length = 1.0, half = length / 2;
  const double drop = std::sqrt(half * half - (span / 2) * (span / 2));  // the V it starts as
  std::vector<Vec<double, 3>> points;
  for (int i = 0; i < nodes; ++i) {
    const double s = double(i) / (nodes - 1) * length;  // arc length
    const double along = s < half ? s : length - s;
    points.emplace_back(-span / 2 + s / length * span, 0, -along / half * drop);
  }
  auto mesh = chain(points, 0.01);
  mesh.gripped = {0, nodes - 1};
  ClothOptions<double> parameters;
  parameters.substeps = substeps;
  parameters.damping = 2;
  parameters.tethers_per_particle = 0;
  ClothModel<double> model(mesh, parameters);
  ClothData<double> data(model);
  for (int f = 0; f < 600; ++f) step(model, data, data.X_WT);
  const double a = catenary_parameter(span, length);
  CatenaryError error;
  for (int i = 0; i < nodes; ++i) {
    const Vec<double, 3> p = data.position(i);
    const double expected = a * std::cosh(p.x() / a) - a * std::cosh(span / (2 * a));
    error.max_deviation = std::max(error.max_deviation, std::abs(p.z() - expected));
    error.sag = std::max(error.sag, -p.z());
  }
  return error;
}

/// T3: vertical chain of 11 nodes (10 g), 5 cm segments, top gripped, compliance 1e-2 m/N; the
/// static elongation after 10 s with damping.
double chain_elongation(int substeps) {
  std::vector<Vec<double, 3>> points;
  for (int i = 0; i < 11; ++i) points.emplace_back(0, 0, -0.05 * i);
  auto mesh = chain(points, 0.01);
  mesh.gripped = {0};
  ClothOptions<double> parameters;
  parameters.substeps = substeps;
  parameters.stretch_compliance = 1e-2;
  parameters.damping = 3;
  parameters.tethers_per_particle = 0;
  ClothModel<double> model(mesh, parameters);
  ClothData<double> data(model);
  for (int f = 0; f < 600; ++f) step(model, data, data.X_WT);
  return -data.z[10] - 0.5;
}

template <class Scalar>
std::vector<unsigned char> state_bytes(const ClothData<Scalar>& data) {
  std::vector<unsigned char> bytes;
  for (const auto* v : {&data.x, &data.y, &data.z, &data.vx, &data.vy, &data.vz}) {
    const auto* p = reinterpret_cast<const unsigned char*>(v->data());
    bytes.insert(bytes.end(), p, p + v->size() * sizeof(Scalar));
  }
  return bytes;
}

/// A sheet gripped along one edge, dragged by the tool over a tapered capsule (T6's scene).
template <class Scalar>
std::vector<unsigned char> dragged_sheet_state() {
  auto mesh = make_grid_mesh<Scalar>({Scalar(-0.2), Scalar(-0.2), Scalar(0.12)}, {Scalar(0.4), 0, 0},
                                     {0, Scalar(0.4), 0}, 16, 16, Scalar(0.05));
  for (int i = 0; i < 16; ++i) mesh.gripped.push_back(i);
  ClothOptions<Scalar> parameters;
  parameters.substeps = 10;
  parameters.damping = Scalar(0.5);
  ClothModel<Scalar> model(mesh, parameters);
  ClothData<Scalar> data(model);
  const std::vector<TaperedCapsule<Scalar>> arm = {
      make_tapered_capsule<Scalar>({Scalar(-0.3), 0, 0}, {Scalar(0.3), 0, 0}, Scalar(0.055), Scalar(0.05))};
  set_colliders(model, data, arm);
  Iso3<Scalar> X_WT = Iso3<Scalar>::Identity();
  for (int f = 0; f < 90; ++f) {
    X_WT.translation().y() += Scalar(0.002);
    X_WT.rotate(Eigen::AngleAxis<Scalar>(Scalar(0.002), Vec<Scalar, 3>::UnitX()));
    step(model, data, X_WT);
  }
  return state_bytes(data);
}

}  // namespace

TEST_CASE("cloth: a swinging sheet stays inextensible with tethers (T1)", "[cloth][oracle]") {
  ClothOptions<double> parameters;
  parameters.bending_compliance = 1e3;
  parameters.substeps = 20;
  const StrainRecord tethered = hang(swinging_sheet(), parameters, 10);
  CHECK(tethered.max_strain <= 0.02);
  CHECK(tethered.mean_strain <= 0.003);
  parameters.tethers_per_particle = 0;
  CHECK(hang(swinging_sheet(), parameters, 10).max_strain <= 0.05);
}

TEST_CASE("cloth: more substeps never stretch the sheet more (T1)", "[cloth][oracle]") {
  // The mean strain falls with every doubling of the substeps. (The maximum over edges is one
  // edge's transient during a chaotic swing, up to ±0.5 % either way: checked above, not here.)
  ClothOptions<double> parameters;
  parameters.bending_compliance = 1e3;
  double previous = 1;
  for (int substeps : {5, 10, 20, 40}) {
    parameters.substeps = substeps;
    const double mean = hang(swinging_sheet(), parameters, 3).mean_strain;
    INFO("substeps " << substeps << ": mean strain " << mean);
    CHECK(mean < previous);
    previous = mean;
  }
}

TEST_CASE("cloth: a hanging chain takes the catenary's shape (T2)", "[cloth][oracle]") {
  // 2a sinh(S/2a) = L with S = 0.8 m, L = 1 m: a = 0.26541…, sag a cosh(S/2a) − a = 0.26544 m.
  const double a = catenary_parameter(0.8, 1.0);
  const double sag = a * std::cosh(0.4 / a) - a;
  REQUIRE(sag == Approx(0.26544).margin(5e-5));
  for (int nodes : {21, 51}) {
    const CatenaryError fine = catenary(nodes, 40);
    INFO(nodes << " nodes: deviation " << fine.max_deviation << " m, sag " << fine.sag << " m");
    CHECK(fine.max_deviation <= 0.003);
    CHECK(std::abs(fine.sag - sag) <= 0.01 * sag);
  }
  // Converging with the substeps: the error at 40 is at most a quarter of the error at 10.
  CHECK(catenary(51, 40).max_deviation <= catenary(51, 10).max_deviation / 4);
}

TEST_CASE("cloth: XPBD stiffness does not depend on the substep count (T3)", "[cloth][oracle]") {
  // Static elongation of the compliant chain: Σ_k α T_k = α m g (10 + 9 + … + 1) = 0.05396 m.
  // One iteration per substep leaves an error of order h² Σw / α (the λ-reset XPBD update
  // F = C / (α + h² Σw)): +0.63 % at 20 substeps, +0.16 % at 40, +0.04 % at 80 here.
  const double expected = 1e-2 * 0.01 * kG * 55;
  const double at20 = chain_elongation(20), at40 = chain_elongation(40), at80 = chain_elongation(80);
  INFO("elongation at 20 substeps " << at20 << ", at 40 " << at40 << ", at 80 " << at80 << ", expected " << expected);
  CHECK(std::abs(at20 - expected) <= 0.01 * expected);
  CHECK(std::abs(at80 - expected) <= 0.01 * expected);
  // Second order in h: doubling the substeps divides the error by about 4.
  CHECK(std::abs(at40 - expected) <= std::abs(at20 - expected) / 3);
  CHECK(std::abs(at80 - expected) <= std::abs(at40 - expected) / 3);
}

TEST_CASE("cloth: no particle ends a substep inside a capsule (T4)", "[cloth][oracle]") {
  // A 0.5 m cloth dropped from 0.3 m onto a horizontal forearm-sized tapered capsule. One substep
  // per step() (frame_dt = h, substeps = 1) is the same computation as a substep of a frame.
  for (const double r0 : {0.05, 0.0552}) {
    auto mesh = make_grid_mesh<double>({-0.25, -0.25, 0.3}, {0.5, 0, 0}, {0, 0.5, 0}, 24, 24, 0.05);
    ClothOptions<double> parameters;
    parameters.frame_dt = 1.0 / 1200;
    parameters.substeps = 1;
    ClothModel<double> model(mesh, parameters);
    ClothData<double> data(model);
    const std::vector<TaperedCapsule<double>> arm = {make_tapered_capsule<double>({0, -0.3, 0}, {0, 0.3, 0}, r0, 0.05)};
    set_colliders(model, data, arm);
    const PreparedCapsule<double> capsule(arm[0]);
    double worst = 1, lowest_end = 1;
    int touching = 0;
    for (int s = 0; s < 1800; ++s) {
      step(model, data, data.X_WT);
      for (int i = 0; i < model.particle_count(); ++i)
        worst = std::min(worst, capsule.signed_distance(data.position(i)));
    }
    for (int i = 0; i < model.particle_count(); ++i) {
      lowest_end = std::min(lowest_end, data.z[static_cast<std::size_t>(i)]);
      touching += capsule.signed_distance(data.position(i)) < parameters.thickness + 1e-3 ? 1 : 0;
    }
    INFO("r0 = " << r0 << ": min distance " << worst << " m, " << touching << " particles on the capsule");
    CHECK(worst >= parameters.thickness - 1e-4);
    CHECK(touching > 24);       // it landed on the capsule…
    CHECK(lowest_end < -0.05);  // …and draped over it
  }
}

TEST_CASE("cloth: free cloth conserves momentum (T5)", "[cloth][oracle]") {
  auto mesh = make_grid_mesh<double>({-0.3, -0.3, 0}, {0.6, 0, 0}, {0, 0.5, 0.1}, 16, 14, 0.08);
  ClothOptions<double> parameters;
  parameters.gravity.setZero();
  parameters.substeps = 2;
  parameters.stretch_compliance = 1e-3;
  parameters.bending_compliance = 10;
  ClothModel<double> model(mesh, parameters);
  ClothData<double> data(model);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> velocity(-0.5, 0.5);
  for (int i = 0; i < model.particle_count(); ++i) {  // random velocities, a drift and a spin
    const auto k = static_cast<std::size_t>(i);
    const Vec<double, 3> v = Vec<double, 3>(velocity(rng) + 0.2, velocity(rng), velocity(rng)) +
                             Vec<double, 3>(0, 0, 2).cross(data.position(i));
    data.vx[k] = v.x();
    data.vy[k] = v.y();
    data.vz[k] = v.z();
  }
  auto momentum = [&] {
    Vec<double, 3> p = Vec<double, 3>::Zero();
    double scale = 0;
    for (int i = 0; i < model.particle_count(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec<double, 3> v(data.vx[k], data.vy[k], data.vz[k]);
      p += model.masses()[k] * v;
      scale += model.masses()[k] * v.norm();
    }
    return std::pair<Vec<double, 3>, double>(p, scale);
  };
  const auto [p0, scale] = momentum();
  for (int f = 0; f < 1000; ++f) step(model, data, data.X_WT);
  const Vec<double, 3> p1 = momentum().first;
  INFO("momentum drift " << (p1 - p0).norm() / scale << " of Σ m|v|");
  CHECK((p1 - p0).norm() <= 1e-10 * scale);
  CHECK(max_edge_strain(model, data) < 0.5);  // and it is still a cloth
}

TEST_CASE("cloth: a sheet swinging from two corners never gains energy (T5)", "[cloth][oracle]") {
  auto energy_ratio = [](int substeps) {
    auto mesh = make_grid_mesh<double>({-0.5, 0, 0}, {1, 0, 0}, {0, 1, 0}, 16, 16, 0.1);
    mesh.gripped = {0, 15};
    ClothOptions<double> parameters;
    parameters.substeps = substeps;
    parameters.bending_compliance = 1e3;
    ClothModel<double> model(mesh, parameters);
    ClothData<double> data(model);
    auto energy = [&] {  // kinetic + potential, datum 1 m below the corners
      double e = 0;
      for (int i = 0; i < model.particle_count(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double v2 = data.vx[k] * data.vx[k] + data.vy[k] * data.vy[k] + data.vz[k] * data.vz[k];
        e += model.masses()[k] * (v2 / 2 + kG * (data.z[k] + 1));
      }
      return e;
    };
    const double e0 = energy();
    double worst = 0;
    for (int f = 0; f < 600; ++f) {
      step(model, data, data.X_WT);
      worst = std::max(worst, energy() / e0);
    }
    return std::pair<double, double>(worst, energy() / e0);
  };
  const auto [worst5, end5] = energy_ratio(5);
  const auto [worst20, end20] = energy_ratio(20);
  INFO("E/E0: max " << worst5 << " (5 substeps), " << worst20 << " (20); at 10 s " << end5 << ", " << end20);
  CHECK(worst5 <= 1.001);
  CHECK(worst20 <= 1.001);
  CHECK(end20 > end5);  // small steps damp less
}

TEST_CASE("cloth: reruns and parallel runs are bitwise identical (T6)", "[cloth][determinism]") {
  const auto d1 = dragged_sheet_state<double>(), f1 = dragged_sheet_state<float>();
  CHECK(d1 == dragged_sheet_state<double>());
  CHECK(f1 == dragged_sheet_state<float>());
  std::vector<unsigned char> d2, f2;
  std::thread a([&] { d2 = dragged_sheet_state<double>(); });
  std::thread b([&] { f2 = dragged_sheet_state<float>(); });
  a.join();
  b.join();
  CHECK(d1 == d2);
  CHECK(f1 == f2);
}

TEST_CASE("cloth: Coulomb friction on an incline (T7)", "[cloth][oracle]") {
  // A small stiff triangle resting on a plane tilted by θ; gravity −z.
  auto slide = [](double theta, double mu_s, double mu_k, double seconds) {
    const Vec<double, 3> normal(std::sin(theta), 0, std::cos(theta));
    const Vec<double, 3> downhill = Vec<double, 3>(std::cos(theta), 0, -std::sin(theta));
    const Vec<double, 3> across = Vec<double, 3>::UnitY();
    const double thickness = 0.004;
    ClothMesh<double> mesh;
    mesh.positions.resize(3, 3);
    mesh.positions.col(0) = thickness * normal;
    mesh.positions.col(1) = thickness * normal + 0.01 * downhill;
    mesh.positions.col(2) = thickness * normal + 0.005 * downhill + 0.01 * across;
    mesh.triangles = {{0, 1, 2}};
    mesh.mass = 0.001;
    ClothOptions<double> parameters;
    parameters.static_friction = mu_s;
    parameters.kinetic_friction = mu_k;
    parameters.thickness = thickness;
    ClothModel<double> model(mesh, parameters);
    ClothData<double> data(model);
    set_colliders(model, data, std::vector<TaperedCapsule<double>>{}, std::vector<ClothPlane<double>>{{normal, 0}});
    const int frames = static_cast<int>(std::lround(seconds / parameters.frame_dt));
    for (int f = 0; f < frames; ++f) step(model, data, data.X_WT);
    return (data.position(0) - mesh.positions.col(0)).dot(downhill);
  };
  // Static: tan θ = 0.4 < μ_s = 0.5 holds.
  CHECK(std::abs(slide(std::atan(0.4), 0.5, 0.5, 2)) < 1e-3);
  // Sliding: a = g (sin θ − μ_k cos θ) at θ = 30°, μ = 0.2; s = a t²/2 over 1 s.
  const double theta = toorad::kPi / 6;
  const double expected = kG * (std::sin(theta) - 0.2 * std::cos(theta));
  const double measured = 2 * slide(theta, 0.2, 0.2, 1.0);
  INFO("acceleration " << measured << " m/s², expected " << expected);
  CHECK(std::abs(measured - expected) <= 0.05 * expected);
}

TEST_CASE("cloth: a strip over a capsule stays with friction and slides off without (T7)", "[cloth][oracle]") {
  auto drape = [](double mu, double offset) {
    auto mesh = make_grid_mesh<double>({-0.2 + offset, -0.02, 0.056}, {0.4, 0, 0}, {0, 0.04, 0}, 41, 3, 0.01);
    ClothOptions<double> parameters;
    parameters.substeps = 10;
    parameters.static_friction = parameters.kinetic_friction = mu;
    parameters.bending_compliance = 1e5;
    parameters.damping = 0.5;
    ClothModel<double> model(mesh, parameters);
    ClothData<double> data(model);
    set_colliders(
        model, data,
        std::vector<TaperedCapsule<double>>{make_tapered_capsule<double>({0, -0.2, 0}, {0, 0.2, 0}, 0.05, 0.05)});
    for (int f = 0; f < 180; ++f) step(model, data, data.X_WT);
    Vec<double, 3> centre = Vec<double, 3>::Zero();
    for (int i = 0; i < model.particle_count(); ++i) centre += data.position(i) / model.particle_count();
    return centre;
  };
  const Vec<double, 3> held = drape(0.6, 0), held_offset = drape(0.6, 0.01), slipped = drape(0, 0.01);
  INFO("centre with μ = 0.6: " << held.transpose() << "; offset 1 cm: " << held_offset.transpose()
                               << "; μ = 0, offset 1 cm: " << slipped.transpose());
  CHECK(std::abs(held.x()) < 0.005);
  CHECK(std::abs(held_offset.x() - 0.01) < 0.01);
  CHECK(held.z() > -0.1);
  CHECK(slipped.z() < -0.25);  // fell off (it started at the top of the capsule)
}

TEST_CASE("cloth: a moving capsule carries a strip by friction but one placed anew each frame does not (T7)",
          "[cloth][oracle]") {
  // The strip of the test above, draped with μ = 0.6; then the capsule moves 0.1 m along +x in
  // 1 s. Moved through the frames (move_capsules), friction acts on the slide relative to its
  // surface and the strip rides along; placed anew each frame (set_colliders), friction holds the
  // strip where it lies in the world and only the capsule's jumps push it, so it lags and slides.
  auto carry = [](bool moving) {
    auto mesh = make_grid_mesh<double>({-0.2, -0.02, 0.056}, {0.4, 0, 0}, {0, 0.04, 0}, 41, 3, 0.01);
    ClothOptions<double> parameters;
    parameters.substeps = 10;
    parameters.static_friction = parameters.kinetic_friction = 0.6;
    parameters.bending_compliance = 1e5;
    parameters.damping = 0.5;
    ClothModel<double> model(mesh, parameters);
    ClothData<double> data(model);
    auto capsule_at = [](double x) {
      return std::vector<TaperedCapsule<double>>{make_tapered_capsule<double>({x, -0.2, 0}, {x, 0.2, 0}, 0.05, 0.05)};
    };
    set_colliders(model, data, capsule_at(0));
    for (int f = 0; f < 120; ++f) step(model, data, data.X_WT);
    for (int f = 1; f <= 60; ++f) {
      if (moving) {
        move_capsules(model, data, capsule_at(0.1 * f / 60));
      } else {
        set_colliders(model, data, capsule_at(0.1 * f / 60));
      }
      step(model, data, data.X_WT);
    }
    Vec<double, 3> centre = Vec<double, 3>::Zero();
    for (int i = 0; i < model.particle_count(); ++i) centre += data.position(i) / model.particle_count();
    CHECK(data.capsules()[0].capsule.p0.x() == 0.1);  // the capsule rests where it was moved to
    return centre;
  };
  const Vec<double, 3> carried = carry(true), placed = carry(false);
  INFO("strip centre after the capsule moved 0.1 m: moving " << carried.transpose() << ", placed each frame "
                                                             << placed.transpose());
  CHECK(std::abs(carried.x() - 0.1) < 0.01);
  CHECK(carried.z() > -0.1);               // still on top
  CHECK(placed.x() < carried.x() - 0.02);  // pushed along by the jumps only, lagging
  CHECK(placed.z() < carried.z() - 0.01);  // and sliding down the far side
}

TEST_CASE("cloth: capsules moved to where they are step exactly as static ones", "[cloth][determinism]") {
  auto mesh = make_grid_mesh<double>({-0.2, -0.2, 0.1}, {0.4, 0, 0}, {0, 0.4, 0}, 16, 16, 0.05);
  for (int i = 0; i < 16; ++i) mesh.gripped.push_back(i);
  ClothModel<double> model(mesh, ClothOptions<double>{});
  const std::vector<TaperedCapsule<double>> capsules{
      make_tapered_capsule<double>({0, -0.3, 0}, {0.05, 0.3, 0.02}, 0.05, 0.04)};
  ClothData<double> still(model), moved(model);
  set_colliders(model, still, capsules);
  set_colliders(model, moved, capsules);
  Iso3<double> X_WT = Iso3<double>::Identity();
  for (int f = 0; f < 40; ++f) {
    X_WT.translation().x() += 0.003;
    move_capsules(model, moved, capsules);
    step(model, still, X_WT);
    step(model, moved, X_WT);
  }
  CHECK(std::memcmp(still.x.data(), moved.x.data(), still.x.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(still.z.data(), moved.z.data(), still.z.size() * sizeof(double)) == 0);
  CHECK(still.contact_forces[0] == moved.contact_forces[0]);
}

TEST_CASE("cloth: move_capsules names bad input", "[cloth][validation]") {
  auto mesh = make_grid_mesh<double>({0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, 4, 4, 0.01);
  ClothModel<double> model(mesh, ClothOptions<double>{});
  ClothData<double> data(model);
  const std::vector<TaperedCapsule<double>> one{make_tapered_capsule<double>({0, 0, 0}, {0, 1, 0}, 0.1, 0.1)};
  CHECK_THROWS_WITH(move_capsules(model, data, one), Catch::Contains("1 capsules for the data's 0"));
  set_colliders(model, data, one);
  std::vector<TaperedCapsule<double>> bad = one;
  bad[0].r0 = -1;
  CHECK_THROWS_WITH(move_capsules(model, data, bad), Catch::Contains("move_capsules: capsule"));
}

TEST_CASE("cloth: the tool carries the weight of the hanging cloth", "[cloth][physics]") {
  auto mesh = make_grid_mesh<double>({-0.2, 0, 0}, {0.4, 0, 0}, {0, 0, -0.3}, 12, 10, 0.06);
  for (int i = 0; i < 12; ++i) mesh.gripped.push_back(i);
  ClothOptions<double> parameters;
  parameters.damping = 2;
  ClothModel<double> model(mesh, parameters);
  ClothData<double> data(model);
  for (int f = 0; f < 120; ++f) step(model, data, data.X_WT);
  double free_mass = 0;
  for (int i = 12; i < model.particle_count(); ++i) free_mass += model.masses()[static_cast<std::size_t>(i)];
  CHECK(data.tool_force.z() == Approx(-free_mass * kG).epsilon(1e-6));
  CHECK(std::abs(data.tool_force.x()) < 1e-9);
  CHECK(std::abs(data.tool_force.y()) < 1e-9);
}

TEST_CASE("cloth: a cloth lying on a plane presses with its weight", "[cloth][physics]") {
  auto mesh = make_grid_mesh<double>({-0.2, -0.2, 0.004}, {0.4, 0, 0}, {0, 0.4, 0}, 10, 10, 0.05);
  ClothOptions<double> parameters;
  ClothModel<double> model(mesh, parameters);
  ClothData<double> data(model);
  set_colliders(model, data, std::vector<TaperedCapsule<double>>{},
                std::vector<ClothPlane<double>>{{Vec<double, 3>::UnitZ(), 0}});
  for (int f = 0; f < 60; ++f) step(model, data, data.X_WT);
  REQUIRE(data.contact_forces.size() == 1);
  CHECK(data.contact_forces[0].z() == Approx(-0.05 * kG).epsilon(1e-6));
}

TEST_CASE("cloth: float and double agree on a short drop", "[cloth]") {
  auto run = [](auto zero) {
    using Scalar = decltype(zero);
    auto mesh = make_grid_mesh<Scalar>({Scalar(-0.25), Scalar(-0.25), Scalar(0.1)}, {Scalar(0.5), 0, 0},
                                       {0, Scalar(0.5), 0}, 12, 12, Scalar(0.05));
    ClothModel<Scalar> model(mesh, ClothOptions<Scalar>{});
    ClothData<Scalar> data(model);
    set_colliders(model, data,
                  std::vector<TaperedCapsule<Scalar>>{make_tapered_capsule<Scalar>(
                      {0, Scalar(-0.3), 0}, {0, Scalar(0.3), 0}, Scalar(0.05), Scalar(0.05))});
    for (int f = 0; f < 30; ++f) step(model, data, data.X_WT);
    return std::vector<double>(data.z.begin(), data.z.end());
  };
  const auto zd = run(0.0);
  const auto zf = run(0.0f);
  double worst = 0;
  for (std::size_t i = 0; i < zd.size(); ++i) worst = std::max(worst, std::abs(zd[i] - zf[i]));
  CHECK(worst < 1e-3);
}

TEST_CASE("cloth: the model names bad input", "[cloth][validation]") {
  using test::invalid_argument_message;
  auto good = [] {
    auto mesh = make_grid_mesh<double>({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 3, 3, 0.1);
    mesh.gripped = {0};
    return mesh;
  };
  auto message = [&](auto&& edit_mesh, auto&& edit_parameters) {
    auto mesh = good();
    ClothOptions<double> parameters;
    edit_mesh(mesh);
    edit_parameters(parameters);
    return invalid_argument_message([&] { ClothModel<double>(mesh, parameters); });
  };
  auto keep_mesh = [](ClothMesh<double>&) {};
  auto keep_parameters = [](ClothOptions<double>&) {};
  auto contains = [](const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; };
  CHECK(
      contains(message([](auto& m) { m.positions(1, 4) = std::numeric_limits<double>::quiet_NaN(); }, keep_parameters),
               "ClothMesh.positions"));
  CHECK(contains(message([](auto& m) { m.triangles[2][1] = 9; }, keep_parameters), "ClothMesh.triangles[2][1] = 9"));
  CHECK(contains(message([](auto& m) { m.triangles[0] = {1, 1, 2}; }, keep_parameters), "repeated corner"));
  CHECK(contains(message([](auto& m) { m.mass = -1; }, keep_parameters), "ClothMesh.mass = -1"));
  CHECK(contains(message([](auto& m) { m.gripped = {0, 0}; }, keep_parameters), "listed twice"));
  CHECK(contains(message([](auto& m) { m.gripped = {12}; }, keep_parameters), "ClothMesh.gripped[0] = 12"));
  CHECK(contains(message([](auto& m) { m.particle_masses = {1, 2}; }, keep_parameters), "particle_masses: size 2"));
  CHECK(contains(message([](auto& m) { m.edges = {{3, 3}}; }, keep_parameters), "ClothMesh.edges[0] = (3, 3)"));
  CHECK(contains(message(keep_mesh, [](auto& p) { p.substeps = 0; }), "ClothOptions.substeps = 0"));
  CHECK(contains(message(keep_mesh, [](auto& p) { p.frame_dt = std::numeric_limits<double>::infinity(); }),
                 "ClothOptions.frame_dt = inf"));
  CHECK(
      contains(message(keep_mesh, [](auto& p) { p.bending_compliance = -1; }), "ClothOptions.bending_compliance = -1"));
  CHECK(contains(message(keep_mesh, [](auto& p) { p.tether_slack = 0.5; }), "ClothOptions.tether_slack = 0.5"));
  CHECK(contains(message(keep_mesh, [](auto& p) { p.kinetic_friction = std::numeric_limits<double>::quiet_NaN(); }),
                 "ClothOptions.kinetic_friction = nan"));
  CHECK(contains(message(keep_mesh, keep_parameters), "no exception"));

  ClothModel<double> model(good(), ClothOptions<double>{});
  ClothData<double> data(model, 1);
  const std::vector<TaperedCapsule<double>> two(2, make_tapered_capsule<double>({0, 0, 0}, {1, 0, 0}, 0.1, 0.1));
  CHECK(contains(invalid_argument_message([&] { set_colliders(model, data, two); }), "more than max_colliders = 1"));
  CHECK(contains(invalid_argument_message([&] {
                   set_colliders(model, data, std::vector<TaperedCapsule<double>>{},
                                 std::vector<ClothPlane<double>>{{Vec<double, 3>(0, 0, 2), 0}});
                 }),
                 "plane normal = (0, 0, 2)"));
}

TEST_CASE("cloth: a declared mirror must be a symmetry of the mesh", "[cloth][validation]") {
  using test::invalid_argument_message;
  auto contains = [](const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; };
  auto message = [](auto&& edit) {
    auto mesh = make_sleeve(SleeveOptions<double>{}).mesh;
    edit(mesh);
    return invalid_argument_message([&] { ClothModel<double>(mesh, ClothOptions<double>{}); });
  };
  CHECK(contains(message([](auto&) {}), "no exception"));
  CHECK(contains(message([](auto& m) { m.mirror.resize(3); }), "ClothMesh.mirror: size 3 != 1150 particles"));
  CHECK(contains(message([](auto& m) { m.mirror[7] = 1000; }), "ClothMesh.mirror[7] = 1000"));
  CHECK(contains(message([](auto& m) { std::swap(m.mirror[50], m.mirror[51]); }), "must be an involution"));
  CHECK(contains(message([](auto& m) { m.gripped.pop_back(); }), "one of the two is gripped"));
  CHECK(contains(message([](auto& m) { m.particle_masses[45] *= 1.01; }), "kg: not mirror-symmetric"));
  CHECK(contains(message([](auto& m) { m.positions(2, 123) += 1e-3; }), "m: not mirror-symmetric"));
  // The first quad split along its other diagonal: that edge has no image.
  CHECK(contains(message([](auto& m) {
                   const int a = m.triangles[0][0], b = m.triangles[0][1], d = m.triangles[0][2], c = m.triangles[1][2];
                   m.triangles[0] = {a, b, c};
                   m.triangles[1] = {b, d, c};
                 }),
                 "which has none: the mesh is not mirror-symmetric"));
  // A free particle on the mirror plane (the middle column of a 3 × 3 sheet).
  auto sheet = make_grid_mesh<double>({-0.5, 0, 0}, {1, 0, 0}, {0, 1, 0}, 3, 3, 0.1);
  sheet.gripped = {0, 2};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) sheet.mirror.push_back(3 * j + 2 - i);
  CHECK(contains(invalid_argument_message([&] { ClothModel<double>(sheet, ClothOptions<double>{}); }),
                 "ClothMesh.mirror[1] = 1: a free particle may not be its own image"));
}

TEST_CASE("cloth: a step allocates nothing", "[cloth][alloc]") {
  auto mesh = make_grid_mesh<float>({-0.2f, -0.2f, 0.1f}, {0.4f, 0, 0}, {0, 0.4f, 0}, 20, 20, 0.05f);
  for (int i = 0; i < 20; ++i) mesh.gripped.push_back(i);
  ClothOptions<float> parameters;
  parameters.iterations = 2;
  ClothModel<float> model(mesh, parameters);
  ClothData<float> data(model);
  set_colliders(
      model, data,
      std::vector<TaperedCapsule<float>>{make_tapered_capsule<float>({0, -0.3f, 0}, {0, 0.3f, 0}, 0.05f, 0.05f)},
      std::vector<ClothPlane<float>>{{Vec<float, 3>::UnitZ(), -0.3f}});
  Iso3<float> X_WT = Iso3<float>::Identity();
  long allocations = 0;
  {
    test::AllocScope scope;
    for (int f = 0; f < 20; ++f) {
      X_WT.translation().x() += 0.002f;
      if (f % 2 == 1)
        move_capsules(model, data,
                      std::array<TaperedCapsule<float>, 1>{make_tapered_capsule<float>(
                          {0.001f * static_cast<float>(f), -0.3f, 0}, {0, 0.3f, 0}, 0.05f, 0.05f)});
      step(model, data, X_WT);
    }
    reset(model, data, X_WT);
    allocations = scope.count();
  }
  CHECK(allocations == 0);
}
