// Explicit updated-Lagrangian dynamics on the flat arrays of the mesh.
//
// The program follows the structure of a deal.II tutorial: the constructor
// does setup_system() (mesh, DoFs, lumped mass, material states, boundary
// conditions, the first stable step), and step() is one explicit step of
//
//   1. integrate():       v^{n+½} = v^n + ½Δt a^n,  x^{n+1} = x^n + Δt v^{n+½}
//   2. check_geometry():  det J > 0 at every Gauss point of x^{n+1}; else the
//                         step is retried from x^n with Δt/2 (up to
//                         max_step_retries times), then the run stops with a
//                         diagnosis (or, with erosion on, the element goes and
//                         the step is taken again).
//                         An element going concave also shrinks its stable
//                         step (characteristic_length()); a step that falls
//                         below 1e-3 of the initial one stops the run with the
//                         same "element distortion at t = …" diagnosis.
//   3. internal_forces(): strain and spin increments at x^{n+½}, the shared
//                         material update, mean-dilatation pressure and bulk
//                         viscosity, f_int at x^{n+1}; the next stable Δt
//   4. contact_forces():  two-pass penalty node-to-segment (frictionless,
//                         ε = f_s K/h per pass, force ε g × tributary area),
//                         Dugdale–Barenblatt bonds (cs/mat/cohesive_law.hpp)
//                         on the particle-node → substrate-segment pairs of
//                         pass 1: a node that touched carries a bond that pulls
//                         with σc × its tributary area while 0 < g < δc
//   5. finish_step():     a^{n+1} = (f_c − f_int)/m, v^{n+1} = v^{n+½} + ½Δt a^{n+1}
//   6. erode_elements():  with [fem] erosion on, the elements that meet the
//                         criterion of cs/fem/erosion.hpp (a folding corner, a
//                         collapsed stable step) leave the model: their share
//                         of the nodal masses goes with them (a node left with
//                         none is an orphan and drops out), their internal
//                         energy and the kinetic energy of that mass are booked
//                         as the "eroded" sink of the energy balance, and the
//                         contact surfaces are rebuilt from the remaining
//                         elements. A pair on a newly exposed face that starts
//                         overlapped is penalised only for penetration beyond
//                         the overlap it was created with (LS-DYNA's IGNORE = 1),
//                         otherwise its penalty spring would start loaded and
//                         inject energy.
//
// Velocity Verlet is the central-difference method written at integer steps;
// it is second-order accurate and, with a lumped mass, conserves energy to
// O(Δt²) (Belytschko, Liu & Moran, Nonlinear Finite Elements, 2000, §6.2).
//
// Element: bilinear quadrilateral (FE_Q(1)), 2×2 Gauss points, the volumetric
// part of the strain rate replaced by its element mean (mean dilatation /
// B-bar; Nagtegaal, Parks & Rice 1974; Hughes 1980), so that nearly
// incompressible plastic flow does not lock. In axisymmetry (x = r, y = z)
// the hoop strain rate is v_r/r and volumes carry 2πr.
#include "cs/fem/explicit_solver.hpp"

#include "cs/fem/erosion.hpp"
#include "mesh_io.hpp"

#include "cs/impact/material_point_frames.hpp"
#include "cs/mat/cohesive_law.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace cs::fem {

namespace {

constexpr double two_pi = 2.0 * M_PI;
constexpr double g_pt = 0.57735026918962576451;  // 1/√3

/// Natural coordinates of the nodes (deal.II lexicographic order) and of the
/// 2×2 Gauss points (weights 1).
constexpr double node_xi[4] = {-1.0, 1.0, -1.0, 1.0};
constexpr double node_eta[4] = {-1.0, -1.0, 1.0, 1.0};
constexpr double qp_xi[4] = {-g_pt, g_pt, -g_pt, g_pt};
constexpr double qp_eta[4] = {-g_pt, -g_pt, g_pt, g_pt};

/// Shape functions and their natural derivatives at the Gauss points.
struct Q1Table {
  double N[4][4], dxi[4][4], deta[4][4];  // [qp][node]
  Q1Table() {
    for (int q = 0; q < 4; ++q)
      for (int a = 0; a < 4; ++a) {
        N[q][a] = 0.25 * (1 + node_xi[a] * qp_xi[q]) * (1 + node_eta[a] * qp_eta[q]);
        dxi[q][a] = 0.25 * node_xi[a] * (1 + node_eta[a] * qp_eta[q]);
        deta[q][a] = 0.25 * node_eta[a] * (1 + node_xi[a] * qp_xi[q]);
      }
  }
};
const Q1Table q1;

/// Geometry of one element at one configuration: shape-function gradients,
/// radius and volume weight of each Gauss point.
struct ElementGeometry {
  double gx[4][4], gy[4][4];  // [qp][node] ∂N/∂x, ∂N/∂y
  double r[4];                // radius of the point (axisymmetry)
  double dV[4];               // det J (× 2πr in axisymmetry)
  double min_det, max_det;
};

inline ElementGeometry element_geometry(const double (&ex)[4], const double (&ey)[4], bool axi) {
  ElementGeometry g;
  g.min_det = std::numeric_limits<double>::max();
  g.max_det = -std::numeric_limits<double>::max();
  for (int q = 0; q < 4; ++q) {
    double x_xi = 0, x_eta = 0, y_xi = 0, y_eta = 0, r = 0;
    for (int a = 0; a < 4; ++a) {
      x_xi += ex[a] * q1.dxi[q][a];
      x_eta += ex[a] * q1.deta[q][a];
      y_xi += ey[a] * q1.dxi[q][a];
      y_eta += ey[a] * q1.deta[q][a];
      r += ex[a] * q1.N[q][a];
    }
    const double det = x_xi * y_eta - x_eta * y_xi;
    g.min_det = std::min(g.min_det, det);
    g.max_det = std::max(g.max_det, det);
    const double inv = 1.0 / det;
    for (int a = 0; a < 4; ++a) {
      g.gx[q][a] = (y_eta * q1.dxi[q][a] - y_xi * q1.deta[q][a]) * inv;
      g.gy[q][a] = (-x_eta * q1.dxi[q][a] + x_xi * q1.deta[q][a]) * inv;
    }
    g.r[q] = r;
    g.dV[q] = axi ? det * two_pi * r : det;
  }
  return g;
}

inline double min_det_j(const double (&ex)[4], const double (&ey)[4]) {
  double m = std::numeric_limits<double>::max();
  for (int q = 0; q < 4; ++q) {
    double x_xi = 0, x_eta = 0, y_xi = 0, y_eta = 0;
    for (int a = 0; a < 4; ++a) {
      x_xi += ex[a] * q1.dxi[q][a];
      x_eta += ex[a] * q1.deta[q][a];
      y_xi += ey[a] * q1.dxi[q][a];
      y_eta += ey[a] * q1.deta[q][a];
    }
    m = std::min(m, x_xi * y_eta - x_eta * y_xi);
  }
  return m;
}

/// Characteristic length for the stable step: area over the longer diagonal
/// (exact h/√2 for a square, the Q1 lumped-mass limit; cf. LS-DYNA), with the
/// area taken as 4 × the smallest Gauss-point det J, so that an element going
/// concave (one corner's det J → 0 while its area stays finite) shows up as a
/// shrinking length, hence a shrinking stable step, before it inverts.
inline double characteristic_length(const double (&ex)[4], const double (&ey)[4], double min_det) {
  // Lexicographic order: the diagonals are 0–3 and 1–2.
  const double d1 = std::hypot(ex[3] - ex[0], ey[3] - ey[0]);
  const double d2 = std::hypot(ex[2] - ex[1], ey[2] - ey[1]);
  return 4.0 * std::max(min_det, 0.0) / std::max(d1, d2);
}

std::string micro(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v * 1e6);
  return b;
}
std::string nano(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v * 1e9);
  return b;
}

