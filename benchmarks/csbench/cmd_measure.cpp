// `csbench measure RUN_DIR CASE [--set ...]`: the deformation metrics of
// every frame a run wrote, and the record's validity verdict at each, as CSV
// on stdout.
//
// The result record holds the metrics at the run's end only. How they got
// there (the crater's peak depth and its elastic spring-back, the splat's
// spreading in time) is in the point frames (frames.h5). This reads each
// frame back into material points (cs/impact/material_point_frames.hpp) and
// measures it with the outcome layer's own function (measure_impact,
// cs/impact/impact_metrics.hpp), so a frame's numbers are the record's
// numbers had the run ended there. The validity columns
// (cs/impact/run_validity.hpp) take the first frame as the initial state:
// with frames written from t = 0 (output.frames > 1), lost top points are
// those of the first frame that a later one no longer holds. The deck (with the run's --set
// overrides) gives the particle's diameter and the geometry, which the
// frames do not carry.
//
// With --surface it prints instead the substrate's undeformed top surface at
// every frame (the points the crater depth reads, undeformed_top in
// cs/impact/impact_metrics.hpp): their initial and current x and their tops
// y + a, so that a crater's profile is read on the record's own points.
#include "commands.hpp"

#include "cs/deck/case_deck.hpp"
#include "cs/impact/impact_metrics.hpp"
#include "cs/impact/impact_run.hpp"
#include "cs/impact/material_point_frames.hpp"
#include "cs/impact/run_validity.hpp"
#include "cs/io/point_frames.hpp"
#include "cs/io/result_record.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cs::bench {
namespace {

/// The frames do not say their geometry, but they show it: an axisymmetric
/// run has x = r ≥ 0 everywhere, a plane-strain one the whole particle
/// about x = 0. A deck (or missing --set) of the other geometry would
/// measure every flattening wrong, so it is refused.
void check_geometry(const io::PointFrame& f, deck::Geometry geometry, const std::string& run_dir) {
  bool left = false;
  for (std::size_t i = 0; i < f.n && !left; ++i) left = f.position[3 * i] < 0.0;
  const bool axi = geometry == deck::Geometry::axisymmetric;
  if (axi == left)
    throw std::invalid_argument(run_dir + ": its frames are " + (left ? "plane strain" : "axisymmetric") +
                                " (" + (left ? "points at x < 0" : "no point at x < 0") +
                                "), the deck's case.geometry is not: give the deck and --set the run was made with");
}

/// The run's record names the deck it ran (its hash, --set included): a
/// deck of another diameter would halve every flattening, so any other deck
/// is refused. A run without a record (killed) cannot be checked: said so.
/// Returns the record's resolution (a sweep's, which no --set carries), or
/// the deck's without a record.
int check_deck_hash(const deck::Case& c, const std::string& run_dir) {
  namespace fs = std::filesystem;
  for (const char* name : {"summary.json", "summary_failed.json"}) {
    const fs::path file = fs::path(run_dir) / name;
    if (!fs::exists(file)) continue;
    const io::ResultRecord rec = io::read_result(file);
    const std::string& ran = rec.provenance.deck_sha256;
    if (ran != c.sha256)
      throw std::invalid_argument(run_dir + ": the run was made with another deck or --set (deck "
                                  "sha256 " + ran.substr(0, 12) + "..., this one " +
                                  c.sha256.substr(0, 12) + "...): give the deck and --set it was made with");
    return rec.resolution;
  }
  std::fprintf(stderr, "measure: %s has no summary.json; the deck cannot be checked against it\n",
               run_dir.c_str());
  return c.simulation.resolution;
}

}  // namespace

void add_measure_command(CLI::App& app) {
  struct Args {
    std::string run_dir, file;
    std::vector<std::string> overrides;
    bool surface = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "measure", "The outcome layer's deformation metrics at every frame of a run (CSV on stdout)");
  cmd->add_option("run_dir", args->run_dir, "a run directory (holds frames.h5)")->required();
  cmd->add_option("case", args->file, "the case deck the run was made with")->required();
  add_set_option(cmd, args->overrides);
  cmd->add_flag("--surface", args->surface,
                "print the undeformed top surface's points at every frame instead (time_s,x0_m,x_m,top_m)");
  cmd->callback([args] {
    namespace fs = std::filesystem;
    const deck::Case c = deck::load_case(args->file, args->overrides);
    // The run's own setup: its bodies, diameter and geometry, as the run measured them.
    const impact::RunSetup setup = impact::run_setup("", c, io::RunRequest{});
    const fs::path frames = fs::path(args->run_dir) / "frames.h5";
    if (!fs::exists(frames)) throw std::invalid_argument(args->run_dir + ": no frames.h5");
    const std::size_t n = io::count_point_frames(frames);
    double spacing = 0.0;
    std::vector<double> initial_top;
    for (std::size_t k = 0; k < n; ++k) {
      const io::PointFrame f = io::read_point_frame(frames, k);
      const impact::MaterialPoints points = impact::material_points_of(f);
      if (k == 0) {
        check_geometry(f, setup.geometry, args->run_dir);  // the more telling reason, first
        spacing = setup.diameter / check_deck_hash(c, args->run_dir);
        initial_top = impact::top_initial_positions(points, setup.substrate_body, setup.diameter);
        if (args->surface)
          std::printf("time_s,x0_m,x_m,top_m\n");
        else
          std::printf("time_s,flattening_ratio,foot_radius_m,final_length_m,crater_depth_m,"
                      "penetration_depth_m,max_temperature_K,max_eqps,splat_points,detached_points,"
                      "interpenetration_m,tangled_points,lost_top_points\n");
      }
      const auto t = f.attributes.find("time");
      if (t == f.attributes.end()) throw std::runtime_error(frames.string() + ": a frame without a time");
      if (args->surface) {
        for (std::size_t i : impact::undeformed_top(points, setup.substrate_body, setup.diameter))
          std::printf("%.9g,%.12g,%.12g,%.12g\n", t->second, points.x0[i], points.x[i],
                      points.y[i] + points.half_size[i]);
        continue;
      }
      const impact::ImpactMetrics m = impact::measure_impact(
          points, setup.particle_body, setup.substrate_body, setup.diameter, setup.geometry);
      const impact::ValidityInputs in{setup.particle_body, setup.substrate_body, setup.diameter,
                                      spacing, setup.geometry, 0.0, 0.0, 0.0, m.foot_radius};
      const io::Validity v = impact::assess_validity(points, in, initial_top);
      std::printf("%.9g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%zu,%zu,%.12g,%lld,%lld\n",
                  t->second, m.flattening_ratio, m.foot_radius, m.final_length, m.crater_depth,
                  m.penetration_depth, m.max_temperature, m.max_eqps, m.splat_points,
                  m.detached_points, v.interpenetration_m, v.tangled_points, v.lost_top_points);
    }
  });
}

}  // namespace cs::bench
