#include "cs/sph/contact.hpp"
#include "cs/sph/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cs::sph {

void ContactInterface::rebuild(const NeighborSearch& nbr, const ParticleSystem& s) {
  const Body& A = s.bodies[static_cast<std::size_t>(body_a_)];
  const Body& B = s.bodies[static_cast<std::size_t>(body_b_)];
  a_begin_ = A.begin;
  b_begin_ = B.begin;
  ever_bonded_.resize(A.size(), 0);
  ContactPairs next;
  next.dissipated_cohesive = pairs_.dissipated_cohesive;
  next.departed_bonds = pairs_.departed_bonds;
  next.a_offset.assign(A.size() + 1, 0);
  std::vector<int> partners;
  for (std::size_t i = A.begin; i < A.end; ++i) {
    const int* list = nbr.pair_neighbors(i);
    partners.assign(list, list + nbr.pair_count(i));
    std::sort(partners.begin(), partners.end());
    for (int j : partners) {
      next.a.push_back(static_cast<int>(i));
      next.b.push_back(j);
    }
    next.a_offset[i - A.begin + 1] = static_cast<int>(next.a.size());
  }
  const std::size_t m = next.a.size();
  next.fx.assign(m, 0.0);
  next.fy.assign(m, 0.0);
  next.energy.assign(m, 0.0);
  next.cohesive.assign(m, 0.0);
  next.touching.assign(m, 0);
  next.bonded.assign(m, 0);
  next.proposed.assign(m, 0);
  next.distance.assign(m, 0.0);
  next.weight.assign(m, 1.0);
  next.ref_nx.assign(m, 0.0);
  next.ref_ny.assign(m, 0.0);
  next.bond_length.assign(m, 0.0);
  next.bond_energy.assign(m, 0.0);
  next.bond.assign(m, mat::CohesiveBond{});

  // Carry bond states over: both lists are sorted by (a, b).
  std::size_t k = 0;
  for (std::size_t old = 0; old < pairs_.size(); ++old) {
    if (!pairs_.bonded[old]) continue;
    const int ia = pairs_.a[old], jb = pairs_.b[old];
    while (k < m && (next.a[k] < ia || (next.a[k] == ia && next.b[k] < jb))) ++k;
    if (k < m && next.a[k] == ia && next.b[k] == jb) {
      next.bonded[k] = 1;
      next.bond[k] = pairs_.bond[old];
      next.cohesive[k] = pairs_.cohesive[old];
      next.ref_nx[k] = pairs_.ref_nx[old];
      next.ref_ny[k] = pairs_.ref_ny[old];
      next.bond_length[k] = pairs_.bond_length[old];
      next.bond_energy[k] = pairs_.bond_energy[old];
    } else if (cohesion_) {
      // Left the list: beyond reach, so broken; the rest of its work of
      // separation is spent (none once broken: bond_energy is then all of it).
      next.dissipated_cohesive +=
          pairs_.cohesive[old] + pairs_.weight[old] * pairs_.bond_length[old] *
                                     (cohesion_->separation_work() - pairs_.bond_energy[old]);
      ++next.departed_bonds;
    }
  }

  // Reverse index: pairs of each B particle, in pair order.
  next.b_offset.assign(B.size() + 1, 0);
  for (std::size_t q = 0; q < m; ++q) ++next.b_offset[static_cast<std::size_t>(next.b[q]) - B.begin + 1];
  std::partial_sum(next.b_offset.begin(), next.b_offset.end(), next.b_offset.begin());
  next.b_pairs.resize(m);
  std::vector<int> fillpos(next.b_offset.begin(), next.b_offset.end() - 1);
  for (std::size_t q = 0; q < m; ++q) {
    const std::size_t jb = static_cast<std::size_t>(next.b[q]) - B.begin;
    next.b_pairs[static_cast<std::size_t>(fillpos[jb]++)] = static_cast<int>(q);
  }
  pairs_ = std::move(next);
}

