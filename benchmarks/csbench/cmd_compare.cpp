// `csbench compare DIR... [--out results/]`: tables (markdown, CSV, LaTeX)
// and, through the Python module benchmarks.analysis.compare_plots, the
// comparison figures.
#include "commands.hpp"

#include "compare.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#ifndef CS_SOURCE_DIR
#define CS_SOURCE_DIR "."
#endif

namespace cs::bench {

namespace {
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}
}  // namespace

void add_compare_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out = "results";
    bool plots = true;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare runs and sweeps of both methods: tables and plots");
  cmd->add_option("DIRS", a->dirs, "run directories, sweep directories or directories of runs")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out,-o", a->out, "where the tables and plots go")->capture_default_str();
  cmd->add_flag("!--no-plots", a->plots, "tables only (no matplotlib)");
  cmd->callback([a] {
    std::vector<std::filesystem::path> dirs(a->dirs.begin(), a->dirs.end());
    const ComparisonInput in = collect_runs(dirs);
    write_comparison(build_comparison(in), a->out);
    int failed = 0;
    for (const auto& r : in.runs) failed += r.record.ok() ? 0 : 1;
    std::printf("compare: %zu runs (%d failed) -> %s/comparison.{md,csv,tex}\n", in.runs.size(),
                failed, a->out.c_str());
    if (!a->plots) return;
    // The package resolves from the source root; the paths stay the caller's.
    std::string cmdline = "PYTHONPATH=" + shell_quote(std::string(CS_SOURCE_DIR)) +
                          " /usr/bin/python3 -m benchmarks.analysis.compare_plots --out " +
                          shell_quote(a->out);
    for (const auto& d : a->dirs) cmdline += " " + shell_quote(d);
    if (std::system(cmdline.c_str()) != 0)
      throw std::runtime_error("plotting failed: " + cmdline);
  });
}

}  // namespace cs::bench
