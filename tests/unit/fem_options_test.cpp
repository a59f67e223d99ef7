// [fem] deck section: defaults, strict parsing (unknown keys and impossible
// values are errors naming the key), and the problem built from a deck.
#include "cs/deck/case_deck.hpp"
#include "cs/deck/deck_reader.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/fem/fem_options.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace cs;

std::string deck_with(const std::string& fem_section) {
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
)" + fem_section;
}

TEST(FemOptions, DefaultsWithoutSection) {
  const deck::Case c = deck::parse_case(deck_with(""), "t.toml");
  const fem::FemOptions o = fem::parse_fem_options(c);
  EXPECT_DOUBLE_EQ(o.cfl, 0.6);
  EXPECT_DOUBLE_EQ(o.q_quadratic, 1.5);
  EXPECT_DOUBLE_EQ(o.q_linear, 0.06);
  EXPECT_TRUE(o.erosion);  // on by default: cold-spray impacts need it (fem_options.hpp)
  EXPECT_DOUBLE_EQ(o.erosion_jacobian_ratio, 0.05);
  EXPECT_DOUBLE_EQ(o.erosion_dt_ratio, 0.05);
  EXPECT_DOUBLE_EQ(o.erosion_eqps, 0.0);
  EXPECT_TRUE(o.two_pass);
  EXPECT_FALSE(o.conservative_penalty);
  EXPECT_TRUE(o.vertex_contact);
  EXPECT_FALSE(o.rezone);
  EXPECT_EQ(o.rezone_interval, 10);
  EXPECT_DOUBLE_EQ(o.rezone_quality, 0.3);
  EXPECT_DOUBLE_EQ(o.fine_zone_half_width, 0.8 * 25e-6);
  EXPECT_DOUBLE_EQ(o.fine_zone_depth, 0.5 * 25e-6);
}

TEST(FemOptions, ReadsEveryKey) {
  const deck::Case c = deck::parse_case(deck_with(R"(
[fem]
cfl = 0.5
q_quadratic = 1.0
q_linear = 0.1
contact_penalty = 1.0
erosion = false
fine_zone_half_width = "10 um"
fine_zone_depth = "5 um"
grading = 1.1
max_step_retries = 2
[fem.experimental]
two_pass = false
conservative_penalty = true
vertex_contact = false
erosion_jacobian_ratio = 0.02
erosion_dt_ratio = 0.1
erosion_eqps = 5.0
rezone = true
rezone_interval = 5
rezone_quality = 0.2
)"),
                                        "t.toml");
  const fem::FemOptions o = fem::parse_fem_options(c);
  EXPECT_DOUBLE_EQ(o.cfl, 0.5);
  EXPECT_DOUBLE_EQ(o.q_quadratic, 1.0);
  EXPECT_DOUBLE_EQ(o.q_linear, 0.1);
  EXPECT_DOUBLE_EQ(o.contact_penalty, 1.0);
  EXPECT_FALSE(o.two_pass);
  EXPECT_TRUE(o.conservative_penalty);
  EXPECT_FALSE(o.vertex_contact);
  EXPECT_FALSE(o.erosion);
  EXPECT_DOUBLE_EQ(o.erosion_jacobian_ratio, 0.02);
  EXPECT_DOUBLE_EQ(o.erosion_dt_ratio, 0.1);
  EXPECT_DOUBLE_EQ(o.erosion_eqps, 5.0);
  EXPECT_TRUE(o.rezone);
  EXPECT_EQ(o.rezone_interval, 5);
  EXPECT_DOUBLE_EQ(o.rezone_quality, 0.2);
  EXPECT_DOUBLE_EQ(o.fine_zone_half_width, 10e-6);
  EXPECT_DOUBLE_EQ(o.fine_zone_depth, 5e-6);
  EXPECT_DOUBLE_EQ(o.grading, 1.1);
  EXPECT_EQ(o.max_step_retries, 2);
  EXPECT_EQ(fem::research_options(c).size(), 9u);  // each one set: each one warned of
  EXPECT_EQ(fem::research_options(c).front(), "fem.experimental.two_pass");
}

TEST(FemOptions, AResearchOptionUnderFemItselfSaysWhereItWent) {
  const deck::Case c = deck::parse_case(deck_with("[fem]\nrezone = true\n"), "t.toml");
  try {
    fem::parse_fem_options(c);
    FAIL() << "no error for [fem] rezone";
  } catch (const deck::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("fem.rezone"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[fem.experimental] rezone"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fem::research_options(deck::parse_case(deck_with("[fem]\ncfl = 0.5\n"), "t.toml")).empty());
}

TEST(FemOptions, SettleTimeMovedToSimulation) {
  const deck::Case c = deck::parse_case(deck_with("[fem]\nsettle_time = \"5 ns\"\n"), "t.toml");
  try {
    fem::parse_fem_options(c);
    FAIL() << "no error for [fem] settle_time";
  } catch (const deck::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("fem.settle_time"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[simulation] settle_time"), std::string::npos) << e.what();
  }
}

TEST(FemOptions, UnknownKeyIsAnError) {
  const deck::Case c = deck::parse_case(deck_with("[fem]\ncfll = 0.5\n"), "t.toml");
  try {
    fem::parse_fem_options(c);
    FAIL() << "no error for an unknown key";
  } catch (const deck::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("fem.cfll"), std::string::npos) << e.what();
  }
}

TEST(FemOptions, UnstableCourantNumberIsAnError) {
  const deck::Case c = deck::parse_case(deck_with("[fem]\ncfl = 1.2\n"), "t.toml");
  EXPECT_THROW(fem::parse_fem_options(c), deck::DeckError);
}

TEST(FemOptions, ErosionThresholdOutOfRangeIsAnError) {
  const deck::Case c = deck::parse_case(deck_with("[fem.experimental]\nerosion_jacobian_ratio = 1.5\n"), "t.toml");
  try {
    fem::parse_fem_options(c);
    FAIL() << "no error for a Jacobian ratio above 1";
  } catch (const deck::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("fem.experimental.erosion_jacobian_ratio"), std::string::npos) << e.what();
  }
}

TEST(FemOptions, RezoneValuesOutOfRangeAreErrors) {
  for (const std::string& bad : {std::string("rezone_interval = 0"), std::string("rezone_quality = 1.5"),
                                 std::string("rezone_quality = 0")}) {
    const deck::Case c = deck::parse_case(deck_with("[fem.experimental]\n" + bad + "\n"), "t.toml");
    const std::string key = "fem.experimental." + bad.substr(0, bad.find(' '));
    try {
      fem::parse_fem_options(c);
      FAIL() << "no error for " << bad;
    } catch (const deck::DeckError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("t.toml"), std::string::npos) << e.what();
    }
  }
}

TEST(FemOptions, SeedDeckIsValid) {
  const deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  EXPECT_NO_THROW(fem::parse_fem_options(c));
  io::RunRequest req;
  req.velocity = 650.0;
  req.resolution = 16;
  req.cohesion = true;
  const fem::Problem p = fem::make_problem(c, req);
  EXPECT_DOUBLE_EQ(p.impact_velocity, 650.0);
  EXPECT_EQ(p.resolution, 16);
  EXPECT_TRUE(p.cohesion);
  EXPECT_DOUBLE_EQ(p.cohesive_law.traction_strength(), 6.1e6);
  EXPECT_DOUBLE_EQ(p.cohesive_law.critical_opening(), 0.2e-6);
  EXPECT_DOUBLE_EQ(p.substrate_width, 175e-6);
}

}  // namespace