void ContactInterface::compute_forces(const ParticleData& p, const NeighborSearch& nbr,
                                      const std::vector<double>& spin, double dt) {
  ContactPairs& c = pairs_;
  const long long n_a = static_cast<long long>(c.a_offset.size()) - 1;
  const double d0 = penalty_.distance();
  // An interface particle (bounding the bonds' tributary lengths): one
  // within half a spacing of touching, or holding an intact bond.
  const double r_interface = d0 + 0.5 * spacing_;
  const bool one_to_one = matching_ == BondMatching::one_to_one;
  interface_.assign(static_cast<std::size_t>(n_a), 0);
  if (cohesion_ && one_to_one) mark_substrate_particles_with_intact_bonds();
  // Distances and bond formation, one A particle at a time (its pairs are
  // contiguous), so that formation can see all of the particle's pairs: each
  // particle of the powder particle holds at most one intact bond, of
  // tributary length ℓ = dx per unit depth. The bonded interface is then
  // (intact bonds) × dx long, however many substrate particles a compressed
  // surface particle touches. A bond forms on the closest touching pair that
  // never carried one, when the particle has no intact bond (first contact,
  // or after its previous bond broke: a fresh contact can weld again); with
  // one_to_one matching it is only proposed here, and the substrate side decides.
#pragma omp parallel for schedule(static) if (worth_parallel(n_a))
  for (long long kk = 0; kk < n_a; ++kk) {
    const auto begin = static_cast<std::size_t>(c.a_offset[static_cast<std::size_t>(kk)]);
    const auto end = static_cast<std::size_t>(c.a_offset[static_cast<std::size_t>(kk) + 1]);
    if (begin == end) continue;
    const std::size_t i = static_cast<std::size_t>(c.a[begin]);
    bool has_intact_bond = false;
    std::size_t closest = end;
    double r_closest = d0;
    for (std::size_t q = begin; q < end; ++q) {
      const std::size_t j = static_cast<std::size_t>(c.b[q]);
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      const double r = std::sqrt(dx * dx + dy * dy);
      c.distance[q] = r;
      c.touching[q] = r < d0 ? 1 : 0;
      c.proposed[q] = 0;
      if (r < r_interface) interface_[static_cast<std::size_t>(kk)] = 1;
      if (c.bonded[q] && !c.bond[q].broken) has_intact_bond = true;
      // One_to_one: a substrate particle that holds an intact bond takes no other.
      const bool b_free = !one_to_one || !b_intact_[static_cast<std::size_t>(c.b[q]) - b_begin_];
      if (!c.bonded[q] && b_free && r < r_closest) {
        r_closest = r;
        closest = q;
      }
    }
    if (has_intact_bond) interface_[static_cast<std::size_t>(kk)] = 1;
    if (cohesion_ && !has_intact_bond && closest < end) {
      if (one_to_one) {
        c.proposed[closest] = 1;
      } else {
        c.bonded[closest] = 1;
        ever_bonded_[i - a_begin_] = 1;
      }
    }
  }
  if (cohesion_ && one_to_one) accept_one_bond_per_substrate_particle();

#pragma omp parallel for schedule(static) if (worth_parallel(n_a))
  for (long long kk = 0; kk < n_a; ++kk) {
    const auto begin = static_cast<std::size_t>(c.a_offset[static_cast<std::size_t>(kk)]);
    const auto end = static_cast<std::size_t>(c.a_offset[static_cast<std::size_t>(kk) + 1]);
    for (std::size_t q = begin; q < end; ++q) {
      const std::size_t i = static_cast<std::size_t>(c.a[q]);
      const std::size_t j = static_cast<std::size_t>(c.b[q]);
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      const double r = c.distance[q];
      const double weight = rings_ ? M_PI * (std::abs(p.x[i]) + std::abs(p.x[j])) : 1.0;
      c.weight[q] = weight;
      double f = penalty_.force(r);  // repulsive > 0
      double f_tangent = 0.0;
      if (cohesion_ && c.bonded[q] && !c.bond[q].broken) {
        double f_bond = 0.0;
        load_bond(q, p, nbr, spin, dt, f_bond, f_tangent);
        f += f_bond;
      }
      const double inv_r = r > 0.0 ? 1.0 / r : 0.0;
      c.fx[q] = weight * f * dx * inv_r;
      c.fy[q] = weight * f * dy * inv_r;
      if (f_tangent != 0.0) {  // along the frame's t = (−n_y, n_x)
        c.fx[q] -= weight * f_tangent * c.ref_ny[q];
        c.fy[q] += weight * f_tangent * c.ref_nx[q];
      }
      c.energy[q] = weight * penalty_.energy(r);
    }
  }
}

void ContactInterface::gather(std::size_t i, int body, double& fx, double& fy) const {
  const ContactPairs& c = pairs_;
  if (body == body_a_) {
    const std::size_t k = i - a_begin_;
    for (int q = c.a_offset[k]; q < c.a_offset[k + 1]; ++q) {
      fx += c.fx[static_cast<std::size_t>(q)];
      fy += c.fy[static_cast<std::size_t>(q)];
    }
  } else if (body == body_b_) {
    const std::size_t k = i - b_begin_;
    for (int t = c.b_offset[k]; t < c.b_offset[k + 1]; ++t) {
      const std::size_t q = static_cast<std::size_t>(c.b_pairs[static_cast<std::size_t>(t)]);
      fx -= c.fx[q];
      fy -= c.fy[q];
    }
  }
}

std::vector<double> ContactInterface::bond_state(std::size_t n_points) const {
  std::vector<double> state(n_points, 0.0);
  for (std::size_t k = 0; k < ever_bonded_.size(); ++k)
    if (ever_bonded_[k]) state[a_begin_ + k] = -1.0;
  const ContactPairs& c = pairs_;
  for (std::size_t q = 0; q < c.size(); ++q)
    if (c.bonded[q] && !c.bond[q].broken) state[static_cast<std::size_t>(c.a[q])] = 1.0;
  return state;
}

std::size_t ContactInterface::touching_pairs() const {
  return static_cast<std::size_t>(
      std::count(pairs_.touching.begin(), pairs_.touching.end(), std::uint8_t{1}));
}

std::size_t ContactInterface::intact_bonds() const {
  std::size_t n = 0;
  for (std::size_t q = 0; q < pairs_.size(); ++q)
    if (pairs_.bonded[q] && !pairs_.bond[q].broken) ++n;
  return n;
}

std::size_t ContactInterface::broken_bonds() const {
  std::size_t n = pairs_.departed_bonds;
  for (std::size_t q = 0; q < pairs_.size(); ++q)
    if (pairs_.bonded[q] && pairs_.bond[q].broken) ++n;
  return n;
}

double ContactInterface::penalty_energy() const {
  double e = 0.0;
  for (std::size_t q = 0; q < pairs_.size(); ++q) e += pairs_.energy[q];
  return e;
}

double ContactInterface::cohesive_energy() const {
  double e = pairs_.dissipated_cohesive;
  for (std::size_t q = 0; q < pairs_.size(); ++q) e += pairs_.cohesive[q];
  return e;
}

}  // namespace cs::sph
