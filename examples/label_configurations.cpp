// Labels arm configurations with cloth trials for the sleeve map (the feasibility dataset):
//
//   label_configurations [--profile P.json] [--garment G.json] [--side left|right] [--subtask all|forearm|upper_arm]
//                        [--assistance pull|hold_out] [--samples N] [--seed S] [--threads T]
//                        [--shard K --num-shards S] [--max-new M] --out FILE
//   label_configurations [--profile …] [--garment …] [--side …] [--subtask …] [--samples N] [--seed S] [--threads T]
//                        --near-failures [--stride K] [--radius-deg D] --out FILE
//   label_configurations --merge SHARD... --out FILE
//
// The sample is latin_hypercube(the arm's range-of-motion box, N, S); shard K of S labels the
// indices i with i % S == K. FILE is append-only: if it exists, its header must match and the
// indices it holds are skipped (resume); rows are written in index order as soon as every earlier
// row of this run is done, so a run, a resumed run and merged shards give the same bytes.
// --max-new stops after M new rows (to test resuming). Without --profile: the built-in profile;
// without --garment: the hospital gown's sleeve (a garment file's is named in FILE's header).
// --assistance hold_out (with --subtask forearm) labels the held sleeve's trials instead of the
// pull's: the person reaches into a sleeve the robot holds still (dressing/held_sleeve.hpp).
// N ≤ 1,000,000 (each shard builds the whole sample). A second run on one FILE is refused (a lock
// on FILE.lock), never interleaved. Exit codes: 0 done, 2 bad arguments or a file that does not match.
//
// --near-failures spends the trials near the failures instead (dressing/boundary_labelling.hpp):
// every K-th sample that passes the person's checks (default 32), then, round after round, every
// one within D degrees (default 15) of a failure found so far; the others are not_trialled.
// Trials stop once their outcome is decided (the same labels). FILE is written whole at the end
// and must not exist (there is no resume: the run is minutes).
//
// Built with toorad::mpi (TOORAD_WITH_MPI), it also runs under `mpirun -np K`: rank 0 owns FILE
// (the lock, the resume, the writing), the indices to label go round the ranks (distributed_stream:
// the i-th index to rank i mod K, each rank on its own --threads), and rank 0 appends each row as
// soon as every earlier row has come, so the file is the same bytes for any K and any thread count,
// and a stopped run resumes as a single process's does (docs/cluster.md).
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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
#include <toorad/dressing/boundary_labelling.hpp>
#include <toorad/dressing/garment.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>
#include <toorad/io/feasibility_dataset.hpp>
#include <toorad/io/garment_json.hpp>
#include <toorad/io/personal_sleeve_maps.hpp>
#include <toorad/io/profile_json.hpp>

#ifdef TOORAD_LABEL_WITH_MPI
#include <toorad/mpi/distributed_stream.hpp>
#include <toorad/mpi/mpi_process_group.hpp>
#include <toorad/mpi/mpi_session.hpp>
#endif

#include "cli.hpp"