/// The edges of a Q1 element (lexicographic vertex order), and an edge's
/// orientation-free key.
constexpr int q1_edges[4][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}};
inline std::pair<unsigned, unsigned> edge_key(unsigned p, unsigned q) {
  return {std::min(p, q), std::max(p, q)};
}

/// A contact surface node's cohesive bond (pass particle → substrate only).
struct Bond {
  bool created = false;
  double last_opening = 0.0;
  mat::CohesiveBond state;
};

}  // namespace

Problem make_problem(const deck::Case& c, const io::RunRequest& request) {
  // The mesher builds a disc (sphere) on a deformable block; the peer decks'
  // bars and rigid plates (benchmarks/peer/) are SPH-only.
  if (c.particle.shape != deck::ParticleShape::disc)
    throw std::invalid_argument("the FEM reference meshes a disc particle only, the deck's is a " +
                                std::string(deck::to_string(c.particle.shape)));
  if (c.substrate.rigid)
    throw std::invalid_argument("the FEM reference has no rigid substrate (substrate.rigid = true)");
  Problem p;
  p.geometry = c.geometry;
  p.bodies[0] = {deck::particle_material(c), c.particle.temperature};
  p.bodies[1] = {deck::substrate_material(c), c.substrate.temperature};
  p.model.plasticity = c.simulation.plasticity;
  p.model.damage_mode =
      c.simulation.damage_degradation ? mat::DamageMode::degrade : mat::DamageMode::indicator;
  p.options = parse_fem_options(c);
  p.particle_diameter = c.particle.diameter;
  p.gap = c.impact.gap;
  p.impact_velocity = request.velocity > 0.0 ? request.velocity : c.impact.velocity;
  p.resolution = request.resolution > 0 ? request.resolution : c.simulation.resolution;
  p.substrate_width = c.substrate.width;
  p.substrate_depth = c.substrate.depth;
  p.fix_base = c.substrate.fix_base;
  p.fix_sides = c.substrate.fix_sides;
  p.cohesion = request.cohesion;
  p.cohesive_traction = c.cohesion.traction;
  p.critical_opening = c.cohesion.critical_opening;
  p.end_time = c.simulation.end_time;
  p.max_end_time = c.simulation.max_end_time;
  p.threads = request.threads;
  return p;
}

// ---------------------------------------------------------------------------

struct ExplicitSolver::Impl {
  Problem problem;
  bool axi;
  internal::MeshIo mesh_io;
  std::array<mat::MaterialModel, 2> models;
  mat::DugdaleBarenblatt cohesive_law;

  // Nodes (vertex-indexed).
  std::size_t n_nodes = 0;
  std::vector<std::array<double, 2>> x, v, a, f_int, f_con;
  std::vector<double> mass;
  std::vector<int> node_body;
  std::vector<std::array<char, 2>> fixed;        // component held
  std::vector<std::array<double, 2>> v_fixed;     // its prescribed velocity
  std::vector<std::array<double, 2>> x_save, v_save;

  // Elements.
  std::size_t n_el = 0;
  std::vector<std::array<unsigned, 4>> conn;
  std::vector<int> el_body;
  std::vector<double> el_mass, el_length, el_dt;
  std::vector<std::array<double, 4>> el_node_mass;  // the element's share of each node's lumped mass
  std::vector<double> el_heat;                      // plastic + viscous work done in it, cumulative
  std::vector<double> el_jratio;                    // J_min/J_max of its Gauss points at x^{n+1}
  std::vector<char> eroded;
  std::vector<std::array<double, 8>> f_el;        // element nodal forces
  std::vector<mat::PointState> state;             // 4 per element
  std::vector<std::array<double, 4>> sigma;       // xx, yy, xy, zz per point
  std::vector<double> qp_mass;                    // ρ dV per point
  // Node → (element, local node) adjacency for the force gather.
  std::vector<unsigned> adj_start, adj_item;

  // Contact.
  std::array<std::vector<std::array<unsigned, 2>>, 2> segments;
  std::array<std::vector<unsigned>, 2> surface_nodes;
  std::array<std::vector<double>, 2> segment_h0;  // initial segment lengths
  // Outer edges of the initial mesh that are not contact surface (the
  // substrate's base and sides, the axis): they never join it after erosion.
  std::set<std::pair<unsigned, unsigned>> outer_edges;
  std::array<double, 2> bulk_modulus{};
  std::vector<Bond> bonds;                       // per node (used on body 0's surface)
  double contact_energy = 0.0, cohesive_work = 0.0, max_pen = 0.0;
  bool contact_now = false;
  std::size_t n_pairs = 0;                       // node–segment pairs with a force, last step
  std::size_t n_compression = 0;                 // of which with a penalty force (in compression)
  double bonded_length = 0.0;                    // tributary length of the intact bonds, last step
  // Per pass and slave node: penetrating in the last step, and the overlap
  // its pair was created with (≤ 0; penalised is only g − offset < 0).
  std::array<std::vector<char>, 2> penetrating;
  std::array<std::vector<double>, 2> pen_offset;
  // Surface parts exposed by the last erosion, until the next contact pass.
  bool fresh_pending = false;
  std::vector<char> fresh_node;
  std::array<std::vector<char>, 2> fresh_segment;

  // Time and energy.
  double t = 0.0, dt = 0.0, dt_initial = 0.0;
  long long steps = 0;
  double plastic_work = 0.0, viscous_work = 0.0, external_work = 0.0;
  ErosionCriterion erosion_criterion;
  ErosionLedger ledger;
  double dt_stable0 = 0.0;  // the smallest initial stable step (without the Courant number)
  std::string failure;
  /// Threads only pay off above a few hundred elements: each step opens
  /// five parallel regions, and their barriers cost more than a small mesh's work.
  bool parallel = false;
  long last_inverting = -1;  // the last element that forced a smaller step
  std::vector<int> active_elements;  // per node: adjacent elements not eroded
  std::vector<char> orphan;          // per node: no element left (eroded away)

  explicit Impl(const Problem& p)
      : problem(p), axi(p.geometry == deck::Geometry::axisymmetric), mesh_io(p),
        models{mat::MaterialModel(p.bodies[0].material, p.model),
               mat::MaterialModel(p.bodies[1].material, p.model)} {
    if (p.threads > 0) omp_set_num_threads(p.threads);
    if (p.cohesion) cohesive_law = mat::DugdaleBarenblatt(p.cohesive_traction, p.critical_opening);
    setup_system();
  }

