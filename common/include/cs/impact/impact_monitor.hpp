// Contact history of the impacting particle, the one both solvers feed after
// every step (docs/design.md, "The impact-outcome layer").
//
//   in contact  a contact pair is in compression (SPH: a particle pair inside
//               the penalty range; FEM: a node–segment pair with a penalty force)
//   attached    in contact, or an intact cohesive bond holds the particle
//   separated   it has touched and is no longer attached
//
// The COR of the result record needs the particle separated before its
// velocity is read (DESIGN rule); the contact time is the span of mechanical
// contact, from the first to the last step with a pair in compression.
#pragma once

#include <cstddef>
#include <string>

namespace cs::impact {

/// What a solver reports of its contact interface after a step.
struct ContactState {
  std::size_t pairs_in_compression = 0;
  std::size_t intact_bonds = 0;
  std::size_t broken_bonds = 0;
  double bonded_length = 0.0;  ///< Σ tributary interface length of the intact bonds [m]
  /// Their interface area: plane strain per unit depth [m²/m], axisymmetric
  /// the rings' area 2π r ℓ [m²].
  double bonded_area = 0.0;
};

class ImpactMonitor {
public:
  void observe(double time, const ContactState& c) {
    const bool in_contact = c.pairs_in_compression > 0;
    if (in_contact) {
      if (!contacted_) first_contact_ = time;
      contacted_ = true;
      last_contact_ = time;
    }
    const bool attached = in_contact || (contacted_ && c.intact_bonds > 0);
    if (contacted_ && attached_ && !attached) separated_since_ = time;
    if (!attached) moved_away_attached_ = false;
    attached_ = attached;
  }

  /// The particle's normal centre-of-mass velocity after the step observed
  /// last (+ away from the substrate).
  void note_motion(double normal_velocity) {
    if (contacted_ && attached_ && normal_velocity > 0.0) moved_away_attached_ = true;
  }

  bool contacted() const { return contacted_; }
  /// Has moved away from the substrate since it last became attached, while
  /// attached: an approach now is the bonds (or the jet) pulling it back.
  bool pulled_back() const { return attached_ && moved_away_attached_; }
  bool attached() const { return attached_; }
  bool separated() const { return contacted_ && !attached_; }
  /// Still attached but moving away (normal centre-of-mass velocity > 0):
  /// whether it rebounds or stays is not decided yet.
  bool unresolved(double normal_velocity) const {
    return contacted_ && attached_ && normal_velocity > 0.0;
  }
  /// Time since the first step the particle was found separated (0 while
  /// attached or before any contact).
  double separated_for(double time) const { return separated() ? time - separated_since_ : 0.0; }
  /// First to last step with a pair in compression [s].
  double contact_time() const { return contacted_ ? last_contact_ - first_contact_ : 0.0; }

  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    ar(at + "contacted", contacted_), ar(at + "attached", attached_);
    ar(at + "first_contact", first_contact_), ar(at + "last_contact", last_contact_);
    ar(at + "separated_since", separated_since_), ar(at + "moved_away_attached", moved_away_attached_);
  }

private:
  bool contacted_ = false, attached_ = false, moved_away_attached_ = false;
  double first_contact_ = 0.0, last_contact_ = 0.0, separated_since_ = 0.0;
};

}  // namespace cs::impact
