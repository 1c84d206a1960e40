// Each integrator against problems with known solutions: free fall (constant acceleration), the
// harmonic oscillator (smooth, conservative) and the damped oscillator (velocity-dependent force,
// which is what a dashpot is).
#include "integrators/integrators.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace vdem;

namespace {

Particles one_particle(double x0, double v0) {
  Particles p;
  p.add(Vec3(x0, 0, 0), Vec3(v0, 0, 0), 0.1, 1000.0, 0, 0);
  return p;
}

// x'' = -w^2 x - 2 b x' from x = 1, v = 0; returns the position error at t_end.
// A smooth force with nothing to freeze: what an event-locating integrator sees between events.
template <class F> struct Smooth {
  F f;
  void operator()() const { f(); }
  void freeze() const {}
  void unfreeze() const {}
  bool changed() const { return false; }
};
template <class F> Smooth(F) -> Smooth<F>;

template <class Integrator> double oscillator_error(double w, double b, double dt, double t_end) {
  Particles p = one_particle(1.0, 0.0);
  const auto evaluate = Smooth{[&] {
    p.acceleration[0] = Vec3(-w * w * p.position[0].x() - 2.0 * b * p.velocity[0].x(), 0, 0);
  }};
  evaluate();
  Integrator integ;
  const long n = std::lround(t_end / dt);
  for (long i = 0; i < n; ++i)
    integ.step(p, dt, 1, evaluate);
  const double wd = std::sqrt(w * w - b * b);
  const double exact =
      std::exp(-b * t_end) * (std::cos(wd * t_end) + b / wd * std::sin(wd * t_end));
  return std::abs(p.position[0].x() - exact);
}

template <class Integrator> double observed_order(double b) {
  const double e1 = oscillator_error<Integrator>(2.0, b, 1e-3, 2.0);
  const double e2 = oscillator_error<Integrator>(2.0, b, 5e-4, 2.0);
  return std::log2(e1 / e2);
}

template <class Integrator> Particles free_fall(double dt, long steps) {
  Particles p = one_particle(10.0, 3.0);
  const auto evaluate = [&] { p.acceleration[0] = Vec3(-9.81, 0, 0); };
  evaluate();
  Integrator integ;
  for (long i = 0; i < steps; ++i)
    integ.step(p, dt, 1, evaluate);
  return p;
}

} // namespace

TEST(SymplecticEuler, FirstOrderOnTheOscillator) {
  EXPECT_NEAR(observed_order<SymplecticEuler>(0.0), 1.0, 0.1);
  EXPECT_NEAR(observed_order<SymplecticEuler>(0.3), 1.0, 0.1);
}

TEST(VelocityVerlet, SecondOrderWithoutDampingFirstOrderWithIt) {
  EXPECT_NEAR(observed_order<VelocityVerlet>(0.0), 2.0, 0.1);
  // The force sees the half-step velocity (as in LAMMPS): first order once it depends on v.
  EXPECT_NEAR(observed_order<VelocityVerlet>(0.3), 1.0, 0.1);
}

TEST(AdamsBashforthMfix, SecondOrderWithAndWithoutDamping) {
  EXPECT_NEAR(observed_order<AdamsBashforthMfix>(0.0), 2.0, 0.15);
  EXPECT_NEAR(observed_order<AdamsBashforthMfix>(0.3), 2.0, 0.15);
}

TEST(EventRk4, FourthOrderWithAndWithoutDamping) {
  EXPECT_NEAR(observed_order<EventRk4>(0.0), 4.0, 0.15);
  EXPECT_NEAR(observed_order<EventRk4>(0.3), 4.0, 0.15);
}