  // ---- setup ---------------------------------------------------------------
  void setup_system() {
    const internal::FlatMesh& m = mesh_io.mesh();
    n_nodes = m.x.size();
    n_el = m.cells.size();
    x = m.x;
    v.assign(n_nodes, {0.0, 0.0});
    a = f_int = f_con = v;
    mass.assign(n_nodes, 0.0);
    node_body.assign(n_nodes, 0);
    fixed.assign(n_nodes, {0, 0});
    v_fixed.assign(n_nodes, {0.0, 0.0});
    conn = m.cells;
    el_body = m.cell_body;
    el_mass.assign(n_el, 0.0);
    el_length.assign(n_el, 0.0);
    el_dt.assign(n_el, std::numeric_limits<double>::max());
    el_node_mass.assign(n_el, {0.0, 0.0, 0.0, 0.0});
    el_heat.assign(n_el, 0.0);
    el_jratio.assign(n_el, 1.0);
    eroded.assign(n_el, 0);
    f_el.assign(n_el, {});
    sigma.assign(4 * n_el, {0.0, 0.0, 0.0, 0.0});
    qp_mass.assign(4 * n_el, 0.0);
    state.resize(4 * n_el);

    // Lumped (row-sum) mass, element masses, point masses, initial states.
    for (std::size_t e = 0; e < n_el; ++e) {
      const int b = el_body[e];
      const double rho0 = problem.bodies[b].material.rho0;
      double ex[4], ey[4];
      gather(e, x, ex, ey);
      const ElementGeometry g = element_geometry(ex, ey, axi);
      if (g.min_det <= 0.0) throw std::logic_error("fem: inverted element in the initial mesh");
      for (int q = 0; q < 4; ++q) {
        const double mq = rho0 * g.dV[q];
        qp_mass[4 * e + q] = mq;
        el_mass[e] += mq;
        for (int k = 0; k < 4; ++k) el_node_mass[e][k] += mq * q1.N[q][k];
        state[4 * e + q] = models[b].initial_state(problem.bodies[b].temperature);
      }
      for (int k = 0; k < 4; ++k) {
        mass[conn[e][k]] += el_node_mass[e][k];
        node_body[conn[e][k]] = b;
      }
      el_length[e] = characteristic_length(ex, ey, g.min_det);
    }

    // Node → element adjacency (for a race-free, deterministic force gather).
    adj_start.assign(n_nodes + 1, 0);
    for (const auto& c : conn)
      for (unsigned n : c) ++adj_start[n + 1];
    for (std::size_t i = 0; i < n_nodes; ++i) adj_start[i + 1] += adj_start[i];
    adj_item.resize(adj_start.back());
    std::vector<unsigned> fill(adj_start.begin(), adj_start.end() - 1);
    for (std::size_t e = 0; e < n_el; ++e)
      for (unsigned k = 0; k < 4; ++k) adj_item[fill[conn[e][k]]++] = static_cast<unsigned>(4 * e + k);

    // Initial velocities and boundary conditions.
    if (problem.blocks.empty()) {
      for (std::size_t i = 0; i < n_nodes; ++i)
        if (node_body[i] == 0) v[i] = {0.0, -problem.impact_velocity};
      if (problem.fix_base)
        for (unsigned n : m.base_nodes) hold(n, 0, 0.0), hold(n, 1, 0.0);
      if (problem.fix_sides)
        for (unsigned n : m.side_nodes) hold(n, 0, 0.0);
    } else {
      // Each block's velocity on its nodes (blocks do not share nodes).
      for (std::size_t i = 0; i < n_nodes; ++i)
        for (const Block& blk : problem.blocks) {
          const double eps = 1e-9 * (blk.x1 - blk.x0);
          if (node_body[i] == blk.body && x[i][0] >= blk.x0 - eps && x[i][0] <= blk.x1 + eps &&
              x[i][1] >= blk.y0 - eps && x[i][1] <= blk.y1 + eps)
            v[i] = {blk.vx, blk.vy};
        }
      if (problem.uniaxial_x)
        for (std::size_t i = 0; i < n_nodes; ++i) hold(static_cast<unsigned>(i), 1, 0.0);
      if (problem.drive_left)
        for (unsigned n : m.left_nodes) hold(n, 0, problem.drive_velocity);
    }
    if (axi)
      for (unsigned n : m.axis_nodes) hold(n, 0, 0.0);
    for (std::size_t i = 0; i < n_nodes; ++i)
      for (int c = 0; c < 2; ++c)
        if (fixed[i][c]) v[i][c] = v_fixed[i][c];

    // Contact surfaces.
    for (int b = 0; b < 2; ++b) {
      segments[b] = m.segments[b];
      std::vector<char> on(n_nodes, 0);
      for (const auto& s : segments[b]) {
        on[s[0]] = on[s[1]] = 1;
        segment_h0[b].push_back(std::hypot(x[s[1]][0] - x[s[0]][0], x[s[1]][1] - x[s[0]][1]));
      }
      for (std::size_t i = 0; i < n_nodes; ++i)
        if (on[i]) surface_nodes[b].push_back(static_cast<unsigned>(i));
      bulk_modulus[b] = problem.bodies[b].material.bulk_modulus();
    }
    {
      std::map<std::pair<unsigned, unsigned>, int> count;
      for (const auto& c : conn)
        for (const auto& ed : q1_edges) ++count[edge_key(c[ed[0]], c[ed[1]])];
      std::set<std::pair<unsigned, unsigned>> contact;
      for (int b = 0; b < 2; ++b)
        for (const auto& sg : segments[b]) contact.insert(edge_key(sg[0], sg[1]));
      for (const auto& [key, k] : count)
        if (k == 1 && !contact.count(key)) outer_edges.insert(key);
    }
    bonds.assign(n_nodes, Bond{});
    parallel = n_el >= 1000 && omp_get_max_threads() > 1;
    active_elements.assign(n_nodes, 0);
    for (const auto& c : conn)
      for (unsigned n : c) ++active_elements[n];
    orphan.assign(n_nodes, 0);
    for (int pass = 0; pass < 2; ++pass) {
      penetrating[pass].assign(n_nodes, 0);
      pen_offset[pass].assign(n_nodes, 0.0);
      fresh_segment[pass].assign(segments[pass].size(), 0);
    }
    fresh_node.assign(n_nodes, 0);
    erosion_criterion.min_jacobian_ratio = problem.options.erosion_jacobian_ratio;
    erosion_criterion.min_dt_ratio = problem.options.erosion_dt_ratio;
    erosion_criterion.max_eqps = problem.options.erosion_eqps;
    erosion_criterion.damage = problem.model.damage_mode == mat::DamageMode::degrade;

    // The first stable step, from the reference sound speeds.
    double dt0 = std::numeric_limits<double>::max();
    for (std::size_t e = 0; e < n_el; ++e)
      dt0 = std::min(dt0, el_length[e] / problem.bodies[el_body[e]].material.longitudinal_wave_speed());
    dt_stable0 = dt0;
    dt = dt_initial = problem.options.cfl * dt0;
  }

  void hold(unsigned n, int c, double value) {
    fixed[n][c] = 1;
    v_fixed[n][c] = value;
  }

  void gather(std::size_t e, const std::vector<std::array<double, 2>>& pos, double (&ex)[4],
              double (&ey)[4]) const {
    for (int k = 0; k < 4; ++k) {
      ex[k] = pos[conn[e][k]][0];
      ey[k] = pos[conn[e][k]][1];
    }
  }

