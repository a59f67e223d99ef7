// Mixed-mode cohesive law of the particle–substrate bond, one for both solvers.
//
// A bond opens by δn normal to the interface and δt along it. Following
// Camacho & Ortiz (1996) and Ortiz & Pandolfi (1999) the two combine into an
// effective opening
//     δ_eff = sqrt(<δn>² + β² δt²),        <δn> = max(δn, 0)
// (compression is not opening: it is the contact law's business), an
// effective traction t(δ_eff) from one of three shapes, and the traction
// vector
//     Tn = t δn / δ_eff,   Tt = β² t δt / δ_eff,
// which derives from a potential of δ_eff: Tn dδn + Tt dδt = t dδ_eff. The
// work of separation is therefore the same in every mode mixture, and the
// shear strength is β times the normal one. β = shear_weight; β = 0 is a
// normal-only bond (the seed's).
//
// Shapes (σc = traction, δc = critical_opening, Gc = fracture_energy):
//   dugdale      Dugdale (1960), Barenblatt (1962), the seed's Sect. 2.3:
//                t = σc while 0 < δ_eff < δc, also on unloading (the seed's
//                rule, unchanged); breaks at δc.  Gc = σc δc.
//   bilinear     Linear softening from σc at first opening to 0 at δc
//                (Camacho & Ortiz 1996: the bond is rigid until it opens, the
//                contact penalty being its elastic branch); breaks at δc.
//                Gc = σc δc / 2.
//   exponential  Xu & Needleman (1994): t = e σc (δ/δc) exp(−δ/δc), peak σc
//                at δ_eff = δc; the bond is deleted at δ_eff = 10 δc, where
//                all but 11 e^−10 = 5.0e-4 of Gc has been spent.
//                Gc = e σc δc.
// Damage never heals: bilinear and exponential bonds unload linearly towards
// the origin with the stiffness t(δmax)/δmax of their largest effective
// opening δmax, and reload along the same line.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace cs::mat {

enum class CohesiveShape { dugdale, bilinear, exponential };

/// "dugdale", "bilinear", "exponential".
const char* to_string(CohesiveShape shape);
/// The shape of that name, none for any other string.
std::optional<CohesiveShape> cohesive_shape_from(std::string_view name);

/// State of one bond, owned by the solver that created it.
struct CohesiveBond {
  bool broken = false;
  double max_opening = 0.0;  ///< largest effective opening δmax so far [m]
};

/// Traction on the bond [Pa]: `normal` > 0 pulls the faces together (it
/// opposes δn > 0); `tangential` has the sign of δt and opposes it.
struct CohesiveTraction {
  double normal = 0.0;
  double tangential = 0.0;
};

class CohesiveLaw {
public:
  CohesiveLaw() = default;
  /// traction σc [Pa] ≥ 0, critical opening δc [m] > 0, shear weight β ≥ 0.
  CohesiveLaw(CohesiveShape shape, double traction, double critical_opening,
              double shear_weight = 0.0);
  /// The same law given its fracture energy Gc [J/m²] > 0 instead of δc
  /// (σc > 0 then).
  static CohesiveLaw from_fracture_energy(CohesiveShape shape, double traction,
                                          double fracture_energy, double shear_weight = 0.0);

  /// δ_eff of a normal and a tangential opening [m].
  double effective_opening(double normal_opening, double tangential_opening) const;

  /// Traction at the openings (δn, δt) [m]; records δmax and breaks the
  /// bond at δ_eff ≥ the breaking opening. A broken bond pulls no more.
  CohesiveTraction traction(double normal_opening, double tangential_opening,
                            CohesiveBond& bond) const;

  /// Work per unit area [J/m²] done against the bond to bring it to (δn, δt)
  /// with its present δmax: dissipated plus stored, exact (the loading
  /// envelope's integral to δmax, then the unloading line). The separation
  /// work once broken. A state function: solvers book its increments.
  double energy(double normal_opening, double tangential_opening, const CohesiveBond& bond) const;

  /// Effective traction on the loading envelope at δ_eff [Pa].
  double envelope(double effective_opening) const;

  /// Work per unit area a bond absorbs until it breaks, in any mode: Gc,
  /// or for the exponential shape Gc (1 − 11 e^−10).
  double separation_work() const;
  double fracture_energy() const;                  ///< Gc [J/m²]
  double breaking_opening() const;                 ///< δ_eff at which it breaks [m]
  CohesiveShape shape() const { return shape_; }
  double traction_strength() const { return traction_; }  ///< σc [Pa]
  double critical_opening() const { return critical_opening_; }  ///< δc [m]
  double shear_weight() const { return shear_weight_; }  ///< β

private:
  double envelope_work(double effective_opening) const;  // ∫0^δ envelope

  CohesiveShape shape_ = CohesiveShape::dugdale;
  double traction_ = 0.0;
  double critical_opening_ = 1.0;
  double shear_weight_ = 0.0;
};

}  // namespace cs::mat
