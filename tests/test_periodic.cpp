// Periodic boundaries (neighbor/periodic_box.hpp, `periodic:` in a scene). What must hold:
//  - wrapping brings a position into [lo, hi) and counts the box lengths moved;
//  - every search lists the same pairs, with the same image shifts, as a test of all 27 images;
//  - a collision through a face, an edge or a corner is the same collision away from the faces;
//  - an elastic gas in a fully periodic box, its particles crossing faces and corners while in
//    contact, keeps its momentum to round-off and its energy as velocity Verlet allows, and a
//    frictional one closes its energy balance with contact history carried across the faces;
//  - a sphere falling through a periodic axis along gravity keeps its energy balance (the
//    potential is taken at the unwrapped height);
//  - the scene keys refuse what cannot work, naming the key.
#include "io/scene_yaml.hpp"
#include "neighbor/neighbor_search.hpp"
#include "neighbor/periodic_box.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <utility>

using namespace vdem;

namespace {

PeriodicBox cube(double lo, double hi, std::array<bool, 3> axes = {true, true, true}) {
  PeriodicBox b;
  b.periodic = axes;
  b.lo = Vec3::Constant(lo);
  b.hi = Vec3::Constant(hi);
  return b;
}

// The pairs of a list as (i, j) -> shift.
std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3> pairs_of(const HalfList& l) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3> m;
  for (std::uint32_t i = 0; i + 1 < l.offsets.size(); ++i)
    for (std::uint32_t k = l.offsets[i]; k < l.offsets[i + 1]; ++k)
      m[{i, l.neighbors[k]}] = l.shift.empty() ? Vec3::Zero() : l.shift[k];
  return m;
}

} // namespace

TEST(PeriodicBox, WrapsIntoTheBoxAndCountsTheLengths) {
  const PeriodicBox b = cube(-1.0, 2.0, {true, false, true}); // L = 3 along x and z
  std::array<int, 3> image{0, 0, 0};
  Vec3 x(2.5, 7.0, -1.5);
  EXPECT_TRUE(b.wrap(x, image));
  EXPECT_DOUBLE_EQ(x.x(), -0.5);
  EXPECT_EQ(x.y(), 7.0); // not periodic: left alone
  EXPECT_DOUBLE_EQ(x.z(), 1.5);
  EXPECT_EQ(image, (std::array<int, 3>{1, 0, -1}));
  EXPECT_TRUE(b.unwrapped(x, image).isApprox(Vec3(2.5, 7.0, -1.5), 1e-15));
  // hi itself belongs to the next image; lo to this one; several lengths at once.
  Vec3 y(2.0, 0.0, -1.0);
  image = {0, 0, 0};
  EXPECT_TRUE(b.wrap(y, image));
  EXPECT_EQ(y.x(), -1.0);
  EXPECT_EQ(y.z(), -1.0);
  EXPECT_EQ(image, (std::array<int, 3>{1, 0, 0}));
  Vec3 z(-1.0 - 3.0 * 4 - 0.25, 0.0, 0.0);
  image = {0, 0, 0};
  b.wrap(z, image);
  EXPECT_NEAR(z.x(), 1.75, 1e-14);
  EXPECT_EQ(image[0], -5);
  // Just below lo by less than the rounding of hi: inside, at the top.
  Vec3 w(std::nextafter(-1.0, -2.0), 0.0, 0.0);
  image = {0, 0, 0};
  b.wrap(w, image);
  EXPECT_GE(w.x(), -1.0);
  EXPECT_LT(w.x(), 2.0);
  // Nearest image: d = 2.9 along x is -0.1 through the face.
  EXPECT_TRUE(b.image_shift(Vec3(2.9, 2.9, 0.1)).isApprox(Vec3(3.0, 0.0, 0.0)));
}

