// When the field frames of a run are written: `frames` frames evenly over
// [0, end_time] (one frame: at end_time), and the final state once more when
// the run ended early by failure or went on past end_time.
#pragma once

#include <string>

namespace cs::impact {

class FrameSchedule {
public:
  FrameSchedule(int frames, double end_time) : frames_(frames > 0 ? frames : 0), end_time_(end_time) {}

  /// Whether a frame is due at `time`; counts it when it is.
  bool due(double time) {
    if (written_ >= frames_) return false;
    const double at = frames_ > 1 ? end_time_ * written_ / (frames_ - 1) : end_time_;
    if (time < at * (1.0 - 1e-9) - 1e-15) return false;
    ++written_;
    return true;
  }
  /// Whether the final state needs a frame of its own.
  bool final_due(double time, bool failed) {
    if (frames_ == 0) return false;
    const bool needed = written_ < frames_ || failed || time > end_time_ * (1.0 + 1e-9);
    if (needed) ++written_;
    return needed;
  }
  int written() const { return written_; }

  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    ar(at + "written", written_);
  }

private:
  int frames_;
  double end_time_;
  int written_ = 0;
};

}  // namespace cs::impact
