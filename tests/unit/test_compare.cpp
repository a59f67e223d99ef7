// csbench compare on small run directories (one per method): every metric and
// row is in the tables, failed and missing runs show as such, the LaTeX
// compiles as booktabs tabulars.
#include "compare.hpp"
#include "cs/io/result_record.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace cs;

namespace {

io::ResultRecord record(const std::string& method, double v, bool cohesion, bool bonded, double cor) {
  io::ResultRecord r;
  r.method = method;
  r.case_name = "al_on_al_seed";
  r.velocity_m_s = v;
  r.resolution = 10;
  r.cohesion = cohesion;
  r.cor = cor;
  r.bonded = bonded;
  r.flattening_ratio = 1.4;
  r.crater_depth_m = 3e-6;
  r.max_temperature_K = 600;
  r.max_eqps = 2.5;
  r.contact_time_s = 40e-9;
  r.energy.total_error_rel = 0.004;
  r.wall_s = 2.0;
  r.point_steps_per_s = 1.5e6;
  r.n_points = 1000;
  return r;
}

class Compare : public ::testing::Test {
protected:
  void SetUp() override {
    root_ = cs::test::scratch_dir("compare");
    fs::remove_all(root_);
    // SPH: 600 rebound, 700 bonded, 800 bonded (cohesion on); FEM: 600
    // rebound, 700 failed, no 800 (missing).
    io::write_result(record("sph", 600, true, false, 0.1), root_ / "sph" / "a" / "summary.json");
    io::write_result(record("sph", 700, true, true, 0.0), root_ / "sph" / "b" / "summary.json");
    io::write_result(record("sph", 800, true, true, 0.0), root_ / "sph" / "c" / "summary.json");
    io::write_result(record("fem", 600, true, false, 0.12), root_ / "fem" / "a" / "summary.json");
    auto failed = record("fem", 700, true, false, 0.0);
    failed.status = "failed: element distortion at t = 3.1e-08 s (cell 17, det J = -2e-15)";
    io::write_result(failed, root_ / "fem" / "b" / "summary.json");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

}  // namespace

TEST_F(Compare, TablesHaveEveryMetricAndRow) {
  const auto in = bench::collect_runs({root_ / "sph", root_ / "fem"});
  ASSERT_EQ(in.runs.size(), 5u);
  const auto t = bench::build_comparison(in);
  for (const char* metric : {"COR", "bonded", "flattening ratio", "crater depth", "max T",
                             "max eqps", "contact time", "energy error", "wall", "point-steps/s"})
    EXPECT_NE(t.markdown.find(metric), std::string::npos) << metric;
  // 3 velocities × 2 methods = 6 rows in the CSV, plus the header.
  EXPECT_EQ(std::count(t.csv.begin(), t.csv.end(), '\n'), 7);
  EXPECT_NE(t.markdown.find("| 700 | fem | on | 10 | failed: element distortion"), std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| 800 | fem | on | 10 | missing |"), std::string::npos) << t.markdown;
  // SPH's window opens between 600 and 700 m/s.
  EXPECT_NE(t.markdown.find("| sph | 10 | on | 650 [600, 700] | none found |"), std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("seed SPH (external)"), std::string::npos);
  EXPECT_NE(t.markdown.find("experiment (external) |  | on | 680 | 880 |"), std::string::npos);
}

TEST_F(Compare, UnreadableSummaryIsAFailedRow) {
  std::ofstream(root_ / "sph" / "c" / "summary.json") << "{ not json";
  const auto in = bench::collect_runs({root_ / "sph"});
  int failed = 0;
  for (const auto& r : in.runs) failed += r.record.ok() ? 0 : 1;
  EXPECT_EQ(failed, 1);
}

TEST_F(Compare, LatexCompilesAsBooktabsTabular) {
  if (std::system("command -v pdflatex > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "pdflatex missing (scripts/install_deps.sh installs texlive-latex-base): "
                    "the LaTeX table is written but not compiled";
  const auto t = bench::build_comparison(bench::collect_runs({root_ / "sph", root_ / "fem"}));
  const fs::path dir = root_ / "tex";
  fs::create_directories(dir);
  std::ofstream(dir / "doc.tex") << "\\documentclass{article}\n\\usepackage{booktabs}\n"
                                    "\\usepackage[margin=5mm,landscape,a3paper]{geometry}\n"
                                    "\\begin{document}\n\\tiny\n" << t.latex << "\\end{document}\n";
  const std::string cmd = "cd '" + dir.string() +
                          "' && pdflatex -interaction=nonstopmode -halt-on-error doc.tex > log.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "see " << (dir / "log.txt");
  EXPECT_TRUE(fs::exists(dir / "doc.pdf"));
}

TEST(LatexEscape, SpecialCharacters) {
  EXPECT_EQ(bench::latex_escape("a_b 5% & $x$ #1"), "a\\_b 5\\% \\& \\$x\\$ \\#1");
}
