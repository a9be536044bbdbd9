#pragma once
// Command-line helpers shared by the example programs (not part of the library).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toorad/core/check.hpp>
#include <toorad/core/progress.hpp>

namespace toorad_examples {

/// The value that follows the option argv[i] (i then points at it), else InvalidArgument
/// "<option>: missing value".
inline std::string option_value(int argc, char** argv, int& i) {
  if (i + 1 >= argc) throw toorad::InvalidArgument(std::string(argv[i]) + ": missing value");
  return argv[++i];
}

/// `text` as an integer in [lo, hi], else InvalidArgument naming the option and the value.
inline long long parse_integer(const std::string& option, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || errno != 0 || *end != '\0' || v < lo || v > hi)
    throw toorad::InvalidArgument(option + " '" + text + "': must be an integer in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
  return v;
}

/// `text` as a finite number, else InvalidArgument "<option> '<text>': not a finite number".
inline double parse_finite(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw toorad::InvalidArgument(option + " '" + text + "': not a finite number");
  return v;
}

/// `text` as comma-separated finite numbers (at least one; parse_finite's errors).
inline std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  std::vector<double> values;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    values.push_back(parse_finite(option, text.substr(start, comma - start)));
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

/// Prints a planner progress event on one line of stderr, overwriting the last one ("best" only
/// when the stage has one).
inline void print_progress(const toorad::ProgressEvent& e) {
  const double eta =
      e.done > 0 ? e.elapsed_seconds / static_cast<double>(e.done) * static_cast<double>(e.total - e.done) : 0;
  char best[32] = "";
  if (std::isfinite(e.best)) std::snprintf(best, sizeof best, "best %8.3f", e.best);
  std::fprintf(stderr, "\r  %-16.*s %-14.*s %6lld/%-6lld %-13s  %5.1f s (about %.0f s left)   ",
               static_cast<int>(e.stage.size()), e.stage.data(), static_cast<int>(e.detail.size()), e.detail.data(),
               static_cast<long long>(e.done), static_cast<long long>(e.total), best, e.elapsed_seconds, eta);
  if (e.stage == "refine") std::fprintf(stderr, "\n");
}

/// Writes `text` to `path` (replacing it). @throws std::runtime_error "cannot write '<path>'".
inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.good()) throw std::runtime_error("cannot write '" + path + "'");
}

/// Refuses an option given twice (the second would silently win): call it with each argument that
/// starts with "--". `seen` collects them. @throws InvalidArgument "<option>: given twice".
inline void refuse_repeat(std::set<std::string>& seen, const std::string& arg) {
  if (arg.rfind("--", 0) != 0) return;
  const std::string name = arg.substr(0, arg.find('='));
  if (!seen.insert(name).second) throw toorad::InvalidArgument(name + ": given twice");
}

/// The same file, as far as the file system can tell (both need not exist).
inline bool same_path(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  const auto ca = std::filesystem::weakly_canonical(a, ea), cb = std::filesystem::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

/// Checks, before any work, that the program can write the output file `path` of `option` and
/// that it names none of the `inputs` (paths given for reading) and none of the `other_outputs`
/// (empty paths skipped): its folder must exist and take a new file, and `path` must not be a
/// folder.
/// @throws InvalidArgument "<option> '<path>': …".
inline void check_output_file(const std::string& option, const std::string& path,
                              const std::vector<std::string>& inputs,
                              const std::vector<std::string>& other_outputs = {}) {
  namespace fs = std::filesystem;
  const std::string what = option + " '" + path + "': ";
  for (const std::string& input : inputs)
    if (!input.empty() && same_path(path, input))
      throw toorad::InvalidArgument(what + "is an input of this run; it would be overwritten");
  for (const std::string& other : other_outputs)
    if (!other.empty() && same_path(path, other))
      throw toorad::InvalidArgument(what + "is also another output of this run");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw toorad::InvalidArgument(what + "is a folder, not a file");
  const fs::path parent = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::is_directory(parent, ec)) throw toorad::InvalidArgument(what + "its folder does not exist");
  const bool existed = fs::exists(path, ec);
  {
    std::ofstream probe(path, std::ios::binary | std::ios::app);
    if (!probe) throw toorad::InvalidArgument(what + "cannot be written");
  }
  if (!existed) fs::remove(path, ec);
}

/// Prepares the output folder `dir` of `option` before any work: creates it if missing, refuses a
/// path that is a file or cannot take new files, refuses to overwrite an input (any of `inputs`
/// among `dir`/`outputs`), and removes the files named `<stale_prefix>*<stale_suffix>` left in it
/// by an earlier run (so that no picture of an old plan stays next to the new one).
/// @throws InvalidArgument "<option> '<dir>': …".
inline void prepare_output_dir(const std::string& option, const std::string& dir,
                               const std::vector<std::string>& outputs, const std::string& stale_prefix,
                               const std::string& stale_suffix, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  const std::string what = option + " '" + dir + "': ";
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw toorad::InvalidArgument(what + "is a file, not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw toorad::InvalidArgument(what + "cannot be created (" + ec.message() + ")");
  for (const std::string& name : outputs) check_output_file(option, (fs::path(dir) / name).string(), inputs);
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file(ec) && name.size() >= stale_prefix.size() + stale_suffix.size() &&
        name.compare(0, stale_prefix.size(), stale_prefix) == 0 &&
        name.compare(name.size() - stale_suffix.size(), stale_suffix.size(), stale_suffix) == 0)
      stale.push_back(e.path());
  }
  for (const fs::path& old : stale) {
    for (const std::string& input : inputs)
      if (!input.empty() && same_path(old.string(), input))
        throw toorad::InvalidArgument(what + "holds the input '" + input + "' under an output's name");
  }
  for (const fs::path& old : stale) fs::remove(old, ec);
}

/// An exclusive lock on `<path>.lock` for the object's lifetime (POSIX flock, released by the
/// system if the process dies), so that two runs never write one file at once. The lock file is
/// removed when the lock is let go.
/// @throws InvalidArgument "<option> '<path>': another run is writing it" when it is held, or
///         "… cannot create its lock file" when the folder does not take one.
class FileLock {
 public:
  FileLock(const std::string& option, const std::string& path) : path_(path + ".lock") {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw toorad::InvalidArgument(option + " '" + path + "': cannot create its lock file '" + path_ + "'");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw toorad::InvalidArgument(option + " '" + path + "': another run is writing it (it holds '" + path_ + "')");
    }
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock() {
    ::unlink(path_.c_str());
    ::close(fd_);
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace toorad_examples