  // ---- one step --------------------------------------------------------------
  bool step() {
    if (!failure.empty()) return false;
    x_save = x;
    v_save = v;
    long bad = -1;
    double bad_det = 0.0;
    for (int attempt = 0;; ++attempt) {
      integrate();
      bad = check_geometry(bad_det);
      if (bad < 0) break;
      last_inverting = bad;
      if (attempt < problem.options.max_step_retries) {
        x = x_save;
        v = v_save;
        dt *= 0.5;
        continue;
      }
      if (problem.options.erosion) {
        // The last resort: the element goes from the start-of-step state and
        // the step is tried again (with the halved Δt).
        x = x_save;
        v = v_save;
        erode(static_cast<std::size_t>(bad), ErosionCause::inversion);
        rebuild_surfaces();
        x_save = x;
        v_save = v;
        attempt = -1;
        continue;
      }
      x = x_save;
      v = v_save;
      const auto c = centroid(static_cast<std::size_t>(bad));
      failure = "element distortion at t = " + nano(t) + " ns: element " + std::to_string(bad) +
                " (" + (el_body[bad] == 0 ? "particle" : "substrate") + ", centre (" + micro(c[0]) +
                ", " + micro(c[1]) + ") um) has det J = " + std::to_string(bad_det) +
                " after " + std::to_string(problem.options.max_step_retries) +
                " step halvings (dt = " + nano(dt) + " ns)";
      return false;
    }
    double dt_stable = internal_forces();
    contact_forces();
    finish_step();
    t += dt;
    ++steps;
    if (problem.options.erosion) erode_elements(dt_stable);

    // NaN guard on the nodal velocities (a cheap norm).
    double ke = 0.0;
    for (std::size_t i = 0; i < n_nodes; ++i) ke += v[i][0] * v[i][0] + v[i][1] * v[i][1];
    if (!std::isfinite(ke) || !std::isfinite(dt_stable)) {
      std::size_t worst = 0;
      for (std::size_t i = 0; i < n_nodes; ++i)
        if (!std::isfinite(v[i][0]) || !std::isfinite(v[i][1])) {
          worst = i;
          break;
        }
      failure = "NaN in the nodal velocity at t = " + nano(t) + " ns (node " + std::to_string(worst) +
                ", " + (node_body[worst] == 0 ? "particle" : "substrate") + ")";
      return false;
    }
    // Next step: the stable one, but never growing by more than 10 % per step.
    dt = std::min(problem.options.cfl * dt_stable, 1.1 * dt);
    if (dt < 1.0e-3 * dt_initial) {
      const std::size_t e =
          last_inverting >= 0 ? static_cast<std::size_t>(last_inverting)
                              : static_cast<std::size_t>(std::min_element(el_dt.begin(), el_dt.end()) -
                                                         el_dt.begin());
      const auto c = centroid(e);
      failure = "element distortion at t = " + nano(t) + " ns (time-step collapse): element " +
                std::to_string(e) + " (" + (el_body[e] == 0 ? "particle" : "substrate") +
                ", centre (" + micro(c[0]) + ", " + micro(c[1]) + ") um) allows dt = " + nano(dt) +
                " ns, below 1e-3 of the initial " + nano(dt_initial) + " ns";
      return false;
    }
    return true;
  }

