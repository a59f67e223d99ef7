// A verification result: what a test measured against its analytic or
// published reference, the tolerance it holds it to and where the reference
// comes from. expect_verified() asserts it and appends it as one JSON line to
// <build>/tests/verification/<name>.json, from which
// benchmarks/analysis/verification_table.py writes results/verification.md, the table the
// READMEs quote. Tolerances are a few times the error achieved (a stated
// multiple), so that a change that loses accuracy fails.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>

namespace cs::test {

namespace detail {
inline void record(const std::string& name, const std::string& quantity, double value,
                   double reference, double error, double tolerance, const std::string& kind,
                   const std::string& source, bool passed) {
  const std::filesystem::path dir = CS_VERIFICATION_DIR;
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / (name + ".json"), std::ios::app);
  out << std::setprecision(10) << "{\"name\": \"" << name << "\", \"quantity\": \"" << quantity
      << "\", \"kind\": \"" << kind << "\", \"value\": " << value << ", \"reference\": "
      << reference << ", \"error\": " << error << ", \"tolerance\": " << tolerance
      << ", \"source\": \"" << source << "\", \"passed\": " << (passed ? "true" : "false") << "}\n";
}
}  // namespace detail

/// EXPECT |value/reference − 1| ≤ tolerance (relative) and records the result.
inline void expect_verified(const std::string& name, const std::string& quantity, double value,
                            double reference, double tolerance, const std::string& source) {
  const double error = value / reference - 1.0;
  const bool passed = std::abs(error) <= tolerance;
  EXPECT_TRUE(passed) << name << ": " << quantity << " = " << value << ", reference " << reference
                      << " (" << source << "), error " << 100.0 * error << " %, tolerance "
                      << 100.0 * tolerance << " %";
  detail::record(name, quantity, value, reference, error, tolerance, "relative", source, passed);
}

/// EXPECT 0 ≤ value ≤ bound for a quantity whose exact answer is zero (an
/// energy budget error, a momentum drift) and records the result.
inline void expect_bounded(const std::string& name, const std::string& quantity, double value,
                           double bound, const std::string& source) {
  const bool passed = std::abs(value) <= bound;
  EXPECT_TRUE(passed) << name << ": " << quantity << " = " << value << ", bound " << bound << " ("
                      << source << ")";
  detail::record(name, quantity, value, 0.0, value, bound, "bound", source, passed);
}

}  // namespace cs::test
