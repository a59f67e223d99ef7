// Small text-output helpers shared by the result record, sweeps and comparisons.
#pragma once

#include <filesystem>
#include <string>

namespace cs::io {

/// Writes `text` to `file` through `file.tmp` and a rename (atomic on POSIX),
/// so a reader never sees a half-written file.
void write_text_atomically(const std::filesystem::path& file, const std::string& text);

/// One number through a printf format with a single conversion ("%.3g",
/// "%.1f ns"): for messages and tables.
std::string format(const char* printf_format, double value);

/// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& s);

}  // namespace cs::io
