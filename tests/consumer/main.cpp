// Built against the installed package by the "package:" ctest: uses the umbrella header and
// checks that CMA-ES minimizes a 3-D sphere; with toorad::urdf, also reads a two-joint chain from
// a URDF text and checks its tool pose.
#include <cmath>
#include <cstdio>

#include <toorad/toorad.hpp>
#ifdef TOORAD_CONSUMER_URDF
#include <toorad/urdf.hpp>
#endif

int main() {
  toorad::CmaesOptions<double> options;
  options.sigma0 = 0.5;
  options.f_target = 1e-10;
  const toorad::Vec<double, 3> x0(1.0, -2.0, 0.5);
  const auto result =
      toorad::cmaes_minimize([](const toorad::Vec<double, 3>& x) { return x.squaredNorm(); }, x0, options);
  std::printf("toorad %s: f = %.3g after %lld evaluations (%s)\n", toorad::kVersion, result.f,
              static_cast<long long>(result.evaluations), toorad::to_string(result.status));
  if (result.status != toorad::CmaesStatus::FTarget) return 1;
#ifdef TOORAD_CONSUMER_URDF
  const toorad::RobotChain<double> chain = toorad::parse_urdf_chain(
      "<robot name='r'><link name='a'/><link name='b'/><link name='c'/>"
      "<joint name='j1' type='continuous'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint>"
      "<joint name='j2' type='prismatic'><parent link='b'/><child link='c'/><origin xyz='1 0 0'/>"
      "<axis xyz='1 0 0'/><limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>",
      "inline", "a", "c");
  toorad::ChainConfig<double> q(2);
  q << 0.5 * toorad::kPi, 0.5;  // a quarter turn, then 0.5 m further out: the tool at (0, 1.5, 0)
  const toorad::Vec<double, 3> p = toorad::tip_pose(chain, q).translation();
  std::printf("toorad::urdf: %d joints, tool at (%.3f, %.3f, %.3f)\n", chain.size(), p.x(), p.y(), p.z());
  if (chain.size() != 2 || (p - toorad::Vec<double, 3>(0, 1.5, 0)).norm() > 1e-12) return 1;
#endif
  return 0;
}
