// Loading and validating case decks (see case_deck.hpp for the schema and
// benchmarks/cases/al_on_al_seed.toml for a commented example).
#include "cs/deck/case_deck.hpp"

#include "cs/deck/deck_reader.hpp"
#include "cs/io/sha256.hpp"
#include "cs/mat/hugoniot.hpp"
#include "cs/mat/material_library.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace cs::deck {
namespace {

/// A material key: must name one of the deck's [materials] or a library entry.
std::string read_material(const DeckReader& r, const Case& c) {
  const std::string name = r.string("material");
  if (!deck_material(c, name) && !mat::has_material(name)) {
    std::string known;
    for (const auto& m : c.materials) known += (known.empty() ? "" : ", ") + m.name;
    for (const auto& n : mat::material_names()) known += (known.empty() ? "" : ", ") + n;
    r.require("material", false, "unknown material '" + name + "' (known: " + known + ")");
  }
  return name;
}

void read_temperature(const DeckReader& r, const Case& c, const std::string& material, double& T) {
  T = r.quantity_or("temperature", Dimension::temperature, 300.0);
  const auto& m = case_material(c, material);
  r.require("temperature", T > 0.0, "temperature must be > 0 K");
  r.require("temperature", T < m.T_melt,
            "initial temperature must be below the melting temperature of " + material + " (" +
                std::to_string(static_cast<long>(std::lround(m.T_melt))) + " K)");
}

/// The reader of a required top-level section.
DeckReader section(const DeckReader& root, const std::string& name) {
  auto t = root.table(name);
  if (!t) root.require(name, false, "missing required section [" + name + "]");
  return *t;
}

/// Applies one "section.key=value" override to the parsed deck.
void apply_override(toml::table& root, const std::string& assignment,
                    const std::filesystem::path& file) {
  const auto eq = assignment.find('=');
  const std::string path = assignment.substr(0, eq);
  if (eq == std::string::npos || path.empty())
    throw DeckError(file, "--set " + assignment, "expected section.key=value");
  std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed.insert_or_assign("v", value);  // a bare word or "10 MPa": a string
  }
  toml::table* t = &root;
  std::size_t start = 0;
  for (std::size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1) {
    const std::string part = path.substr(start, dot - start);
    if (!t->contains(part)) t->insert(part, toml::table{});
    toml::node& n = *t->get(part);
    t = n.as_table();
    // Where the deck defines it as something else, the line says where.
    if (!t)
      throw DeckError(file, n.source(), path.substr(0, dot),
                      std::string("is ") + (n.is_array() ? "an array" : "a value") +
                          " here, not a section: --set " + path + " cannot go into it");
  }
  t->insert_or_assign(path.substr(start), *parsed.get("v"));
}

/// A case name becomes a directory name (runs/<case>/...): no separators,
/// no "..", nothing hidden, a length any file system takes.
bool is_plain_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name.front() == '.') return false;
  for (char ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-'))
      return false;
  return true;
}

bool has_duplicate(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

}  // namespace

DeckError error_at(const Case& c, const std::string& dotted, const std::string& message) {
  const toml::node* n = c.toml ? c.toml->at_path(dotted).node() : nullptr;
  if (n) return DeckError(c.file, n->source(), dotted, message);
  return DeckError(c.file, dotted, message);
}

std::string beyond_eos_fits(const Case& c, double v) {
  const double v_max = max_impact_velocity(c);
  if (v <= v_max) return {};
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%.4g m/s is beyond the materials' Mie-Gruneisen fits (at most %.0f m/s, which "
                "shocks to rho/rho0 = 1.5)",
                v, v_max);
  return buf;
}

double max_impact_velocity(const Case& c) {
  return std::min(mat::max_symmetric_impact_velocity(case_material(c, c.particle.material)),
                  mat::max_symmetric_impact_velocity(case_material(c, c.substrate.material)));
}

const char* to_string(Geometry g) {
  return g == Geometry::plane_strain ? "plane_strain" : "axisymmetric";
}

const char* to_string(ParticleShape s) { return s == ParticleShape::disc ? "disc" : "rectangle"; }

