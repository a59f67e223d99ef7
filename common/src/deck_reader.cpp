// Strict, unit-aware reading of deck tables (see deck_reader.hpp).
#include "cs/deck/deck_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <regex>
#include <sstream>
#include <utility>

namespace cs::deck {
namespace {

/// A unit is a power of ten of the SI unit, so that "25 um" can be read as
/// the decimal 25e-6 in one correctly rounded conversion (25 * 1e-6 is one
/// ulp off 2.5e-05, and a deck written in SI floats would differ in its bits).
struct Unit {
  const char* name;
  int exponent;  ///< 1 unit = 10^exponent SI units
};

// Accepted units per dimension; the first is the SI unit. "u" stands for µ.
const std::vector<Unit>& units_of(Dimension dim) {
  static const std::vector<Unit> none = {};
  static const std::vector<Unit> length = {{"m", 0},     {"mm", -3}, {"um", -6},
                                           {"µm", -6},   {"nm", -9}, {"cm", -2}};
  static const std::vector<Unit> velocity = {{"m/s", 0}, {"km/s", 3}, {"mm/us", 3},
                                             {"um/ns", 3}};
  static const std::vector<Unit> stress = {{"Pa", 0}, {"kPa", 3}, {"MPa", 6}, {"GPa", 9}};
  static const std::vector<Unit> time = {{"s", 0},   {"ms", -3}, {"us", -6},
                                         {"µs", -6}, {"ns", -9}, {"ps", -12}};
  static const std::vector<Unit> temperature = {{"K", 0}};
  static const std::vector<Unit> force = {{"N", 0}, {"mN", -3}, {"uN", -6}, {"µN", -6}};
  static const std::vector<Unit> density = {{"kg/m^3", 0}, {"kg/m3", 0}, {"g/cm^3", 3},
                                            {"g/cm3", 3}};
  static const std::vector<Unit> specific_heat = {{"J/(kg K)", 0}, {"J/kg/K", 0},
                                                  {"kJ/(kg K)", 3}};
  static const std::vector<Unit> rate = {{"1/s", 0}, {"/s", 0}, {"1/ms", 3},
                                         {"1/us", 6}};
  static const std::vector<Unit> energy_per_area = {{"J/m^2", 0}, {"J/m2", 0},
                                                    {"mJ/m^2", -3}, {"kJ/m^2", 3}};
  static const std::vector<Unit> thermal_conductivity = {{"W/(m K)", 0}, {"W/m/K", 0}};
  switch (dim) {
    case Dimension::length: return length;
    case Dimension::velocity: return velocity;
    case Dimension::stress: return stress;
    case Dimension::time: return time;
    case Dimension::temperature: return temperature;
    case Dimension::force: return force;
    case Dimension::density: return density;
    case Dimension::specific_heat: return specific_heat;
    case Dimension::rate: return rate;
    case Dimension::energy_per_area: return energy_per_area;
    case Dimension::thermal_conductivity: return thermal_conductivity;
    case Dimension::dimensionless: return none;
  }
  return none;
}

const char* dimension_name(Dimension dim) {
  switch (dim) {
    case Dimension::length: return "a length";
    case Dimension::velocity: return "a velocity";
    case Dimension::stress: return "a stress";
    case Dimension::time: return "a time";
    case Dimension::temperature: return "a temperature";
    case Dimension::force: return "a force";
    case Dimension::density: return "a density";
    case Dimension::specific_heat: return "a specific heat";
    case Dimension::rate: return "a rate";
    case Dimension::energy_per_area: return "an energy per area";
    case Dimension::thermal_conductivity: return "a thermal conductivity";
    case Dimension::dimensionless: return "a number";
  }
  return "a value";
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string location(const std::filesystem::path& file, const toml::source_region& where) {
  if (where.begin.line == 0) return file.string() + " (--set)";  // a value from the command line
  std::ostringstream os;
  os << file.string() << ':' << where.begin.line << ':' << where.begin.column;
  return os.str();
}

std::string format_count(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, n < 1e15 ? "%.0f" : "%.3g", n);
  return buf;
}

/// The text with control characters escaped: an error is one line even when
/// it quotes a deck's cut line ("saw 'fals\n'", from toml++).
std::string one_line(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '\n') out += "\\n";
    else if (ch == '\r') out += "\\r";
    else if (ch == '\t') out += "\\t";
    else if (static_cast<unsigned char>(ch) < 0x20) out += '?';
    else out += ch;
  }
  return out;
}

