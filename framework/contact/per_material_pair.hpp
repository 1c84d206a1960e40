#pragma once
// Laws whose parameters depend on the two materials in contact: one instance of Law per
// pair of materials, chosen per contact by the materials the contact loops already put in
// PairProperties. It is itself a NormalContactLaw, so the contact loops do not know of it.
// Particle pairs index the table by (material_i, material_j); wall contacts use a table of one
// entry per material (stride 1, material_j = 0). A scene of one material has one entry.
#include "contact/contact_law.hpp"

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <vector>

namespace vdem {

// The table itself: one law per pair of materials, looked up per contact.
template <class Law>
requires std::equality_comparable<Law>
class MaterialTable {
public:
  // laws: the law of materials (a, b) at a * stride + b, non-empty.
  MaterialTable(std::vector<Law> laws, int stride)
      : laws_(std::move(laws)), stride_(stride), first_(laws_.front()),
        uniform_(std::all_of(laws_.begin(), laws_.end(),
                             [&](const Law& l) { return l == laws_.front(); })) {}

  // Where every pair has the same law (a scene of one material, or of materials alike), the law
  // is held inline and the materials are not looked at: one predictable branch per contact.
  const Law& of(const PairProperties& pp) const {
    return uniform_ ? first_
                    : laws_[static_cast<std::size_t>(pp.material_i * stride_ + pp.material_j)];
  }
  bool uniform() const { return uniform_; }
  const Law& first() const { return first_; }
  bool operator==(const MaterialTable&) const = default;

private:
  std::vector<Law> laws_;
  int stride_;
  Law first_;
  bool uniform_;
};

template <NormalContactLaw Law> class PerMaterialPair : public MaterialTable<Law> {
public:
  static constexpr const char* name = Law::name;
  static constexpr bool continues_below_zero = Law::continues_below_zero;
  using MaterialTable<Law>::MaterialTable;
  using MaterialTable<Law>::of;

  double normal_force(double delta, double rate, const PairProperties& pp) const {
    return of(pp).normal_force(delta, rate, pp);
  }
  double unclamped_force(double delta, double rate, const PairProperties& pp) const {
    return of(pp).unclamped_force(delta, rate, pp);
  }
  // The end-of-contact choice is the scene's, the same for every pair.
  bool clamps() const { return this->first().clamps(); }
  double elastic_force(double delta, const PairProperties& pp) const {
    return of(pp).elastic_force(delta, pp);
  }
  double stored_energy(double delta, const PairProperties& pp) const {
    return of(pp).stored_energy(delta, pp);
  }
  double dissipation(double delta, double rate, const PairProperties& pp) const {
    return of(pp).dissipation(delta, rate, pp);
  }
  LinearFrequency linear_frequency(const PairProperties& pp, double impact_speed) const {
    return of(pp).linear_frequency(pp, impact_speed);
  }
  double collision_time(const PairProperties& pp, double impact_speed) const {
    return of(pp).collision_time(pp, impact_speed);
  }
  bool operator==(const PerMaterialPair&) const = default;
};

// A tangential (or rolling) law per pair of materials: friction coefficients and stiffnesses
// that differ between pairs. Itself a TangentialContactLaw.
template <TangentialContactLaw Law> class PerMaterialPairTangential : public MaterialTable<Law> {
public:
  using State = typename Law::State;
  static constexpr const char* name = Law::name;
  static constexpr bool has_state = Law::has_state;
  static constexpr bool exerts_torque = Law::exerts_torque;
  using MaterialTable<Law>::MaterialTable;
  using MaterialTable<Law>::of;

  template <bool kEnergies, class Out>
  void add(const ContactGeometry& g, double bound, State& state, double dt, Out& out) const {
    of(g.pair).template add<kEnergies>(g, bound, state, dt, out);
  }
  auto springs(const ContactGeometry& g) const { return of(g.pair).springs(g); }
  double frequency_ratio(const PairProperties& pp) const { return of(pp).frequency_ratio(pp); }
  bool operator==(const PerMaterialPairTangential&) const = default;
};

} // namespace vdem
