// Reproduces the paper's Fig. 3: pulls the simulated sleeve along a forearm of the 50th-percentile
// model held at several angles from horizontal, from tool start offsets (Y, Z) on a grid, and maps
// where it goes on (success), catches, or misses.
//
//   sleeve_sweep [--angles=-30,0,30] [--y=MIN:MAX:STEP] [--z=MIN:MAX:STEP] [--garment G.json] [--threads N]
//                --out DIR
//
// Y is the tool's lateral offset (horizontal, positive to the left of the direction of travel), Z its
// height above the forearm's axis. Defaults: angles -40..40 every 10 degrees, Y -0.2..0.2 m and
// Z 0..0.3 m every 0.025 m, the hospital gown's sleeve (--garment: a garment file's, docs/garments.md),
// all cores. Writes DIR/sweep.csv
// (angle_deg,y_m,z_m,outcome,tool_arm_collision,peak_force_n) and one
// DIR/sweep_angle_<deg>.svg map per angle, and prints each angle's success count and centroid.
// Options take "--name=value" or "--name value". Exit code 0 on success, 2 on a bad argument, 1 when
// an output cannot be written.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/core/check.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/dressing/garment.hpp>
#include <toorad/dressing/sleeve_sweep.hpp>
#include <toorad/io/garment_json.hpp>
#include <toorad/viz/svg_sleeve_map.hpp>

#include "cli.hpp"