// A system whose set changes again as soon as it is frozen (every event at the start of its
// substep), under free fall: each step stalls kMaxStalledEvents times, then takes its rest
// without locating the switch, still RK4 of the constant force (exact); counted per step. A
// system with one real switch inside a step is located with no step so counted.
TEST(EventRk4, ASetThatChangesAtOnceAfterEveryFreezeEndsTheStepAndIsCounted) {
  Particles p = one_particle(10.0, 3.0);
  int freezes = 0;
  struct AlwaysChanged {
    Particles& p;
    int& freezes;
    void operator()() const { p.acceleration[0] = Vec3(-9.81, 0, 0); }
    void freeze() const { ++freezes; }
    void unfreeze() const {}
    bool changed() const { return true; }
  } sys{p, freezes};
  sys();
  EventRk4 integ;
  for (int i = 0; i < 50; ++i)
    integ.step(p, 1e-2, 1, sys);
  const double t = 0.5;
  EXPECT_NEAR(p.position[0].x(), 10.0 + 3.0 * t - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(p.velocity[0].x(), 3.0 - 9.81 * t, 1e-12);
  EXPECT_EQ(integ.unlocated_switches, 50);
  EXPECT_EQ(freezes, 50 * EventRk4::kMaxStalledEvents);

  // A switch at x = 9.99 (reached once, mid-step): located, none counted.
  Particles q = one_particle(10.0, -1.0);
  struct OneSwitch {
    Particles& p;
    double frozen_side = 0.0;
    void operator()() const { p.acceleration[0] = Vec3(-9.81, 0, 0); }
    void freeze() { frozen_side = p.position[0].x() > 9.99 ? 1.0 : -1.0; }
    void unfreeze() const {}
    bool changed() const { return (p.position[0].x() > 9.99 ? 1.0 : -1.0) != frozen_side; }
  } one{q};
  one();
  EventRk4 located;
  for (int i = 0; i < 5; ++i)
    located.step(q, 1e-2, 1, one);
  EXPECT_LT(q.position[0].x(), 9.99);
  EXPECT_EQ(located.unlocated_switches, 0);
}

TEST(Integrators, FreeFallExactForVerletAndAdamsBashforth) {
  // Constant acceleration: x(t) = 10 + 3 t - g t^2 / 2, v = 3 - g t, at t = 0.5 s.
  const double t = 0.5, x = 10.0 + 3.0 * t - 0.5 * 9.81 * t * t, v = 3.0 - 9.81 * t;
  for (const Particles& p :
       {free_fall<VelocityVerlet>(1e-2, 50), free_fall<AdamsBashforthMfix>(1e-2, 50)}) {
    EXPECT_NEAR(p.position[0].x(), x, 1e-12);
    EXPECT_NEAR(p.velocity[0].x(), v, 1e-12);
  }
  // Symplectic Euler: velocity exact, position off by g t dt / 2 (first order).
  const Particles se = free_fall<SymplecticEuler>(1e-2, 50);
  EXPECT_NEAR(se.velocity[0].x(), v, 1e-12);
  EXPECT_NEAR(se.position[0].x(), x - 0.5 * 9.81 * t * 1e-2, 1e-12);
}

TEST(VelocityVerlet, KeepsOscillatorEnergyBounded) {
  // Symplectic: after 1000 periods at w dt = 0.1 the amplitude stays within O((w dt)^2).
  Particles p = one_particle(1.0, 0.0);
  const auto evaluate = [&] { p.acceleration[0] = -p.position[0]; };
  evaluate();
  VelocityVerlet vv;
  double max_energy = 0.0;
  for (int i = 0; i < 62832; ++i) {
    vv.step(p, 0.1, 1, evaluate);
    max_energy =
        std::max(max_energy, 0.5 * (p.position[0].squaredNorm() + p.velocity[0].squaredNorm()));
  }
  EXPECT_LT(std::abs(max_energy - 0.5), 0.5 * 0.01);
}

namespace {
// Rotation is integrated as translation's velocity is: with omega' = f(omega) and v' = f(v) for
// the same f (here a linear drag plus a constant, what a rolling torque and a body force give),
// every scheme must give omega the numbers it gives v, bit for bit.
template <class Integrator> void rotation_follows_velocity() {
  Particles p;
  p.add(Vec3::Zero(), Vec3(0.7, -0.2, 0.1), 0.01, 1000.0, 0, 0);
  p.add(Vec3(1, 0, 0), Vec3(-0.4, 0.3, 0.0), 0.02, 1000.0, 0, 1);
  p.enable_rotation();
  for (std::size_t i = 0; i < p.size(); ++i)
    p.angular_velocity[i] = p.velocity[i];
  const Vec3 c(0.3, -1.0, 2.0);
  const auto f = [&](const Vec3& u) -> Vec3 { return -3.0 * u + c; };
  const auto evaluate = Smooth{[&] {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.acceleration[i] = f(p.velocity[i]);
      p.angular_acceleration[i] = f(p.angular_velocity[i]);
    }
  }};
  evaluate();
  Integrator integ;
  for (int s = 0; s < 200; ++s)
    integ.step(p, 1e-2, 1, evaluate);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.angular_velocity[i], p.velocity[i]) << Integrator::name << " particle " << i;
    EXPECT_EQ(p.angular_acceleration[i], p.acceleration[i]) << Integrator::name;
  }
  // And both approach the fixed point c / 3 (the test is not of a state that never moved).
  EXPECT_LT((p.angular_velocity[0] - c / 3.0).norm(), 1e-2) << Integrator::name;
}
} // namespace

TEST(Integrators, RotationIsIntegratedAsTheVelocityIs) {
  rotation_follows_velocity<SymplecticEuler>();
  rotation_follows_velocity<VelocityVerlet>();
  rotation_follows_velocity<AdamsBashforthMfix>();
  rotation_follows_velocity<EventRk4>();
}

TEST(Integrators, NamesRoundTrip) {
  for (const std::string& n : integrator_names()) {
    const auto k = integrator_from_string(n);
    ASSERT_TRUE(k) << n;
    EXPECT_EQ(to_string(*k), n);
    with_integrator(*k, [&](auto integ) { EXPECT_EQ(decltype(integ)::name, n); });
  }
  EXPECT_FALSE(integrator_from_string("leapfrog"));
}