// Random spheres of unequal radii in a box periodic along every axis (and along x and z only):
// each search's list is the pairs within reach + skin among all 27 images, with their shifts,
// including particles that stand outside the box (as they do between rebuilds).
TEST(PeriodicSearch, EverySearchListsThePairsThroughTheFaces) {
  for (const std::array<bool, 3> axes :
       {std::array<bool, 3>{true, true, true}, std::array<bool, 3>{true, false, true}}) {
    const PeriodicBox box = cube(0.0, 0.1, axes);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.002, 0.102), r(0.002, 0.006);
    Particles p;
    for (int i = 0; i < 300; ++i)
      p.add(Vec3(u(rng), u(rng), u(rng)), Vec3::Zero(), r(rng), 1000.0, 0, i);
    const double skin = 0.001;
    // The reference: every pair, every image.
    std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3> want;
    for (std::uint32_t i = 0; i < p.size(); ++i)
      for (std::uint32_t j = i + 1; j < p.size(); ++j)
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            for (int c = -1; c <= 1; ++c) {
              const Vec3 s(axes[0] ? 0.1 * a : 0.0, axes[1] ? 0.1 * b : 0.0,
                           axes[2] ? 0.1 * c : 0.0);
              if ((!axes[0] && a) || (!axes[1] && b) || (!axes[2] && c))
                continue;
              const double reach = p.radius[i] + p.radius[j] + skin;
              if ((p.position[i] - p.position[j] - s).squaredNorm() < reach * reach)
                want[{i, j}] = s;
            }
    int through = 0;
    for (const auto& [ij, s] : want)
      through += s != Vec3::Zero();
    EXPECT_GT(through, 20) << "the sample must have pairs through the faces";
    HalfList all, cells;
    build_half_list_all_pairs(p, skin, all, box);
    CellGrid grid;
    build_half_list(p, skin, grid, cells, box);
    for (const auto* l : {&all, &cells}) {
      const auto got = pairs_of(*l);
      ASSERT_EQ(got.size(), want.size());
      for (const auto& [ij, s] : want) {
        ASSERT_TRUE(got.count(ij)) << ij.first << "," << ij.second;
        EXPECT_TRUE(got.at(ij).isApprox(s, 1e-12)) << ij.first << "," << ij.second;
      }
    }
  }
}

namespace {

// Two spheres (r = 5 mm) meeting head-on along `dir` at `meet`, in a box [0, 0.1)^3 periodic
// along every axis, linear law, elastic or not; returns, per step, sphere 0's unwrapped
// position and velocity.
constexpr const char* kPair = R"(materials: [{{name: m, density: 2500}}]
contact: {{k_n: 1.0e4, e_n: {}{}}}
{}
particles: [{{position: [{:.17g}, {:.17g}, {:.17g}], velocity: [{:.17g}, {:.17g}, {:.17g}],
              radius: 0.005, material: m}},
            {{position: [{:.17g}, {:.17g}, {:.17g}], velocity: [{:.17g}, {:.17g}, {:.17g}],
              radius: 0.005, material: m}}]
neighbor_search: {{method: {}}}
integrator: velocity_verlet
time_step: {{value: 1.0e-5}}
end_time: 0.02
)";

std::vector<std::pair<Vec3, Vec3>> collide(const Vec3& meet, const Vec3& dir, bool periodic,
                                           const char* search, bool friction) {
  const Vec3 n = dir.normalized();
  // Oblique with friction (offset 4 mm across the line of approach, so the tangential spring
  // and the spins take part), head-on without.
  const Vec3 across = friction ? Vec3(0.004 * n.unitOrthogonal()) : Vec3::Zero();
  const Vec3 x0 = meet - 0.006 * n - 0.5 * across, x1 = meet + 0.006 * n + 0.5 * across;
  const Vec3 v0 = 0.5 * n, v1 = -0.3 * n;
  const Scene s = parse_scene(
      fmt::format(kPair, 0.8,
                  friction ? ", tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, "
                             "friction: 0.3}"
                           : "",
                  periodic ? "periodic: {x: [0, 0.1], y: [0, 0.1], z: [0, 0.1]}" : "", x0.x(),
                  x0.y(), x0.z(), v0.x(), v0.y(), v0.z(), x1.x(), x1.y(), x1.z(), v1.x(), v1.y(),
                  v1.z(), search),
      "pair.yaml");
  std::vector<std::pair<Vec3, Vec3>> out;
  Simulation sim = compose(s);
  std::visit(
      [&](auto& eng) {
        eng.run(s.end_time, [&](const auto& en) {
          const Particles& p = en.particles();
          const Vec3 x = p.image.empty()
                             ? p.position[0]
                             : en.forces().periodic().unwrapped(p.position[0], p.image[0]);
          out.emplace_back(x, p.velocity[0]);
          return true;
        });
      },
      sim);
  return out;
}

} // namespace