namespace {

/// A sweep axis: its step and its values (toorad::symmetric_range).
struct Range {
  double step;
  std::vector<double> values;
};

constexpr double kMaxOffsetM = 1.0;    // the largest |y| or |z| [m]
constexpr double kMaxTrials = 100000;  // the largest sweep (each trial ~0.45 s of a core)

struct Arguments {
  std::vector<double> angles_deg = {-40, -30, -20, -10, 0, 10, 20, 30, 40};
  Range y{0.025, toorad::symmetric_range(-0.2, 0.2, 0.025)};
  Range z{0.025, toorad::symmetric_range(0.0, 0.3, 0.025)};
  int threads = 0;
  toorad::Garment garment;
  std::string out;
};

Range parse_range(const std::string& text, const std::string& option) {
  const auto a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw toorad::InvalidArgument(option + " '" + text + "': expected MIN:MAX:STEP");
  using toorad_examples::parse_finite;
  const double min = parse_finite(option, text.substr(0, a)), max = parse_finite(option, text.substr(a + 1, b - a - 1)),
               step = parse_finite(option, text.substr(b + 1));
  try {
    return Range{step, toorad::symmetric_range(min, max, step)};
  } catch (const toorad::InvalidArgument& e) {
    throw toorad::InvalidArgument(option + " '" + text + "': " + e.what());
  }
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    toorad_examples::refuse_repeat(seen, arg);
    const auto eq = arg.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    auto next = [&]() -> std::string {
      if (inline_value) return value;
      if (i + 1 >= argc) throw toorad::InvalidArgument(arg + ": missing value");
      return argv[++i];
    };
    if (arg == "--angles") {
      const std::string list = next();
      a.angles_deg = toorad_examples::parse_number_list("--angles", list);
      for (std::size_t k = 0; k < a.angles_deg.size(); ++k) {
        if (std::abs(a.angles_deg[k]) >= 90)
          throw toorad::InvalidArgument("--angles: " + list + ": each angle must be in (-90, 90)");
        for (std::size_t j = 0; j < k; ++j)
          if (a.angles_deg[j] == a.angles_deg[k])
            throw toorad::InvalidArgument("--angles: " + list + ": an angle is given twice");
      }
    } else if (arg == "--y") {
      a.y = parse_range(next(), "--y");
    } else if (arg == "--z") {
      a.z = parse_range(next(), "--z");
    } else if (arg == "--threads") {
      const double t = toorad_examples::parse_finite("--threads", next());
      if (t < 0 || t > 1024 || t != std::floor(t))
        throw toorad::InvalidArgument("--threads: must be an integer in [0, 1024]");
      a.threads = static_cast<int>(t);
    } else if (arg == "--garment") {
      a.garment = toorad::load_garment_file(next()).garment;
    } else if (arg == "--out") {
      a.out = next();
    } else {
      throw toorad::InvalidArgument("unknown option '" + std::string(argv[i]) +
                                    "' (usage: sleeve_sweep [--angles=A,B] [--y=MIN:MAX:STEP] [--z=MIN:MAX:STEP] "
                                    "[--garment G.json] [--threads N] --out DIR)");
    }
  }
  if (a.out.empty()) throw toorad::InvalidArgument("--out DIR is required");
  // Physical bounds: a tool offset beyond 1 m from the forearm's axis never meets the sleeve's arm.
  for (const auto& [option, range] : {std::pair{"--y", &a.y}, std::pair{"--z", &a.z}})
    for (double v : range->values)
      if (std::abs(v) > kMaxOffsetM)
        throw toorad::InvalidArgument(std::string(option) + ": " + std::to_string(v) + " m is beyond +-1 m");
  const double trials = static_cast<double>(a.angles_deg.size() * a.y.values.size() * a.z.values.size());
  if (trials > kMaxTrials)
    throw toorad::InvalidArgument("the sweep has " + std::to_string(static_cast<long long>(trials)) +
                                  " trials, more than 100000 (about 6 h on 2 cores); split it by angle");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    args = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sleeve_sweep: %s\n", e.what());
    return 2;
  }
  const std::vector<double>& ys = args.y.values;
  const std::vector<double>& zs = args.z.values;
  const std::size_t total = args.angles_deg.size() * ys.size() * zs.size();
  toorad::ThreadPool pool(args.threads);
  std::fprintf(stderr, "sleeve_sweep: %zu trials (%zu angles x %zu x %zu) of the %s's sleeve on %d threads\n", total,
               args.angles_deg.size(), ys.size(), zs.size(), args.garment.name.c_str(), pool.size());
  const auto start = std::chrono::steady_clock::now();
  const std::vector<toorad::SleeveSweepTrial> trials = toorad::run_sleeve_sweep(
      args.angles_deg, ys, zs, &pool,
      [total](std::size_t n) {
        if (n % 50 == 0 || n == total) std::fprintf(stderr, "\r  %zu/%zu", n, total);
      },
      args.garment.sleeve);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "\n");

  std::error_code error;
  std::filesystem::create_directories(args.out, error);
  std::ofstream csv(args.out + "/sweep.csv");
  if (!csv) {
    std::fprintf(stderr, "sleeve_sweep: cannot write %s/sweep.csv\n", args.out.c_str());
    return 1;
  }
  csv << "angle_deg,y_m,z_m,outcome,tool_arm_collision,peak_force_n\n";
  char line[160];
  for (const toorad::SleeveSweepTrial& t : trials) {
    std::snprintf(line, sizeof(line), "%g,%.4f,%.4f,%s,%d,%.3f\n", t.angle_deg, t.y_m, t.z_m, to_string(t.outcome),
                  t.tool_arm_collision ? 1 : 0, t.peak_force_n);
    csv << line;
  }
  std::printf("%-9s %-11s %-18s %s\n", "angle", "success", "centroid (Y, Z) m", "same outcome at -Y");
  for (double angle : args.angles_deg) {
    std::vector<toorad::SleeveMapCell> cells;
    for (const toorad::SleeveSweepTrial& t : trials)
      if (t.angle_deg == angle) cells.push_back({t.y_m, t.z_m, t.outcome, t.tool_arm_collision});
    const auto centroid = toorad::sleeve_success_centroid(cells);
    int successes = 0, mirrored = 0, agree = 0;
    for (const auto& c : cells) {
      successes += c.outcome == toorad::SleeveOutcome::Success ? 1 : 0;
      for (const auto& m : cells) {
        if (std::abs(m.y_m + c.y_m) > 1e-9 || std::abs(m.z_m - c.z_m) > 1e-9) continue;
        ++mirrored;
        agree += m.outcome == c.outcome ? 1 : 0;
      }
    }
    char symmetry[48] = "-";
    if (mirrored > 0) std::snprintf(symmetry, sizeof(symmetry), "%d/%d", agree, mirrored);
    char name[64];
    std::snprintf(name, sizeof(name), "/sweep_angle_%g.svg", angle);
    char title[320];
    std::snprintf(title, sizeof(title), "Sleeve pulled along the forearm at %g deg from horizontal (%s)", angle,
                  args.garment.name.c_str());
    std::ofstream svg(args.out + name);
    svg << toorad::sleeve_map_svg(cells, ys.size() > 1 ? args.y.step : 0.025, zs.size() > 1 ? args.z.step : 0.025,
                                  title);
    if (!svg) {
      std::fprintf(stderr, "sleeve_sweep: cannot write %s%s\n", args.out.c_str(), name);
      return 1;
    }
    char where[48] = "none";
    if (centroid.found) std::snprintf(where, sizeof(where), "(%+.3f, %.3f)", centroid.y_m, centroid.z_m);
    std::printf("%-9g %4d/%-6zu %-18s %s\n", angle, successes, cells.size(), where, symmetry);
  }
  std::printf("wrote %s/sweep.csv and %zu maps; %.1f s wall for %zu trials\n", args.out.c_str(), args.angles_deg.size(),
              seconds, trials.size());
  return 0;
}