  // 1. Half-step velocity and new positions.
  void integrate() {
    const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t i = 0; i < n_nodes; ++i)
      for (int c = 0; c < 2; ++c) {
        v[i][c] = fixed[i][c] ? v_fixed[i][c] : v[i][c] + h * a[i][c];
        x[i][c] += dt * v[i][c];
      }
  }

  // 2. The smallest det J of the new configuration; −1 when all are positive.
  long check_geometry(double& worst_det) const {
    long bad = -1;
    double worst = 0.0;
#pragma omp parallel if (parallel)
    {
      long my_bad = -1;
      double my_worst = 0.0;
#pragma omp for schedule(static) nowait
      for (std::size_t e = 0; e < n_el; ++e) {
        if (eroded[e]) continue;
        double ex[4], ey[4];
        gather(e, x, ex, ey);
        const double d = min_det_j(ex, ey);
        if (!(d > 0.0) && (my_bad < 0 || d < my_worst)) {
          my_bad = static_cast<long>(e);
          my_worst = d;
        }
      }
#pragma omp critical
      if (my_bad >= 0 && (bad < 0 || my_worst < worst)) {
        bad = my_bad;
        worst = my_worst;
      }
    }
    worst_det = worst;
    return bad;
  }

  // 3. Internal forces; returns the stable step of the new configuration.
  double internal_forces() {
    const double C0 = problem.options.q_quadratic, C1 = problem.options.q_linear;
    const double step_dt = dt;
    double dt_min = std::numeric_limits<double>::max();
    double w_plastic = 0.0, w_visc = 0.0;
    // One parallel region for the element loop and the nodal gather (their
    // barrier is the implicit one of the first loop): each region's fork and
    // join costs, most on a loaded machine.
#pragma omp parallel if (parallel)
    {
#pragma omp for schedule(static) reduction(min : dt_min) reduction(+ : w_plastic, w_visc)
    for (std::size_t e = 0; e < n_el; ++e) {
      auto& fe = f_el[e];
      if (eroded[e]) {
        fe.fill(0.0);
        continue;
      }
      const mat::MaterialModel& model = models[el_body[e]];
      double ex[4], ey[4], mx[4], my[4], vx[4], vy[4];
      for (int k = 0; k < 4; ++k) {
        const unsigned n = conn[e][k];
        ex[k] = x[n][0];
        ey[k] = x[n][1];
        vx[k] = v[n][0];
        vy[k] = v[n][1];
        mx[k] = ex[k] - 0.5 * step_dt * vx[k];
        my[k] = ey[k] - 0.5 * step_dt * vy[k];
      }
      const ElementGeometry gm = element_geometry(mx, my, axi);  // x^{n+½}: rates
      const ElementGeometry g = element_geometry(ex, ey, axi);   // x^{n+1}: forces

      // Velocity gradient at the points; mean dilatation over the element.
      double L[4][2][2], hoop[4], tr[4], vol_mid = 0.0, tr_mean = 0.0, vol = 0.0;
      for (int q = 0; q < 4; ++q) {
        double l00 = 0, l01 = 0, l10 = 0, l11 = 0, vr = 0;
        for (int k = 0; k < 4; ++k) {
          l00 += vx[k] * gm.gx[q][k];
          l01 += vx[k] * gm.gy[q][k];
          l10 += vy[k] * gm.gx[q][k];
          l11 += vy[k] * gm.gy[q][k];
          vr += vx[k] * q1.N[q][k];
        }
        L[q][0][0] = l00, L[q][0][1] = l01, L[q][1][0] = l10, L[q][1][1] = l11;
        hoop[q] = axi ? vr / gm.r[q] : 0.0;
        tr[q] = l00 + l11 + hoop[q];
        tr_mean += tr[q] * gm.dV[q];
        vol_mid += gm.dV[q];
        vol += g.dV[q];
      }
      tr_mean /= vol_mid;
      const double rho = el_mass[e] / vol;

      // The shared material update at each Gauss point.
      double c_max = 0.0, p_dV = 0.0;
      double s_loc[4][4];  // deviatoric xx, yy, xy, zz
      for (int q = 0; q < 4; ++q) {
        mat::PointIncrement inc;
        const double corr = (tr_mean - tr[q]) / 3.0;
        inc.dD << L[q][0][0] + corr, 0.5 * (L[q][0][1] + L[q][1][0]), 0.0,
            0.5 * (L[q][0][1] + L[q][1][0]), L[q][1][1] + corr, 0.0, 0.0, 0.0, hoop[q] + corr;
        inc.dD *= step_dt;
        const double w = 0.5 * (L[q][0][1] - L[q][1][0]) * step_dt;
        inc.dW << 0.0, w, 0.0, -w, 0.0, 0.0, 0.0, 0.0, 0.0;
        inc.dt = step_dt;
        inc.rho = rho;
        mat::PointState& st = state[4 * e + q];
        const mat::PointResponse r = model.update(inc, st);
        const mat::Mat3& sg = r.sigma;
        const double p = -sg.trace() / 3.0;
        s_loc[q][0] = sg(0, 0) + p;
        s_loc[q][1] = sg(1, 1) + p;
        s_loc[q][2] = sg(0, 1);
        s_loc[q][3] = sg(2, 2) + p;
        sigma[4 * e + q] = {sg(0, 0), sg(1, 1), sg(0, 1), sg(2, 2)};
        p_dV += p * g.dV[q];
        c_max = std::max(c_max, r.sound_speed);
        const double mq = rho * g.dV[q];
        qp_mass[4 * e + q] = mq;
        w_plastic += mq * r.plastic_work;
        el_heat[e] += mq * r.plastic_work;
      }
      el_jratio[e] = g.max_det > 0.0 ? g.min_det / g.max_det : 0.0;

      // Bulk viscosity (von Neumann–Richtmyer quadratic + linear; Wilkins
      // 1980), on compression only; its work q ε̇v heats the points.
      const double l = characteristic_length(ex, ey, g.min_det);
      el_length[e] = l;
      double qv = 0.0;
      if (tr_mean < 0.0) {
        qv = rho * l * (C0 * l * tr_mean * tr_mean - C1 * c_max * tr_mean);
        const double de = -qv * tr_mean * step_dt / rho;
        for (int q = 0; q < 4; ++q) {
          mat::PointState& st = state[4 * e + q];
          models[el_body[e]].deposit_heat(st, de);
          sigma[4 * e + q][0] -= qv;
          sigma[4 * e + q][1] -= qv;
          sigma[4 * e + q][3] -= qv;
        }
        w_visc += -qv * tr_mean * step_dt * vol_mid;
        el_heat[e] += -qv * tr_mean * step_dt * vol_mid;
      }
      const double p_bar = p_dV / vol + qv;

      // f_a = ∫ s ∇N_a dV (+ hoop) − p̄ ∫ div N_a dV  (the B-bar form).
      fe.fill(0.0);
      for (int q = 0; q < 4; ++q) {
        const double dv = g.dV[q];
        for (int k = 0; k < 4; ++k) {
          const double gx = g.gx[q][k], gy = g.gy[q][k];
          const double h = axi ? q1.N[q][k] / g.r[q] : 0.0;
          fe[2 * k] += dv * (s_loc[q][0] * gx + s_loc[q][2] * gy + s_loc[q][3] * h - p_bar * (gx + h));
          fe[2 * k + 1] += dv * (s_loc[q][2] * gx + s_loc[q][1] * gy - p_bar * gy);
        }
      }

      // Stable step with the viscosity's effect (Δt = l / (Q + sqrt(Q² + c²))).
      const double Q = tr_mean < 0.0 ? C1 * c_max + C0 * l * (-tr_mean) : 0.0;
      el_dt[e] = l / (Q + std::sqrt(Q * Q + c_max * c_max));
      dt_min = std::min(dt_min, el_dt[e]);
    }
    // Gather element forces to the nodes.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n_nodes; ++i) {
      double fx = 0.0, fy = 0.0;
      for (unsigned k = adj_start[i]; k < adj_start[i + 1]; ++k) {
        const unsigned item = adj_item[k];
        fx += f_el[item / 4][2 * (item % 4)];
        fy += f_el[item / 4][2 * (item % 4) + 1];
      }
      f_int[i] = {fx, fy};
    }
    }  // omp parallel
    plastic_work += w_plastic;
    viscous_work += w_visc;
    return dt_min;
  }

  // 4. Contact: penalty node-to-segment, both bodies as slave in turn.
  void contact_forces() {
    for (auto& f : f_con) f = {0.0, 0.0};
    contact_energy = 0.0;
    contact_now = false;
    n_pairs = 0;
    n_compression = 0;
    bonded_length = 0.0;
    if (segments[0].empty() || segments[1].empty()) return;
    // Tributary areas (half of the adjacent segments, × 2πr in axisymmetry).
    std::array<std::vector<double>, 2> area, length;
    for (int b = 0; b < 2; ++b) {
      area[b].assign(n_nodes, 0.0);  // indexed by node; only surface nodes non-zero
      length[b].assign(n_nodes, 0.0);
      for (const auto& s : segments[b]) {
        const double len = std::hypot(x[s[1]][0] - x[s[0]][0], x[s[1]][1] - x[s[0]][1]);
        for (unsigned n : s) {
          area[b][n] += 0.5 * len * (axi ? two_pi * std::max(x[n][0], 0.25 * len) : 1.0);
          length[b][n] += 0.5 * len;
        }
      }
    }
    const int passes = problem.options.two_pass ? 2 : 1;
    for (int pass = 0; pass < passes; ++pass) {
      const int slave = pass == 0 ? 0 : 1, master = 1 - slave;
      const auto& segs = segments[master];
      const double K = bulk_modulus[master];
      for (std::size_t si = 0; si < surface_nodes[slave].size(); ++si) {
        const unsigned n = surface_nodes[slave][si];
        if (orphan[n]) continue;
        const double px = x[n][0], py = x[n][1];
        // Among the segments the node projects onto: the penetrated one with
        // the shallowest penetration, else the nearest one in front (for the
        // cohesive bond). A node exactly on a segment's line is not inside.
        // A node nearer to a face it is (strictly) in front of than to the
        // one it is behind is outside: below a thin part of the other body (a
        // flattened rim, a jet) it is behind that part's far face too. A node
        // on a face's line (a block's corner) is not in front of it.
        long best = -1, front = -1;
        double best_g = 0.0, best_xi = 0.0, bnx = 0.0, bny = 0.0;
        double front_g = 0.0, front_xi = 0.0, fnx = 0.0, fny = 0.0;
        for (std::size_t j = 0; j < segs.size(); ++j) {
          const auto& s = segs[j];
          if (orphan[s[0]] || orphan[s[1]]) continue;
          const double ax = x[s[0]][0], ay = x[s[0]][1], bx = x[s[1]][0], by = x[s[1]][1];
          const double h0 = segment_h0[master][j];
          const double reach = std::max(h0, problem.critical_opening) * 1.5;
          if (px < std::min(ax, bx) - reach || px > std::max(ax, bx) + reach ||
              py < std::min(ay, by) - reach || py > std::max(ay, by) + reach)
            continue;
          const double tx = bx - ax, ty = by - ay, len2 = tx * tx + ty * ty;
          if (len2 <= 0.0) continue;
          const double xi = ((px - ax) * tx + (py - ay) * ty) / len2;
          if (xi < 0.0 || xi > 1.0) continue;
          const double len = std::sqrt(len2);
          const double nx = ty / len, ny = -tx / len;
          const double gap = (px - ax) * nx + (py - ay) * ny;
          if (gap < -0.5 * h0 || gap > reach) continue;
          if (gap < 0.0 && (best < 0 || gap > best_g)) {
            best = static_cast<long>(j), best_g = gap, best_xi = xi, bnx = nx, bny = ny;
          } else if (gap >= 0.0 && (front < 0 || gap < front_g)) {
            front = static_cast<long>(j), front_g = gap, front_xi = xi, fnx = nx, fny = ny;
          }
        }
        const bool outside =
            front >= 0 && front_g > 1e-6 * segment_h0[master][front] && front_g < -best_g;
        if (front >= 0 && (best < 0 || outside)) {
          best = front, best_g = front_g, best_xi = front_xi, bnx = fnx, bny = fny;
        }
        Bond* bond = (pass == 0 && problem.cohesion) ? &bonds[n] : nullptr;
        char& was_in = penetrating[pass][n];
        double& offset = pen_offset[pass][n];
        if (best < 0) {
          if (bond && bond->created && !bond->state.broken) bond->state.broken = true;  // slid off
          continue;  // was_in and offset kept: off a segment's end for a step, not out
        }
        const auto& s = segs[static_cast<std::size_t>(best)];
        const double A = area[slave][n];
        // With erosion, a pair that starts overlapped is penalised only for
        // the penetration beyond that initial overlap, and the offset shrinks
        // as the overlap does (LS-DYNA *CONTACT IGNORE = 1): a pair on a face
        // (or of a node) exposed by the last erosion, or one created deeper
        // than a quarter of the segment, which no approach within one step
        // reaches (|v| Δt < 0.1 h at the Courant limit and 1000 m/s).
        double g_pen = best_g;
        if (best_g < 0.0 && problem.options.erosion) {
          if (!was_in) {
            const bool fresh = fresh_pending && (fresh_node[n] || fresh_segment[master][best]);
            offset = (fresh || best_g < -0.25 * segment_h0[master][best]) ? best_g : 0.0;
          }
          offset = std::max(offset, best_g);  // never more than the overlap now
          g_pen = best_g - offset;
        }
        was_in = best_g < 0.0 ? 1 : 0;
        if (best_g >= 0.0) offset = 0.0;
        double fn = 0.0;  // force on the slave along +n
        if (best_g < 0.0) {
          if (g_pen < 0.0) {
            const double eps = problem.options.contact_penalty * K / segment_h0[master][best];
            fn = -eps * g_pen * A;
            contact_energy += 0.5 * eps * g_pen * g_pen * A;
            max_pen = std::max(max_pen, -g_pen);
          }
          if (bond) {
            bond->created = true;
            bond->last_opening = 0.0;
          }
        } else if (bond && bond->created && !bond->state.broken) {
          const double tr = cohesive_law.traction(best_g, bond->state);
          fn = -tr * A;
          cohesive_work += A * cohesive_law.work(bond->last_opening, best_g);
          bond->last_opening = best_g;
        }
        if (bond && bond->created && !bond->state.broken) bonded_length += length[slave][n];
        // Only a force makes contact: a forgiven overlap alone holds nothing.
        if (fn == 0.0) continue;
        contact_now = true;
        ++n_pairs;
        if (fn > 0.0 && best_g < 0.0) ++n_compression;
        const double fx = fn * bnx, fy = fn * bny;
        f_con[n][0] += fx;
        f_con[n][1] += fy;
        f_con[s[0]][0] -= (1.0 - best_xi) * fx;
        f_con[s[0]][1] -= (1.0 - best_xi) * fy;
        f_con[s[1]][0] -= best_xi * fx;
        f_con[s[1]][1] -= best_xi * fy;
      }
    }
    if (fresh_pending) {
      fresh_pending = false;
      std::fill(fresh_node.begin(), fresh_node.end(), 0);
    }
  }

  // 5. New accelerations and the velocity at the end of the step.
  void finish_step() {
    const double h = 0.5 * dt;
    double w_ext = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : w_ext) if (parallel)
    for (std::size_t i = 0; i < n_nodes; ++i)
      for (int c = 0; c < 2; ++c) {
        if (fixed[i][c]) {
          // The support supplies f_int − f_con; its power with the held velocity.
          w_ext += (f_int[i][c] - f_con[i][c]) * v_fixed[i][c] * dt;
          a[i][c] = 0.0;
          v[i][c] = v_fixed[i][c];
        } else if (orphan[i]) {
          a[i][c] = v[i][c] = 0.0;  // no mass left: out of the model
        } else {
          a[i][c] = (f_con[i][c] - f_int[i][c]) / mass[i];
          v[i][c] += h * a[i][c];
        }
      }
    external_work += w_ext;
  }

  // ---- erosion ---------------------------------------------------------------
  /// Removes element e (its stress, its share of the nodal masses) and books
  /// its internal energy and the kinetic energy of that mass. Called between
  /// steps (v = v^n, a = a^n): the accelerations of its nodes are recomputed
  /// without its force and with their new masses, so the next half-step
  /// velocity is that of the model without it. A node left without an element
  /// (an orphan) has no mass left and drops out of the model and the contact.
  void erode(std::size_t e, ErosionCause cause) {
    if (eroded[e]) return;
    eroded[e] = 1;
    double ke = 0.0, ei = 0.0;
    for (int q = 0; q < 4; ++q) ei += qp_mass[4 * e + q] * state[4 * e + q].e_int;
    for (int k = 0; k < 4; ++k) {
      const unsigned n = conn[e][k];
      const double v2 = v[n][0] * v[n][0] + v[n][1] * v[n][1];
      if (--active_elements[n] == 0) {
        ke += 0.5 * mass[n] * v2;
        orphan[n] = 1;
        if (bonds[n].created) bonds[n].state.broken = true;  // its bond goes with it
        mass[n] = 0.0;
        v[n] = a[n] = f_int[n] = {0.0, 0.0};
        continue;
      }
      ke += 0.5 * el_node_mass[e][k] * v2;
      mass[n] -= el_node_mass[e][k];
      for (int c = 0; c < 2; ++c) {
        f_int[n][c] -= f_el[e][2 * k + c];
        if (!fixed[n][c]) a[n][c] = (f_con[n][c] - f_int[n][c]) / mass[n];
      }
    }
    f_el[e].fill(0.0);
    ledger.book(cause, el_body[e], el_mass[e], ke, ei, el_heat[e]);
    el_dt[e] = std::numeric_limits<double>::max();
    for (int q = 0; q < 4; ++q) sigma[4 * e + q] = {0.0, 0.0, 0.0, 0.0};
  }
  /// After erosion the contact surfaces are the edges that belong to exactly
  /// one remaining element of a body (the newly exposed faces join, eroded
  /// ones leave), except the outer edges of the initial mesh that were not
  /// contact surface (base, sides, axis).
  void rebuild_surfaces() {
    std::vector<char> was_surface(n_nodes, 0);
    for (int b = 0; b < 2; ++b)
      for (unsigned nd : surface_nodes[b]) was_surface[nd] = 1;
    for (int b = 0; b < 2; ++b) {
      std::set<std::pair<unsigned, unsigned>> old_segments;
      for (const auto& sg : segments[b]) old_segments.insert(edge_key(sg[0], sg[1]));
      fresh_segment[b].clear();
      std::map<std::pair<unsigned, unsigned>, std::pair<int, std::size_t>> count;
      for (std::size_t e = 0; e < n_el; ++e) {
        if (eroded[e] || el_body[e] != b) continue;
        for (const auto& ed : q1_edges) {
          auto& c = count[edge_key(conn[e][ed[0]], conn[e][ed[1]])];
          ++c.first;
          c.second = e;
        }
      }
      segments[b].clear();
      segment_h0[b].clear();
      std::vector<char> on(n_nodes, 0);
      for (const auto& [key, c] : count) {
        if (c.first != 1 || outer_edges.count(key)) continue;
        unsigned p = key.first, q = key.second;
        const auto cc = centroid(c.second);
        const double nx = x[q][1] - x[p][1], ny = -(x[q][0] - x[p][0]);
        if ((cc[0] - x[p][0]) * nx + (cc[1] - x[p][1]) * ny > 0.0) std::swap(p, q);
        segments[b].push_back({p, q});
        segment_h0[b].push_back(std::hypot(x[q][0] - x[p][0], x[q][1] - x[p][1]));
        fresh_segment[b].push_back(old_segments.count(key) ? 0 : 1);
        on[p] = on[q] = 1;
      }
      surface_nodes[b].clear();
      for (std::size_t i = 0; i < n_nodes; ++i)
        if (on[i]) {
          surface_nodes[b].push_back(static_cast<unsigned>(i));
          fresh_node[i] = was_surface[i] ? 0 : 1;
        }
    }
    fresh_pending = true;
  }

  /// Erodes the elements that meet the criterion (cs/fem/erosion.hpp) in the
  /// state after the step; recomputes the stable step of what remains.
  void erode_elements(double& dt_stable) {
    bool any = false;
    for (std::size_t e = 0; e < n_el; ++e) {
      if (eroded[e]) continue;
      double d = 0.0, ep = 0.0;
      for (int q = 0; q < 4; ++q) {
        d += 0.25 * state[4 * e + q].damage;
        ep += 0.25 * state[4 * e + q].eqps;
      }
      // The geometric stable step l/c_L0: without the bulk viscosity, whose
      // share spikes for a step where a contact impulse first hits an element.
      const double dt_geo =
          el_length[e] / problem.bodies[el_body[e]].material.longitudinal_wave_speed();
      const ErosionCause cause = erosion_cause(erosion_criterion, el_jratio[e], dt_geo / dt_stable0, ep, d);
      if (cause != ErosionCause::none) {
        erode(e, cause);
        any = true;
      }
    }
    if (any) {
      dt_stable = *std::min_element(el_dt.begin(), el_dt.end());
      rebuild_surfaces();
    }
  }

  // ---- queries -------------------------------------------------------------
  std::array<double, 2> centroid(std::size_t e) const {
    double cx = 0.0, cy = 0.0;
    for (unsigned n : conn[e]) cx += 0.25 * x[n][0], cy += 0.25 * x[n][1];
    return {cx, cy};
  }

  Energies energies() const {
    Energies E;
    for (std::size_t i = 0; i < n_nodes; ++i)
      E.kinetic += 0.5 * mass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    for (std::size_t k = 0; k < state.size(); ++k)
      if (!eroded[k / 4]) E.internal += qp_mass[k] * state[k].e_int;
    E.plastic = plastic_work;
    E.viscous = viscous_work;
    E.contact = contact_energy;
    E.cohesive = cohesive_work;
    E.eroded = ledger.energy();
    E.eroded_heat = ledger.dissipated;
    return E;
  }
};

