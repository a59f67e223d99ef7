// Ownership of output directories (see output_dir.hpp).
#include "output_dir.hpp"

#include "cs/io/text_output.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace cs::bench {
namespace {

namespace fs = std::filesystem;

const char* marker_name(OutputKind kind) {
  return kind == OutputKind::run ? ".csbench-run" : ".csbench-sweep";
}

const char* kind_name(OutputKind kind) { return kind == OutputKind::run ? "run" : "sweep"; }

/// Every name a run directory holds (impact_run.cpp, point_frames.cpp,
/// checkpoint.cpp, the FEM's rezone.json), with the temporaries of their
/// atomic replacement.
bool is_run_file(const std::string& name) {
  static constexpr std::array<std::string_view, 10> files = {{
      "summary.json", "summary_failed.json", "series.h5",  "series.csv",    "frames.h5",
      "frames.xdmf",  "points.xdmf",         "rezone.json", "checkpoint.h5", ".csbench-run"}};
  std::string_view n = name;
  if (n.size() > 4 && n.substr(n.size() - 4) == ".tmp") n.remove_suffix(4);
  return std::find(files.begin(), files.end(), n) != files.end();
}

/// A directory csbench wrote before markers: only a run's files, a summary among them.
bool is_unmarked_run(const fs::path& dir) {
  bool summary = false;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !is_run_file(name)) return false;
    summary = summary || name == "summary.json" || name == "summary_failed.json";
  }
  return summary;
}

/// A sweep directory csbench wrote before markers: its tables, the locks of
/// its runs, and run directories (with those kept beside them).
bool is_unmarked_sweep(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const bool table = name.rfind("sweep.", 0) == 0;  // sweep.csv, sweep.json and their .tmp
    const bool lock = name.front() == '.' && name.size() > 5 && name.substr(name.size() - 5) == ".lock";
    const bool run = e.is_directory() && (fs::is_regular_file(e.path() / marker_name(OutputKind::run)) ||
                                          is_unmarked_run(e.path()));
    if (!(e.is_regular_file() && (table || lock)) && !run) return false;
  }
  return true;
}

}  // namespace

fs::path normal_output_path(const std::string& text) {
  if (text.empty()) throw std::invalid_argument("--out: an empty path");
  fs::path p = fs::path(text).lexically_normal();
  while (!p.empty() && !p.has_filename() && p != p.root_path()) p = p.parent_path();
  if (p.empty() || p == p.root_path() || p.filename() == "." || p.filename() == "..")
    throw std::invalid_argument("--out " + text + ": name a directory of its own (not '.', '..' or '/')");
  return p;
}

void claim_output_dir(const fs::path& dir, OutputKind kind) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return;
  const std::string refusal = "--out " + dir.string() + ": ";
  if (!fs::is_directory(st))
    throw std::invalid_argument(refusal + "exists and is not a directory; csbench writes only "
                                "into a new, an empty or a csbench " + kind_name(kind) + " directory");
  if (fs::is_empty(dir, ec) || fs::is_regular_file(dir / marker_name(kind))) return;
  if (kind == OutputKind::run && is_unmarked_run(dir)) return;
  if (kind == OutputKind::sweep && is_unmarked_sweep(dir)) return;
  throw std::invalid_argument(refusal + "holds files csbench did not write (no " +
                              marker_name(kind) + "); pick a new or an empty directory");
}

void claim_run_dirs(const fs::path& dir) {
  for (const char* suffix : {"", ".partial", ".failed"})
    claim_output_dir(dir.string() + suffix, OutputKind::run);
}

void mark_output_dir(const fs::path& dir, OutputKind kind) {
  fs::create_directories(dir);
  const fs::path marker = dir / marker_name(kind);
  if (!fs::exists(marker))
    io::write_text_atomically(marker, std::string("csbench ") + kind_name(kind) + " directory\n");
}

void remove_output_dir(const fs::path& dir, OutputKind kind) {
  claim_output_dir(dir, kind);
  fs::remove_all(dir);
}

}  // namespace cs::bench
