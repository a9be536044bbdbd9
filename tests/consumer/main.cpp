// Built against the installed package by the "package:" ctest: uses the umbrella header and
// checks that CMA-ES minimizes a 3-D sphere.
#include <cstdio>

#include <toorad/toorad.hpp>

int main() {
  toorad::CmaesOptions<double> options;
  options.sigma0 = 0.5;
  options.f_target = 1e-10;
  const toorad::Vec<double, 3> x0(1.0, -2.0, 0.5);
  const auto result =
      toorad::cmaes_minimize([](const toorad::Vec<double, 3>& x) { return x.squaredNorm(); }, x0, options);
  std::printf("toorad %s: f = %.3g after %lld evaluations (%s)\n", toorad::kVersion, result.f,
              static_cast<long long>(result.evaluations), toorad::to_string(result.status));
  return result.status == toorad::CmaesStatus::FTarget ? 0 : 1;
}
