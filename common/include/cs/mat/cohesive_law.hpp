// Dugdale–Barenblatt cohesive law (Dugdale 1960; Barenblatt 1962), the bonding
// model of the seed (Sect. 2.3, Table 1): a constant traction σc resists the
// normal opening δ of a bond while 0 < δ < δc; once δ ≥ δc the bond is broken
// for good. The work of separation is σc δc per unit bond area whatever the
// opening path, because the traction is constant (∫σc dδ from 0 to δc).
// Compression (δ ≤ 0) is the contact law's business: zero cohesive traction.
// Both solvers call this law on their own bond geometry (SPH particle pairs,
// FEM node–segment pairs) with the same deck parameters.
#pragma once

#include <algorithm>
#include <stdexcept>

namespace cs::mat {

/// State of one bond, owned by the solver that created it.
struct CohesiveBond {
  bool broken = false;
  double max_opening = 0.0;  ///< largest normal opening seen so far [m]
};

class DugdaleBarenblatt {
public:
  DugdaleBarenblatt() = default;
  /// traction σc [Pa] ≥ 0, critical opening δc [m] > 0.
  DugdaleBarenblatt(double traction, double critical_opening)
      : traction_(traction), critical_opening_(critical_opening) {
    if (!(traction >= 0.0)) throw std::invalid_argument("cohesive traction must be >= 0");
    if (!(critical_opening > 0.0))
      throw std::invalid_argument("cohesive critical opening must be > 0");
  }

  /// Normal traction [Pa] (positive pulls the faces together) on a bond at
  /// opening δ [m]; records the maximum opening and breaks the bond at δ ≥ δc.
  double traction(double opening, CohesiveBond& bond) const {
    if (bond.broken) return 0.0;
    if (opening > bond.max_opening) bond.max_opening = opening;
    if (opening >= critical_opening_) {
      bond.broken = true;
      return 0.0;
    }
    return opening > 0.0 ? traction_ : 0.0;
  }

  /// Work per unit area [J/m²] that the traction does against an opening
  /// from δ1 to δ2: the exact integral of traction() over [δ1, δ2], σc times
  /// the part of it inside (0, δc). Both solvers book their cohesive work with
  /// it (SPH: from 0 to the bond's opening now, on a fixed bond length; FEM:
  /// step by step on the node's tributary area, which changes).
  double work(double from, double to) const {
    const auto inside = [&](double d) { return std::clamp(d, 0.0, critical_opening_); };
    return traction_ * (inside(to) - inside(from));
  }

  /// Work of separation per unit area, σc δc [J/m²].
  double fracture_energy() const { return traction_ * critical_opening_; }
  double traction_strength() const { return traction_; }
  double critical_opening() const { return critical_opening_; }

private:
  double traction_ = 0.0;
  double critical_opening_ = 1.0;
};

}  // namespace cs::mat
