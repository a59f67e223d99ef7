// The data of the explicit solver, ExplicitSolver::Impl, shared by the files
// that advance it (private to src/). Impl plays the part of the class of a
// deal.II tutorial program; its member functions live in one file per
// responsibility:
//
//   explicit_solver.cpp  setup_system() and step(): the outline of one step,
//                        the time integration (velocity Verlet)
//   element_kernel.cpp   internal_forces(): the Q1/B-bar element, the material
//                        update at the Gauss points, bulk viscosity
//   contact.cpp          the contact surfaces, penalty node-to-segment, cohesion
//   erosion.cpp          erode(), erode_elements() (and the criterion, ledger)
//   time_step.cpp        the stable step, the Δt halvings of a step, the
//                        failure diagnoses
//   absorbing_layer.cpp  the substrate's absorbing layer (its damping, its sink)
//   heat_conduction.cpp  Fourier conduction inside each body (deck option)
//   rezone.cpp           the rezone of crushed elements (deck option)
//   remesh.cpp           the global remesh of a crushed body (deck option)
//   energies.cpp         the energy ledger (Energies)
//   solver_queries.cpp   the public accessors (and the contact observer)
//   solver_output.cpp    frames and material points
//   problem.cpp          make_problem() and the BlockProblem builder
#pragma once

#include "cs/fem/block_problem.hpp"
#include "cs/fem/contact_observer.hpp"
#include "cs/fem/erosion.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/fem/field_transfer.hpp"
#include "cs/fem/remesh.hpp"
#include "cs/fem/rezone.hpp"
#include "mesh_io.hpp"

#include "cs/mat/cohesive_law.hpp"
#include "cs/parallel/balanced_split.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cs::fem {

