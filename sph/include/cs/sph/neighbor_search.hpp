// Cell-linked-list neighbour search with Verlet lists (Hockney & Eastwood
// 1988; Verlet 1967). Cells of size r_list = 2h + skin; each particle keeps
// the list of same-body particles within r_list (SPH interactions stay inside
// a body) and, for the contact pair of bodies, the other-body particles within
// the pair radius. Lists are gathered per particle in cell order, so they are
// identical for any thread count. They stay valid until some particle has
// moved by half the skin since the build.
//
// Axisymmetric runs mirror the particles across the axis x = r = 0: a
// particle within r_list of the axis also lists the same-body particles j
// whose reflection (−x_j, y_j) lies within r_list, as the entry j + N (N: the
// particle count; its own reflection included). These reflecting ghosts
// (Spheral's reflecting boundary on the axis) give the particles near the
// axis a full kernel support. They follow the real list entries, in cell
// order, so the lists stay thread-count independent; contact pairs never
// cross the axis.
#pragma once

#include "cs/sph/particle_system.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace cs::sph {

/// A same-body list entry decoded: the particle and the sign its x and v_x
/// (and the rz components of its tensors) take, −1 for a reflection across
/// the axis. `kMirrored`: the lists hold reflections (axisymmetric runs).
struct ListEntry {
  std::size_t j;
  double sign;
};
template <bool kMirrored>
inline ListEntry decode_entry(int entry, int n_particles) {
  const bool reflection = kMirrored && entry >= n_particles;
  return {static_cast<std::size_t>(reflection ? entry - n_particles : entry),
          reflection ? -1.0 : 1.0};
}

class NeighborSearch {
public:
  /// Rebuilds the lists. `pair_radius` ≤ `list_radius`; contact pairs are
  /// collected for particles of `body_a` against `body_b` (−1: none);
  /// `mirror_axis` adds the reflections across x = 0 (see above).
  void build(const ParticleData& p, double list_radius, double pair_radius, int body_a,
             int body_b, bool mirror_axis = false);

  /// Same-body neighbours of particle i; an entry ≥ N is the reflection of
  /// particle entry − N (axisymmetric runs only).
  int count(std::size_t i) const { return count_[i]; }
  /// Slots per particle in the same-body lists (≥ every count).
  int stride() const { return stride_; }
  const int* neighbors(std::size_t i) const { return &list_[i * stride_]; }

  /// Other-body (contact candidate) particles of particle i of body_a.
  int pair_count(std::size_t i) const { return pair_count_[i]; }
  const int* pair_neighbors(std::size_t i) const { return &pair_list_[i * pair_stride_]; }

  /// Squared displacement of particle i since the last build.
  double displacement_sq(const ParticleData& p, std::size_t i) const {
    const double dx = p.x[i] - x_build_[i], dy = p.y[i] - y_build_[i];
    return dx * dx + dy * dy;
  }
  long long builds() const { return builds_; }
  /// Mean same-body neighbour count of the last build.
  double mean_count() const { return mean_count_; }

  /// The lists and the positions they were built at (run checkpoints): a
  /// restart continues with the same lists, so with the same summation order.
  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    ar(at + "stride", stride_), ar(at + "pair_stride", pair_stride_);
    ar(at + "count", count_), ar(at + "list", list_);
    ar(at + "pair_count", pair_count_), ar(at + "pair_list", pair_list_);
    ar(at + "x_min", x_min_), ar(at + "y_min", y_min_), ar(at + "cell", cell_);
    ar(at + "ncx", ncx_), ar(at + "ncy", ncy_);
    ar(at + "cell_of", cell_of_), ar(at + "cell_start", cell_start_);
    ar(at + "cell_particles", cell_particles_);
    ar(at + "x_build", x_build_), ar(at + "y_build", y_build_);
    ar(at + "mean_count", mean_count_), ar(at + "builds", builds_);
  }

  /// After a restore into a system of `n` particles: empty when every list
  /// has its size, every count lies in [0, its stride] and every entry names
  /// a particle (or a reflection, < 2n); otherwise what does not.
  std::string restored_fault(std::size_t n) const;

private:
  bool fill(const ParticleData& p, double r2_list, double r2_pair, int body_a, int body_b,
            bool mirror_axis);

  int stride_ = 40, pair_stride_ = 8;
  std::vector<int> count_, list_, pair_count_, pair_list_;
  // cell grid
  double x_min_ = 0.0, y_min_ = 0.0, cell_ = 1.0;
  int ncx_ = 0, ncy_ = 0;
  std::vector<int> cell_of_, cell_start_, cell_particles_;
  std::vector<double> x_build_, y_build_;
  double mean_count_ = 0.0;
  long long builds_ = 0;
};

}  // namespace cs::sph
