// MPI for sweeps: several independent runs at once across ranks when csbench
// is started by `mpirun -n K`. Started any other way, csbench does not touch
// MPI at all (rank 0 of 1), so plain runs need no MPI launcher.
#pragma once

namespace cs::bench {

class MpiContext {
public:
  MpiContext();   ///< initialises MPI only when launched by mpirun/srun
  ~MpiContext();  ///< finalises what it initialised
  MpiContext(const MpiContext&) = delete;
  MpiContext& operator=(const MpiContext&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool active() const { return active_; }
  void barrier() const;
  /// Sum of `value` over all ranks (the value itself without MPI).
  int sum(int value) const;

private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace cs::bench