Case parse_case(std::string_view text, const std::filesystem::path& file,
                const std::vector<std::string>& overrides) {
  auto parsed = std::make_shared<toml::table>();
  try {
    *parsed = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw DeckError(file, e.source(), "(syntax)", std::string(e.description()));
  }
  toml::table& root_table = *parsed;
  std::string hashed(text);
  for (const auto& o : overrides) {
    apply_override(root_table, o, file);
    hashed += "\n# --set " + o;
  }
  const DeckReader root(root_table, file, "");
  Case c;
  c.file = file;
  c.overrides = overrides;
  c.sha256 = io::sha256_hex(hashed);
  c.toml = parsed;

  {
    const DeckReader r = section(root, "case");
    c.name = r.string("name");
    r.require("name", is_plain_name(c.name),
              "'" + c.name + "' cannot name a run directory: use 1-64 letters, digits, '.', "
              "'_' or '-', not starting with '.'");
    c.description = r.string_or("description", "");
    const std::string g = r.choice_or("geometry", {"plane_strain", "axisymmetric"}, "plane_strain");
    c.geometry = g == "plane_strain" ? Geometry::plane_strain : Geometry::axisymmetric;
    r.finish();
  }
  c.materials = read_deck_materials(root);  // before [particle] and [substrate] name them
  {
    const DeckReader r = section(root, "particle");
    c.particle.material = read_material(r, c);
    const std::string shape = r.choice_or("shape", {"disc", "rectangle"}, "disc");
    if (shape == "disc") {
      c.particle.diameter = r.quantity("diameter", Dimension::length);
      r.require("diameter", c.particle.diameter > 0.0, "diameter must be > 0");
      r.require("width", !r.has("width"), "a disc takes a diameter, not a width");
      r.require("height", !r.has("height"), "a disc takes a diameter, not a height");
    } else {
      // A bar: `resolution` counts points across its width.
      c.particle.shape = ParticleShape::rectangle;
      r.require("diameter", !r.has("diameter"), "a rectangle takes width and height, not a diameter");
      c.particle.diameter = r.quantity("width", Dimension::length);
      r.require("width", c.particle.diameter > 0.0, "width must be > 0");
      c.particle.height = r.quantity("height", Dimension::length);
      r.require("height", c.particle.height > 0.0, "height must be > 0");
    }
    read_temperature(r, c, c.particle.material, c.particle.temperature);
    r.finish();
  }
  {
    const DeckReader r = section(root, "substrate");
    c.substrate.material = read_material(r, c);
    const double D = c.particle.diameter;
    c.substrate.width = r.quantity_or("width", Dimension::length, 7.0 * D);
    c.substrate.depth = r.quantity_or("depth", Dimension::length, 7.0 * D);
    r.require("width", c.substrate.width > D, "substrate width must exceed the particle's diameter (a bar: its width)");
    r.require("depth", c.substrate.depth > 0.0, "substrate depth must be > 0");
    read_temperature(r, c, c.substrate.material, c.substrate.temperature);
    c.substrate.fix_base = r.boolean_or("fix_base", true);
    c.substrate.fix_sides = r.boolean_or("fix_sides", false);
    c.substrate.rigid = r.boolean_or("rigid", false);
    c.substrate.absorbing.width = r.quantity_or("absorbing_width", Dimension::length,
                                                impact::kAbsorbingWidthInDiameters * D);
    r.require("absorbing_width", c.substrate.absorbing.width >= 0.0, "must be >= 0 (0: reflecting)");
    c.substrate.absorbing.strength =
        r.quantity_or("absorbing_strength", Dimension::dimensionless, c.substrate.absorbing.strength);
    r.require("absorbing_strength", c.substrate.absorbing.strength >= 0.0, "must be >= 0");
    r.finish();
  }
  {
    const DeckReader r = section(root, "impact");
    c.impact.velocity = r.quantity("velocity", Dimension::velocity);
    r.require("velocity", c.impact.velocity > 0.0, "impact velocity must be > 0");
    const std::string too_fast = beyond_eos_fits(c, c.impact.velocity);
    r.require("velocity", too_fast.empty(), too_fast);
    c.impact.velocities = r.quantity_list_or("velocities", Dimension::velocity, {c.impact.velocity});
    r.require("velocities", !c.impact.velocities.empty(), "lists no velocity");
    for (double v : c.impact.velocities) {
      r.require("velocities", v > 0.0, "every sweep velocity must be > 0");
      const std::string why = beyond_eos_fits(c, v);
      r.require("velocities", why.empty(), why);
    }
    r.require("velocities", !has_duplicate(c.impact.velocities),
              "a velocity is listed twice");
    c.impact.gap = r.quantity_or("gap", Dimension::length, 0.01 * c.particle.diameter);
    r.require("gap", c.impact.gap >= 0.0, "gap must be >= 0");
    r.finish();
  }
  if (auto r = root.table("cohesion")) {
    c.cohesion.enabled = r->boolean_or("enabled", false);
    const std::string law = r->choice_or("law", {"dugdale", "bilinear", "exponential"}, "dugdale");
    c.cohesion.law = *mat::cohesive_shape_from(law);
    c.cohesion.traction = r->quantity("traction", Dimension::stress);
    r->require("traction", c.cohesion.traction >= 0.0, "cohesive traction must be >= 0");
    c.cohesion.shear_weight = r->quantity_or("shear_weight", Dimension::dimensionless, 0.0);
    r->require("shear_weight", c.cohesion.shear_weight >= 0.0, "shear_weight (beta) must be >= 0");
    // δc, or Gc from which the shape gives δc: one of the two.
    const bool by_opening = r->has("critical_opening"), by_energy = r->has("fracture_energy");
    r->require(by_energy ? "fracture_energy" : "critical_opening", by_opening != by_energy,
               by_energy ? "give critical_opening or fracture_energy, not both"
                         : "missing: give critical_opening or fracture_energy");
    if (by_opening) {
      c.cohesion.critical_opening = r->quantity("critical_opening", Dimension::length);
      r->require("critical_opening", c.cohesion.critical_opening > 0.0,
                 "critical opening (delta_c) must be > 0");
    } else {
      const double gc = r->quantity("fracture_energy", Dimension::energy_per_area);
      r->require("fracture_energy", gc > 0.0, "fracture energy must be > 0");
      r->require("traction", c.cohesion.traction > 0.0,
                 "cohesive traction must be > 0 with a fracture energy");
      c.cohesion.critical_opening =
          mat::CohesiveLaw::from_fracture_energy(c.cohesion.law, c.cohesion.traction, gc)
              .critical_opening();
    }
    r->finish();
  }
  {
    const DeckReader r = section(root, "simulation");
    c.simulation.end_time = r.quantity("end_time", Dimension::time);
    r.require("end_time", c.simulation.end_time > 0.0, "end time must be > 0");
    c.simulation.max_end_time =
        r.quantity_or("max_end_time", Dimension::time, 2.0 * c.simulation.end_time);
    r.require("max_end_time", c.simulation.max_end_time >= c.simulation.end_time,
              "max_end_time must be >= end_time");
    c.simulation.settle_time =
        r.quantity_or("settle_time", Dimension::time, c.simulation.settle_time);
    r.require("settle_time", c.simulation.settle_time >= 0.0, "settle_time must be >= 0");
    c.simulation.resolution = r.integer("resolution");
    r.require("resolution", c.simulation.resolution >= 4,
              "resolution (points across the diameter) must be >= 4");
    c.simulation.plasticity = r.boolean_or("plasticity", true);
    c.simulation.damage_degradation = r.boolean_or("damage_degradation", false);
    c.simulation.taylor_quinney = r.quantity_or("taylor_quinney", Dimension::dimensionless, 0.9);
    r.require("taylor_quinney",
              c.simulation.taylor_quinney >= 0.0 && c.simulation.taylor_quinney <= 1.0,
              "Taylor-Quinney coefficient must lie in [0, 1]");
    c.simulation.heat_conduction = r.boolean_or("heat_conduction", false);
    r.finish();
  }
  if (auto r = root.table("output")) {
    c.output.frames = r->integer_or("frames", 0);
    r->require("frames", c.output.frames >= 0, "frames must be >= 0");
    c.output.series_every = r->integer_or("series_every", 0);
    r->require("series_every", c.output.series_every >= 0, "series_every must be >= 0");
    r->finish();
  }
  // Views into the shared deck, not copies: a copy would lose the lines.
  if (root.table("sph")) c.sph = std::shared_ptr<const toml::table>(parsed, root_table["sph"].as_table());
  if (root.table("fem")) c.fem = std::shared_ptr<const toml::table>(parsed, root_table["fem"].as_table());
  root.finish();
  return c;
}

