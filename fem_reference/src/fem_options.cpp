// Strict parsing of the [fem] section (see fem_options.hpp for the keys).
#include "cs/fem/fem_options.hpp"

#include "cs/deck/deck_reader.hpp"

namespace cs::fem {

namespace {

/// The research options, which live under [fem.experimental].
const char* const kResearchKeys[] = {"two_pass",         "conservative_penalty",   "vertex_contact",
                                     "erosion_jacobian_ratio", "erosion_dt_ratio", "erosion_eqps",
                                     "rezone",           "rezone_interval",        "rezone_quality",
                                     "remesh",           "remesh_quality",         "remesh_dt_ratio",
                                     "remesh_interval",  "remesh_restore_kinetic"};

void parse_research(const deck::DeckReader& r, FemOptions& o) {
  using deck::Dimension;
  o.two_pass = r.boolean_or("two_pass", o.two_pass);
  o.conservative_penalty = r.boolean_or("conservative_penalty", o.conservative_penalty);
  o.vertex_contact = r.boolean_or("vertex_contact", o.vertex_contact);
  o.erosion_jacobian_ratio =
      r.quantity_or("erosion_jacobian_ratio", Dimension::dimensionless, o.erosion_jacobian_ratio);
  r.require("erosion_jacobian_ratio", o.erosion_jacobian_ratio >= 0.0 && o.erosion_jacobian_ratio < 1.0,
            "a ratio of Jacobians must lie in [0, 1)");
  o.erosion_dt_ratio = r.quantity_or("erosion_dt_ratio", Dimension::dimensionless, o.erosion_dt_ratio);
  r.require("erosion_dt_ratio", o.erosion_dt_ratio >= 0.0 && o.erosion_dt_ratio < 1.0,
            "a ratio of time steps must lie in [0, 1)");
  o.erosion_eqps = r.quantity_or("erosion_eqps", Dimension::dimensionless, o.erosion_eqps);
  r.require("erosion_eqps", o.erosion_eqps >= 0.0, "a plastic strain cannot be negative");
  o.rezone = r.boolean_or("rezone", o.rezone);
  o.rezone_interval = r.integer_or("rezone_interval", o.rezone_interval);
  r.require("rezone_interval", o.rezone_interval >= 1, "must be at least 1 step");
  o.rezone_quality = r.quantity_or("rezone_quality", Dimension::dimensionless, o.rezone_quality);
  r.require("rezone_quality", o.rezone_quality > 0.0 && o.rezone_quality <= 1.0,
            "a shape quality must lie in (0, 1]");
  o.remesh = r.boolean_or("remesh", o.remesh);
  o.remesh_quality = r.quantity_or("remesh_quality", Dimension::dimensionless, o.remesh_quality);
  r.require("remesh_quality", o.remesh_quality > 0.0 && o.remesh_quality < 1.0,
            "a shape quality must lie in (0, 1)");
  o.remesh_dt_ratio = r.quantity_or("remesh_dt_ratio", Dimension::dimensionless, o.remesh_dt_ratio);
  r.require("remesh_dt_ratio", o.remesh_dt_ratio >= 0.0 && o.remesh_dt_ratio < 1.0,
            "a ratio of time steps must lie in [0, 1)");
  o.remesh_interval = r.integer_or("remesh_interval", o.remesh_interval);
  r.require("remesh_interval", o.remesh_interval >= 1, "must be at least 1 step");
  o.remesh_restore_kinetic = r.boolean_or("remesh_restore_kinetic", o.remesh_restore_kinetic);
  r.finish();
}

}  // namespace

FemOptions parse_fem_options(const deck::Case& c) {
  FemOptions o;
  const double D = c.particle.diameter;
  o.fine_zone_half_width = 0.8 * D;
  o.fine_zone_depth = 0.5 * D;
  if (!c.fem) return o;

  using deck::Dimension;
  deck::DeckReader r(*c.fem, c.file, "fem");
  o.cfl = r.quantity_or("cfl", Dimension::dimensionless, o.cfl);
  r.require("cfl", o.cfl > 0.0 && o.cfl <= 0.8,
            "the Courant number must lie in (0, 0.8] for the explicit step to be stable");
  o.q_quadratic = r.quantity_or("q_quadratic", Dimension::dimensionless, o.q_quadratic);
  r.require("q_quadratic", o.q_quadratic >= 0.0, "a viscosity coefficient cannot be negative");
  o.q_linear = r.quantity_or("q_linear", Dimension::dimensionless, o.q_linear);
  r.require("q_linear", o.q_linear >= 0.0, "a viscosity coefficient cannot be negative");
  o.contact_penalty = r.quantity_or("contact_penalty", Dimension::dimensionless, o.contact_penalty);
  r.require("contact_penalty", o.contact_penalty > 0.0 && o.contact_penalty <= 10.0,
            "the penalty factor must lie in (0, 10]; larger values destabilise the explicit step");
  o.erosion = r.boolean_or("erosion", o.erosion);
  o.fine_zone_half_width =
      r.quantity_or("fine_zone_half_width", Dimension::length, o.fine_zone_half_width);
  r.require("fine_zone_half_width", o.fine_zone_half_width > 0.0, "must be positive");
  o.fine_zone_depth = r.quantity_or("fine_zone_depth", Dimension::length, o.fine_zone_depth);
  r.require("fine_zone_depth", o.fine_zone_depth > 0.0, "must be positive");
  o.grading = r.quantity_or("grading", Dimension::dimensionless, o.grading);
  r.require("grading", o.grading >= 1.0 && o.grading <= 2.0,
            "the growth ratio of neighbouring elements must lie in [1, 2]");
  o.max_step_retries = r.integer_or("max_step_retries", o.max_step_retries);
  r.require("max_step_retries", o.max_step_retries >= 0 && o.max_step_retries <= 20,
            "must lie in [0, 20]");
  for (const char* key : kResearchKeys)
    r.require(key, !r.has(key), std::string("a research option: it moved to [fem.experimental] ") + key);
  if (const auto experimental = r.table("experimental")) parse_research(*experimental, o);
  // The end rule is the same for both methods now (cs/impact/end_rule.hpp).
  r.require("settle_time", !r.has("settle_time"), "moved to [simulation] settle_time");
  r.finish();
  return o;
}

std::vector<std::string> research_options(const deck::Case& c) {
  std::vector<std::string> set;
  if (!c.fem) return set;
  if (const toml::table* t = (*c.fem)["experimental"].as_table())
    for (const char* key : kResearchKeys)
      if (t->contains(key)) set.push_back(std::string("fem.experimental.") + key);
  return set;
}

}  // namespace cs::fem
