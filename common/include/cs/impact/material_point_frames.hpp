// The material points in a frame of frames.h5 (cs/io/point_frames.hpp): both
// solvers write them this way, and read back they give the record's metrics
// through the same measure_impact (tests/regression/outcome_frames_test.cpp).
//
//   position           n × 3 (x, y, 0)          double
//   initial_position   n × 3 (x0, y0, 0)        double
//   half_size, temperature, eqps, body          double
//   attribute link_length                       [m]
#pragma once

#include "cs/impact/material_points.hpp"
#include "cs/io/point_frames.hpp"

#include <string>
#include <utility>
#include <vector>

namespace cs::impact {

struct FrameContent {
  std::vector<double> position;
  std::vector<io::PointField> fields;
  std::vector<std::pair<std::string, double>> attributes;
};

/// The frame content of the material points; a solver appends its own fields.
FrameContent frame_content(const MaterialPoints& p);

/// The material points of a frame read back (throws std::runtime_error when a
/// field is missing).
MaterialPoints material_points_of(const io::PointFrame& frame);

}  // namespace cs::impact