Case load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  // A deck is a regular file of bounded size: /dev/zero would be read until
  // memory runs out, a FIFO would block forever.
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw DeckError(file, "(file)", "cannot open the deck (no such file)");
  if (!std::filesystem::is_regular_file(status))
    throw DeckError(file, "(file)", "the deck is not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxDeckBytes)
    throw DeckError(file, "(file)", "the deck is larger than " + std::to_string(kMaxDeckBytes >> 20) +
                                        " MiB (not a case deck?)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DeckError(file, "(file)", "cannot open the deck");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parse_case(text, file, overrides);
}

namespace {
mat::MaterialParams with_deck_options(mat::MaterialParams m, const Case& c) {
  // A material that declares no heating (Taylor-bar copper) keeps β = 0.
  if (m.taylor_quinney > 0.0) m.taylor_quinney = c.simulation.taylor_quinney;
  // An adiabatic run records the conductivity it used: none.
  if (!c.simulation.heat_conduction) m.thermal_conductivity = 0.0;
  return m;
}
}  // namespace

mat::ModelOptions model_options(const Case& c) {
  mat::ModelOptions m;
  m.plasticity = c.simulation.plasticity;
  m.damage_mode =
      c.simulation.damage_degradation ? mat::DamageMode::degrade : mat::DamageMode::indicator;
  m.heat_conduction = c.simulation.heat_conduction;
  return m;
}

mat::MaterialParams particle_material(const Case& c) {
  return with_deck_options(case_material(c, c.particle.material), c);
}

mat::MaterialParams substrate_material(const Case& c) {
  return with_deck_options(case_material(c, c.substrate.material), c);
}

}  // namespace cs::deck