// The same collision at the box's centre (no face near) and through a face, an edge and a
// corner: the spheres' velocities agree every step to 1e-12 m/s, their unwrapped positions to
// 1e-14 m, for each search (the centre run's x_i - x_j is the periodic run's x_i - x_j - shift
// up to the rounding of positions near 0.1 rather than 0.05).
TEST(PeriodicContacts, ACollisionThroughAFaceEdgeOrCornerIsTheOneInside) {
  const Vec3 centre(0.05, 0.05, 0.05);
  const std::vector<std::pair<Vec3, Vec3>> cases = {
      {Vec3(0.0, 0.05, 0.05), Vec3(1, 0, 0)},      // through the x face
      {Vec3(0.1, 0.0, 0.05), Vec3(1, 1, 0)},       // through the z-parallel edge
      {Vec3(0.0, 0.1, 0.0), Vec3(1, -1, 1)},       // through the corner
      {Vec3(0.0998, 0.0003, 0.05), Vec3(0, 1, 0)}, // along a face, through another
  };
  for (const bool friction : {false, true})
    for (const char* search : {"all_pairs", "cell_list", "verlet_list"})
      for (const auto& [meet, dir] : cases) {
        const auto inside = collide(centre, dir, false, search, friction);
        const auto through = collide(meet, dir, true, search, friction);
        ASSERT_EQ(inside.size(), through.size());
        double dx = 0.0, dv = 0.0;
        for (std::size_t k = 0; k < inside.size(); ++k) {
          dx = std::max(dx, (through[k].first - meet - (inside[k].first - centre)).norm());
          dv = std::max(dv, (through[k].second - inside[k].second).norm());
        }
        // They did collide: the velocity turned round.
        EXPECT_LT(inside.back().second.dot(dir), 0.0);
        // Positions near 0.1 round 2x coarser than near 0.05, and a contact that begins a step
        // earlier or later by rounding changes the velocities by some 1e-12 of them: measured
        // at most 1.1e-14 m and 1.9e-12 m/s.
        EXPECT_LT(dx, 1e-13) << search << " at " << meet.transpose() << " friction " << friction;
        EXPECT_LT(dv, 1e-11) << search << " at " << meet.transpose() << " friction " << friction;
      }
}

namespace {

constexpr const char* kGas = R"(materials: [{{name: m, density: 2500}}]
contact: {{k_n: 1.0e4, e_n: {}{}}}
periodic: {{x: [0, 0.06], y: [0, 0.06], z: [0, 0.06]}}
particles: [{}]
integrator: velocity_verlet
time_step: {{value: 2.0e-6}}
end_time: {}
energy: true
)";

// per_side^3 spheres on a jittered lattice filling the box, with random velocities; the lattice
// rows at 0 stand partly below the box and start wrapped.
std::string gas_particles(int per_side, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> j(-0.001, 0.001), v(-1.0, 1.0);
  std::string out;
  const double h = 0.06 / per_side;
  for (int a = 0; a < per_side; ++a)
    for (int b = 0; b < per_side; ++b)
      for (int c = 0; c < per_side; ++c)
        out += fmt::format("{}{{position: [{:.17g}, {:.17g}, {:.17g}], velocity: [{:.17g}, "
                           "{:.17g}, {:.17g}], radius: 0.0035, material: m}}",
                           out.empty() ? "" : ", ", a * h + j(rng), b * h + j(rng), c * h + j(rng),
                           v(rng), v(rng), v(rng));
  return out;
}

