// Comparison tables: collection of records, grid of rows, three formats.
#include "compare.hpp"

#include "cs/io/text_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace cs::bench {
namespace {

namespace fs = std::filesystem;

// External data (seed paper): its SPH deposition window (Fig. 3, with
// cohesion), its COR minimum without cohesion, and the experimental window
// from the bond ratio (Fig. 6). Marked as external in every table.
struct ExternalWindow {
  const char* source;
  double critical, maximum;
  const char* remark;
};
constexpr ExternalWindow kSeedSph{"seed SPH (external)", 650.0, 900.0,
                                  "COR minimum without cohesion at 780 m/s"};
constexpr ExternalWindow kExperiment{"experiment (external)", 680.0, 880.0,
                                     "best bond ratio near 780 m/s"};

void add_summary(const fs::path& file, std::vector<ComparedRun>& runs) {
  ComparedRun run;
  run.dir = file.parent_path();
  try {
    run.record = io::read_result(file);
  } catch (const std::exception& e) {
    run.record.status = "failed: unreadable " + file.string() + " (" + e.what() + ")";
    run.record.method = "?";
    run.record.case_name = "?";
  }
  runs.push_back(std::move(run));
}


/// One row of the comparison grid: a record, or a hole where a record is due.
struct Row {
  std::string case_name, method;
  double velocity = 0.0;
  bool cohesion = false;
  int resolution = 0;
  const io::ResultRecord* record = nullptr;  // null: missing
};

std::string status_cell(const Row& r) {
  if (!r.record) return "missing";
  return r.record->status;
}

/// The metric cells of a row (empty strings where the run did not produce
/// them): rounded for reading (md, LaTeX), or with 7 significant digits for
/// machines (CSV, 12 significant digits: the regression tests pin the physics
/// numbers from it).
std::vector<std::string> metric_cells(const Row& r, bool full_precision) {
  if (!r.record || !r.record->ok()) return std::vector<std::string>(11, "");
  const io::ResultRecord& x = *r.record;
  const auto num = [&](const char* rounded, double v) { return io::format(full_precision ? "%.12g" : rounded, v); };
  return {num("%.3f", x.cor),
          x.bonded ? "yes" : "no",
          num("%.3f", x.flattening_ratio),
          num("%.2f", x.crater_depth_m * 1e6),
          num("%.0f", x.max_temperature_K),
          num("%.2f", x.max_eqps),
          num("%.1f", x.contact_time_s * 1e9),
          num("%.2f", x.energy.total_error_rel * 100.0),
          io::format("%.1f", x.wall_s),
          io::format("%.3g", x.point_steps_per_s),
          std::to_string(x.n_points)};
}

const std::vector<std::string> kHeader = {
    "velocity [m/s]", "method", "cohesion", "resolution", "status", "COR", "bonded",
    "flattening ratio", "crater depth [um]", "max T [K]", "max eqps", "contact time [ns]",
    "energy error [%]", "wall [s]", "point-steps/s", "points"};

/// A Markdown table cell: '|' escaped and line breaks as spaces, so that a
/// status such as "failed: a | b\nc" stays one cell of one row.
std::string md_cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += "\\|";
    else if (ch == '\n' || ch == '\r') out += ' ';
    else out += ch;
  }
  return out;
}

std::string md_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + md_cell(c) + " |";
  return s + "\n";
}

std::string csv_row(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + io::csv_field(cells[i]);
  return s + "\n";
}

std::string tex_row(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? " & " : "") + latex_escape(cells[i]);
  return s + " \\\\\n";
}

std::string window_cell(const std::vector<Transition>& ts, const std::string& kind) {
  std::string out;
  for (const auto& t : ts)
    if (t.kind == kind)
      out += (out.empty() ? "" : "; ") + io::format("%.0f", t.estimate()) + " [" + io::format("%g", t.lo) + ", " +
             io::format("%g", t.hi) + "]";
  return out.empty() ? "none found" : out;
}

/// Velocity of the smallest COR among the ok, rebounding runs of one series.
double cor_minimum_velocity(const std::vector<const io::ResultRecord*>& rs) {
  double best = -1.0, v = 0.0;
  for (const auto* r : rs)
    if (r->ok() && (best < 0.0 || r->cor < best)) {
      best = r->cor;
      v = r->velocity_m_s;
    }
  return best < 0.0 ? std::nan("") : v;
}

}  // namespace

std::string latex_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "\\&"; break;
      case '%': out += "\\%"; break;
      case '$': out += "\\$"; break;
      case '#': out += "\\#"; break;
      case '_': out += "\\_"; break;
      case '{': out += "\\{"; break;
      case '}': out += "\\}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      default: out += ch;
    }
  }
  return out;
}

