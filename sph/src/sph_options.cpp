#include "cs/sph/sph_options.hpp"

#include "cs/deck/deck_reader.hpp"

namespace cs::sph {

const char* to_string(DensityMode m) {
  return m == DensityMode::continuity ? "continuity" : "summation";
}

SphOptions parse_sph_options(const deck::Case& c) {
  SphOptions o;
  o.absorbing = c.substrate.absorbing;  // one layer for both methods, from [substrate]
  if (!c.sph) return o;
  using deck::Dimension;
  deck::DeckReader r(*c.sph, c.file, "sph");
  const auto number = [&](const char* key, double fallback) {
    return r.quantity_or(key, Dimension::dimensionless, fallback);
  };

  o.h_over_dx = number("h_over_dx", o.h_over_dx);
  r.require("h_over_dx", o.h_over_dx >= 1.0 && o.h_over_dx <= 2.0,
            "must lie in [1, 2] (fewer neighbours than a lattice needs, or a wasteful support)");
  o.neighbor_skin = number("neighbor_skin", o.neighbor_skin);
  r.require("neighbor_skin", o.neighbor_skin >= 0.0 && o.neighbor_skin <= 2.0,
            "must lie in [0, 2] particle spacings");

  o.cfl = number("cfl", o.cfl);
  r.require("cfl", o.cfl > 0.0 && o.cfl <= 1.0, "must lie in (0, 1] (0.3 or less is stable)");
  o.fixed_time_step = r.quantity_or("fixed_time_step", Dimension::time, o.fixed_time_step);
  r.require("fixed_time_step", o.fixed_time_step >= 0.0, "must be >= 0 (0: CFL time step)");
  o.min_dt_ratio = number("min_dt_ratio", o.min_dt_ratio);
  r.require("min_dt_ratio", o.min_dt_ratio > 0.0 && o.min_dt_ratio < 1.0, "must lie in (0, 1)");

  o.artificial_viscosity = r.boolean_or("artificial_viscosity", o.artificial_viscosity);
  o.av_alpha = number("av_alpha", o.av_alpha);
  r.require("av_alpha", o.av_alpha >= 0.0, "must be >= 0");
  o.av_beta = number("av_beta", o.av_beta);
  r.require("av_beta", o.av_beta >= 0.0, "must be >= 0");
  o.av_eta = number("av_eta", o.av_eta);
  r.require("av_eta", o.av_eta > 0.0 && o.av_eta < 1.0, "must lie in (0, 1)");

  o.av_balsara = r.boolean_or("av_balsara", o.av_balsara);
  o.artificial_stress = r.boolean_or("artificial_stress", o.artificial_stress);
  o.as_epsilon = number("as_epsilon", o.as_epsilon);
  r.require("as_epsilon", o.as_epsilon >= 0.0 && o.as_epsilon <= 1.0, "must lie in [0, 1]");
  o.as_exponent = number("as_exponent", o.as_exponent);
  r.require("as_exponent", o.as_exponent >= 1.0 && o.as_exponent <= 10.0, "must lie in [1, 10]");

  o.ring_disc = r.choice_or("disc_lattice", {"rings", "square"}, "rings") == "rings";
  o.kernel_correction = r.boolean_or("kernel_correction", o.kernel_correction);
  o.density = r.choice_or("density", {"continuity", "summation"}, "continuity") == "summation"
                  ? DensityMode::summation
                  : DensityMode::continuity;
  o.xsph_epsilon = number("xsph_epsilon", o.xsph_epsilon);
  r.require("xsph_epsilon", o.xsph_epsilon >= 0.0 && o.xsph_epsilon <= 1.0, "must lie in [0, 1]");

  o.conduction_tensor_correction =
      r.choice_or("conduction_laplacian", {"brookshaw", "tensor_corrected"}, "brookshaw") ==
      "tensor_corrected";

  o.contact_stiffness = number("contact_stiffness", o.contact_stiffness);
  r.require("contact_stiffness", o.contact_stiffness > 0.0 && o.contact_stiffness <= 20.0,
            "must lie in (0, 20] (times the bulk modulus; stiffer needs a smaller time step)");
  o.contact_distance = number("contact_distance", o.contact_distance);
  r.require("contact_distance", o.contact_distance >= 0.5 && o.contact_distance <= 1.5,
            "must lie in [0.5, 1.5] particle spacings");

  o.segment_contact = r.boolean_or("segment_contact", o.segment_contact);
  r.require("segment_contact", !(o.segment_contact && c.substrate.rigid),
            "a rigid substrate is a plane wall already; it has no particle surface to segment");

  o.one_to_one_bonds =
      r.choice_or("bond_matching", {"particle", "one_to_one"}, "particle") == "one_to_one";
  o.tributary_bond_area =
      r.choice_or("bond_area", {"lattice", "tributary"}, "tributary") == "tributary";

  o.fixed_layers = r.integer_or("fixed_layers", o.fixed_layers);
  r.require("fixed_layers", o.fixed_layers >= 1 && o.fixed_layers <= 10, "must lie in [1, 10]");
  // The absorbing layer is the same for both methods now (cs/impact/absorbing_layer.hpp).
  for (const char* moved : {"absorbing_width", "absorbing_strength"})
    r.require(moved, !r.has(moved), std::string("moved to [substrate] ") + moved);

  // The end rule is the same for both methods now (cs/impact/end_rule.hpp).
  for (const char* moved : {"settle_time", "stop_when_separated"})
    r.require(moved, !r.has(moved), "moved to [simulation] settle_time (0: run to end_time)");

  // Research options: what no measurement has made a default yet.
  if (const auto experimental = r.table("experimental")) {
    o.av_limiter = experimental->boolean_or("av_limiter", o.av_limiter);
    experimental->finish();
  }
  r.finish();
  return o;
}

std::vector<std::string> research_options(const deck::Case& c) {
  std::vector<std::string> set;
  if (!c.sph) return set;
  if (const toml::table* t = (*c.sph)["experimental"].as_table())
    for (const auto& [key, value] : *t) set.push_back("sph.experimental." + std::string(key.str()));
  return set;
}

}  // namespace cs::sph