struct GasRun {
  double momentum_drift = 0.0, momentum_scale = 0.0; // max |P(t) - P(0)|, sum m |v| at 0
  double energy_error = 0.0, energy = 0.0;           // max |balance error|, initial energy
  int wrapped = 0;                                   // particles that crossed a face at least once
  long through = 0;        // contacts touching through a face, summed over the steps
  double dissipated = 0.0; // J
};

GasRun run_gas(double e, const std::string& tangential, double end) {
  const Scene s =
      parse_scene(fmt::format(kGas, e, tangential, gas_particles(5, 3), end), "gas.yaml");
  GasRun g;
  Simulation sim = compose(s);
  std::visit(
      [&](auto& eng) {
        const auto momentum = [](const Particles& p) {
          Vec3 m = Vec3::Zero();
          for (std::size_t i = 0; i < p.size(); ++i)
            m += p.mass[i] * p.velocity[i];
          return m;
        };
        const Vec3 p0 = momentum(eng.particles());
        for (std::size_t i = 0; i < eng.particles().size(); ++i)
          g.momentum_scale += eng.particles().mass[i] * eng.particles().velocity[i].norm();
        g.energy = eng.energy()->initial;
        const std::vector<std::array<int, 3>> start = eng.particles().image;
        std::vector<bool> crossed(start.size(), false);
        eng.run(s.end_time, [&](const auto& en) {
          const Particles& p = en.particles();
          for (std::size_t i = 0; i < p.size(); ++i)
            crossed[i] = crossed[i] || p.image[i] != start[i];
          g.momentum_drift = std::max(g.momentum_drift, (momentum(p) - p0).norm());
          g.energy_error = std::max(g.energy_error, std::abs(en.energy()->error()));
          const HalfList& l = en.forces().search()->pairs();
          for (std::uint32_t i = 0; i + 1 < l.offsets.size(); ++i)
            for (std::uint32_t k = l.offsets[i]; k < l.offsets[i + 1]; ++k) {
              const std::uint32_t j = l.neighbors[k];
              const double reach = p.radius[i] + p.radius[j];
              if (l.shift[k] != Vec3::Zero() &&
                  (p.position[i] - p.position[j] - l.shift[k]).squaredNorm() < reach * reach)
                ++g.through;
            }
          return true;
        });
        g.wrapped = static_cast<int>(std::count(crossed.begin(), crossed.end(), true));
        g.dissipated = eng.energy()->dissipated();
      },
      sim);
  return g;
}

} // namespace

// 125 spheres at a solid fraction of 0.10, speeds up to 1.7 m/s, for 0.2 s: each crosses the
// box some 3 times. Momentum: the pair forces cancel to the last bit only pair by pair; summed
// over the steps the rounding of m v stays below 1e-15 of sum m |v| per step.
TEST(PeriodicGas, AnElasticGasKeepsItsMomentumAndEnergyThroughTheFaces) {
  const GasRun g = run_gas(1.0, "", 0.2);
  std::printf("elastic gas: momentum drift %.3g of %.3g kg m/s, energy error %.3g of %.3g J, "
              "%d of 125 wrapped, %ld contact-steps through a face\n",
              g.momentum_drift, g.momentum_scale, g.energy_error, g.energy, g.wrapped, g.through);
  EXPECT_LT(g.momentum_drift, 1e-12 * g.momentum_scale);
  // Velocity Verlet, elastic: the energy error is bounded by the contacts' (dt / t_c)^2 swing;
  // t_c = pi sqrt(m* / k) = 4.7e-4 s here, dt / t_c = 4.2e-3.
  EXPECT_LT(g.energy_error, 1e-5 * g.energy);
  EXPECT_GT(g.wrapped, 100);
  EXPECT_GT(g.through, 1000);
}

