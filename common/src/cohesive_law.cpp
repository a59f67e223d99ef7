// Mixed-mode cohesive law (cohesive_law.hpp for the equations and sources).
#include "cs/mat/cohesive_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cs::mat {

namespace {
// The exponential bond is deleted at this many δc (Xu & Needleman's law
// never reaches zero traction); the work left in its tail is (1 + k) e^−k.
constexpr double kExponentialCutoff = 10.0;
const double kE = std::exp(1.0);
}  // namespace

const char* to_string(CohesiveShape shape) {
  switch (shape) {
    case CohesiveShape::dugdale: return "dugdale";
    case CohesiveShape::bilinear: return "bilinear";
    case CohesiveShape::exponential: return "exponential";
  }
  return "?";
}

std::optional<CohesiveShape> cohesive_shape_from(std::string_view name) {
  for (auto s : {CohesiveShape::dugdale, CohesiveShape::bilinear, CohesiveShape::exponential})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

CohesiveLaw::CohesiveLaw(CohesiveShape shape, double traction, double critical_opening,
                         double shear_weight)
    : shape_(shape), traction_(traction), critical_opening_(critical_opening),
      shear_weight_(shear_weight) {
  if (!(traction >= 0.0)) throw std::invalid_argument("cohesive traction must be >= 0");
  if (!(critical_opening > 0.0))
    throw std::invalid_argument("cohesive critical opening must be > 0");
  if (!(shear_weight >= 0.0)) throw std::invalid_argument("cohesive shear weight must be >= 0");
}

CohesiveLaw CohesiveLaw::from_fracture_energy(CohesiveShape shape, double traction,
                                              double fracture_energy, double shear_weight) {
  if (!(traction > 0.0))
    throw std::invalid_argument("cohesive traction must be > 0 with a fracture energy");
  if (!(fracture_energy > 0.0)) throw std::invalid_argument("fracture energy must be > 0");
  // Gc = σc δc (dugdale), σc δc / 2 (bilinear), e σc δc (exponential).
  const double per_traction = fracture_energy / traction;
  const double critical = shape == CohesiveShape::dugdale    ? per_traction
                          : shape == CohesiveShape::bilinear ? 2.0 * per_traction
                                                             : per_traction / kE;
  return CohesiveLaw(shape, traction, critical, shear_weight);
}

double CohesiveLaw::effective_opening(double dn, double dt) const {
  const double open = std::max(dn, 0.0);
  // β = 0: exactly today's normal opening, not sqrt(δn²).
  if (shear_weight_ == 0.0) return open;
  const double bt = shear_weight_ * dt;
  return std::sqrt(open * open + bt * bt);
}

double CohesiveLaw::envelope(double d) const {
  if (d >= breaking_opening()) return 0.0;
  const double s = std::max(d, 0.0) / critical_opening_;
  switch (shape_) {
    case CohesiveShape::dugdale: return traction_;
    case CohesiveShape::bilinear: return traction_ * (1.0 - s);
    case CohesiveShape::exponential: return kE * traction_ * s * std::exp(-s);
  }
  return 0.0;
}

double CohesiveLaw::envelope_work(double d) const {
  const double dc = critical_opening_;
  d = std::clamp(d, 0.0, breaking_opening());
  switch (shape_) {
    case CohesiveShape::dugdale: return traction_ * d;
    case CohesiveShape::bilinear: return traction_ * (d - 0.5 * d * d / dc);
    case CohesiveShape::exponential: {
      const double s = d / dc;
      return kE * traction_ * dc * (1.0 - (1.0 + s) * std::exp(-s));
    }
  }
  return 0.0;
}

CohesiveTraction CohesiveLaw::traction(double dn, double dt, CohesiveBond& bond) const {
  if (bond.broken) return {};
  const double d = effective_opening(dn, dt);
  if (d > bond.max_opening) bond.max_opening = d;
  if (d >= breaking_opening()) {
    bond.broken = true;
    return {};
  }
  if (d <= 0.0) return {};
  // On the envelope while loading; below δmax the damaged line to the
  // origin (dugdale: the constant σc on unloading too).
  double t = envelope(d);
  if (shape_ != CohesiveShape::dugdale && d < bond.max_opening)
    t = envelope(bond.max_opening) * (d / bond.max_opening);
  if (shear_weight_ == 0.0) return {t, 0.0};  // normal only: Tn = t exactly
  return {t * (std::max(dn, 0.0) / d), t * (shear_weight_ * shear_weight_ * dt / d)};
}

double CohesiveLaw::energy(double dn, double dt, const CohesiveBond& bond) const {
  if (bond.broken) return separation_work();
  const double d = effective_opening(dn, dt);
  if (shape_ == CohesiveShape::dugdale) return envelope_work(d);  // reversible until it breaks
  const double dmax = bond.max_opening;
  if (dmax <= 0.0 || d >= dmax) return envelope_work(d);
  // Envelope to δmax, less what the unloading line gives back from δmax to δ.
  const double stiffness = envelope(dmax) / dmax;
  return envelope_work(dmax) - 0.5 * stiffness * (dmax * dmax - d * d);
}

double CohesiveLaw::separation_work() const { return envelope_work(breaking_opening()); }

double CohesiveLaw::fracture_energy() const {
  switch (shape_) {
    case CohesiveShape::dugdale: return traction_ * critical_opening_;
    case CohesiveShape::bilinear: return 0.5 * traction_ * critical_opening_;
    case CohesiveShape::exponential: return kE * traction_ * critical_opening_;
  }
  return 0.0;
}

double CohesiveLaw::breaking_opening() const {
  return shape_ == CohesiveShape::exponential ? kExponentialCutoff * critical_opening_
                                              : critical_opening_;
}

}  // namespace cs::mat
