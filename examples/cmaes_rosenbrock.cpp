// Minimizes the Rosenbrock function with CMA-ES (IPOP restarts) and prints a run summary.
//
//   cmaes_rosenbrock [--dimension=N] [--seed=S] [--threads=T] [--quick]
//
// Exit code 0 when the target f <= 1e-10 was reached, 1 when not, 2 on a bad argument.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <set>
#include <string>

#include <toorad/core/check.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/types.hpp>
#include <toorad/core/version.hpp>
#include <toorad/optim/cmaes.hpp>

#include "cli.hpp"

namespace {

struct Arguments {
  int dimension = 10;
  std::uint64_t seed = 1;
  int threads = 1;
  bool quick = false;
};

long parse_integer(const std::string& text, const char* name) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
    throw toorad::InvalidArgument(std::string(name) + ": '" + text + "' is not an integer");
  return value;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    toorad_examples::refuse_repeat(seen, arg);
    const auto value = [&](const char* key) { return arg.substr(std::strlen(key)); };
    if (arg == "--quick") {
      a.quick = true;
    } else if (arg.rfind("--dimension=", 0) == 0) {
      a.dimension = int(parse_integer(value("--dimension="), "--dimension"));
    } else if (arg.rfind("--seed=", 0) == 0) {
      a.seed = std::uint64_t(parse_integer(value("--seed="), "--seed"));
    } else if (arg.rfind("--threads=", 0) == 0) {
      a.threads = int(parse_integer(value("--threads="), "--threads"));
    } else if (arg == "--help" || arg == "-h") {
      std::printf("usage: cmaes_rosenbrock [--dimension=N] [--seed=S] [--threads=T] [--quick]\n");
      std::exit(0);
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.quick) a.dimension = 4;
  if (a.dimension < 2 || a.dimension > 200)
    throw toorad::InvalidArgument("--dimension=" + std::to_string(a.dimension) + ": must be in [2, 200]");
  if (a.threads < 1) throw toorad::InvalidArgument("--threads=" + std::to_string(a.threads) + ": must be >= 1");
  return a;
}

double rosenbrock(const toorad::VecX<double>& x) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    f += 100 * (x[i] * x[i] - x[i + 1]) * (x[i] * x[i] - x[i + 1]) + (x[i] - 1) * (x[i] - 1);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    args = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cmaes_rosenbrock: %s\n", e.what());
    return 2;
  }
  toorad::CmaesOptions<double> options;
  options.sigma0 = 0.5;
  options.f_target = 1e-10;
  options.seed = args.seed;
  options.restarts = toorad::CmaesRestarts::Ipop;
  options.max_restarts = 4;
  const toorad::VecX<double> x0 = toorad::VecX<double>::Zero(args.dimension);
  toorad::ThreadPool pool(args.threads);

  const auto start = std::chrono::steady_clock::now();
  const auto result = toorad::cmaes_minimize(rosenbrock, x0, options, &pool);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("toorad %s CMA-ES on the %d-D Rosenbrock function from x0 = 0 (seed %llu, %d thread%s)\n",
              toorad::kVersion, args.dimension, static_cast<unsigned long long>(args.seed), args.threads,
              args.threads == 1 ? "" : "s");
  std::printf("  status: %s\n", toorad::to_string(result.status));
  std::printf("  best f: %.3e\n", result.f);
  std::printf("  max |x_i - 1|: %.3e\n", (result.x.array() - 1.0).abs().maxCoeff());
  std::printf("  evaluations: %lld in %d iterations, %d restart%s\n", static_cast<long long>(result.evaluations),
              result.iterations, result.restarts, result.restarts == 1 ? "" : "s");
  std::printf("  wall time: %.3f s\n", seconds);
  return result.status == toorad::CmaesStatus::FTarget ? 0 : 1;
}