// The same gas with friction and dissipation (linear spring-dashpot, Coulomb friction): the
// tangential springs of contacts through the faces carry over rebuilds and wrapping, the
// balance closes, and momentum is still kept.
TEST(PeriodicGas, AFrictionalGasClosesItsEnergyBalanceThroughTheFaces) {
  const GasRun g =
      run_gas(0.7, ", tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.4}", 0.2);
  std::printf("frictional gas: momentum drift %.3g of %.3g kg m/s, balance error %.3g J of %.3g "
              "J dissipated, %d wrapped, %ld contact-steps through a face\n",
              g.momentum_drift, g.momentum_scale, g.energy_error, g.dissipated, g.wrapped,
              g.through);
  EXPECT_LT(g.momentum_drift, 1e-12 * g.momentum_scale);
  EXPECT_GT(g.dissipated, 0.1 * g.energy);
  // The balance with Coulomb friction is first order in dt (its stick-slip switches fall
  // within steps): measured 1.40e-4 J at dt = 2e-6 s and 3.47e-5 J at 5e-7 s, of 0.025 J.
  // A tangential spring lost at a face or a rebuild would leave its energy unaccounted.
  EXPECT_LT(g.energy_error, 1e-2 * g.dissipated);
  EXPECT_GT(g.wrapped, 50);
  EXPECT_GT(g.through, 1000);
}

// A sphere falling freely along a periodic z for 0.5 s (it crosses the 5 cm box some 24 times):
// the energy balance takes the potential at the unwrapped height, so it closes to the rounding.
TEST(PeriodicGas, AFallThroughAPeriodicAxisKeepsTheBalance) {
  const Scene s = parse_scene(R"(gravity: [0, 0, -9.81]
materials: [{name: m, density: 2500}]
contact: {k_n: 1.0e4, e_n: 0.9}
periodic: {z: [0, 0.05]}
particles: [{position: [0, 0, 0.02], radius: 0.005, material: m}]
integrator: velocity_verlet
time_step: {value: 1.0e-4}
end_time: 0.5
energy: true
)",
                              "fall.yaml");
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        e.run(s.end_time);
        const Particles& p = e.particles();
        EXPECT_GE(p.position[0].z(), 0.0);
        EXPECT_LT(p.position[0].z(), 0.05);
        EXPECT_LE(p.image[0][2], -20);
        const double z = e.forces().periodic().unwrapped(p.position[0], p.image[0]).z();
        EXPECT_NEAR(z, 0.02 - 0.5 * 9.81 * 0.25, 1e-9);
        std::printf("fall: balance error %.3g J, kinetic energy %.3g J\n", e.energy()->error(),
                    e.kinetic_energy());
        EXPECT_LT(std::abs(e.energy()->error()), 1e-12 * e.kinetic_energy());
      },
      sim);
}

