// The deck's [sph] section: documented defaults when absent, values read when
// present, and strict errors (unknown keys, impossible values) naming the key.
#include "cs/deck/deck_reader.hpp"
#include "cs/sph/sph_options.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

std::string seed_text() {
  return R"(
[case]
name = "t"
[particle]
material = "aluminium-seed"
diameter = "25 um"
[substrate]
material = "aluminium-seed"
[impact]
velocity = "780 m/s"
[simulation]
end_time = "150 ns"
resolution = 20
)";
}

cs::deck::Case with_sph(const std::string& sph) {
  return cs::deck::parse_case(seed_text() + "[sph]\n" + sph, "test.toml");
}

TEST(SphOptions, DefaultsWithoutSection) {
  const auto c = cs::deck::parse_case(seed_text(), "test.toml");
  const cs::sph::SphOptions o = cs::sph::parse_sph_options(c);
  EXPECT_DOUBLE_EQ(o.h_over_dx, 1.3);
  EXPECT_DOUBLE_EQ(o.cfl, 0.3);
  EXPECT_DOUBLE_EQ(o.av_alpha, 1.0);
  EXPECT_DOUBLE_EQ(o.av_beta, 2.0);
  EXPECT_DOUBLE_EQ(o.av_eta, 0.1);
  EXPECT_DOUBLE_EQ(o.as_epsilon, 0.3);
  EXPECT_DOUBLE_EQ(o.as_exponent, 4.0);
  EXPECT_TRUE(o.kernel_correction);
  EXPECT_EQ(o.density, cs::sph::DensityMode::continuity);
  EXPECT_DOUBLE_EQ(o.xsph_epsilon, 0.0);
  EXPECT_DOUBLE_EQ(o.absorbing.width, 2.0 * c.particle.diameter);  // deck default: 2 D
  EXPECT_DOUBLE_EQ(cs::sph::SphOptions{}.absorbing.width, 0.0);    // programs: off
  EXPECT_TRUE(o.ring_disc);
  EXPECT_FALSE(o.conduction_tensor_correction);  // Brookshaw's Laplacian
}

// benchmarks/cases/sph_seed_options.toml documents every key at its default:
// it must parse (no unknown key) to exactly the defaults a deck without an
// [sph] section gets.
TEST(SphOptions, ReferenceDeckSpellsOutTheDefaults) {
  const auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                                     "benchmarks/cases/sph_seed_options.toml");
  ASSERT_NE(c.sph, nullptr);
  const auto o = cs::sph::parse_sph_options(c);
  auto without_section = c;
  without_section.sph.reset();
  const cs::sph::SphOptions d = cs::sph::parse_sph_options(without_section);
  EXPECT_EQ(o.h_over_dx, d.h_over_dx);
  EXPECT_EQ(o.neighbor_skin, d.neighbor_skin);
  EXPECT_EQ(o.cfl, d.cfl);
  EXPECT_EQ(o.min_dt_ratio, d.min_dt_ratio);
  EXPECT_EQ(o.fixed_time_step, d.fixed_time_step);
  EXPECT_EQ(o.artificial_viscosity, d.artificial_viscosity);
  EXPECT_EQ(o.av_alpha, d.av_alpha);
  EXPECT_EQ(o.av_beta, d.av_beta);
  EXPECT_EQ(o.av_eta, d.av_eta);
  EXPECT_EQ(o.av_balsara, d.av_balsara);
  EXPECT_EQ(o.artificial_stress, d.artificial_stress);
  EXPECT_EQ(o.as_epsilon, d.as_epsilon);
  EXPECT_EQ(o.as_exponent, d.as_exponent);
  EXPECT_EQ(o.kernel_correction, d.kernel_correction);
  EXPECT_EQ(o.density, d.density);
  EXPECT_EQ(o.xsph_epsilon, d.xsph_epsilon);
  EXPECT_EQ(o.ring_disc, d.ring_disc);
  EXPECT_EQ(o.contact_stiffness, d.contact_stiffness);
  EXPECT_EQ(o.contact_distance, d.contact_distance);
  EXPECT_EQ(o.segment_contact, d.segment_contact);
  EXPECT_EQ(o.one_to_one_bonds, d.one_to_one_bonds);
  EXPECT_EQ(o.tributary_bond_area, d.tributary_bond_area);
  EXPECT_EQ(o.fixed_layers, d.fixed_layers);
  EXPECT_EQ(o.conduction_tensor_correction, d.conduction_tensor_correction);
  EXPECT_EQ(o.absorbing.width, d.absorbing.width);
  EXPECT_EQ(o.absorbing.strength, d.absorbing.strength);
}

