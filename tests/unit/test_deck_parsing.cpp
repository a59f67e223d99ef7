// Case decks: the seed deck loads with the seed's values, and each kind of bad
// deck fails with a one-line "file:line:col: key: message" error.
#include "cs/deck/case_deck.hpp"
#include "cs/deck/deck_reader.hpp"
#include "cs/mat/hugoniot.hpp"
#include "cs/mat/material_library.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace cs::deck;

namespace {

const std::string kSeedDeck = std::string(CS_SOURCE_DIR) + "/benchmarks/cases/al_on_al_seed.toml";

std::string seed_text() {
  std::ifstream in(kSeedDeck);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The seed deck with the first line starting with `prefix` replaced.
std::string replace_line(const std::string& prefix, const std::string& replacement) {
  std::istringstream in(seed_text());
  std::ostringstream out;
  bool done = false;
  for (std::string line; std::getline(in, line);) {
    if (!done && line.rfind(prefix, 0) == 0) {
      out << replacement << '\n';
      done = true;
    } else {
      out << line << '\n';
    }
  }
  EXPECT_TRUE(done) << "no line starts with " << prefix;
  return out.str();
}

/// Line number (1-based) of the first line starting with `prefix` in the seed deck.
int seed_line_of(const std::string& prefix) {
  std::istringstream in(seed_text());
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.rfind(prefix, 0) == 0) return n;
  }
  return -1;
}

