// The bonds of the particle–substrate contact (contact.hpp): matching,
// frames, tributary lengths, the cohesive law's traction and its work.
#include "cs/sph/contact.hpp"
#include "cs/sph/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cs::sph {

void ContactInterface::mark_substrate_particles_with_intact_bonds() {
  const ContactPairs& c = pairs_;
  const long long n_b = static_cast<long long>(c.b_offset.size()) - 1;
  b_intact_.assign(static_cast<std::size_t>(n_b), 0);
#pragma omp parallel for schedule(static) if (worth_parallel(n_b))
  for (long long kk = 0; kk < n_b; ++kk) {
    const auto k = static_cast<std::size_t>(kk);
    for (int t = c.b_offset[k]; t < c.b_offset[k + 1]; ++t) {
      const std::size_t q = static_cast<std::size_t>(c.b_pairs[static_cast<std::size_t>(t)]);
      if (c.bonded[q] && !c.bond[q].broken) b_intact_[k] = 1;
    }
  }
}

// One_to_one matching: each substrate particle without an intact bond (as
// marked at the start of the step; no bond forms or breaks in between)
// accepts the closest of the bonds proposed to it (each powder particle
// proposes at most one, so ever_bonded_ has one writer per entry).
void ContactInterface::accept_one_bond_per_substrate_particle() {
  ContactPairs& c = pairs_;
  const long long n_b = static_cast<long long>(c.b_offset.size()) - 1;
#pragma omp parallel for schedule(static) if (worth_parallel(n_b))
  for (long long kk = 0; kk < n_b; ++kk) {
    const auto k = static_cast<std::size_t>(kk);
    if (b_intact_[k]) continue;
    std::size_t best = c.size();
    for (std::size_t t = static_cast<std::size_t>(c.b_offset[k]);
         t < static_cast<std::size_t>(c.b_offset[k + 1]); ++t) {
      const std::size_t q = static_cast<std::size_t>(c.b_pairs[t]);
      // b_pairs is in pair order, so a tie keeps the lower powder-particle index.
      if (c.proposed[q] && (best == c.size() || c.distance[q] < c.distance[best])) best = q;
    }
    if (best == c.size()) continue;
    c.bonded[best] = 1;
    ever_bonded_[static_cast<std::size_t>(c.a[best]) - a_begin_] = 1;
  }
}

double ContactInterface::tributary_length(const ParticleData& p, const NeighborSearch& nbr,
                                          std::size_t i, double tx, double ty) const {
  const int n = static_cast<int>(p.x.size());
  const double inf = std::numeric_limits<double>::infinity();
  double ahead = inf, behind = inf;
  const int* list = nbr.neighbors(i);
  for (int k = 0; k < nbr.count(i); ++k) {
    const ListEntry e = rings_ ? decode_entry<true>(list[k], n) : decode_entry<false>(list[k], n);
    if ((e.j == i && e.sign > 0.0) || !interface_[e.j - a_begin_]) continue;
    const double rx = e.sign * p.x[e.j] - p.x[i], ry = p.y[e.j] - p.y[i];
    const double along = rx * tx + ry * ty;
    const double across = std::abs(rx * ty - ry * tx);  // along the normal n = (t_y, −t_x)
    if (across >= std::abs(along)) continue;  // not beside it along the interface
    // The side from the frame's t, the length from the distance itself: the
    // frame follows the pair, which may be tilted against the surface.
    const double distance = std::hypot(rx, ry);
    if (along > 0.0)
      ahead = std::min(ahead, distance);
    else
      behind = std::min(behind, distance);
  }
  if (ahead == inf && behind == inf) return spacing_;
  if (ahead == inf) return behind;
  if (behind == inf) return ahead;
  return 0.5 * (ahead + behind);
}

void ContactInterface::load_bond(std::size_t q, const ParticleData& p, const NeighborSearch& nbr,
                                 const std::vector<double>& spin, double dt, double& f_radial,
                                 double& f_tangent) {
  ContactPairs& c = pairs_;
  const auto i = static_cast<std::size_t>(c.a[q]), j = static_cast<std::size_t>(c.b[q]);
  const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
  const double r = c.distance[q], d0 = penalty_.distance();
  // The frame: the pair direction under pressure (or when first loaded),
  // else turned by the mean spin over the step (exact rotation).
  if (r < d0 || (c.ref_nx[q] == 0.0 && c.ref_ny[q] == 0.0)) {
    c.ref_nx[q] = dx / r;
    c.ref_ny[q] = dy / r;
  } else if (dt > 0.0) {
    const double angle = 0.5 * (spin[i] + spin[j]) * dt;
    const double cs = std::cos(angle), sn = std::sin(angle);
    const double nx = c.ref_nx[q], ny = c.ref_ny[q];
    c.ref_nx[q] = cs * nx - sn * ny;
    c.ref_ny[q] = sn * nx + cs * ny;
  }
  const double tx = -c.ref_ny[q], ty = c.ref_nx[q];
  const double ell =
      area_ == BondArea::lattice ? spacing_ : tributary_length(p, nbr, i, tx, ty);
  c.bond_length[q] = ell;
  const double normal_opening = r - d0, tangential_opening = dx * tx + dy * ty;
  const mat::CohesiveTraction T = cohesion_->traction(normal_opening, tangential_opening, c.bond[q]);
  f_radial = -T.normal * ell;
  f_tangent = -T.tangential * ell;
  // The work on the bond's area now: the law's energy is a state function
  // of the openings and δmax; the area changes, so its increments are booked.
  const double e = cohesion_->energy(normal_opening, tangential_opening, c.bond[q]);
  c.cohesive[q] += c.weight[q] * ell * (e - c.bond_energy[q]);
  c.bond_energy[q] = e;
}

double ContactInterface::bonded_length() const {
  double l = 0.0;
  for (std::size_t q = 0; q < pairs_.size(); ++q)
    if (pairs_.bonded[q] && !pairs_.bond[q].broken) l += pairs_.bond_length[q];
  return l;
}

double ContactInterface::bonded_area() const {
  double a = 0.0;
  for (std::size_t q = 0; q < pairs_.size(); ++q)
    if (pairs_.bonded[q] && !pairs_.bond[q].broken) a += pairs_.weight[q] * pairs_.bond_length[q];
  return a;
}

}  // namespace cs::sph
