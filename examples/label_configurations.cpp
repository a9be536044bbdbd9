// Labels arm configurations with cloth trials for the sleeve map (the feasibility dataset):
//
//   label_configurations [--profile P.json] [--side left|right] [--subtask all|forearm|upper_arm] [--samples N]
//                        [--seed S] [--threads T] [--shard K --num-shards S] [--max-new M] --out FILE
//   label_configurations --merge SHARD... --out FILE
//
// The sample is latin_hypercube(the arm's range-of-motion box, N, S); shard K of S labels the
// indices i with i % S == K. FILE is append-only: if it exists, its header must match and the
// indices it holds are skipped (resume); rows are written in index order as soon as every earlier
// row of this run is done, so a run, a resumed run and merged shards give the same bytes.
// --max-new stops after M new rows (to test resuming). Without --profile: the built-in profile.
// N ≤ 1,000,000 (each shard builds the whole sample). A second run on one FILE is refused (a lock
// on FILE.lock), never interleaved. Exit codes: 0 done, 2 bad arguments or a file that does not match.
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toorad/body/human_model.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/cloth/xpbd_cloth.hpp>
#include <toorad/core/check.hpp>
#include <toorad/core/latin_hypercube.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/version.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>
#include <toorad/io/feasibility_dataset.hpp>
#include <toorad/io/profile_json.hpp>

#include "cli.hpp"

namespace {

struct Arguments {
  std::string profile;
  toorad::Side side = toorad::Side::Left;
  toorad::SubtaskKind kind = toorad::SubtaskKind::WholeArm;
  int samples = 2000;
  std::uint64_t seed = 1;
  int threads = 0;
  int shard = 0, num_shards = 1;
  long long max_new = -1;
  std::string out;
  std::vector<std::string> merge;
};

using toorad_examples::parse_integer;

Arguments parse(int argc, char** argv) {
  Arguments a;
  bool merging = false;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    toorad_examples::refuse_repeat(seen, arg);
    auto next = [&] { return toorad_examples::option_value(argc, argv, i); };
    if (arg == "--profile") {
      a.profile = next();
    } else if (arg == "--side") {
      const std::string v = next();
      const std::optional<toorad::Side> side = toorad::parse_side(v);
      if (!side) throw toorad::InvalidArgument("--side '" + v + "': must be left or right");
      a.side = *side;
    } else if (arg == "--subtask") {
      const std::string v = next();
      const std::optional<toorad::SubtaskKind> kind = toorad::parse_subtask_kind(v);
      if (!kind) throw toorad::InvalidArgument("--subtask '" + v + "': must be all, forearm or upper_arm");
      a.kind = *kind;
    } else if (arg == "--samples") {
      a.samples = static_cast<int>(parse_integer(arg, next(), 1, 1000000));
    } else if (arg == "--seed") {
      a.seed = static_cast<std::uint64_t>(parse_integer(arg, next(), 0, (1LL << 62)));
    } else if (arg == "--threads") {
      a.threads = static_cast<int>(parse_integer(arg, next(), 0, 1024));
    } else if (arg == "--shard") {
      a.shard = static_cast<int>(parse_integer(arg, next(), 0, 1000000));
    } else if (arg == "--num-shards") {
      a.num_shards = static_cast<int>(parse_integer(arg, next(), 1, 1000000));
    } else if (arg == "--max-new") {
      a.max_new = parse_integer(arg, next(), 0, 100000000);
    } else if (arg == "--out") {
      a.out = next();
    } else if (arg == "--merge") {
      merging = true;
    } else if (merging && arg.rfind("--", 0) != 0) {
      a.merge.push_back(arg);
    } else if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: label_configurations [--profile P.json] [--side left|right] [--subtask all|forearm|upper_arm]\n"
          "         [--samples N] [--seed S] [--threads T] [--shard K --num-shards S] [--max-new M] --out FILE\n"
          "       label_configurations --merge SHARD... --out FILE\n");
      std::exit(0);
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.out.empty()) throw toorad::InvalidArgument("--out FILE is required");
  if (merging && a.merge.empty()) throw toorad::InvalidArgument("--merge: no shard files given");
  for (const std::string& flag : seen)  // a flag --merge would ignore is a mistake, not a no-op
    if (merging && flag != "--merge" && flag != "--out") throw toorad::InvalidArgument(flag + ": not with --merge");
  if (a.shard >= a.num_shards)
    throw toorad::InvalidArgument("--shard " + std::to_string(a.shard) + ": must be below --num-shards " +
                                  std::to_string(a.num_shards));
  return a;
}