TEST(PeriodicScene, TheKeysRefuseWhatCannotWork) {
  const auto error = [](const std::string& extra, const std::string& walls = "") {
    try {
      parse_scene(fmt::format(R"(materials: [{{name: m, density: 2500}}]
contact: {{k_n: 1.0e4, e_n: 0.9}}
{}
{}
particles: [{{position: [0.02, 0.02, 0.02], radius: 0.005, material: m}},
            {{position: [0.04, 0.02, 0.02], radius: 0.005, material: m}}]
integrator: velocity_verlet
time_step: {{value: 1.0e-4}}
end_time: 0.1
)",
                              extra, walls),
                  "bad.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      error("periodic: {x: [0.1, 0]}").find("periodic.x: must be [lo, hi] with finite lo < hi"),
      std::string::npos);
  EXPECT_NE(error("periodic: {x: [0, .inf]}").find("periodic.x"), std::string::npos);
  EXPECT_NE(error("periodic: {x: 0.1}").find("periodic.x: must be [lo, hi]"), std::string::npos);
  EXPECT_NE(error("periodic: {w: [0, 1]}").find("periodic.w: unknown key"), std::string::npos);
  EXPECT_NE(error("periodic: {}").find("periodic: must name at least one"), std::string::npos);
  // 2 (2 r_max + skin) = 2 (0.01 + 0.001) = 0.022 m.
  EXPECT_NE(error("periodic: {y: [0, 0.02]}").find("periodic.y: the box is 0.02 m long"),
            std::string::npos);
  EXPECT_EQ(error("periodic: {y: [0, 0.023]}"), "no error");
  EXPECT_NE(error("periodic: {x: [0, 0.1]}",
                  "walls: [{plane: {point: [0, 0, 0], normal: [1, 0, 1], name: ramp}}]")
                .find("periodic.x: wall 'ramp' has a normal with a component"),
            std::string::npos);
  EXPECT_EQ(error("periodic: {x: [0, 0.1]}",
                  "walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1], name: floor}}]"),
            "no error");
  // A particle 1000 box lengths away: wrapping it would lose its digits.
  try {
    parse_scene(R"(materials: [{name: m, density: 2500}]
contact: {k_n: 1.0e4, e_n: 0.9}
periodic: {z: [0, 0.1]}
particles: [{position: [0, 0, 150.0], radius: 0.005, material: m}]
integrator: velocity_verlet
time_step: {value: 1.0e-4}
end_time: 0.1
)",
                "far.yaml");
    ADD_FAILURE() << "a particle 1500 box lengths away was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particles[0].position: z = 150 m is more than 1000 box "
                                         "lengths from the periodic box"),
              std::string::npos)
        << e.what();
  }
  // Overlap through a face at the start is an overlap.
  EXPECT_NE(error("periodic: {x: [0.015, 0.044]}").find("through a periodic face"),
            std::string::npos);
}

// Insertion into a region 1 cm wider than a periodic box of 3 cm on each side (more than a reach:
// candidates are wrapped into the box before they are tested), at a solid fraction of 0.04 of
// the region (0.19 of the box), then a second block in a slab at the low x face, which must see
// the first block's spheres at the high face: no two spheres overlap through a face (the start
// check would refuse the scene), and spheres do straddle the faces.
TEST(PeriodicScene, InsertionLeavesNoOverlapThroughTheFaces) {
  const Scene s = parse_scene(R"(materials: [{name: m, density: 2500}]
contact: {k_n: 1.0e4, e_n: 0.9}
periodic: {x: [0, 0.03], y: [0, 0.03], z: [0, 0.03]}
insert:
  - region: {box: {min: [-0.01, -0.01, -0.01], max: [0.04, 0.04, 0.04]}}
    solid_fraction: 0.04
    radius: {uniform: {min: 0.0015, max: 0.002}}
    material: m
    seed: 4
  - region: {box: {min: [0, 0, 0], max: [0.006, 0.03, 0.03]}}
    count: 40
    radius: 0.0012
    material: m
    seed: 5
integrator: velocity_verlet
time_step: {value: 1.0e-5}
end_time: 0.001
)",
                              "insert.yaml");
  const PeriodicBox& box = s.periodic;
  int straddling = 0;
  double worst = 1.0; // smallest distance / (r_i + r_j) over the nearest images
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    Vec3 x = s.particles[i].position;
    std::array<int, 3> image{0, 0, 0};
    box.wrap(x, image);
    for (int a = 0; a < 3; ++a)
      straddling += x[a] < s.particles[i].radius || x[a] > 0.03 - s.particles[i].radius;
    for (std::size_t j = i + 1; j < s.particles.size(); ++j) {
      const Vec3 d = x - s.particles[j].position;
      worst = std::min(worst, (d - box.image_shift(d)).norm() /
                                  (s.particles[i].radius + s.particles[j].radius));
    }
  }
  std::printf("insert: %zu spheres, %d straddle a face, closest pair at %.4f of r_i + r_j\n",
              s.particles.size(), straddling, worst);
  EXPECT_GT(s.particles.size(), 250u);
  EXPECT_GT(straddling, 50);
  EXPECT_GE(worst, 1.0);
}