/// Levenshtein distance, to spot a misspelt key.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// `number` (as written, already read as `value`) times 10^exponent, rounded
/// once: a decimal literal gets its exponent shifted in the text and is
/// converted again; anything else (hex floats) is multiplied.
double scaled_decimal(const std::string& number, double value, int exponent) {
  if (exponent == 0) return value;
  static const std::regex decimal(R"(([+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+))(?:[eE]([+-]?[0-9]{1,6}))?)");
  std::smatch m;
  if (!std::regex_match(number, m, decimal)) return value * std::pow(10.0, exponent);
  const long e = (m[2].matched ? std::stol(m[2].str()) : 0L) + exponent;
  const std::string shifted = m[1].str() + "e" + std::to_string(e);
  return std::strtod(shifted.c_str(), nullptr);
}

}  // namespace

DeckError::DeckError(const std::filesystem::path& file, const toml::source_region& where,
                     const std::string& key, const std::string& message)
    : std::runtime_error(location(file, where) + ": " + one_line(key) + ": " + one_line(message)),
      key_(key), line_(static_cast<int>(where.begin.line)) {}

DeckError::DeckError(const std::filesystem::path& file, const std::string& key,
                     const std::string& message)
    : std::runtime_error(file.string() + ": " + one_line(key) + ": " + one_line(message)),
      key_(key) {}

std::string accepted_units(Dimension dim) {
  std::string out;
  for (const auto& u : units_of(dim)) out += (out.empty() ? "" : ", ") + std::string(u.name);
  return out.empty() ? "none (a plain number)" : out;
}

double parse_quantity(const std::string& text, Dimension dim) {
  const std::string t = trim(text);
  std::size_t consumed = 0;
  double value = 0.0;
  try {
    value = std::stod(t, &consumed);
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + text + "' is not " + dimension_name(dim));
  }
  const std::string unit = trim(t.substr(consumed));
  if (!std::isfinite(value)) throw std::invalid_argument("'" + text + "' is not finite");
  if (unit.empty()) return value;  // plain SI number
  for (const auto& u : units_of(dim))
    if (unit == u.name) {
      const double si = scaled_decimal(t.substr(0, consumed), value, u.exponent);
      if (!std::isfinite(si)) throw std::invalid_argument("'" + text + "' is not finite in SI units");
      return si;
    }
  throw std::invalid_argument("unit '" + unit + "' is not one of " + dimension_name(dim) + " (" +
                              accepted_units(dim) + ")");
}

std::vector<double> parse_quantity_range(const std::string& text, Dimension dim) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  if (parts.size() != 3)
    throw std::invalid_argument("expected a list or a range \"start:stop:step\", got '" + text + "'");
  const double a = parse_quantity(parts[0], dim);
  const double b = parse_quantity(parts[1], dim);
  const double step = parse_quantity(parts[2], dim);
  if (!(step > 0.0) || b < a) throw std::invalid_argument("range needs start <= stop and step > 0");
  // Count first, in floating point, so that a huge range is refused before
  // anything is allocated (and the conversion below cannot overflow).
  const double intervals = std::floor((b - a) / step + 1e-9);
  if (!(intervals + 1.0 <= static_cast<double>(kMaxRangeValues)))
    throw std::invalid_argument("range '" + text + "' gives " + format_count(intervals + 1.0) +
                                " values, more than the " + std::to_string(kMaxRangeValues) +
                                " a deck may list");
  const auto count = static_cast<long>(intervals);
  std::vector<double> out;
  for (long i = 0; i <= count; ++i) out.push_back(a + static_cast<double>(i) * step);
  return out;
}

DeckReader::DeckReader(const toml::table& table, std::filesystem::path file, std::string section)
    : table_(&table), file_(std::move(file)), section_(std::move(section)) {}

std::string DeckReader::dotted(const std::string& key) const {
  return section_.empty() ? key : section_ + "." + key;
}

void DeckReader::fail(const std::string& key, const std::string& message) const {
  if (const toml::node* n = table_->get(key)) throw DeckError(file_, n->source(), dotted(key), message);
  throw DeckError(file_, table_->source(), dotted(key), message);
}