namespace internal {

using NodeVectors = std::vector<std::array<double, 2>>;

/// A contact surface node's cohesive bond (pass particle → substrate only).
/// It is anchored at the material point ξ of the substrate face (p, q) it
/// last touched; the tangential opening is the node's slide from there.
struct Bond {
  bool created = false;
  std::array<unsigned, 2> anchor_face{0, 0};
  double anchor_xi = 0.0;
  double last_energy = 0.0;  ///< the law's energy per area at the last step [J/m²]
  mat::CohesiveBond state;
};

/// The contact surfaces and the state of their node–segment pairs (contact.cpp).
struct ContactState {
  std::array<std::vector<std::array<unsigned, 2>>, 2> segments;
  std::array<std::vector<unsigned>, 2> surface_nodes;
  std::array<std::vector<double>, 2> segment_h0;  // initial segment lengths
  // Per body and node: the (up to two) segments it is a vertex of, −1 for
  // none; derived from `segments` (index_vertices, contact_search.cpp).
  std::array<std::vector<std::array<long, 2>>, 2> vertex_segments;
  // Outer edges of the initial mesh that are not contact surface (the
  // substrate's base and sides, the axis): they never join it after erosion.
  std::set<std::pair<unsigned, unsigned>> outer_edges;
  std::array<double, 2> bulk_modulus{};
  std::vector<Bond> bonds;                       // per node (used on body 0's surface)
  double energy = 0.0;                           // held in the penalty springs now
  double cohesive_work = 0.0;
  std::size_t n_compression = 0;                 // node–segment pairs with a penalty force, last step
  double bonded_length = 0.0;                    // tributary length of the intact bonds, last step
  double bonded_area = 0.0;                      // their area (× 2πr in axisymmetry), last step
  // Per pass and slave node: penetrating in the last step, and the overlap
  // its pair was created with (≤ 0; penalised is only g − offset < 0).
  std::array<std::vector<char>, 2> penetrating;
  std::array<std::vector<double>, 2> pen_offset;
  std::array<std::vector<double>, 2> pen_last;    // the penalised g − offset of the last step (≤ 0)
  // Surface parts exposed by the last erosion, until the next contact pass.
  bool fresh_pending = false;
  std::vector<char> fresh_node;
  std::array<std::vector<char>, 2> fresh_segment;
};

/// Time, the step and its control (time_step.cpp).
struct StepControl {
  double t = 0.0, dt = 0.0, dt_initial = 0.0;
  double dt_stable0 = 0.0;   // the smallest initial stable step (without the Courant number)
  long long steps = 0;
  long last_inverting = -1;  // the last element that forced a smaller step
  std::string failure;
  NodeVectors x_save, v_save;  // the start of the step, for its retries
};

/// The cumulative works of the energy ledger (energies.cpp).
struct Work {
  double plastic = 0.0, viscous = 0.0;
  double external = 0.0;  // done by the prescribed velocities
  // Done by the contact forces (penalty and bonds) on the nodes, by the
  // trapezoid rule over each step: minus the springs' energy plus the bonds'
  // work when the contact forces are the gradient of what the ledger books
  // (contact.cpp; the check of [fem.experimental] conservative_penalty).
  double contact = 0.0;
};

/// The nearest segment a slave node is in contact with (contact.cpp).
struct SegmentHit {
  long segment = -1;  // −1: none
  double gap = 0.0, xi = 0.0, nx = 0.0, ny = 0.0;
  // The length of the penalty ε = f_s K/h: the face's initial length, or in
  // a concave vertex's wedge the blend of its two faces' (contact_search.cpp).
  double penalty_length = 0.0;
  bool at_vertex = false;  // in a concave vertex's wedge: the vertex is the segment's end at ξ (0 or 1)
};

/// The kinds of a remeshed region's boundary edges (remesh.cpp): a contact
/// surface, the axis, the substrate's base or sides, another outer edge, or
/// an edge inside the body (a patch's, which the mesh outside it shares).
enum EdgeKind : int { kind_contact = 1, kind_axis = 2, kind_base = 3, kind_side = 4, kind_other = 5, kind_interior = 6 };

/// A body's new boundary for gmsh (remesh.cpp): its points, each with the
/// old node it is (−1: a new point on an old edge), and each edge's kind.
struct RemeshSkeleton {
  std::vector<Point2> loop;
  std::vector<long> loop_old;
  std::vector<int> kind;
};

/// A Gauss point's state as the remaps carry it (rezone.cpp, remesh_body.cpp):
/// s (xx, yy, zz, xy), p, εp, T, D, e_int, σ (xx, yy, xy, zz).
constexpr int n_point_fields = 13;

inline void pack_point(const mat::PointState& s, const std::array<double, 4>& sigma, double* f) {
  const double v[n_point_fields] = {s.s(0, 0), s.s(1, 1), s.s(2, 2), s.s(0, 1), s.p,        s.eqps,  s.T,
                                    s.damage,  s.e_int,   sigma[0],  sigma[1],  sigma[2], sigma[3]};
  for (int k = 0; k < n_point_fields; ++k) f[k] = v[k];
}

inline void unpack_point(const double* f, mat::PointState& s, std::array<double, 4>& sigma) {
  s.s = mat::Mat3::Zero();
  s.s(0, 0) = f[0], s.s(1, 1) = f[1], s.s(2, 2) = f[2], s.s(0, 1) = s.s(1, 0) = f[3];
  s.p = f[4], s.eqps = f[5], s.T = f[6], s.damage = f[7], s.e_int = f[8];
  s.failed = s.damage >= 1.0;
  sigma = {f[9], f[10], f[11], f[12]};
}

/// What the remeshes keep (remesh.cpp).
struct RemeshState {
  std::array<long long, 2> last_step{-1000000000LL, -1000000000LL};
  /// Each body's initial mesh (reference positions) and its cells' sizes
  /// √A: the size field of every remesh.
  std::array<RemapMesh, 2> initial;
  std::array<std::vector<double>, 2> initial_cell_size;
  std::array<double, 2> initial_size{0.0, 0.0};  // the mean
  std::array<double, 2> dt_born{0.0, 0.0};       // each body's smallest element step when its mesh was made
  double absorbed_gone = 0.0;    // node_absorbed of the nodes a remesh replaced
  double reweighted_gone = 0.0;  // el_reweighted of the elements it replaced
  RemeshSummary summary;         // summary.remap is the ledger's sink
};

}  // namespace internal

struct ExplicitSolver::Impl {
  using NodeVectors = internal::NodeVectors;

  Problem problem;
  BlockLayout layout;  // empty: the deck's impact mesh
  bool axi;
  internal::MeshIo mesh_io;
  std::array<mat::MaterialModel, 2> models;
  const mat::CohesiveLaw& cohesive_law() const { return problem.cohesive_law; }
  /// Threads only pay off above a few hundred elements: each step opens
  /// five parallel regions, and their barriers cost more than a small mesh's work.
  bool parallel = false;