// ---------------------------------------------------------------------------

ExplicitSolver::ExplicitSolver(const Problem& problem) : impl_(std::make_unique<Impl>(problem)) {}
ExplicitSolver::~ExplicitSolver() = default;

bool ExplicitSolver::step() { return impl_->step(); }
bool ExplicitSolver::advance_to(double t_end) {
  while (impl_->t < t_end)
    if (!impl_->step()) return false;
  return true;
}
bool ExplicitSolver::failed() const { return !impl_->failure.empty(); }
const std::string& ExplicitSolver::failure() const { return impl_->failure; }
double ExplicitSolver::time() const { return impl_->t; }
double ExplicitSolver::time_step() const { return impl_->dt; }
long long ExplicitSolver::n_steps() const { return impl_->steps; }
std::size_t ExplicitSolver::n_elements() const { return impl_->n_el; }
std::size_t ExplicitSolver::n_nodes() const { return impl_->n_nodes; }
std::size_t ExplicitSolver::n_eroded() const { return impl_->ledger.elements; }
double ExplicitSolver::eroded_mass() const { return impl_->ledger.mass; }
double ExplicitSolver::eroded_mass(int body) const { return impl_->ledger.body_mass[body == 0 ? 0 : 1]; }
double ExplicitSolver::initial_body_mass(int body) const {
  double m = 0.0;
  for (std::size_t e = 0; e < impl_->n_el; ++e)
    if (impl_->el_body[e] == body) m += impl_->el_mass[e];
  return m;
}
std::string ExplicitSolver::erosion_summary(double E0) const {
  return impl_->ledger.summary({initial_body_mass(0), initial_body_mass(1)}, E0);
}
double ExplicitSolver::external_work() const { return impl_->external_work; }
Energies ExplicitSolver::energies() const { return impl_->energies(); }

