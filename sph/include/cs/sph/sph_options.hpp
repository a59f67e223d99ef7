// Formulation switches of the SPH solver: the deck's [sph] section. Every
// default below names its source; parse_sph_options() reads the section
// strictly (unknown keys are errors) so that `csbench check` can validate it.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/absorbing_layer.hpp"

#include <string>
#include <vector>

namespace cs::sph {

/// How particle density evolves.
enum class DensityMode {
  continuity,  ///< dρ/dt = −ρ tr(L) with the (corrected) velocity gradient (default)
  summation    ///< ρ_i = Σ_j m_j W_ij over the particle's own body (seed Eq. 4)
};

const char* to_string(DensityMode m);

struct SphOptions {
  // --- Kernel and neighbours --------------------------------------------------
  /// Smoothing length over particle spacing. 1.3: Liu & Liu, "Smoothed Particle
  /// Hydrodynamics" (2003) §3.2 and Monaghan (2005) recommend 1.2–1.3.
  double h_over_dx = 1.3;
  /// Verlet skin of the neighbour lists, in particle spacings; lists are rebuilt
  /// when any particle has moved by more than half of it.
  double neighbor_skin = 0.3;

  // --- Time step --------------------------------------------------------------
  /// Courant number of dt = CFL min h/(c + |v| + 0.6(α c + β max μ)),
  /// Monaghan (1992, Annu. Rev. Astron. Astrophys. 30:543, Eq. 4.12): ≤ 0.3.
  double cfl = 0.3;
  /// Fixed time step [s] instead of the CFL one (peer comparisons); 0 = CFL.
  double fixed_time_step = 0.0;
  /// A step below this fraction of the first step is a time-step collapse (failure).
  double min_dt_ratio = 1.0e-3;

  // --- Artificial viscosity, Monaghan (1992) Eq. 4.1 -------------------------
  bool artificial_viscosity = true;
  double av_alpha = 1.0;  ///< linear (bulk) term; Monaghan (1992): α ≈ 1
  double av_beta = 2.0;   ///< quadratic (von Neumann–Richtmyer) term; β = 2 for strong shocks
  double av_eta = 0.1;    ///< singularity guard, η² = 0.01
  /// Balsara (1995, J. Comput. Phys. 121:357) switch: Π_ij scaled by
  /// ½(f_i + f_j), f = |∇·v|/(|∇·v| + |∇×v| + 10⁻⁴ c/h), which keeps the full
  /// viscosity in compression (shocks: f = 1) and removes it from the nearly
  /// isochoric shear of plastic flow, where it is pure numerical dissipation.
  bool av_balsara = false;
  /// `[sph.experimental] av_limiter`: limited reconstruction of the pair's velocity jump (Frontiere, Raskin &
  /// Owen 2017, J. Comput. Phys. 332:160, Sect. 2.4; Rosswog 2020, ApJ
  /// 898:60, Eq. 24): Π_ij is built from v_ij − ½ φ_ij (L_i + L_j) r_ij, the
  /// velocities extrapolated with each particle's velocity gradient L to the
  /// pair's midpoint, φ_ij the van Leer limiter of the two projected
  /// gradients r_ij·L r_ij (1 where they agree, 0 where they disagree in
  /// sign, as across a shock). In a linear velocity field the jump vanishes,
  /// so the viscosity no longer dissipates in smooth compression and plastic
  /// flow; at shocks and where particles close in below a spacing it acts in
  /// full.
  bool av_limiter = false;

  // --- Artificial stress, Monaghan (2000) and Gray, Monaghan & Swift (2001) --
  bool artificial_stress = true;
  double as_epsilon = 0.3;  ///< ε of Gray et al. (2001) Eq. 4.4
  double as_exponent = 4.0; ///< n of f_ij = (W(r)/W(Δp))^n

  // --- Particle generation --------------------------------------------------
  /// Concentric rings (smooth circular surface, exact disc mass) or the
  /// square lattice, whose flat bottom facet strikes like a flat punch and
  /// sends a large share of a low-speed impact's energy into the substrate.
  bool ring_disc = true;

  // --- Kinematics --------------------------------------------------------------
  /// Randles & Libersky (1996) / Bonet & Lok (1999) normalisation of the
  /// kernel gradient in the velocity gradient (exact for linear velocity fields).
  bool kernel_correction = true;
  DensityMode density = DensityMode::continuity;
  /// XSPH position smoothing ε (Monaghan 1989); 0 = off, 0.5 typical when used.
  double xsph_epsilon = 0.0;

  // --- Heat conduction (with [simulation] heat_conduction) ----------------------
  /// The pair Laplacian of heat_conduction.cpp: Brookshaw's sum (false), which
  /// is cut at a free surface (an insulated slab's mode decays −50 %/(rows
  /// across) too slowly), or the same sum with each pair weighted by
  /// ½ e_ij·(C_i + C_j)·e_ij (true), C_i the tensor that makes particle i's sum
  /// exact for a quadratic temperature; C = I in a full support.
  bool conduction_tensor_correction = false;

  // --- Particle–substrate contact (penalty, compressive only) ----------------
  /// Pair stiffness per unit depth as a multiple of the bulk modulus K = ρ0 c0²:
  /// k = factor × K, so a particle column pressed through the contact layer
  /// behaves like a layer of modulus factor × K and thickness dx.
  double contact_stiffness = 1.0;
  /// Contact distance between particle centres, in spacings: 1 = surfaces touch.
  double contact_distance = 1.0;
  /// Also meet the substrate's top surface as a polyline of segments, a
  /// backstop acting where a powder-particle centre has come within half the
  /// contact distance of it (segment_contact.hpp): off by default, which is
  /// the pair contact behind results/.
  bool segment_contact = false;
  /// Which particles may hold an intact cohesive bond (contact.hpp): `particle`
  /// (one per powder-particle particle, the original rule behind results/) or
  /// `one_to_one` (also one per substrate particle).
  bool one_to_one_bonds = false;
  /// A bond's interface length (contact.hpp): `tributary` (the default,
  /// measured from the interface particles' positions, so that crowding
  /// cannot inflate it) or `lattice` (dx per bond, the seed's count; the seed
  /// deck names it).
  bool tributary_bond_area = true;

  // --- Boundaries --------------------------------------------------------------
  /// Fixed particle layers added below the substrate base (and beside it when
  /// fix_sides): 3 ≥ kernel support 2h/dx = 2.6 for full support.
  int fixed_layers = 3;
  /// Absorbing layer inside the substrate along its base and sides
  /// (cs/impact/absorbing_layer.hpp, the FEM's too): off for programs that set
  /// up their own bodies; a deck's comes from [substrate] absorbing_width
  /// (default 2 D) and absorbing_strength.
  impact::AbsorbingLayer absorbing;
};

/// The case's [sph] section (defaults where it is absent); throws
/// deck::DeckError for unknown keys, wrong types and impossible values.
SphOptions parse_sph_options(const deck::Case& c);

/// The [sph.experimental] keys the deck sets, dotted ("sph.experimental.av_limiter"):
/// what `csbench check` warns of.
std::vector<std::string> research_options(const deck::Case& c);

}  // namespace cs::sph