/// Parses `text` and returns the error message (empty when it parsed).
std::string error_of(const std::string& text) {
  try {
    parse_case(text, "bad.toml");
  } catch (const DeckError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DeckParsing, SeedDeckLoads) {
  const Case c = load_case(kSeedDeck);
  EXPECT_EQ(c.name, "al_on_al_seed");
  EXPECT_EQ(c.geometry, Geometry::plane_strain);
  EXPECT_EQ(c.particle.material, "aluminium-seed");
  EXPECT_DOUBLE_EQ(c.particle.diameter, 25e-6);
  EXPECT_DOUBLE_EQ(c.particle.temperature, 300.0);
  EXPECT_DOUBLE_EQ(c.substrate.width, 175e-6);
  EXPECT_DOUBLE_EQ(c.substrate.depth, 175e-6);
  EXPECT_TRUE(c.substrate.fix_base);
  EXPECT_DOUBLE_EQ(c.impact.velocity, 780.0);
  ASSERT_EQ(c.impact.velocities.size(), 11u);
  EXPECT_DOUBLE_EQ(c.impact.velocities.front(), 500.0);
  EXPECT_DOUBLE_EQ(c.impact.velocities.back(), 1000.0);
  EXPECT_FALSE(c.cohesion.enabled);
  EXPECT_DOUBLE_EQ(c.cohesion.critical_opening, 0.2e-6);
  EXPECT_DOUBLE_EQ(c.cohesion.traction, 6.1e6);
  EXPECT_DOUBLE_EQ(c.simulation.end_time, 150e-9);
  EXPECT_EQ(c.simulation.resolution, 20);
  EXPECT_EQ(c.sha256.size(), 64u);
  EXPECT_DOUBLE_EQ(particle_material(c).taylor_quinney, 0.9);
}

TEST(DeckParsing, PlainSiNumbersEqualUnitStrings) {
  const Case a = parse_case(replace_line("diameter", "diameter = 2.5e-5"), "a.toml");
  EXPECT_DOUBLE_EQ(a.particle.diameter, 25e-6);
}

TEST(DeckParsing, UnknownKeyNamesFileLineAndKey) {
  const std::string msg = error_of(replace_line("diameter", "diametre = \"25 um\""));
  const int line = seed_line_of("diameter");
  EXPECT_NE(msg.find("bad.toml:" + std::to_string(line) + ":1: particle.diametre: unknown key"),
            std::string::npos)
      << msg;
}

TEST(DeckParsing, UnknownSectionIsAnError) {
  const std::string msg = error_of(seed_text() + "\n[partcle]\nmaterial = \"x\"\n");
  EXPECT_NE(msg.find("partcle: unknown section [partcle]"), std::string::npos) << msg;
}

TEST(DeckParsing, WrongTypeNamesKey) {
  const std::string msg = error_of(replace_line("resolution", "resolution = \"twenty\""));
  EXPECT_NE(msg.find("bad.toml:" + std::to_string(seed_line_of("resolution")) +
                     ":14: simulation.resolution: expected an integer"),
            std::string::npos)
      << msg;
  const std::string msg2 = error_of(replace_line("fix_base", "fix_base = 1"));
  EXPECT_NE(msg2.find("substrate.fix_base: expected true or false"), std::string::npos) << msg2;
}

TEST(DeckParsing, MissingRequiredValueNamesKey) {
  const std::string msg = error_of(replace_line("end_time", "# no end time"));
  EXPECT_NE(msg.find("simulation.end_time: missing required value"), std::string::npos) << msg;
  EXPECT_TRUE(std::regex_search(msg, std::regex("^bad\\.toml:[0-9]+:[0-9]+: "))) << msg;
}

TEST(DeckParsing, NegativeDiameterIsImpossible) {
  const std::string msg = error_of(replace_line("diameter", "diameter = \"-25 um\""));
  EXPECT_NE(msg.find("bad.toml:" + std::to_string(seed_line_of("diameter")) +
                     ":12: particle.diameter: diameter must be > 0"),
            std::string::npos)
      << msg;
}

TEST(DeckParsing, InitialTemperatureAtOrAboveMeltingIsImpossible) {
  const std::string msg = error_of(replace_line("temperature", "temperature = \"916 K\""));
  EXPECT_NE(msg.find("particle.temperature: initial temperature must be below the melting"),
            std::string::npos)
      << msg;
}

TEST(DeckParsing, NonPositiveCriticalOpeningIsImpossible) {
  const std::string msg = error_of(replace_line("critical_opening", "critical_opening = 0.0"));
  EXPECT_NE(msg.find("cohesion.critical_opening: critical opening (delta_c) must be > 0"),
            std::string::npos)
      << msg;
}

// The seed deck's law is the seed's: Dugdale–Barenblatt, shear-free. A
// fracture energy gives δc by each shape's Gc(σc, δc) (cohesive_law.hpp):
// 1.22 J/m² at 6.1 MPa is δc = 0.2 µm (dugdale), 0.4 µm (bilinear),
// 0.2/e µm (exponential).
TEST(DeckParsing, CohesiveLawByNameAndByFractureEnergy) {
  const Case seed = parse_case(seed_text(), "seed.toml");
  EXPECT_EQ(seed.cohesion.law, cs::mat::CohesiveShape::dugdale);
  EXPECT_EQ(seed.cohesion.shear_weight, 0.0);
  const struct {
    const char* law;
    double critical_opening;
  } cases[] = {{"dugdale", 0.2e-6}, {"bilinear", 0.4e-6}, {"exponential", 0.2e-6 / std::exp(1.0)}};
  for (const auto& k : cases) {
    std::string deck = seed_text();
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"law = \"dugdale\"", std::string("law = \"") + k.law + "\""},
          {"critical_opening = \"0.2 um\"", "fracture_energy = \"1.22 J/m^2\""},
          {"shear_weight = 0.0", "shear_weight = 0.7"}}) {
      ASSERT_NE(deck.find(from), std::string::npos) << from;
      deck.replace(deck.find(from), from.size(), to);
    }
    const Case c = parse_case(deck, "g.toml");
    EXPECT_EQ(cs::mat::to_string(c.cohesion.law), std::string(k.law));
    EXPECT_NEAR(c.cohesion.critical_opening, k.critical_opening, 1e-9 * k.critical_opening) << k.law;
    EXPECT_NEAR(c.cohesion.cohesive_law().fracture_energy(), 1.22, 1e-12) << k.law;
    EXPECT_EQ(c.cohesion.shear_weight, 0.7);
  }
}

TEST(DeckParsing, WrongUnitNamesTheAcceptedOnes) {
  const std::string msg = error_of(replace_line("velocity", "velocity = \"780 MPa\""));
  EXPECT_NE(msg.find("impact.velocity: unit 'MPa' is not one of a velocity (m/s, km/s"),
            std::string::npos)
      << msg;
}

TEST(DeckParsing, UnknownMaterialListsKnownOnes) {
  const std::string msg = error_of(replace_line("material", "material = \"aluminum\""));
  EXPECT_NE(msg.find("particle.material: unknown material 'aluminum' (known: aluminium-seed"),
            std::string::npos)
      << msg;
}

