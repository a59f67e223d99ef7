// Cross-method comparison: the records of run and sweep
// directories side by side per case, with the seed's SPH numbers and the
// experimental window as external rows, as markdown, CSV and LaTeX (booktabs)
// tables and a short agreement summary. Plots come from
// benchmarks/analysis/compare_plots.py over the same directories.
#pragma once

#include "cs/io/result_record.hpp"
#include "sweep.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cs::bench {

/// One record with the run directory it came from (empty for a record known
/// only from a sweep.json).
struct ComparedRun {
  io::ResultRecord record;
  std::filesystem::path dir;
};

struct ComparisonInput {
  std::vector<ComparedRun> runs;
};

/// Collects records from each path: a run directory (summary.json), a sweep
/// directory (sweep.json and its run directories) or a directory holding run
/// directories. Unreadable summaries become failed records naming the file.
ComparisonInput collect_runs(const std::vector<std::filesystem::path>& paths);

struct ComparisonTables {
  std::string markdown;
  std::string csv;
  std::string latex;
};

/// Tables for every case in `in`. A method that lacks a (velocity, cohesion,
/// resolution) point another method has gets a "missing" row.
ComparisonTables build_comparison(const ComparisonInput& in);

/// Writes comparison.md, comparison.csv, comparison.tex into `out_dir`.
void write_comparison(const ComparisonTables& t, const std::filesystem::path& out_dir);

/// Escapes LaTeX's special characters.
std::string latex_escape(const std::string& s);

}  // namespace cs::bench