namespace {

struct Arguments {
  std::string profile, garment;
  toorad::Side side = toorad::Side::Left;
  toorad::SubtaskKind kind = toorad::SubtaskKind::WholeArm;
  toorad::Assistance assistance = toorad::Assistance::Pull;
  int samples = 2000;
  std::uint64_t seed = 1;
  int threads = 0;
  int shard = 0, num_shards = 1;
  long long max_new = -1;
  bool near_failures = false;
  toorad::BoundaryLabellingOptions near;
  std::string out;
  std::vector<std::string> merge;
  bool help = false;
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
    } else if (arg == "--garment") {
      a.garment = next();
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
    } else if (arg == "--assistance") {
      const std::string v = next();
      const std::optional<toorad::Assistance> assistance = toorad::parse_assistance(v);
      if (!assistance) throw toorad::InvalidArgument("--assistance '" + v + "': must be pull or hold_out");
      a.assistance = *assistance;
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
    } else if (arg == "--near-failures") {
      a.near_failures = true;
    } else if (arg == "--stride") {
      a.near.stride = static_cast<int>(parse_integer(arg, next(), 1, 1000000));
    } else if (arg == "--radius-deg") {
      const std::string text = next();
      const double degrees = toorad_examples::parse_finite(arg, text);
      if (!(degrees > 0 && degrees <= 180)) throw toorad::InvalidArgument(arg + " '" + text + "': must be in (0, 180]");
      a.near.radius = degrees * toorad::kPi / 180;
    } else if (arg == "--out") {
      a.out = next();
    } else if (arg == "--merge") {
      merging = true;
    } else if (merging && arg.rfind("--", 0) != 0) {
      a.merge.push_back(arg);
    } else if (arg == "--help" || arg == "-h") {
      a.help = true;
      return a;
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.out.empty()) throw toorad::InvalidArgument("--out FILE is required");
  if (a.assistance == toorad::Assistance::HoldOut && a.kind != toorad::SubtaskKind::Forearm)
    throw toorad::InvalidArgument(
        "--assistance hold_out: only with --subtask forearm (the held sleeve dresses the "
        "forearm)");
  if (merging && a.merge.empty()) throw toorad::InvalidArgument("--merge: no shard files given");
  for (const std::string& flag : seen)  // a flag --merge would ignore is a mistake, not a no-op
    if (merging && flag != "--merge" && flag != "--out") throw toorad::InvalidArgument(flag + ": not with --merge");
  for (const char* flag : {"--stride", "--radius-deg"})
    if (seen.count(flag) && !a.near_failures)
      throw toorad::InvalidArgument(std::string(flag) + ": only with --near-failures");
  for (const char* flag : {"--shard", "--num-shards", "--max-new"})
    if (seen.count(flag) && a.near_failures)
      throw toorad::InvalidArgument(std::string(flag) +
                                    ": not with --near-failures (it labels the whole sample in one run)");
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

/// What every rank of a labelling run holds: the person, the sample and the labeller.
struct Labelling {
  explicit Labelling(const Arguments& args)
      : profile(args.profile.empty() ? toorad::default_profile() : toorad::load_profile(args.profile)),
        garment(args.garment.empty() ? toorad::Garment{} : toorad::load_garment_file(args.garment).garment),
        sample(toorad::profile_sample(profile, args.side, args.samples, args.seed)),
        labeller(toorad::profile_sleeve_labeller(profile, args.side, args.kind, trial_options(args), garment,
                                                 args.assistance)),
        header(toorad::profile_dataset_header(
            profile, args.side, args.kind, args.samples, args.seed,
            args.near_failures ? toorad::boundary_labelling_sampler(args.near) : "latin_hypercube", garment,
            args.assistance)) {}
  /// Trials near the failures stop once decided (the same labels); a full labelling runs them to
  /// the end, as the files it resumes were written.
  static toorad::SleeveTrialOptions<double> trial_options(const Arguments& args) {
    toorad::SleeveTrialOptions<double> o;
    o.stop_when_decided = args.near_failures;
    return o;
  }
  toorad::LabelledConfiguration<double> label(int index) const {
    toorad::ClothData<double> data(labeller.cloth_model());
    return labeller.label(toorad::ArmAngles<double>(sample.col(index)), data);
  }

