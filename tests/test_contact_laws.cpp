// The contact laws against values derived by hand (tests/README: python3 one-liners of the same
// formulas, written out beside each number), their energies against an independent integration,
// their stated frequencies and collision times against an integrated impact, and the composed
// model's force, torque and energy.
#include "contact/contact_law.hpp"
#include "contact/hertz.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "contact/per_material_pair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace vdem;

namespace {

// An elastic normal impact at speed v integrated by RK4 with a fine step: m* delta'' = -F(delta).
struct Impact {
  double max_overlap = 0.0, duration = 0.0;
};
template <class Law> Impact integrate_impact(const Law& law, const PairProperties& pp, double v) {
  double d = 0.0, u = v, t = 0.0;
  const double h = law.collision_time(pp, v) / 2e5;
  const auto acc = [&](double x) {
    return x > 0.0 ? -law.normal_force(x, 0.0, pp) / pp.m_eff : 0.0;
  };
  Impact out;
  while (true) {
    const double k1x = u, k1v = acc(d);
    const double k2x = u + 0.5 * h * k1v, k2v = acc(d + 0.5 * h * k1x);
    const double k3x = u + 0.5 * h * k2v, k3v = acc(d + 0.5 * h * k2x);
    const double k4x = u + h * k3v, k4v = acc(d + h * k3x);
    const double d_new = d + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    u += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d_new <= 0.0 && t > 0.0) {
      out.duration = t + h * d / (d - d_new); // the crossing, interpolated
      return out;
    }
    d = d_new;
    t += h;
    out.max_overlap = std::max(out.max_overlap, d);
  }
}

// The elastic force's integral from 0 to delta (Simpson, 2000 panels): what stored_energy states.
template <class Law>
double integrated_energy(const Law& law, double delta, const PairProperties& pp) {
  const int n = 2000;
  const double h = delta / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += w * law.normal_force(i * h, 0.0, pp);
  }
  return s * h / 3.0;
}

const PairProperties kLsdPair{0.01, 0.005, 0, 0};

} // namespace

TEST(LinearSpringDashpotLaw, ForceMatchesHandDerivedValues) {
  // k = 1e5 N/m, e = 0.5, m* = 0.01 kg: zeta = ln 2 / sqrt(pi^2 + ln^2 2) = 0.21545376196624680,
  // eta = 2 zeta sqrt(m* k) = 13.626492365301957 N s/m.
  const auto pull = LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Pull);
  const auto clamp = LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Clamp);
  EXPECT_NEAR(pull.eta(0.01), 13.626492365301957, 1e-12);
  // F = k delta + eta rate: 10 + 13.6265 x 0.2 = 12.725298473060391 N.
  EXPECT_NEAR(pull.normal_force(1e-4, 0.2, kLsdPair), 12.725298473060391, 1e-12);
  // Separating fast: 10 - 13.6265 = -3.6264923653019565 N (pulls), or 0 when clamped.
  EXPECT_NEAR(pull.normal_force(1e-4, -1.0, kLsdPair), -3.6264923653019565, 1e-12);
  EXPECT_EQ(clamp.normal_force(1e-4, -1.0, kLsdPair), 0.0);
  EXPECT_NEAR(clamp.normal_force(1e-4, 0.2, kLsdPair), 12.725298473060391, 1e-12);
}

TEST(LinearSpringDashpotLaw, EnergiesStoredAndDissipated) {
  const auto pull = LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Pull);
  const auto clamp = LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Clamp);
  EXPECT_DOUBLE_EQ(pull.stored_energy(1e-4, kLsdPair), 0.5 * 1e5 * 1e-8);
  EXPECT_NEAR(pull.stored_energy(1e-4, kLsdPair), integrated_energy(pull, 1e-4, kLsdPair),
              1e-12 * pull.stored_energy(1e-4, kLsdPair));
  // The dashpot takes eta rate^2 whether the contact closes or opens.
  EXPECT_NEAR(pull.dissipation(1e-4, 0.2, kLsdPair), 13.626492365301957 * 0.04, 1e-12);
  EXPECT_NEAR(pull.dissipation(1e-4, -1.0, kLsdPair), 13.626492365301957, 1e-12);
  // Clamped at zero force, the spring's release goes nowhere: -k delta rate = 10 W.
  EXPECT_NEAR(clamp.dissipation(1e-4, -1.0, kLsdPair), 10.0, 1e-12);
}