ComparisonInput collect_runs(const std::vector<fs::path>& paths) {
  ComparisonInput in;
  for (const auto& p : paths) {
    if (!fs::is_directory(p)) throw std::invalid_argument(p.string() + ": not a directory");
    if (fs::exists(p / "summary.json")) {
      add_summary(p / "summary.json", in.runs);
      continue;
    }
    // A sweep directory or any directory of run directories: every child
    // with a summary.json is a run (sweep.json lists the same records),
    // except the ones csbench keeps beside a run (is_kept_aside).
    std::vector<fs::path> children;
    for (const auto& e : fs::directory_iterator(p))
      if (e.is_directory() && fs::exists(e.path() / "summary.json") &&
          !io::is_kept_aside(e.path()))
        children.push_back(e.path());
    std::sort(children.begin(), children.end());
    if (children.empty())
      throw std::invalid_argument(p.string() + ": no summary.json in it or in its subdirectories");
    for (const auto& c : children) add_summary(c / "summary.json", in.runs);
  }
  return in;
}

ComparisonTables build_comparison(const ComparisonInput& in) {
  ComparisonTables t;
  std::set<std::string> cases;
  for (const auto& r : in.runs) cases.insert(r.record.case_name);

  std::ostringstream md, csv, tex;
  csv << csv_row([] {
    std::vector<std::string> h = {"case"};
    h.insert(h.end(), kHeader.begin(), kHeader.end());
    return h;
  }());
  md << "# Cross-method comparison\n\n"
        "Generated by `csbench compare`. Energy error is |E(t) − E(0)| / E(0) of the full "
        "budget; point-steps/s = points × steps / wall time. Rows marked external are data "
        "from the seed paper, not runs of this suite.\n";

  for (const std::string& cs : cases) {
    std::set<std::string> methods;
    std::set<std::tuple<double, bool, int>> grid;
    std::vector<const io::ResultRecord*> recs;
    for (const auto& r : in.runs)
      if (r.record.case_name == cs) {
        methods.insert(r.record.method);
        grid.insert({r.record.velocity_m_s, r.record.cohesion, r.record.resolution});
        recs.push_back(&r.record);
      }
    // Rows: the union grid × every method; holes are "missing".
    std::vector<Row> rows;
    for (const auto& [v, coh, res] : grid)
      for (const auto& m : methods) {
        Row row{cs, m, v, coh, res, nullptr};
        for (const auto* r : recs)
          if (r->method == m && r->velocity_m_s == v && r->cohesion == coh && r->resolution == res)
            row.record = r;
        rows.push_back(row);
      }

    md << "\n## Case `" << cs << "`\n\n" << md_row(kHeader);
    std::string sep = "|";
    for (std::size_t i = 0; i < kHeader.size(); ++i) sep += "---|";
    md << sep << "\n";
    tex << "% Case " << cs << " (generated by csbench compare)\n"
        << "\\begin{tabular}{rlllllllllllllll}\n\\toprule\n" << tex_row(kHeader) << "\\midrule\n";
    for (const Row& row : rows) {
      std::vector<std::string> cells = {io::format("%g", row.velocity), row.method,
                                        row.cohesion ? "on" : "off", std::to_string(row.resolution),
                                        status_cell(row)};
      std::vector<std::string> c2 = {cs};
      c2.insert(c2.end(), cells.begin(), cells.end());
      const auto rounded = metric_cells(row, false), full = metric_cells(row, true);
      cells.insert(cells.end(), rounded.begin(), rounded.end());
      c2.insert(c2.end(), full.begin(), full.end());
      md << md_row(cells);
      tex << tex_row(cells);
      csv << csv_row(c2);
    }
    tex << "\\bottomrule\n\\end{tabular}\n\n";

    // Deposition windows per method and resolution (with cohesion), with the
    // external windows beside them.
    std::vector<io::ResultRecord> copies;
    for (const auto* r : recs) copies.push_back(*r);
    const std::vector<Transition> ts = find_transitions(copies);
    const std::vector<std::string> wh = {"source", "resolution", "cohesion",
                                         "critical velocity [m/s] [bracket]",
                                         "maximum velocity [m/s] [bracket]",
                                         "COR minimum at [m/s]"};
    md << "\n### Deposition window, `" << cs << "`\n\n" << md_row(wh) << "|---|---|---|---|---|---|\n";
    tex << "% Deposition window, case " << cs << "\n\\begin{tabular}{llllll}\n\\toprule\n"
        << tex_row(wh) << "\\midrule\n";
    std::set<std::tuple<std::string, bool, int>> series;
    for (const auto* r : recs) series.insert({r->method, r->cohesion, r->resolution});
    for (const auto& [m, coh, res] : series) {
      std::vector<Transition> mine;
      for (const auto& tr : ts)
        if (tr.series.method == m && tr.series.cohesion == coh && tr.series.resolution == res)
          mine.push_back(tr);
      std::vector<const io::ResultRecord*> srs;
      for (const auto* r : recs)
        if (r->method == m && r->cohesion == coh && r->resolution == res) srs.push_back(r);
      const double vmin = coh ? std::nan("") : cor_minimum_velocity(srs);  // rebound curves only
      const std::vector<std::string> cells = {m, std::to_string(res), coh ? "on" : "off",
                                              window_cell(mine, "critical"),
                                              window_cell(mine, "maximum"),
                                              std::isnan(vmin) ? "" : io::format("%g", vmin)};
      md << md_row(cells);
      tex << tex_row(cells);
    }
    // The external windows are the seed's aluminium-on-aluminium data.
    const bool seed_case = cs.rfind("al_on_al", 0) == 0;
    for (const ExternalWindow& e : {kSeedSph, kExperiment}) {
      if (!seed_case) break;
      const std::vector<std::string> cells = {e.source, "", "on", io::format("%.0f", e.critical),
                                              io::format("%.0f", e.maximum), e.remark};
      md << md_row(cells);
      tex << tex_row(cells);
    }
    tex << "\\bottomrule\n\\end{tabular}\n\n";

    // Agreement: per metric, the mean relative difference between each pair
    // of methods over the points where both succeeded.
    if (methods.size() >= 2) {
      md << "\n### Agreement between methods, `" << cs << "`\n\n"
         << "| metric | methods | points compared | mean relative difference |\n|---|---|---|---|\n";
      const std::vector<std::string> ms(methods.begin(), methods.end());
      struct Metric { const char* name; double (*get)(const io::ResultRecord&); };
      const Metric metrics[] = {
          {"COR", [](const io::ResultRecord& r) { return r.cor; }},
          {"flattening ratio", [](const io::ResultRecord& r) { return r.flattening_ratio; }},
          {"crater depth", [](const io::ResultRecord& r) { return r.crater_depth_m; }},
          {"max temperature", [](const io::ResultRecord& r) { return r.max_temperature_K; }},
          {"max eqps", [](const io::ResultRecord& r) { return r.max_eqps; }},
          {"contact time", [](const io::ResultRecord& r) { return r.contact_time_s; }}};
      for (const Metric& metric : metrics)
        for (std::size_t a = 0; a < ms.size(); ++a)
          for (std::size_t b = a + 1; b < ms.size(); ++b) {
            double sum = 0.0;
            int n = 0;
            for (const auto& [v, coh, res] : grid) {
              const io::ResultRecord *ra = nullptr, *rb = nullptr;
              for (const auto* r : recs)
                if (r->velocity_m_s == v && r->cohesion == coh && r->resolution == res && r->ok()) {
                  if (r->method == ms[a]) ra = r;
                  else if (r->method == ms[b]) rb = r;
                }
              if (!ra || !rb) continue;
              const double x = metric.get(*ra), y = metric.get(*rb);
              const double scale = std::max(std::abs(x), std::abs(y));
              sum += scale > 0.0 ? std::abs(x - y) / scale : 0.0;
              ++n;
            }
            md << "| " << metric.name << " | " << ms[a] << " vs " << ms[b] << " | " << n << " | "
               << (n ? io::format("%.1f %%", 100.0 * sum / n) : std::string("n/a")) << " |\n";
          }
      // Which method's window is closer to the seed and to experiment.
      md << "\nDistance of each window to the external ones, summed over both ends "
            "(critical and maximum velocity):\n\n"
            "| method | resolution | to seed SPH [m/s] | to experiment [m/s] |\n|---|---|---|---|\n";
      for (const auto& [m, coh, res] : series) {
        if (!coh) continue;
        double crit = std::nan(""), max = std::nan("");
        for (const auto& tr : ts)
          if (tr.series.method == m && tr.series.cohesion && tr.series.resolution == res) {
            if (tr.kind == "critical" && std::isnan(crit)) crit = tr.estimate();
            if (tr.kind == "maximum") max = tr.estimate();
          }
        auto dist = [&](const ExternalWindow& e) {
          return std::isnan(crit) || std::isnan(max)
                     ? std::string("no window")
                     : io::format("%.0f", std::abs(crit - e.critical) + std::abs(max - e.maximum));
        };
        md << "| " << m << " | " << res << " | " << dist(kSeedSph) << " | " << dist(kExperiment) << " |\n";
      }
    }
  }
  t.markdown = md.str();
  t.csv = csv.str();
  t.latex = tex.str();
  return t;
}

void write_comparison(const ComparisonTables& t, const fs::path& out_dir) {
  fs::create_directories(out_dir);
  auto write = [&](const char* name, const std::string& text) {
    io::write_text_atomically(out_dir / name, text);
  };
  write("comparison.md", t.markdown);
  write("comparison.csv", t.csv);
  write("comparison.tex", t.latex);
}

}  // namespace cs::bench
