// The explicit updated-Lagrangian FEM reference solver.
//
// A Problem describes one deck's impact: two bodies (0 = particle, 1 =
// substrate) with their materials, the particle-on-substrate mesh, its
// boundary conditions and the [fem] switches. The verification problems of
// the tests (rectangular blocks, a bar under uniaxial strain) are built with
// cs/fem/block_problem.hpp instead. ExplicitSolver advances either step by
// step. Like run.hpp this header carries no deal.II include: deal.II (mesh
// generation, topology, DoF numbering and DataOut frames) lives behind a
// pimpl in src/, so tests and benchmarks compile quickly.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/fem/contact_observer.hpp"
#include "cs/fem/fem_options.hpp"
#include "cs/fem/remesh.hpp"
#include "cs/fem/rezone.hpp"
#include "cs/impact/absorbing_layer.hpp"
#include "cs/impact/material_points.hpp"
#include "cs/io/checkpoint.hpp"
#include "cs/io/point_frames.hpp"
#include "cs/io/run_request.hpp"
#include "cs/mat/material_model.hpp"
#include "cs/mat/material_params.hpp"

#include <array>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace cs::fem {

struct BodySpec {
  mat::MaterialParams material;
  double temperature = 300.0;  ///< initial temperature [K]
};

struct Problem {
  deck::Geometry geometry = deck::Geometry::plane_strain;  ///< axisymmetric: x = r, y = z
  std::array<BodySpec, 2> bodies;  ///< 0: particle / flyer, 1: substrate / target
  mat::ModelOptions model;         ///< plasticity on/off, damage mode
  FemOptions options;

  // --- the impact mesh: particle disc (or rod) above a substrate block
  double particle_diameter = 25.0e-6;  ///< [m]; a rod's width
  bool rod = false;                    ///< a rectangle (rod) particle instead of a disc
  double particle_height = 0.0;        ///< the rod's height [m]
  double gap = 0.25e-6;                ///< initial particle–substrate gap [m]
  double impact_velocity = 0.0;        ///< particle moves with −v along y [m/s]
  int resolution = 20;                 ///< elements across the particle diameter
  double substrate_width = 175.0e-6;   ///< [m]; the substrate's top is y = 0
  double substrate_depth = 175.0e-6;   ///< [m]
  bool fix_base = true;                ///< substrate base held fixed
  bool fix_sides = false;              ///< substrate sides: no normal motion
  /// Velocity damping along the substrate's base and sides (the SPH's layer,
  /// cs/impact/absorbing_layer.hpp); off unless the deck's [substrate] sets it.
  impact::AbsorbingLayer absorbing;
  /// Every substrate node held: its top surface y = 0 is a rigid,
  /// frictionless wall for the node-to-segment contact (contact.cpp).
  bool rigid_substrate = false;

  // --- interface
  bool cohesion = false;             ///< cohesive bonds on the contact pairs
  /// The deck's mixed-mode law (cs/mat/cohesive_law.hpp).
  mat::CohesiveLaw cohesive_law{mat::CohesiveShape::dugdale, 0.0, 0.2e-6};

  double end_time = 150.0e-9;  ///< [s]
  /// Past end_time the run goes on only while the particle is attached but
  /// moving away, until it separates or turns back, at most to this time [s]
  /// (deck [simulation] max_end_time, as in the SPH run).
  double max_end_time = 300.0e-9;
  int threads = 0;             ///< OpenMP threads, 0 = default
};

/// The deck's impact as asked by the request (velocity, resolution, cohesion
/// and threads from the request when set, the rest from the deck and [fem]).
Problem make_problem(const deck::Case& c, const io::RunRequest& request);

/// Energies [J per metre of depth in plane strain, J in axisymmetry].
struct Energies {
  double kinetic = 0.0;
  double internal = 0.0;  ///< Σ m e_int: stored elastic/EOS energy + heat of plastic work and viscosity
  double plastic = 0.0;   ///< plastic work, cumulative
  double viscous = 0.0;   ///< bulk-viscosity dissipation, cumulative
  double contact = 0.0;   ///< elastic energy held in the penalty springs now
  double cohesive = 0.0;  ///< work done against the cohesive tractions, cumulative
  /// Energy carried out of the model by eroded elements, cumulative: their
  /// internal energy and the kinetic energy of their share of the nodal mass
  /// (the eroded elements are no longer in `kinetic` and `internal`).
  double eroded = 0.0;
  /// The part of `eroded` that was plastic and viscous heat (still counted in
  /// `plastic` and `viscous`, which are cumulative): the elastic energy stored
  /// now is internal − (plastic + viscous − eroded_heat).
  double eroded_heat = 0.0;
  /// Kinetic energy taken out by the substrate's absorbing layer, cumulative.
  double absorbed = 0.0;
  /// What the remeshes' transfers took out of the model (cs/fem/remesh.hpp), cumulative.
  double remap = 0.0;
  /// The conserved sum, with the eroded, the absorbed and the remapped energy as sinks.
  double total() const { return kinetic + internal + contact + cohesive + eroded + absorbed + remap; }
  double stored_elastic() const { return internal - (plastic + viscous - eroded_heat); }
};

class BlockProblem;  // cs/fem/block_problem.hpp

class ExplicitSolver {
public:
  /// The deck's impact: the particle disc on the substrate block.
  explicit ExplicitSolver(const Problem& problem);
  /// A verification problem of rectangular blocks (cs/fem/block_problem.hpp).
  explicit ExplicitSolver(const BlockProblem& problem);
  ~ExplicitSolver();
  ExplicitSolver(const ExplicitSolver&) = delete;
  ExplicitSolver& operator=(const ExplicitSolver&) = delete;