  toorad::Profile profile;
  toorad::Garment garment;
  Eigen::Matrix<double, 4, Eigen::Dynamic> sample;
  toorad::SleeveLabeller<double> labeller;
  toorad::FeasibilityDatasetHeader header;
};

/// The indices still to label in `args.out` (created with its header if new), this shard's, at
/// most --max-new of them.
std::vector<int> indices_to_label(const Arguments& args, const toorad::FeasibilityDatasetHeader& header) {
  const std::vector<bool> done = toorad::prepare_feasibility_dataset(args.out, header);  // resume
  std::vector<int> todo;
  for (int i = args.shard; i < args.samples; i += args.num_shards)
    if (!done[static_cast<std::size_t>(i)]) todo.push_back(i);
  if (args.max_new >= 0 && static_cast<long long>(todo.size()) > args.max_new)
    todo.resize(static_cast<std::size_t>(args.max_new));
  return todo;
}

/// The run's first line: what is labelled, on how many threads (of how many ranks).
void announce(const Arguments& args, std::size_t todo, int threads, int ranks) {
  const std::string on = ranks > 1 ? std::to_string(ranks) + " ranks of " : "";
  std::fprintf(stderr, "label_configurations: %s %s, %zu of %d samples to label (shard %d/%d) on %s%d threads\n",
               toorad::to_string(args.side), toorad::to_string(args.kind), todo, args.samples, args.shard,
               args.num_shards, on.c_str(), threads);
}

/// The rows written so far, their labels counted, and the progress line.
struct Progress {
  explicit Progress(std::size_t rows) : total(rows) {}
  void written(std::size_t rows) const {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r  %zu/%zu  %.0f s, about %.0f s left   ", rows, total, seconds,
                 seconds / static_cast<double>(rows ? rows : 1) * static_cast<double>(total - rows));
  }
  int finish(const std::string& out) const {
    std::fprintf(stderr, "\n");
    std::printf("labelled %zu configurations ->", total);
    for (int c = 0; c < toorad::kConfigurationLabelCount; ++c)
      std::printf(" %s %d", toorad::to_string(static_cast<toorad::ConfigurationLabel>(c)),
                  counts[static_cast<std::size_t>(c)]);
    std::printf("\nwrote %s\n", out.c_str());
    return 0;
  }
  std::size_t total;
  std::array<int, toorad::kConfigurationLabelCount> counts{};
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

int label(const Arguments& args) {
  const Labelling run(args);
  const toorad_examples::FileLock out_lock("--out", args.out);  // before reading: no second run interleaves rows
  const std::vector<int> todo = indices_to_label(args, run.header);
  toorad::ThreadPool pool(args.threads);
  announce(args, todo.size(), pool.size(), 1);
  std::vector<toorad::LabelledConfiguration<double>> results(todo.size());
  std::vector<char> finished(todo.size(), 0);
  std::size_t written = 0;
  std::mutex mutex;
  std::ofstream out(args.out, std::ios::binary | std::ios::app);
  Progress progress(todo.size());
  toorad::parallel_for(&pool, todo.size(), [&](std::size_t k) {
    results[k] = run.label(todo[k]);
    std::lock_guard<std::mutex> lock(mutex);
    finished[k] = 1;
    ++progress.counts[static_cast<std::size_t>(results[k].label)];
    while (written < todo.size() && finished[written]) {  // the done prefix, in index order
      out << toorad::feasibility_dataset_row(todo[written], results[written]);
      ++written;
    }
    out.flush();
    progress.written(written);
  });
  if (!out.good()) throw std::runtime_error("cannot write '" + args.out + "'");
  return progress.finish(args.out);
}

/// --near-failures: the whole sample in rounds (on `group`'s ranks too), FILE written at the end
/// by rank 0 (`root`).
int label_near_failures(const Arguments& args, const toorad::ProcessGroup* group, bool root) {
  const Labelling run(args);
  std::optional<toorad_examples::FileLock> out_lock;
  int status = 0;
  if (root) {
    try {
      out_lock.emplace("--out", args.out);
      if (std::filesystem::exists(args.out))
        throw toorad::InvalidArgument("--out " + args.out +
                                      ": exists; --near-failures writes a whole file (remove it, or choose another)");
    } catch (const toorad::InvalidArgument& e) {
      std::fprintf(stderr, "label_configurations: %s\n", e.what());
      status = 2;
    }
  }
  if (group && group->size() > 1) status = group->any(status != 0) ? 2 : 0;
  if (status != 0) return status;
  toorad::ThreadPool pool(args.threads);
  if (root)
    std::fprintf(stderr,
                 "label_configurations: %s %s, %d samples near the failures (stride %d, %.4g deg) on %s%d threads\n",
                 toorad::to_string(args.side), toorad::to_string(args.kind), args.samples, args.near.stride,
                 args.near.radius * 180 / toorad::kPi,
                 group && group->size() > 1 ? (std::to_string(group->size()) + " ranks of ").c_str() : "", pool.size());
  const toorad::BoundaryLabelling<double> labelled = toorad::label_near_failures(
      run.labeller, run.sample, args.near, &pool, group,
      root ? toorad::ProgressCallback(toorad_examples::print_progress) : toorad::ProgressCallback());
  if (!root) return 0;
  toorad::FeasibilityDataset d;
  d.header = run.header;
  Progress progress(labelled.rows.size());
  for (std::size_t i = 0; i < labelled.rows.size(); ++i) {
    d.rows.emplace(static_cast<int>(i), labelled.rows[i]);
    ++progress.counts[static_cast<std::size_t>(labelled.rows[i].label)];
  }
  toorad_examples::write_file(args.out, toorad::feasibility_dataset_text(d));
  std::fprintf(stderr, "\n%d of %d samples passed the checks; %d trials in %zu rounds:", labelled.feasible,
               args.samples, labelled.trials(), labelled.round_trials.size());
  for (int t : labelled.round_trials) std::fprintf(stderr, " %d", t);
  return progress.finish(args.out);
}

#ifdef TOORAD_LABEL_WITH_MPI
/// A labelled configuration as the ranks send it (its angles are the sample's, which every rank has).
struct LabelResult {
  toorad::ConfigurationLabel label;
  double peak_force, force_cost;
};

/// label() over the ranks of `mpi` (see the file comment). Collective.
int label_over_ranks(const Arguments& args, const toorad::MpiSession& mpi) {
  const Labelling run(args);
  // Rank 0 owns the file: it takes the lock, resumes and lists the indices; a failure there ends
  // every rank with its exit code (the message from rank 0).
  std::optional<toorad_examples::FileLock> out_lock;
  std::vector<int> todo;
  int status = 0;
  if (mpi.root()) {
    try {
      out_lock.emplace("--out", args.out);
      todo = indices_to_label(args, run.header);
    } catch (const toorad::InvalidArgument& e) {
      std::fprintf(stderr, "label_configurations: %s\n", e.what());
      status = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "label_configurations: %s\n", e.what());
      status = 1;
    }
  }
  mpi.broadcast(status);
  if (status != 0) return status;
  mpi.broadcast(todo);
  toorad::ThreadPool pool(args.threads);
  std::optional<std::ofstream> out;
  if (mpi.root()) {
    announce(args, todo.size(), pool.size(), mpi.size());
    out.emplace(args.out, std::ios::binary | std::ios::app);
  }
  Progress progress(todo.size());
  toorad::distributed_stream<LabelResult>(
      mpi, &pool, todo.size(),
      [&](std::size_t k) {
        const toorad::LabelledConfiguration<double> c = run.label(todo[k]);
        return LabelResult{c.label, c.peak_force, c.force_cost};
      },
      [&](std::size_t k, const LabelResult& r) {  // rank 0, in index order
        toorad::LabelledConfiguration<double> c;
        c.a = toorad::ArmAngles<double>(run.sample.col(todo[k]));
        c.label = r.label;
        c.peak_force = r.peak_force;
        c.force_cost = r.force_cost;
        ++progress.counts[static_cast<std::size_t>(c.label)];
        *out << toorad::feasibility_dataset_row(todo[k], c);
        out->flush();
        progress.written(k + 1);
      });
  if (mpi.root() && !out->good()) throw std::runtime_error("cannot write '" + args.out + "'");
  return mpi.root() ? progress.finish(args.out) : 0;
}
#endif