double ExplicitSolver::body_mass(int body) const {
  double m = 0.0;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body) m += impl_->mass[i];
  return m;
}
std::array<double, 2> ExplicitSolver::body_com_position(int body) const {
  double m = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body) {
      m += impl_->mass[i];
      mx += impl_->mass[i] * impl_->x[i][0];
      my += impl_->mass[i] * impl_->x[i][1];
    }
  return {mx / m, my / m};
}
std::array<double, 2> ExplicitSolver::body_com_velocity(int body) const {
  double m = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body) {
      m += impl_->mass[i];
      mx += impl_->mass[i] * impl_->v[i][0];
      my += impl_->mass[i] * impl_->v[i][1];
    }
  return {mx / m, my / m};
}
std::array<double, 4> ExplicitSolver::body_bounds(int body) const {
  std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body && !impl_->orphan[i]) {
      b[0] = std::min(b[0], impl_->x[i][0]);
      b[1] = std::min(b[1], impl_->x[i][1]);
      b[2] = std::max(b[2], impl_->x[i][0]);
      b[3] = std::max(b[3], impl_->x[i][1]);
    }
  return b;
}
double ExplicitSolver::substrate_surface_min_y() const {
  double y = 0.0;
  for (unsigned n : impl_->surface_nodes[1]) y = std::min(y, impl_->x[n][1]);
  return y;
}
bool ExplicitSolver::in_contact() const { return impl_->contact_now; }
std::size_t ExplicitSolver::contact_pairs() const { return impl_->n_pairs; }
std::size_t ExplicitSolver::broken_bonds() const {
  std::size_t k = 0;
  for (const auto& b : impl_->bonds) k += (b.created && b.state.broken) ? 1 : 0;
  return k;
}
double ExplicitSolver::body_kinetic_energy(int body) const {
  double e = 0.0;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body)
      e += 0.5 * impl_->mass[i] * (impl_->v[i][0] * impl_->v[i][0] + impl_->v[i][1] * impl_->v[i][1]);
  return e;
}
std::size_t ExplicitSolver::intact_bonds() const {
  std::size_t k = 0;
  for (const auto& b : impl_->bonds) k += (b.created && !b.state.broken) ? 1 : 0;
  return k;
}
double ExplicitSolver::max_penetration() const { return impl_->max_pen; }
double ExplicitSolver::max_temperature() const {
  double T = 0.0;
  for (const auto& s : impl_->state) T = std::max(T, s.T);
  return T;
}
double ExplicitSolver::max_eqps() const {
  double e = 0.0;
  for (const auto& s : impl_->state) e = std::max(e, s.eqps);
  return e;
}
std::size_t ExplicitSolver::nearest_node(double px, double py) const {
  std::size_t best = 0;
  double d = 1e300;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i) {
    const double di = std::hypot(impl_->x[i][0] - px, impl_->x[i][1] - py);
    if (di < d) d = di, best = i;
  }
  return best;
}
std::array<double, 2> ExplicitSolver::node_position(std::size_t n) const { return impl_->x.at(n); }
std::array<double, 2> ExplicitSolver::node_velocity(std::size_t n) const { return impl_->v.at(n); }
std::array<double, 2> ExplicitSolver::element_centroid(std::size_t e) const { return impl_->centroid(e); }
int ExplicitSolver::element_body(std::size_t e) const { return impl_->el_body.at(e); }
double ExplicitSolver::element_pressure(std::size_t e) const {
  double p = 0.0;
  for (int q = 0; q < 4; ++q) p += 0.25 * impl_->state.at(4 * e + q).p;
  return p;
}
double ExplicitSolver::element_stress(std::size_t e, int i, int j) const {
  const int k = (i == j) ? (i == 2 ? 3 : i) : 2;
  if (i != j && (i == 2 || j == 2)) return 0.0;
  double s = 0.0;
  for (int q = 0; q < 4; ++q) s += 0.25 * impl_->sigma.at(4 * e + q)[k];
  return s;
}