  /// Advances one explicit step, retrying with smaller Δt when an element
  /// would invert. Returns false once the run has failed (see failure()).
  bool step();
  /// Steps until `t_end` or failure; false on failure.
  bool advance_to(double t_end);

  bool failed() const;
  const std::string& failure() const;  ///< "element distortion at t = … ns in …", or ""

  double time() const;
  double time_step() const;  ///< Δt of the next step [s]
  long long n_steps() const;
  std::size_t n_elements() const;
  std::size_t n_nodes() const;
  std::size_t n_eroded() const;  ///< elements eroded so far
  double eroded_mass() const;    ///< their mass [kg/m or kg]
  double eroded_mass(int body) const;  ///< of which of one body
  /// A body's mass before any erosion (Σ element masses) [kg/m or kg].
  double initial_body_mass(int body) const;
  /// One line: eroded elements by cause, % of the mass and of `E0`.
  std::string erosion_summary(double E0) const;

  Energies energies() const;
  /// Work done on the model by prescribed velocities, cumulative [J(/m)].
  double external_work() const;
  /// Work done by the contact forces (penalty and bonds) on the nodes, cumulative [J(/m)]:
  /// −(springs' energy + bonds' work) when the forces are their ledger's gradient.
  double contact_work() const;
  /// What the re-weighting of the Gauss points' masses (ρ̄ dV_q) has moved Σ m_q e_int by,
  /// with no work done, cumulative [J(/m)]: a check on the ledger's internal energy (energies.cpp).
  double reweighted_internal_energy() const;
  /// An observer of the contact's passes (cs/fem/contact_observer.hpp), or
  /// none (nullptr); it changes no result. Set it before the first step.
  void set_contact_observer(ContactObserver* observer);
  /// What the rezones ([fem.experimental] rezone) did so far (cs/fem/rezone.hpp).
  RezoneSummary rezone_summary() const;
  /// What the remeshes ([fem.experimental] remesh) did so far (cs/fem/remesh.hpp).
  RemeshSummary remesh_summary() const;
  /// One remesh of `body` now, whatever the trigger (for tests); false, with
  /// failure() set, when it failed.
  bool remesh_now(int body);
  /// One rezone pass now, whatever the interval and the [fem.experimental] rezone switch
  /// (for tests and diagnostics); returns the nodes it moved. Needs the
  /// edge neighbours: a solver built with rezone or heat conduction on.
  long long rezone_now();
  /// Mass [kg/m or kg], centre of mass and its velocity of one body.
  double body_mass(int body) const;
  std::array<double, 2> body_com_position(int body) const;
  std::array<double, 2> body_com_velocity(int body) const;
  /// Σ ½ m |v|² over one body's nodes [J(/m)].
  double body_kinetic_energy(int body) const;
  /// Bounding box {xmin, ymin, xmax, ymax} of one body's nodes now (orphans of erosion left out).
  std::array<double, 4> body_bounds(int body) const;

  /// Node–segment pairs with a penalty force (in compression) in the last step.
  std::size_t pairs_in_compression() const;
  /// Tributary length (half the adjacent segments) of the intact bonds in the last step [m].
  double bonded_length() const;
  /// Their area: plane strain per unit depth [m²/m], axisymmetric × 2πr [m²].
  double bonded_area() const;
  /// Number of intact cohesive bonds (created and not broken).
  std::size_t intact_bonds() const;
  /// Number of broken cohesive bonds.
  std::size_t broken_bonds() const;
  // Max T, max εp, crater and penetration: measured by the outcome layer
  // from material_points() (cs/impact/impact_metrics.hpp), as for SPH.

  // --- probes for tests
  std::size_t nearest_node(double x, double y) const;
  std::array<double, 2> node_position(std::size_t node) const;
  std::array<double, 2> node_velocity(std::size_t node) const;
  std::array<double, 2> element_centroid(std::size_t element) const;
  int element_body(std::size_t element) const;
  double element_pressure(std::size_t element) const;     ///< mean EOS pressure of its points [Pa]
  double element_temperature(std::size_t element) const;  ///< mean temperature of its points [K]
  double element_stress(std::size_t element, int i, int j) const;  ///< mean Cauchy σ_ij [Pa]

  /// Writes one field frame (HDF5 + the XDMF index that ParaView opens) into dir.
  void write_frame(const std::filesystem::path& dir);
  /// The live nodes (orphans of erosion left out) as the material points of
  /// the outcome layer (cs/impact/material_points.hpp).
  impact::MaterialPoints material_points() const;
  /// Appends the live nodes as one point frame: the material points
  /// (cs/impact/material_point_frames.hpp), the nodal velocity, and damage and
  /// pressure averaged over each node's live elements.
  void write_point_frame(io::PointFrameWriter& writer) const;

  /// Run checkpoints (cs/io/checkpoint.hpp, checkpoint.cpp): every state and
  /// history variable of the nodes, elements, contact and bonds, erosion and
  /// the clock, and the element frames written so far. restore() on a solver
  /// built from the same deck continues bitwise as the saved one; the frame
  /// files in `frames_dir` written after the checkpoint are deleted.
  void save(io::CheckpointWriter& ar);
  void restore(io::CheckpointReader& ar, const std::filesystem::path& frames_dir);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cs::fem