  // Nodes (vertex-indexed).
  std::size_t n_nodes = 0;
  NodeVectors x, v, a, f_int, f_con;
  std::vector<double> mass;
  std::vector<int> node_body;
  std::vector<std::array<char, 2>> fixed;  // component held
  NodeVectors v_fixed;                     // its prescribed velocity
  std::vector<int> active_elements;        // adjacent elements not eroded
  std::vector<char> orphan;                // no element left (eroded away)
  std::vector<double> damping_rate;        // absorbing layer k [1/s] (0 outside it)
  std::vector<double> node_absorbed;       // kinetic energy it took from the node, cumulative

  // Elements.
  std::size_t n_el = 0;
  std::vector<std::array<unsigned, 4>> conn;
  std::vector<int> el_body;
  std::vector<double> el_mass, el_length, el_dt;
  std::vector<std::array<double, 4>> el_node_mass;  // the element's share of each node's lumped mass
  std::vector<double> el_heat;                      // plastic + viscous work done in it, cumulative
  // Σ over the steps of e_int Δm_q at its points: the points' masses are
  // ρ̄ dV_q (the element's mean density, B-bar), so they shift as the element
  // deforms, and Σ m_q e_int moves by this with no work done (energies.cpp).
  std::vector<double> el_reweighted;
  std::vector<std::array<double, 2>> el_work;       // its plastic and viscous work of this step
  std::vector<double> node_work_ext;                // the support's work on a node this step
  std::vector<double> el_jratio;                    // J_min/J_max of its Gauss points at x^{n+1}
  std::vector<char> eroded;
  // The element loop's split between threads (element_kernel.cpp); it changes
  // no result, so it is not checkpointed.
  cs::parallel::BalancedSplit element_split;
  std::vector<std::array<double, 8>> f_el;  // element nodal forces
  std::vector<mat::PointState> state;       // 4 per element
  std::vector<std::array<double, 4>> sigma; // xx, yy, xy, zz per point
  std::vector<double> qp_mass;              // ρ dV per point
  // Node → (element, local node) adjacency for the force gather.
  std::vector<unsigned> adj_start, adj_item;

  // Each element's neighbour across each of its edges (same body; −1: none)
  // and, per edge, the neighbour's local indices of the edge's two nodes
  // (q1_edges order): the subcell faces of heat conduction and of the rezone.
  // Built when either is on (setup_edge_neighbors, heat_conduction.cpp).
  std::vector<std::array<long, 4>> el_edge_neighbor;
  std::vector<std::array<std::array<unsigned char, 2>, 4>> el_edge_neighbor_local;
  // Heat conduction between the Gauss points' subcells (heat_conduction.cpp):
  // on when a body conducts. The flows are rebuilt from the point
  // temperatures every step, so none is checkpointed.
  bool conducting = false;
  std::vector<double> qp_heat_rate;                   // Σ_j Q_qj into each point [W(/m)]
  RezoneSummary rezone_totals;                        // what the rezones did (rezone.cpp)
  internal::RemeshState remesh_state;                 // what the remeshes keep (remesh.cpp)
  std::vector<double> el_quality0;                    // shape quality when its mesh was made (remesh.cpp)

  internal::ContactState contact;
  ContactObserver* observer = nullptr;  // a diagnostic's, or none (contact_observer.hpp)
  internal::StepControl clock;
  internal::Work work;
  ErosionCriterion erosion_criterion;
  ErosionLedger ledger;

  Impl(const Problem& p, const BlockLayout& blocks);

  // ---- setup (explicit_solver.cpp, contact.cpp, time_step.cpp)
  void setup_system();
  /// Every node and element array sized for n_nodes and n_el, zeroed.
  void allocate_arrays();
  void setup_masses_and_states();
  void setup_adjacency();
  void setup_boundary_conditions();
  void hold_supports();                             // the held components, from the mesh's node lists
  void setup_remesh();                              // (remesh.cpp)
  void setup_contact();
  void setup_time_step();
  void setup_absorbing_layer();                     // (absorbing_layer.cpp)
  void setup_heat_conduction();                     // (heat_conduction.cpp)
  void setup_edge_neighbors();                      // (heat_conduction.cpp)