TEST(SphOptions, ReadsEverySwitch) {
  const auto c = with_sph(R"(
h_over_dx = 1.2
cfl = 0.25
av_alpha = 0.5
av_beta = 1.0
artificial_stress = false
kernel_correction = false
density = "summation"
xsph_epsilon = 0.5
contact_stiffness = 2.0
bond_matching = "one_to_one"
bond_area = "tributary"
disc_lattice = "square"
conduction_laplacian = "tensor_corrected"
segment_contact = true
)");
  const auto o = cs::sph::parse_sph_options(c);
  EXPECT_DOUBLE_EQ(o.h_over_dx, 1.2);
  EXPECT_DOUBLE_EQ(o.cfl, 0.25);
  EXPECT_DOUBLE_EQ(o.av_alpha, 0.5);
  EXPECT_DOUBLE_EQ(o.av_beta, 1.0);
  EXPECT_FALSE(o.artificial_stress);
  EXPECT_FALSE(o.kernel_correction);
  EXPECT_EQ(o.density, cs::sph::DensityMode::summation);
  EXPECT_DOUBLE_EQ(o.xsph_epsilon, 0.5);
  EXPECT_DOUBLE_EQ(o.contact_stiffness, 2.0);
  EXPECT_TRUE(o.one_to_one_bonds);
  EXPECT_TRUE(o.tributary_bond_area);
  EXPECT_FALSE(o.ring_disc);
  EXPECT_TRUE(o.conduction_tensor_correction);
  EXPECT_TRUE(o.segment_contact);
}

// A rigid substrate meets the particle as a plane wall (rigid_wall.hpp): it
// has no particle surface for segments, so asking for them is a deck error.
TEST(SphOptions, SegmentContactOnARigidSubstrateIsAnError) {
  EXPECT_FALSE(cs::sph::SphOptions{}.segment_contact);  // the pairs alone by default
  std::string text = seed_text();
  text.replace(text.find("[impact]"), 8, "rigid = true\n[impact]");
  try {
    cs::sph::parse_sph_options(cs::deck::parse_case(text + "[sph]\nsegment_contact = true\n", "test.toml"));
    FAIL() << "no error for segment contact on a rigid substrate";
  } catch (const cs::deck::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("segment_contact"), std::string::npos) << e.what();
  }
}

TEST(SphOptions, EndRuleKeysMovedToSimulation) {
  for (const char* line : {"settle_time = \"2 ns\"\n", "stop_when_separated = false\n"}) {
    try {
      cs::sph::parse_sph_options(with_sph(line));
      FAIL() << "no error for [sph] " << line;
    } catch (const cs::deck::DeckError& e) {
      EXPECT_NE(std::string(e.what()).find("[simulation] settle_time"), std::string::npos) << e.what();
    }
  }
}

TEST(SphOptions, ResearchOptionsLiveUnderExperimental) {
  const auto c = with_sph("cfl = 0.3\n[sph.experimental]\nav_limiter = true\n");
  EXPECT_TRUE(cs::sph::parse_sph_options(c).av_limiter);
  EXPECT_FALSE(cs::sph::parse_sph_options(with_sph("cfl = 0.3\n")).av_limiter);
  const std::vector<std::string> set = cs::sph::research_options(c);
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set[0], "sph.experimental.av_limiter");
  EXPECT_THROW(cs::sph::parse_sph_options(with_sph("av_limiter = true\n")), cs::deck::DeckError);
  EXPECT_THROW(cs::sph::parse_sph_options(with_sph("[sph.experimental]\nav_limitter = true\n")),
               cs::deck::DeckError);
}

TEST(SphOptions, UnknownKeyIsAnError) {
  const auto c = with_sph("h_over_dxx = 1.2\n");
  try {
    cs::sph::parse_sph_options(c);
    FAIL() << "no error for a misspelt key";
  } catch (const cs::deck::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("h_over_dxx"), std::string::npos) << e.what();
  }
}

TEST(SphOptions, ImpossibleValuesAreErrors) {
  EXPECT_THROW(cs::sph::parse_sph_options(with_sph("cfl = 1.5\n")), cs::deck::DeckError);
  EXPECT_THROW(cs::sph::parse_sph_options(with_sph("h_over_dx = 0.5\n")), cs::deck::DeckError);
  EXPECT_THROW(cs::sph::parse_sph_options(with_sph("density = \"magic\"\n")),
               cs::deck::DeckError);
}

}  // namespace
