// A case deck: the TOML description of one impact case that both solvers run
// (benchmarks/cases/*.toml). Parsing is strict (see deck_reader.hpp): unknown
// keys, wrong types, missing required values and physically impossible values
// are errors naming file, line and key.
#pragma once

#include "cs/deck/deck_materials.hpp"
#include "cs/deck/deck_reader.hpp"
#include "cs/deck/geometry.hpp"
#include "cs/impact/absorbing_layer.hpp"
#include "cs/mat/cohesive_law.hpp"
#include "cs/mat/material_model.hpp"
#include "cs/mat/material_params.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace cs::deck {

/// Shape of the impacting body. The powder particle is a disc (plane strain)
/// or sphere (axisymmetric); a rectangle (a bar, plane strain) serves peer
/// problems such as PySPH's Taylor bar (benchmarks/peer/).
enum class ParticleShape { disc, rectangle };

const char* to_string(ParticleShape s);

/// The impacting powder particle.
struct ParticleSpec {
  std::string material;
  ParticleShape shape = ParticleShape::disc;
  /// Disc: its diameter. Rectangle: its width (deck key `width`). Either way
  /// the length that `resolution` counts points across [m].
  double diameter = 0.0;
  double height = 0.0;       ///< rectangle only: extent along the impact [m]
  double temperature = 0.0;  ///< initial temperature [K]
};

/// The substrate block below the particle.
struct SubstrateSpec {
  std::string material;
  double width = 0.0;        ///< [m]
  double depth = 0.0;        ///< [m]
  double temperature = 0.0;  ///< initial temperature [K]
  bool fix_base = true;      ///< base held fixed
  bool fix_sides = false;    ///< sides held fixed (normal motion)
  bool rigid = false;        ///< every substrate point held fixed (a rigid plate)
  /// Along the base and sides (cs/impact/absorbing_layer.hpp); deck keys
  /// absorbing_width (default 2 D, 0 = reflecting) and absorbing_strength.
  impact::AbsorbingLayer absorbing;
};

struct ImpactSpec {
  double velocity = 0.0;          ///< impact speed for a single run [m/s]
  std::vector<double> velocities; ///< default sweep velocities [m/s]
  double gap = 0.0;               ///< initial particle–substrate gap [m]
};

/// Interface bonding, [cohesion]: the mixed-mode law of cs/mat/cohesive_law.hpp
/// (the seed's, Sect. 2.3: law = "dugdale", shear_weight = 0).
struct CohesionSpec {
  bool enabled = false;
  mat::CohesiveShape law = mat::CohesiveShape::dugdale;
  double traction = 0.0;          ///< σc [Pa] (the exponential's peak)
  /// δc [m]: given, or from fracture_energy by the shape's Gc(σc, δc).
  double critical_opening = 0.0;
  double shear_weight = 0.0;      ///< β of δ_eff = sqrt(δn² + β² δt²)
  /// The law these numbers define.
  mat::CohesiveLaw cohesive_law() const {
    return mat::CohesiveLaw(law, traction, critical_opening, shear_weight);
  }
};

struct SimulationSpec {
  double end_time = 0.0;          ///< [s]
  /// A run goes on past end_time only while the outcome is unresolved — the
  /// particle still attached (contact or intact bond) but moving away from the
  /// substrate — until it separates or turns back, at most to this time [s].
  /// Default 2 × end_time; = end_time switches the extension off.
  double max_end_time = 0.0;
  /// A run stops once the particle has been separated from the substrate and
  /// moving away for this long (its velocity is then steady, as the COR
  /// needs); 0 runs to end_time. Both methods (cs/impact/end_rule.hpp) [s].
  double settle_time = 10.0e-9;
  int resolution = 0;             ///< points across the particle diameter
  bool plasticity = true;         ///< false: elastic deviatoric response (verification)
  bool damage_degradation = false;///< JC damage degrades stress (default: indicator only)
  double taylor_quinney = 0.9;    ///< fraction of plastic work to heat
  /// Fourier heat conduction inside each body with the materials'
  /// thermal_conductivity; false (the seed's): adiabatic.
  bool heat_conduction = false;
};

struct OutputSpec {
  int frames = 0;                 ///< field frames written over the run
  int series_every = 0;           ///< time-series sample interval in steps (0 = auto)
};

/// Everything a deck describes.
struct Case {
  std::filesystem::path file;     ///< the deck's path
  std::vector<std::string> overrides;  ///< the --set assignments applied to it
  std::string sha256;             ///< of the deck's bytes and the overrides, for provenance
  std::string name;
  std::string description;
  Geometry geometry = Geometry::plane_strain;
  ParticleSpec particle;
  SubstrateSpec substrate;
  ImpactSpec impact;
  CohesionSpec cohesion;
  SimulationSpec simulation;
  OutputSpec output;
  /// The deck's own [materials.NAME] (deck_materials.hpp), by name like the library's.
  std::vector<mat::MaterialParams> materials;
  /// The parsed deck (overrides applied), shared and never copied: toml++
  /// drops source positions when it copies a node, and every later error
  /// (a solver section's, a method's refusal) must still name the line.
  std::shared_ptr<const toml::table> toml;
  /// Method sections ([sph], [fem]), views into `toml` (null when absent):
  /// each solver reads its own with the same strict DeckReader, and
  /// `csbench check` validates them.
  std::shared_ptr<const toml::table> sph;
  std::shared_ptr<const toml::table> fem;
};

/// A DeckError at the deck key `dotted` ("case.geometry"): file:line:col when
/// the key is in the deck, "(--set)" when it came from the command line, the
/// file alone when the key is absent (a default).
DeckError error_at(const Case& c, const std::string& dotted, const std::string& message);

/// Largest impact speed the Mie–Grüneisen fits of the case's materials hold
/// for: the symmetric Hugoniot solve (cs/mat/hugoniot.hpp) needs the shocked
/// compression ρ/ρ0 − 1 below 0.5 [m/s].
double max_impact_velocity(const Case& c);

/// Empty when impact speed `v` is within max_impact_velocity(c); otherwise
/// why not ("1e+07 m/s is beyond ...").
std::string beyond_eos_fits(const Case& c, double v);

/// The largest deck load_case reads (the seed deck is 4 kB).
inline constexpr std::uintmax_t kMaxDeckBytes = std::uintmax_t{1} << 20;

/// Loads and validates a deck; throws DeckError ("file:line:col: key: message").
/// Only a regular file of at most kMaxDeckBytes is read.
/// `overrides` are "section.key=value" assignments (csbench --set) applied
/// before validation; the value is TOML ("10 MPa" may go without quotes) and
/// is checked as strictly as the deck's own. They enter the deck's sha256.
Case load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// Parses a deck from text (tests); `file` names it in error messages.
Case parse_case(std::string_view text, const std::filesystem::path& file,
                const std::vector<std::string>& overrides = {});

/// The material parameters a body of the case uses, with the deck's
/// Taylor–Quinney coefficient applied.
mat::MaterialParams particle_material(const Case& c);
/// The material model's switches from [simulation]: plasticity, damage
/// degradation, heat conduction (one place for both solvers).
mat::ModelOptions model_options(const Case& c);
mat::MaterialParams substrate_material(const Case& c);

}  // namespace cs::deck
