#include "cs/sph/neighbor_search.hpp"
#include "cs/sph/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cs::sph {

void NeighborSearch::build(const ParticleData& p, double list_radius, double pair_radius,
                           int body_a, int body_b, bool mirror_axis) {
  const std::size_t n = p.size();
  if (pair_radius > list_radius) throw std::invalid_argument("pair radius above list radius");
  double x_lo = p.x[0], x_hi = p.x[0], y_lo = p.y[0], y_hi = p.y[0];
  for (std::size_t i = 1; i < n; ++i) {
    x_lo = std::min(x_lo, p.x[i]);
    x_hi = std::max(x_hi, p.x[i]);
    y_lo = std::min(y_lo, p.y[i]);
    y_hi = std::max(y_hi, p.y[i]);
  }
  // The reflections of the particles near the axis are looked up at −x_i.
  if (mirror_axis) x_lo = std::min(x_lo, -list_radius);
  cell_ = list_radius;
  // One and a half cells of margin: every particle's cell has all eight
  // neighbours inside the grid, whatever the round-off of the divisions.
  x_min_ = x_lo - 1.5 * cell_;
  y_min_ = y_lo - 1.5 * cell_;
  ncx_ = static_cast<int>((x_hi - x_min_) / cell_) + 3;
  ncy_ = static_cast<int>((y_hi - y_min_) / cell_) + 3;
  const double cells = static_cast<double>(ncx_) * static_cast<double>(ncy_);
  if (!(cells < 6.4e7)) throw std::runtime_error("neighbour grid too large (particles spread out)");

  // Counting sort of particles into cells, in index order (deterministic).
  const std::size_t nc = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(ncy_);
  cell_of_.resize(n);
  cell_start_.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = static_cast<int>((p.x[i] - x_min_) / cell_);
    const int cy = static_cast<int>((p.y[i] - y_min_) / cell_);
    cell_of_[i] = cy * ncx_ + cx;
    ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (std::size_t c = 0; c < nc; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  {
    std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_particles_[static_cast<std::size_t>(next[static_cast<std::size_t>(cell_of_[i])]++)] =
          static_cast<int>(i);
  }

  count_.resize(n);
  pair_count_.resize(n);
  const double r2_list = list_radius * list_radius, r2_pair = pair_radius * pair_radius;
  while (!fill(p, r2_list, r2_pair, body_a, body_b, mirror_axis)) {
  }
  x_build_ = p.x;
  y_build_ = p.y;
  ++builds_;
  long long total = 0;
  for (std::size_t i = 0; i < n; ++i) total += count_[i];
  mean_count_ = n ? static_cast<double>(total) / static_cast<double>(n) : 0.0;
}

// Fills the lists; returns false (after growing the strides) when one overflowed.
bool NeighborSearch::fill(const ParticleData& p, double r2_list, double r2_pair, int body_a,
                          int body_b, bool mirror_axis) {
  const std::size_t n = p.size();
  const std::size_t stride = static_cast<std::size_t>(stride_);
  const std::size_t pstride = static_cast<std::size_t>(pair_stride_);
  list_.resize(n * stride);
  pair_list_.resize(n * pstride);
  int max_count = 0, max_pairs = 0;
  const long long nn = static_cast<long long>(n);
#pragma omp parallel for schedule(static) if (worth_parallel(nn)) reduction(max : max_count, max_pairs)
  for (long long ii = 0; ii < nn; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const double xi = p.x[i], yi = p.y[i];
    const int bi = p.body[i];
    const bool collect_pairs = bi == body_a && body_b >= 0;
    const int cx = cell_of_[i] % ncx_, cy = cell_of_[i] / ncx_;
    int c = 0, pc = 0;
    int* out = &list_[i * stride];
    int* pout = &pair_list_[i * pstride];
    // Every particle j in the 3 × 3 cells around cell column `column`, row cy.
    auto for_each_near = [&](int column, auto&& visit) {
      for (int oy = -1; oy <= 1; ++oy) {
        const int row = (cy + oy) * ncx_;
        for (int ox = -1; ox <= 1; ++ox) {
          const std::size_t cell = static_cast<std::size_t>(row + column + ox);
          for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
            visit(cell_particles_[static_cast<std::size_t>(k)]);
        }
      }
    };
    for_each_near(cx, [&](int j) {
      if (j == static_cast<int>(i)) return;
      const std::size_t ju = static_cast<std::size_t>(j);
      const double dx = xi - p.x[ju], dy = yi - p.y[ju];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= r2_list) return;
      const int bj = p.body[ju];
      if (bj == bi) {
        if (c < stride_) out[c] = j;
        ++c;
      } else if (collect_pairs && bj == body_b && r2 < r2_pair) {
        if (pc < pair_stride_) pout[pc] = j;
        ++pc;
      }
    });
    // Reflections across the axis: same-body j with |(−x_j, y_j) − x_i| <
    // r_list, found around the mirror point (−x_i, y_i).
    if (mirror_axis && xi * xi < r2_list)
      for_each_near(static_cast<int>((-xi - x_min_) / cell_), [&](int j) {
        const std::size_t ju = static_cast<std::size_t>(j);
        if (p.body[ju] != bi) return;
        const double dx = xi + p.x[ju], dy = yi - p.y[ju];
        if (dx * dx + dy * dy >= r2_list) return;
        if (c < stride_) out[c] = j + static_cast<int>(n);
        ++c;
      });
    count_[i] = c;
    pair_count_[i] = pc;
    max_count = std::max(max_count, c);
    max_pairs = std::max(max_pairs, pc);
  }
  bool ok = true;
  if (max_count > stride_) {
    stride_ = max_count + 8;
    ok = false;
  }
  if (max_pairs > pair_stride_) {
    pair_stride_ = max_pairs + 4;
    ok = false;
  }
  return ok;
}

namespace {

/// The first fault of a strided list: its size, a count outside [0, stride]
/// or an entry outside [0, bound).
std::string list_fault(const char* name, const std::vector<int>& count, const std::vector<int>& list,
                       int stride, std::size_t n, std::size_t bound) {
  const std::string at = std::string("sph.neighbors.") + name;
  if (stride < 1 || count.size() != n || list.size() != n * static_cast<std::size_t>(stride))
    return at + " does not fit the run's " + std::to_string(n) + " particles";
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] < 0 || count[i] > stride) return at + " has a count outside [0, its stride]";
    for (int k = 0; k < count[i]; ++k) {
      const int j = list[i * static_cast<std::size_t>(stride) + static_cast<std::size_t>(k)];
      if (j < 0 || static_cast<std::size_t>(j) >= bound) return at + " names no particle";
    }
  }
  return {};
}

}  // namespace

std::string NeighborSearch::restored_fault(std::size_t n) const {
  if (x_build_.size() != n || y_build_.size() != n) return "sph.neighbors.x_build does not fit the run";
  if (std::string why = list_fault("list", count_, list_, stride_, n, 2 * n); !why.empty()) return why;
  return list_fault("pair_list", pair_count_, pair_list_, pair_stride_, n, n);
}

}  // namespace cs::sph