void ExplicitSolver::write_frame(const std::filesystem::path& dir) {
  const Impl& m = *impl_;
  std::vector<internal::CellField> f(7);
  const char* names[7] = {"pressure", "von_mises", "eqps", "temperature", "damage", "body", "eroded"};
  for (int k = 0; k < 7; ++k) {
    f[k].name = names[k];
    f[k].values.assign(m.n_el, 0.0);
  }
  for (std::size_t e = 0; e < m.n_el; ++e) {
    for (int q = 0; q < 4; ++q) {
      const mat::PointState& s = m.state[4 * e + q];
      f[0].values[e] += 0.25 * s.p;
      f[1].values[e] += 0.25 * mat::von_mises(s.s);
      f[2].values[e] += 0.25 * s.eqps;
      f[3].values[e] += 0.25 * s.T;
      f[4].values[e] += 0.25 * s.damage;
    }
    f[5].values[e] = m.el_body[e];
    f[6].values[e] = m.eroded[e];
  }
  impl_->mesh_io.write_frame(dir, m.t, m.x, m.v, f);
}

impact::MaterialPoints ExplicitSolver::material_points() const {
  const Impl& m = *impl_;
  // The live nodes (orphans of erosion left out), in node order. T and εp at
  // a node: the maximum over the quadrature points of its live elements, so
  // that the maximum over the nodes is the one over the material points.
  std::vector<long> index(m.n_nodes, -1);
  std::size_t n = 0;
  for (std::size_t i = 0; i < m.n_nodes; ++i)
    if (!m.orphan[i]) index[i] = static_cast<long>(n++);
  impact::MaterialPoints p;
  p.resize(n);
  const internal::FlatMesh& mesh = m.mesh_io.mesh();
  for (std::size_t i = 0; i < m.n_nodes; ++i) {
    if (index[i] < 0) continue;
    const auto k = static_cast<std::size_t>(index[i]);
    p.x[k] = m.x[i][0], p.y[k] = m.x[i][1];
    p.x0[k] = mesh.x[i][0], p.y0[k] = mesh.x[i][1];
    p.body[k] = m.node_body[i];
  }
  for (std::size_t e = 0; e < m.n_el; ++e) {
    if (m.eroded[e]) continue;
    double T = 0.0, eqps = 0.0;
    for (int q = 0; q < 4; ++q) {
      T = std::max(T, m.state[4 * e + q].T);
      eqps = std::max(eqps, m.state[4 * e + q].eqps);
    }
    for (unsigned node : m.conn[e]) {
      const auto k = static_cast<std::size_t>(index[node]);
      p.temperature[k] = std::max(p.temperature[k], T);
      p.eqps[k] = std::max(p.eqps[k], eqps);
    }
    // The longest edge of a live particle element: linked by it, the
    // particle's mesh is connected (the splat cluster is the particle's).
    if (m.el_body[e] != 0) continue;
    for (int c = 0; c < 4; ++c) {
      const auto& a = m.x[m.conn[e][c]];
      const auto& b = m.x[m.conn[e][(c + 1) % 4]];
      p.link_length = std::max(p.link_length, std::hypot(b[0] - a[0], b[1] - a[1]) * (1.0 + 1e-12));
    }
  }
  return p;
}

void ExplicitSolver::write_point_frame(io::PointFrameWriter& writer) const {
  const Impl& m = *impl_;
  const impact::MaterialPoints pts = material_points();
  impact::FrameContent frame = impact::frame_content(pts);
  // Besides the material points: the nodal velocity, and damage and pressure
  // averaged over each node's live elements (equal weights).
  const std::size_t n = pts.size();
  std::vector<long> index(m.n_nodes, -1);
  for (std::size_t i = 0, k = 0; i < m.n_nodes; ++i)
    if (!m.orphan[i]) index[i] = static_cast<long>(k++);
  io::PointField velocity{"velocity", 3, std::vector<double>(3 * n, 0.0), false};
  io::PointField damage{"damage", 1, std::vector<double>(n, 0.0), false};
  io::PointField pressure{"pressure", 1, std::vector<double>(n, 0.0), false};
  std::vector<double> count(n, 0.0);
  for (std::size_t e = 0; e < m.n_el; ++e) {
    if (m.eroded[e]) continue;
    double d = 0.0, pr = 0.0;
    for (int q = 0; q < 4; ++q) d += 0.25 * m.state[4 * e + q].damage, pr += 0.25 * m.state[4 * e + q].p;
    for (unsigned node : m.conn[e]) {
      const auto k = static_cast<std::size_t>(index[node]);
      damage.values[k] += d, pressure.values[k] += pr, count[k] += 1.0;
    }
  }
  for (std::size_t i = 0; i < m.n_nodes; ++i) {
    if (index[i] < 0) continue;
    const auto k = static_cast<std::size_t>(index[i]);
    velocity.values[3 * k] = m.v[i][0], velocity.values[3 * k + 1] = m.v[i][1];
    const double w = count[k] > 0.0 ? 1.0 / count[k] : 0.0;
    damage.values[k] *= w, pressure.values[k] *= w;
  }
  for (auto* f : {&velocity, &damage, &pressure}) frame.fields.push_back(std::move(*f));
  writer.write(m.t, frame.position, frame.fields, frame.attributes);
}

std::size_t ExplicitSolver::pairs_in_compression() const { return impl_->n_compression; }
double ExplicitSolver::bonded_length() const { return impl_->bonded_length; }

}  // namespace cs::fem