  // ---- one step (explicit_solver.cpp) and its parts
  bool step();
  void integrate();                                 // 1. v^{n+½}, x^{n+1}
  bool take_trial_positions();                      // 1–2 with the Δt halvings (time_step.cpp)
  long check_geometry(double& worst_det) const;     // 2. (time_step.cpp)
  double internal_forces();                         // 3. (element_kernel.cpp)
  double element_forces(std::size_t e, double step_dt, double& w_plastic, double& w_visc);
  /// 3b. Conduction of the step (heat_conduction.cpp); returns its stable step.
  double conduct_heat();
  /// The points' heat rates now; returns the stable step, divided by the
  /// Courant number that choose_next_step applies.
  double heat_rates();
  void contact_forces();                            // 4. (contact.cpp)
  internal::SegmentHit nearest_segment(int master, double px, double py) const;  // (contact_search.cpp)
  internal::SegmentHit vertex_hit(int master, std::size_t j, double xi, double px, double py) const;
  void index_vertices();
  /// −e_n ∂A_n/∂x of the penalty springs on the slave body's surface ([fem.experimental] conservative_penalty).
  void area_gradient_forces(int slave, const std::vector<double>& energy_density);
  double contact_force_dot_displacement() const;
  void finish_step();                               // 5. a^{n+1}, v^{n+1}
  void absorb();                                    // 5b. the absorbing layer (absorbing_layer.cpp)
  void erode_elements(double& dt_stable);           // 6. (erosion.cpp)
  /// 7. With [fem.experimental] rezone, every rezone_interval steps (rezone.cpp).
  void rezone(double& dt_stable);
  long long smooth_nodes(NodeVectors& x_new, std::vector<char>& moved);
  /// 8. With [fem.experimental] remesh, each body whose mesh has crushed (remesh.cpp);
  /// false, with the failure set, when a remesh failed.
  bool remesh(double& dt_stable);
  bool remesh_due(int body) const;
  /// Element e's stable step below dt_share × its body's smallest when its
  /// mesh was made, or its shape quality below quality_share × its own then.
  bool crushed(std::size_t e, double dt_share, double quality_share) const;
  /// A new mesh of body `body`, of the patch of it round the other body
  /// (the substrate's impact zone) or of all of it (remesh_body.cpp).
  void remesh_body(int body, bool patch);
  std::vector<std::size_t> remesh_region(int body, bool patch) const;
  internal::RemeshSkeleton remesh_skeleton(int body, const std::vector<unsigned>& loop,
                                           const std::function<double(double, double)>& size) const;
  Point2 face_velocity(std::size_t e, int ka, int kb) const;
  std::array<Point2, 4> element_points(std::size_t e, const NodeVectors& pos) const;
  /// Element e's nodal forces from its stresses (sigma) at x, without a
  /// material update; its length, quality and stable step at x (element_kernel.cpp).
  void stress_forces(std::size_t e);
  void erode(std::size_t e, ErosionCause cause);
  void rebuild_surfaces();                          // (contact.cpp)
  /// Breaks node n's bond (its work so far stays booked).
  void break_bond(unsigned n);
  /// Breaks the bonds whose anchor face is no longer a substrate surface.
  void break_bonds_on_lost_faces();
  /// Node → its index among the live nodes (orphans of erosion: −1), in
  /// node order: the order of material_points() and of the point frames
  /// (solver_output.cpp).
  std::vector<long> live_node_index() const;
  bool state_is_finite(double dt_stable);           // (time_step.cpp)
  bool choose_next_step(double dt_stable);          // (time_step.cpp)

  Energies energies() const;                        // (energies.cpp)

  // ---- small helpers
  void hold(unsigned n, int c, double value) {
    fixed[n][c] = 1;
    v_fixed[n][c] = value;
  }
  void gather(std::size_t e, const NodeVectors& pos, double (&ex)[4], double (&ey)[4]) const {
    for (int k = 0; k < 4; ++k) {
      ex[k] = pos[conn[e][k]][0];
      ey[k] = pos[conn[e][k]][1];
    }
  }
  /// Node n's internal force: its elements' forces, in adjacency order.
  std::array<double, 2> gathered_force(std::size_t n) const {
    double fx = 0.0, fy = 0.0;
    for (unsigned k = adj_start[n]; k < adj_start[n + 1]; ++k) {
      const unsigned item = adj_item[k];
      fx += f_el[item / 4][2 * (item % 4)];
      fy += f_el[item / 4][2 * (item % 4) + 1];
    }
    return {fx, fy};
  }
  std::array<double, 2> centroid(std::size_t e) const {
    double cx = 0.0, cy = 0.0;
    for (unsigned n : conn[e]) cx += 0.25 * x[n][0], cy += 0.25 * x[n][1];
    return {cx, cy};
  }
};

}  // namespace cs::fem
