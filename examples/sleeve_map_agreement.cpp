// How often sleeve maps agree with cloth trials they have not seen:
//
//   sleeve_map_agreement --held-out H.csv [--rows N] MAP.csv...
//
// H.csv is a feasibility dataset (label_configurations with another --seed than the maps'); its
// first N trialled rows (default 1000; all with --rows 0) are compared with each map's answer
// (the planner's veto rule, an empty ball passing): agreement, and the four counts (trial success
// or failure, map passes or vetoes). Each MAP must hold the same subtask as H. Exit codes: 0,
// 2 bad arguments or files.
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <toorad/core/check.hpp>
#include <toorad/io/feasibility_dataset.hpp>

#include "cli.hpp"

namespace {

struct Arguments {
  std::string held_out;
  int rows = 1000;
  std::vector<std::string> maps;
  bool help = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    toorad_examples::refuse_repeat(seen, arg);
    if (arg == "--held-out") {
      a.held_out = toorad_examples::option_value(argc, argv, i);
    } else if (arg == "--rows") {
      a.rows = static_cast<int>(
          toorad_examples::parse_integer(arg, toorad_examples::option_value(argc, argv, i), 0, 100000000));
    } else if (arg == "--help" || arg == "-h") {
      a.help = true;
      return a;
    } else if (arg.rfind("--", 0) == 0) {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    } else {
      a.maps.push_back(arg);
    }
  }
  if (a.held_out.empty()) throw toorad::InvalidArgument("--held-out H.csv is required");
  if (a.maps.empty()) throw toorad::InvalidArgument("no MAP.csv given");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments args = parse(argc, argv);
    if (args.help) {
      std::printf("usage: sleeve_map_agreement --held-out H.csv [--rows N] MAP.csv...\n");
      return 0;
    }
    const toorad::FeasibilityDataset held_out = toorad::load_feasibility_dataset(args.held_out);
    const int rows = args.rows > 0 ? args.rows : -1;
    for (const std::string& path : args.maps) {
      const toorad::FeasibilityDataset d = toorad::load_feasibility_dataset(path);
      TOORAD_CHECK(d.header.kind == held_out.header.kind, path, ": holds the ", toorad::to_string(d.header.kind),
                   " subtask, the held-out set ", toorad::to_string(held_out.header.kind));
      int trials = 0;
      for (const auto& entry : d.rows) trials += toorad::simulated(entry.second.label) ? 1 : 0;
      const toorad::SleeveMapAgreement a = toorad::sleeve_map_agreement(toorad::make_sleeve_map(d), held_out, rows);
      TOORAD_CHECK(rows < 0 || a.rows == rows, args.held_out, ": holds ", a.rows, " trialled rows, --rows asks for ",
                   rows);
      std::printf(
          "%s (%d trials): agreement %.4f on %d held-out trials; success passed %d, vetoed %d; failure "
          "passed %d, vetoed %d\n",
          path.c_str(), trials, a.agreement(), a.rows, a.success_passed, a.success_vetoed, a.failure_passed,
          a.failure_vetoed);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sleeve_map_agreement: %s\n", e.what());
    return 2;
  }
}