int merge(const Arguments& args) {
  std::vector<toorad::FeasibilityDataset> shards;
  for (const std::string& path : args.merge) shards.push_back(toorad::load_feasibility_dataset(path));
  const toorad::FeasibilityDataset merged = toorad::merge_feasibility_datasets(shards);
  toorad_examples::write_file(args.out, toorad::feasibility_dataset_text(merged));
  std::printf("merged %zu shards: %zu of %d samples -> %s\n", shards.size(), merged.rows.size(), merged.header.samples,
              args.out.c_str());
  return 0;
}

int label(const Arguments& args) {
  const toorad::Profile profile = args.profile.empty() ? toorad::default_profile() : toorad::load_profile(args.profile);
  toorad::FeasibilityDatasetHeader header;
  header.profile = profile.name;
  header.model_hash = toorad::model_hash(profile);
  header.side = args.side;
  header.kind = args.kind;
  header.samples = args.samples;
  header.seed = args.seed;
  header.toorad = toorad::kVersion;

  const toorad_examples::FileLock out_lock("--out", args.out);  // before reading: no second run interleaves rows
  const std::vector<bool> done = toorad::prepare_feasibility_dataset(args.out, header);  // resume
  std::vector<int> todo;
  for (int i = args.shard; i < args.samples; i += args.num_shards)
    if (!done[static_cast<std::size_t>(i)]) todo.push_back(i);
  if (args.max_new >= 0 && static_cast<long long>(todo.size()) > args.max_new)
    todo.resize(static_cast<std::size_t>(args.max_new));

  const toorad::RangeOfMotion<double>& rom = profile.rom(args.side);
  const auto sample =
      toorad::latin_hypercube<double, 4>(rom.lower.coeffs(), rom.upper.coeffs(), args.samples, args.seed);
  std::optional<toorad::Wheelchair<double>> chair;
  if (profile.wheelchair) chair.emplace(*profile.wheelchair);
  const toorad::SleeveLabeller<double> labeller(toorad::HumanModel<double>(profile.body), rom, chair, args.side,
                                                args.kind);

  toorad::ThreadPool pool(args.threads);
  std::fprintf(stderr, "label_configurations: %s %s, %zu of %d samples to label (shard %d/%d) on %d threads\n",
               toorad::to_string(args.side), toorad::to_string(args.kind), todo.size(), args.samples, args.shard,
               args.num_shards, pool.size());
  std::vector<toorad::LabelledConfiguration<double>> results(todo.size());
  std::vector<char> finished(todo.size(), 0);
  std::size_t written = 0;
  std::mutex mutex;
  std::ofstream out(args.out, std::ios::binary | std::ios::app);
  const auto start = std::chrono::steady_clock::now();
  std::array<int, toorad::kConfigurationLabelCount> counts{};
  toorad::parallel_for(&pool, todo.size(), [&](std::size_t k) {
    toorad::ClothData<double> data(labeller.cloth_model());
    results[k] = labeller.label(toorad::ArmAngles<double>(sample.col(todo[k])), data);
    std::lock_guard<std::mutex> lock(mutex);
    finished[k] = 1;
    ++counts[static_cast<std::size_t>(results[k].label)];
    while (written < todo.size() && finished[written]) {  // the done prefix, in index order
      out << toorad::feasibility_dataset_row(todo[written], results[written]);
      ++written;
    }
    out.flush();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r  %zu/%zu  %.0f s, about %.0f s left   ", written, todo.size(), seconds,
                 seconds / static_cast<double>(written ? written : 1) * static_cast<double>(todo.size() - written));
  });
  std::fprintf(stderr, "\n");
  if (!out.good()) throw std::runtime_error("cannot write '" + args.out + "'");
  std::printf("labelled %zu configurations ->", todo.size());
  for (int c = 0; c < toorad::kConfigurationLabelCount; ++c)
    std::printf(" %s %d", toorad::to_string(static_cast<toorad::ConfigurationLabel>(c)),
                counts[static_cast<std::size_t>(c)]);
  std::printf("\nwrote %s\n", args.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments args = parse(argc, argv);
    return args.merge.empty() ? label(args) : merge(args);
  } catch (const toorad::InvalidArgument& e) {
    std::fprintf(stderr, "label_configurations: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "label_configurations: %s\n", e.what());
    return 1;
  }
}