void DeckReader::fail_missing(const std::string& key, const std::string& what) const {
  // A missing key next to an unread one of similar spelling is a typo: name
  // the typo's line, which is where the user has to look.
  for (const auto& [k, v] : *table_) {
    const std::string name(k.str());
    if (!used_.count(name) && edit_distance(name, key) <= 2)
      throw DeckError(file_, k.source(), dotted(name), "unknown key (did you mean '" + key + "'?)");
  }
  fail(key, "missing required value (" + what + ")");
}

const toml::node* DeckReader::node(const std::string& key) const {
  used_.insert(key);
  return table_->get(key);
}

bool DeckReader::has(const std::string& key) const { return table_->contains(key); }

std::vector<std::string> DeckReader::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

double DeckReader::quantity(const std::string& key, Dimension dim) const {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, dimension_name(dim));
  if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
  if (n->is_floating_point()) {
    const double v = n->as_floating_point()->get();
    if (!std::isfinite(v)) fail(key, "must be a finite number, not " + std::to_string(v));
    return v;
  }
  if (n->is_string()) {
    try {
      return parse_quantity(n->as_string()->get(), dim);
    } catch (const std::invalid_argument& e) {
      fail(key, e.what());
    }
  }
  fail(key, std::string("expected ") + dimension_name(dim) + " (number or \"value unit\" string)");
}

double DeckReader::quantity_or(const std::string& key, Dimension dim, double fallback) const {
  return has(key) ? quantity(key, dim) : (used_.insert(key), fallback);
}

std::vector<double> DeckReader::quantity_list_or(const std::string& key, Dimension dim,
                                                 std::vector<double> fallback) const {
  const toml::node* n = node(key);
  if (!n) return fallback;
  std::vector<double> out;
  if (const toml::array* arr = n->as_array()) {
    for (const auto& item : *arr) {
      if (item.is_integer()) out.push_back(static_cast<double>(item.as_integer()->get()));
      else if (item.is_floating_point()) out.push_back(item.as_floating_point()->get());
      else if (item.is_string()) {
        try {
          out.push_back(parse_quantity(item.as_string()->get(), dim));
        } catch (const std::invalid_argument& e) {
          throw DeckError(file_, item.source(), dotted(key), e.what());
        }
      } else {
        throw DeckError(file_, item.source(), dotted(key),
                        std::string("expected ") + dimension_name(dim));
      }
    }
    return out;
  }
  if (n->is_string()) {
    try {
      return parse_quantity_range(n->as_string()->get(), dim);
    } catch (const std::invalid_argument& e) {
      fail(key, e.what());
    }
  }
  fail(key, "expected a list or a range \"start:stop:step\"");
}

int DeckReader::integer(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, "an integer");
  if (!n->is_integer()) fail(key, "expected an integer");
  const std::int64_t v = n->as_integer()->get();
  // Refused, never truncated: 4294967300 must not become 4.
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail(key, std::to_string(v) + " is out of range (at most " +
                  std::to_string(std::numeric_limits<int>::max()) + ")");
  return static_cast<int>(v);
}

int DeckReader::integer_or(const std::string& key, int fallback) const {
  return has(key) ? integer(key) : (used_.insert(key), fallback);
}

bool DeckReader::boolean_or(const std::string& key, bool fallback) const {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false");
  return n->as_boolean()->get();
}

std::string DeckReader::string(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, "a string");
  if (!n->is_string()) fail(key, "expected a string");
  return n->as_string()->get();
}

std::string DeckReader::string_or(const std::string& key, std::string fallback) const {
  return has(key) ? string(key) : (used_.insert(key), fallback);
}

std::string DeckReader::choice_or(const std::string& key, const std::vector<std::string>& choices,
                                  std::string fallback) const {
  const std::string v = string_or(key, std::move(fallback));
  for (const auto& c : choices)
    if (v == c) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "'" + v + "' is not one of " + list);
}

std::optional<DeckReader> DeckReader::table(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) fail(key, "expected a table [" + dotted(key) + "]");
  return DeckReader(*n->as_table(), file_, dotted(key));
}

void DeckReader::require(const std::string& key, bool ok, const std::string& what) const {
  if (!ok) fail(key, what);
}

void DeckReader::finish() const {
  for (const auto& [k, v] : *table_) {
    const std::string name(k.str());
    if (!used_.count(name))
      throw DeckError(file_, k.source(), dotted(name),
                      v.is_table() ? "unknown section [" + dotted(name) + "]" : "unknown key");
  }
}

}  // namespace cs::deck