constexpr const char* kUsage =
    "usage: label_configurations [--profile P.json] [--garment G.json] [--side left|right]\n"
    "         [--subtask all|forearm|upper_arm] [--assistance pull|hold_out] [--samples N] [--seed S] [--threads T]\n"
    "         [--shard K --num-shards S] [--max-new M] --out FILE\n"
    "       label_configurations [--profile …] [--garment …] [--side …] [--subtask …] [--samples N] [--seed S]\n"
    "         [--threads T] --near-failures [--stride K] [--radius-deg D] --out FILE\n"
    "       label_configurations --merge SHARD... --out FILE\n";

}  // namespace

int main(int argc, char** argv) {
#ifdef TOORAD_LABEL_WITH_MPI
  std::optional<toorad::MpiSession> mpi;
  try {
    mpi.emplace(&argc, &argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "label_configurations: %s\n", e.what());
    return 1;
  }
  const bool speaks = mpi->root();  // every rank parses the same arguments: one of them reports
#else
  const bool speaks = true;
#endif
  try {
    const Arguments args = parse(argc, argv);
    if (args.help) {
      if (speaks) std::printf("%s", kUsage);
      return 0;
    }
    if (!args.merge.empty()) return speaks ? merge(args) : 0;
#ifdef TOORAD_LABEL_WITH_MPI
    if (args.near_failures) {
      const toorad::MpiProcessGroup group(*mpi);
      return label_near_failures(args, &group, mpi->root());
    }
    if (mpi->size() > 1) return label_over_ranks(args, *mpi);
#endif
    if (args.near_failures) return label_near_failures(args, nullptr, true);
    return label(args);
  } catch (const toorad::InvalidArgument& e) {
    if (speaks) std::fprintf(stderr, "label_configurations: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    if (speaks) std::fprintf(stderr, "label_configurations: %s\n", e.what());
    return 1;
  }
}