TEST(LinearSpringDashpotLaw, StatesItsFrequencyAndCollisionTime) {
  const auto law = LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Pull);
  const LinearFrequency f = law.linear_frequency(kLsdPair, 123.0); // any speed: linear
  EXPECT_DOUBLE_EQ(f.omega0, std::sqrt(1e5 / 0.01));
  EXPECT_NEAR(f.zeta, 0.21545376196624680, 1e-14);
  EXPECT_DOUBLE_EQ(law.collision_time(kLsdPair, 1.0), std::numbers::pi / std::sqrt(1e7));
  const auto elastic = LinearSpringDashpot::from_restitution(1e5, 1.0, EndOfContact::Pull);
  const Impact imp = integrate_impact(elastic, kLsdPair, 0.3);
  EXPECT_NEAR(imp.duration, elastic.collision_time(kLsdPair, 0.3), 1e-6 * imp.duration);
}

TEST(HertzLaw, ForceMatchesHandDerivedValues) {
  // E* = 1 GPa, R* = 5 mm, m* = 2 g, e = 0.7, delta = 20 um, rate 0.3 m/s:
  //   beta = ln 0.7 / sqrt(ln^2 0.7 + pi^2), damping factor 2 sqrt(5/6)|beta| =
  //   0.20595911040694595, S_n = 2 E* sqrt(R* delta), F = (2/3) S_n delta + factor sqrt(S_n m*)
  //   rate = 10.63025749919531 N, of which the elastic part (4/3) E* sqrt(R*) delta^1.5
  //   = 8.432740427115679 N.
  const Hertz law{1e9, Hertz::damping_factor_from_restitution(0.7), EndOfContact::Pull};
  const PairProperties pp{0.002, 0.005, 0, 0};
  EXPECT_NEAR(law.damping_factor, 0.20595911040694595, 1e-15);
  EXPECT_NEAR(law.normal_force(2e-5, 0.3, pp), 10.63025749919531, 1e-11);
  EXPECT_NEAR(law.normal_force(2e-5, 0.0, pp), 8.432740427115679, 1e-11);
  EXPECT_NEAR(law.elastic_force(2e-5, pp), 8.432740427115679, 1e-11);
}

TEST(HertzLaw, EffectiveModulusByMaterialPair) {
  // Two materials: E* of (0, 1) from 1/E* = (1 - nu0^2)/E0 + (1 - nu1^2)/E1; the table of laws
  // by pair reads (a, b) at a * 2 + b.
  const double e01 = effective_modulus(7e10, 0.3, 2e11, 0.29);
  EXPECT_NEAR(1.0 / e01, (1 - 0.09) / 7e10 + (1 - 0.0841) / 2e11, 1e-25);
  EXPECT_DOUBLE_EQ(effective_modulus(7e10, 0.3, std::numeric_limits<double>::infinity(), 0.0),
                   7e10 / 0.91);
  const auto hertz = [](double estar, double e) {
    return Hertz{estar, Hertz::damping_factor_from_restitution(e), EndOfContact::Pull};
  };
  const PerMaterialPair<Hertz> table(
      {hertz(1e9, 1.0), hertz(e01, 0.5), hertz(e01, 0.5), hertz(2e9, 0.9)}, 2);
  EXPECT_FALSE(table.uniform());
  // Alike laws are held once: a scene of one material looks at no materials.
  const PerMaterialPair<Hertz> alike({hertz(e01, 0.5), hertz(e01, 0.5)}, 1);
  EXPECT_TRUE(alike.uniform());
  EXPECT_EQ(alike.of({1, 1, 1, 0}).estar, e01);
  static_assert(NormalContactLaw<PerMaterialPair<Hertz>>);
  EXPECT_EQ(table.of({1, 1, 0, 1}).estar, e01);
  EXPECT_EQ(table.of({1, 1, 1, 0}).estar, e01);
  EXPECT_EQ(table.of({1, 1, 1, 1}).estar, 2e9);
  // The table's force is its entry's.
  const PairProperties pp{0.002, 0.005, 1, 0};
  EXPECT_EQ(table.normal_force(2e-5, 0.3, pp), hertz(e01, 0.5).normal_force(2e-5, 0.3, pp));
  EXPECT_EQ(table.linear_frequency(pp, 1.0).omega0,
            hertz(e01, 0.5).linear_frequency(pp, 1.0).omega0);
}