TEST(DeckParsing, SyntaxErrorNamesLine) {
  const std::string msg = error_of(replace_line("gap", "gap = = 3"));
  EXPECT_NE(msg.find("bad.toml:" + std::to_string(seed_line_of("gap")) + ":"), std::string::npos)
      << msg;
}

TEST(DeckParsing, VelocityListAsArray) {
  const Case c = parse_case(replace_line("velocities", "velocities = [\"0.6 km/s\", 700, 800.5]"),
                            "v.toml");
  ASSERT_EQ(c.impact.velocities.size(), 3u);
  EXPECT_DOUBLE_EQ(c.impact.velocities[0], 600.0);
  EXPECT_DOUBLE_EQ(c.impact.velocities[2], 800.5);
}

TEST(DeckParsing, ErrorsAreOneLine) {
  for (const std::string& text :
       {replace_line("diameter", "diametre = 1"), replace_line("end_time", "end_time = -1")}) {
    const std::string msg = error_of(text);
    ASSERT_FALSE(msg.empty());
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(DeckParsing, MissingFileIsAnError) {
  EXPECT_THROW(load_case("/nonexistent/deck.toml"), DeckError);
}

TEST(DeckParsing, OverridesAreAppliedAndValidated) {
  const Case c = load_case(kSeedDeck, {"cohesion.traction=20 MPa", "cohesion.enabled=true",
                                       "impact.velocity=650"});
  EXPECT_DOUBLE_EQ(c.cohesion.traction, 20e6);
  EXPECT_TRUE(c.cohesion.enabled);
  EXPECT_DOUBLE_EQ(c.impact.velocity, 650.0);
  EXPECT_NE(c.sha256, load_case(kSeedDeck).sha256);  // provenance records the overrides
  try {
    load_case(kSeedDeck, {"cohesion.critical_opening=-1 um"});
    FAIL() << "expected a DeckError";
  } catch (const DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("(--set): cohesion.critical_opening: critical opening"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_case(kSeedDeck, {"particle.diametre=1"}), DeckError);
  EXPECT_THROW(load_case(kSeedDeck, {"no_equals_sign"}), DeckError);
}

TEST(DeckParsing, RectangleParticleTakesWidthAndHeight) {
  const Case c = parse_case(replace_line("diameter", "shape = \"rectangle\"\nwidth = \"80 um\"\nheight = \"250 um\""),
                            "bar.toml");
  EXPECT_EQ(c.particle.shape, ParticleShape::rectangle);
  EXPECT_DOUBLE_EQ(c.particle.diameter, 80e-6);  // the width: what resolution counts across
  EXPECT_DOUBLE_EQ(c.particle.height, 250e-6);
  EXPECT_NE(error_of(replace_line("diameter", "shape = \"rectangle\"\nwidth = \"80 um\"")).find("particle.height"),
            std::string::npos);
  const std::string both = error_of(replace_line("diameter", "diameter = \"25 um\"\nwidth = \"8 mm\""));
  EXPECT_NE(both.find("particle.width: a disc takes a diameter, not a width"), std::string::npos) << both;
  const std::string shape = error_of(replace_line("diameter", "shape = \"cube\""));
  EXPECT_NE(shape.find("particle.shape"), std::string::npos) << shape;
}

TEST(DeckParsing, RigidSubstrateDefaultsOff) {
  EXPECT_FALSE(parse_case(seed_text(), "seed.toml").substrate.rigid);
  EXPECT_TRUE(parse_case(replace_line("fix_base", "fix_base = true\nrigid = true"), "r.toml").substrate.rigid);
}

TEST(DeckParsing, MaxEndTimeDefaultsToTwiceEndTimeAndMayNotBeShorter) {
  const Case c = parse_case(seed_text(), "seed.toml");
  EXPECT_DOUBLE_EQ(c.simulation.max_end_time, 2.0 * c.simulation.end_time);
  const std::string e = error_of(replace_line("end_time", "end_time = \"150 ns\"\nmax_end_time = \"100 ns\""));
  EXPECT_NE(e.find("simulation.max_end_time: max_end_time must be >= end_time"), std::string::npos) << e;
}

// Hostile input: values that were truncated, paths, copies that lost their lines.

TEST(DeckParsing, IntegersOutOfRangeAreRefusedNotTruncated) {
  // static_cast<int>(4294967300) is 4: the deck must say so instead.
  const std::string e = error_of(replace_line("resolution", "resolution = 4294967300"));
  EXPECT_NE(e.find("bad.toml:" + std::to_string(seed_line_of("resolution")) +
                   ":14: simulation.resolution: 4294967300 is out of range (at most 2147483647)"),
            std::string::npos)
      << e;
  const std::string f = error_of(replace_line("frames", "frames = 4294967297"));
  EXPECT_NE(f.find("output.frames: 4294967297 is out of range"), std::string::npos) << f;
}

TEST(DeckParsing, CaseNameCannotBeAPath) {
  for (const char* name : {"../../../x", "/tmp/abs", "a/b", ".hidden", ""}) {
    const std::string e = error_of(replace_line("name", std::string("name = \"") + name + "\""));
    EXPECT_NE(e.find("case.name: '" + std::string(name) + "' cannot name a run directory"),
              std::string::npos)
        << e;
  }
  EXPECT_EQ(error_of(replace_line("name", "name = \"Al-6061_v2.1\"")), "");
}

TEST(DeckParsing, SolverSectionsKeepTheirLinesThroughCopies) {
  // toml++ drops source positions when it copies a node: the sections are
  // views into the one parsed deck, so a copied Case still names the line.
  const Case parsed =
      parse_case(replace_line("bond_area", "bond_area = \"lattice\"\ncfl = 0.25"), "s.toml");
  const Case copy = parsed;  // NOLINT(performance-unnecessary-copy-initialization): the point
  ASSERT_NE(copy.sph, nullptr);
  const toml::node* cfl = copy.sph->get("cfl");
  ASSERT_NE(cfl, nullptr);
  EXPECT_EQ(cfl->source().begin.line, static_cast<unsigned>(seed_line_of("bond_area") + 1));
  EXPECT_EQ(error_at(copy, "case.geometry", "x").line(), seed_line_of("geometry"));
}

TEST(DeckParsing, RangesAreCountedBeforeTheyAreAllocated) {
  // 5e8 values would take 4 GB: refused from the count alone.
  EXPECT_THROW(parse_quantity_range("500:1000:1e-6", Dimension::velocity), std::invalid_argument);
  EXPECT_THROW(parse_quantity_range("1:1e300:1", Dimension::velocity), std::invalid_argument);
  EXPECT_EQ(parse_quantity_range("1:10000:1", Dimension::velocity).size(), 10000u);
  try {
    parse_quantity_range("1:10001:1", Dimension::velocity);
    ADD_FAILURE() << "10001 values accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "range '1:10001:1' gives 10001 values, more than the 10000 a deck may list");
  }
  const std::string dup = error_of(replace_line("velocities", "velocities = [500, 600, 500]"));
  EXPECT_NE(dup.find("impact.velocities: a velocity is listed twice"), std::string::npos) << dup;
}

TEST(DeckParsing, ImpactsBeyondTheEosFitAreRefusedWithTheirLine) {
  // The bound is where the symmetric Hugoniot solve reaches ρ/ρ0 = 1.5.
  const Case c = parse_case(seed_text(), "seed.toml");
  const double v_max = max_impact_velocity(c);
  const cs::mat::MaterialParams m = particle_material(c);
  EXPECT_NEAR(cs::mat::symmetric_impact_shock(m, 0.999999 * v_max).compression, 0.5, 1e-5);
  EXPECT_THROW(cs::mat::symmetric_impact_shock(m, 1.000001 * v_max), std::domain_error);
  const std::string e = error_of(replace_line("velocity ", "velocity = 1e7"));
  EXPECT_NE(e.find("bad.toml:" + std::to_string(seed_line_of("velocity ")) +
                   ":12: impact.velocity: 1e+07 m/s is beyond the materials' Mie-Gruneisen fits"),
            std::string::npos)
      << e;
}

TEST(DeckParsing, NonFiniteNumbersAreRefused) {
  const std::string e = error_of(replace_line("diameter", "diameter = nan"));
  EXPECT_NE(e.find("particle.diameter: must be a finite number, not nan"), std::string::npos) << e;
  const std::string i = error_of(replace_line("end_time", "end_time = inf"));
  EXPECT_NE(i.find("simulation.end_time: must be a finite number, not inf"), std::string::npos) << i;
}

namespace {

// The seed deck with its particle made of a deck material `table` names.
std::string with_deck_material(const std::string& table) {
  return replace_line("material = \"aluminium-seed\"", "material = \"al_copy\"") + "\n" + table;
}

const char* kAluminiumCopy = R"toml([materials.al_copy]
density = "2710 kg/m^3"
shear_modulus = "27 GPa"
specific_heat = "904 J/(kg K)"
melting_temperature = "916 K"
jc_A = "148.4 MPa"
jc_B = "345.5 MPa"
jc_n = 0.183
jc_C = 0.001
jc_m = 0.895
jc_reference_strain_rate = "1 1/s"
damage_d1 = 0.071
damage_d2 = 1.248
damage_d3 = -1.142
damage_d4 = 0.147
damage_d5 = 1.0
eos_c0 = "5386 m/s"
eos_S = 1.339
eos_gamma0 = 1.97
)toml";

}  // namespace

// The library's seed aluminium written out as a deck material is the same
// material, field by field, and the particle uses it by name.
TEST(DeckMaterials, SeedAluminiumWrittenInTheDeckIsTheLibraryEntry) {
  const Case c = parse_case(with_deck_material(kAluminiumCopy), "user.toml");
  ASSERT_EQ(c.materials.size(), 1u);
  const cs::mat::MaterialParams& m = case_material(c, c.particle.material);
  const cs::mat::MaterialParams& lib = cs::mat::find_material("aluminium-seed");
  EXPECT_EQ(m.name, "al_copy");
  EXPECT_EQ(m.source, "deck user.toml");
  for (const auto& [a, b] : std::vector<std::pair<double, double>>{
           {m.rho0, lib.rho0}, {m.shear_modulus, lib.shear_modulus},
           {m.specific_heat, lib.specific_heat}, {m.T_ref, lib.T_ref}, {m.T_melt, lib.T_melt},
           {m.taylor_quinney, lib.taylor_quinney}, {m.jc.A, lib.jc.A}, {m.jc.B, lib.jc.B},
           {m.jc.n, lib.jc.n}, {m.jc.C, lib.jc.C}, {m.jc.m, lib.jc.m},
           {m.jc.eps_dot0, lib.jc.eps_dot0}, {m.damage.d1, lib.damage.d1},
           {m.damage.d2, lib.damage.d2}, {m.damage.d3, lib.damage.d3},
           {m.damage.d4, lib.damage.d4}, {m.damage.d5, lib.damage.d5}, {m.eos.c0, lib.eos.c0},
           {m.eos.S, lib.eos.S}, {m.eos.gamma0, lib.eos.gamma0}})
    EXPECT_DOUBLE_EQ(a, b);
  EXPECT_EQ(particle_material(c).name, "al_copy");
  EXPECT_EQ(substrate_material(c).name, "aluminium-seed");
}

// E and ν instead of G: G = E/(2(1 + ν)), c0 = sqrt(K/ρ0), K = E/(3(1 − 2ν));
// the Wilkins–Guinan copper (E 117 GPa, ν 0.35) gives the library's entry.
// Linear hardening and a linear EOS by leaving n, C, S and Γ at their defaults.
TEST(DeckMaterials, YoungsModulusAndPoissonRatioGiveShearModulusAndBulkSpeed) {
  const Case c = parse_case(with_deck_material(R"toml([materials.al_copy]
density = "8930 kg/m^3"
youngs_modulus = "117 GPa"
poisson_ratio = 0.35
specific_heat = "383 J/(kg K)"
melting_temperature = "1e9 K"
taylor_quinney = 0
jc_A = "400 MPa"
jc_B = "100 MPa"
)toml"), "user.toml");
  const cs::mat::MaterialParams& m = c.materials.at(0);
  const cs::mat::MaterialParams& wg = cs::mat::find_material("copper-wilkins-guinan");
  EXPECT_NEAR(m.shear_modulus, wg.shear_modulus, 1e-6 * wg.shear_modulus);
  EXPECT_NEAR(m.eos.c0, wg.eos.c0, 1e-9 * wg.eos.c0);
  EXPECT_NEAR(m.youngs_modulus(), 117e9, 1e-6 * 117e9);
  EXPECT_NEAR(m.poisson_ratio(), 0.35, 1e-12);
  EXPECT_EQ(m.jc.n, 1.0);
  EXPECT_EQ(m.jc.C, 0.0);
  EXPECT_EQ(m.eos.S, 0.0);
  EXPECT_EQ(m.eos.gamma0, 0.0);
  EXPECT_EQ(m.taylor_quinney, 0.0);
}

TEST(DeckMaterials, UnitsOfTheMaterialParameters) {
  EXPECT_DOUBLE_EQ(parse_quantity("0.904 kJ/(kg K)", Dimension::specific_heat), 904.0);
  EXPECT_DOUBLE_EQ(parse_quantity("904 J/kg/K", Dimension::specific_heat), 904.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1e-3 1/ms", Dimension::rate), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity("2.5 J/m^2", Dimension::energy_per_area), 2.5);
  EXPECT_DOUBLE_EQ(parse_quantity("2500 mJ/m^2", Dimension::energy_per_area), 2.5);
  EXPECT_THROW(parse_quantity("904 J/kg", Dimension::specific_heat), std::invalid_argument);
}

// A malformed material table: each error names the file, line and key.
TEST(DeckMaterials, MalformedTablesNameFileLineAndKey) {
  const std::string poisson = error_of(with_deck_material(R"toml([materials.al_copy]
density = "8930 kg/m^3"
youngs_modulus = "117 GPa"
poisson_ratio = 0.6
)toml"));
  EXPECT_NE(poisson.find(": materials.al_copy.poisson_ratio: poisson_ratio must lie in (-1, 0.5)"),
            std::string::npos)
      << poisson;
  EXPECT_NE(poisson.find("bad.toml:"), std::string::npos) << poisson;
  const std::string both = error_of(with_deck_material(std::string(kAluminiumCopy) +
                                                       "youngs_modulus = \"70 GPa\"\n"));
  EXPECT_NE(both.find("materials.al_copy.youngs_modulus: give shear_modulus"), std::string::npos)
      << both;
  const std::string unknown = error_of(with_deck_material(std::string(kAluminiumCopy) +
                                                          "jc_D = 1.0\n"));
  EXPECT_NE(unknown.find("materials.al_copy.jc_D: unknown key"), std::string::npos) << unknown;
  const std::string shadow = error_of(replace_line("[case]", "[materials.copper-ofhc]\n"
                                                             "density = 8930\n[case]"));
  EXPECT_NE(shadow.find("materials.copper-ofhc: 'copper-ofhc' is a library material"),
            std::string::npos)
      << shadow;
}

// Heat conduction is off in the seed deck: the materials then conduct
// nothing, and the run's record says so (k = 0). Switched on, the library's
// aluminium conducts with k = 237 W/(m K) (Incropera et al. 2007, Table A.1),
// and a deck material with its own thermal_conductivity.
TEST(DeckParsing, HeatConductionUsesTheMaterialsConductivityOnlyWhenSwitchedOn) {
  const Case seed = parse_case(seed_text(), "seed.toml");
  EXPECT_FALSE(seed.simulation.heat_conduction);
  EXPECT_FALSE(model_options(seed).heat_conduction);
  EXPECT_EQ(particle_material(seed).thermal_conductivity, 0.0);
  EXPECT_EQ(cs::mat::find_material("aluminium-seed").thermal_conductivity, 237.0);
  const Case on = parse_case(replace_line("resolution", "resolution = 20\nheat_conduction = true"),
                             "on.toml");
  EXPECT_TRUE(on.simulation.heat_conduction);
  EXPECT_TRUE(model_options(on).heat_conduction);
  // A model built from the library alone does not conduct (the adiabatic tests).
  EXPECT_EQ(cs::mat::MaterialModel(cs::mat::find_material("aluminium-seed")).conductivity(), 0.0);
  EXPECT_EQ(particle_material(on).thermal_conductivity, 237.0);
  EXPECT_EQ(substrate_material(on).thermal_conductivity, 237.0);
  EXPECT_NEAR(particle_material(on).thermal_diffusivity(), 237.0 / (2710.0 * 904.0), 1e-18);
  const Case user = parse_case(
      with_deck_material(kAluminiumCopy + std::string("thermal_conductivity = \"120 W/(m K)\"\n")),
      "user.toml");
  EXPECT_EQ(case_material(user, user.particle.material).thermal_conductivity, 120.0);
}
