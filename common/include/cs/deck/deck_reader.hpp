// Strict reading of one TOML table of a deck. Every value read is marked
// used; finish() reports the first key that was never read, so a misspelt key
// is an error instead of a silently ignored default. Every error names
// file:line:column and the dotted key.
//
// Quantities may carry units ("25 um", "780 m/s", "148.4 MPa", "150 ns") or be
// plain numbers in SI units.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace cs::deck {

/// A deck error; what() is one line "file:line:col: key: message".
class DeckError : public std::runtime_error {
public:
  DeckError(const std::filesystem::path& file, const toml::source_region& where,
            const std::string& key, const std::string& message);
  DeckError(const std::filesystem::path& file, const std::string& key, const std::string& message);
  const std::string& key() const { return key_; }
  int line() const { return line_; }

private:
  std::string key_;
  int line_ = 0;
};

/// Physical dimension of a quantity, naming the units accepted for it.
enum class Dimension {
  dimensionless,
  length,
  velocity,
  stress,
  time,
  temperature,
  force,
  density,
  specific_heat,    ///< J/(kg K)
  rate,             ///< 1/s
  energy_per_area,  ///< J/m² (fracture energies)
  thermal_conductivity,  ///< W/(m K)
};

/// Parses "25 um" (or a bare number) into SI; throws std::invalid_argument
/// with the accepted units when the unit does not fit `dim`.
double parse_quantity(const std::string& text, Dimension dim);

/// Most values a range may expand to (a sweep of more is a typo).
inline constexpr long kMaxRangeValues = 10000;

/// Parses a range "start:stop:step" (stop included; units allowed) into SI
/// values; throws std::invalid_argument when it is not one or when it would
/// give more than kMaxRangeValues values (counted before allocating).
std::vector<double> parse_quantity_range(const std::string& text, Dimension dim);

/// Human-readable list of the units accepted for `dim`.
std::string accepted_units(Dimension dim);

class DeckReader {
public:
  /// `section` is the dotted path of `table` in the deck ("" for the root).
  DeckReader(const toml::table& table, std::filesystem::path file, std::string section);

  bool has(const std::string& key) const;
  /// The table's keys (in key order).
  std::vector<std::string> keys() const;

  /// A quantity (number or "value unit" string) converted to SI.
  double quantity(const std::string& key, Dimension dim) const;
  double quantity_or(const std::string& key, Dimension dim, double fallback) const;
  /// A list of quantities, or a range string "500:1000:50" (start:stop:step, inclusive).
  std::vector<double> quantity_list_or(const std::string& key, Dimension dim,
                                       std::vector<double> fallback) const;

  int integer(const std::string& key) const;
  int integer_or(const std::string& key, int fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, std::string fallback) const;
  /// A string that must be one of `choices`.
  std::string choice_or(const std::string& key, const std::vector<std::string>& choices,
                        std::string fallback) const;

  /// A sub-table; the reader for it shares this reader's file.
  std::optional<DeckReader> table(const std::string& key) const;

  /// Throws for a value outside (lo, hi) / [lo, hi]; `what` says why it is impossible.
  void require(const std::string& key, bool ok, const std::string& what) const;

  /// Throws DeckError for the first key of the table that was never read.
  void finish() const;

  const std::filesystem::path& file() const { return file_; }

private:
  const toml::node* node(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_missing(const std::string& key, const std::string& what) const;
  std::string dotted(const std::string& key) const;

  const toml::table* table_;
  std::filesystem::path file_;
  std::string section_;
  mutable std::set<std::string> used_;
};

}  // namespace cs::deck
