// Output directories are csbench's alone. `run` and `sweep` write, replace
// and delete only inside a directory that is absent, empty, or one csbench
// made: it holds a marker file naming what it is (".csbench-run" or
// ".csbench-sweep"). Anything else — a user's folder with a thesis in it, a
// file — is refused in one line before anything is touched. Directories
// written before markers existed count as csbench's when they hold only
// files a run writes (a run), or only a sweep's tables, locks and run
// directories (a sweep).
#pragma once

#include <filesystem>
#include <string>

namespace cs::bench {

enum class OutputKind { run, sweep };

/// `--out` as given, made the one spelling of its place: lexically normal,
/// without a trailing separator ("o/" and "o" are one directory, one lock,
/// one "o.partial"). Throws for an empty path or one that names no folder.
std::filesystem::path normal_output_path(const std::string& text);

/// Throws std::invalid_argument naming `dir` unless csbench may write there
/// as `kind` (absent, an empty directory, or csbench's own).
void claim_output_dir(const std::filesystem::path& dir, OutputKind kind);

/// The run directory and the two beside it that a run may replace or
/// delete, DIR.partial and DIR.failed: all three claimed as a run's.
void claim_run_dirs(const std::filesystem::path& dir);

/// Creates `dir` (if needed) and puts the marker of `kind` in it.
void mark_output_dir(const std::filesystem::path& dir, OutputKind kind);

/// Removes `dir` with everything in it, after claim_output_dir(dir, kind).
void remove_output_dir(const std::filesystem::path& dir, OutputKind kind);

}  // namespace cs::bench