TEST(HertzLaw, EnergiesFrequencyAndCollisionTimeAgainstAnIntegratedImpact) {
  const Hertz law{1e9, Hertz::damping_factor_from_restitution(0.7), EndOfContact::Pull};
  const Hertz elastic{1e9, 0.0, EndOfContact::Pull};
  const PairProperties pp{0.002, 0.005, 0, 0};
  // (8/15) E* sqrt(R*) delta^2.5 = 6.746192341692544e-05 J, the integral of the elastic force.
  EXPECT_NEAR(law.stored_energy(2e-5, pp), 6.746192341692544e-05, 1e-18);
  EXPECT_NEAR(elastic.stored_energy(2e-5, pp), integrated_energy(elastic, 2e-5, pp), 1e-9 * 6.7e-5);
  EXPECT_NEAR(law.dissipation(2e-5, 0.3, pp), (10.63025749919531 - 8.432740427115679) * 0.3, 1e-11);
  const double v = 0.8;
  const Impact imp = integrate_impact(elastic, pp, v);
  EXPECT_NEAR(elastic.max_overlap(pp, v), imp.max_overlap, 1e-6 * imp.max_overlap);
  EXPECT_NEAR(elastic.collision_time(pp, v), imp.duration, 1e-6 * imp.duration);
  // Linearised at the deepest overlap: omega0^2 = (dF/d delta) / m* = S_n / m*.
  const LinearFrequency f = law.linear_frequency(pp, v);
  const double dmax = imp.max_overlap, h = 1e-6 * dmax;
  const double stiffness =
      (elastic.normal_force(dmax + h, 0, pp) - elastic.normal_force(dmax - h, 0, pp)) / (2 * h);
  EXPECT_NEAR(f.omega0, std::sqrt(stiffness / pp.m_eff), 1e-5 * f.omega0);
  EXPECT_NEAR(f.zeta, 0.5 * 0.20595911040694595, 1e-15);
  // The stiffest linearisation grows with the impact speed (as v^(1/5)).
  EXPECT_NEAR(law.linear_frequency(pp, 32 * v).omega0 / f.omega0, 2.0, 1e-12);
}

TEST(ContactModel, FrictionlessModelIsItsNormalLawAndCarriesNoState) {
  using Model = ContactModel<LinearSpringDashpot>;
  static_assert(!Model::has_state && !Model::exerts_torque);
  static_assert(std::is_empty_v<Model::State>);
  const Model m{LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Pull)};
  ContactGeometry g;
  g.normal = Vec3(0.6, 0.0, 0.8);
  g.overlap = 1e-4;
  g.relative_velocity = -0.2 * g.normal + Vec3(0.0, 3.0, 0.0); // approaching at 0.2, sliding
  g.lever_i = 0.005;
  g.pair = kLsdPair;
  Model::State state;
  const ContactResult r = m.evaluate(g, state, 1e-6);
  EXPECT_NEAR(g.normal_rate(), 0.2, 1e-15);
  EXPECT_NEAR((r.force - 12.725298473060391 * g.normal).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.torque_i, Vec3::Zero());
  EXPECT_EQ(r.torque_j, Vec3::Zero());
  EXPECT_DOUBLE_EQ(r.stored_energy, 0.5e-3);
  EXPECT_NEAR(r.dissipated.normal, 13.626492365301957 * 0.04, 1e-12);
  // The hot loops ask for no energies and get the same force.
  const ContactResult fast = m.evaluate<false>(g, state, 1e-6);
  EXPECT_EQ(fast.force, r.force);
  EXPECT_EQ(fast.stored_energy, 0.0);
}
