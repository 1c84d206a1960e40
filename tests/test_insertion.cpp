// Insertion (scene/insertion.hpp, a scene's `insert:` blocks): the random stream is the
// standard's mt19937_64; each size distribution's draws against its distribution function
// (Kolmogorov-Smirnov) and moments; placed particles lie whole in their region, on the inner
// side of every wall, overlapping nothing; a solid fraction stops where it says; a seed gives the
// same scene; a region too full or too small is an input error naming the block.
#include "io/scene_yaml.hpp"
#include "scene/insertion.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

using namespace vdem;

namespace {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

// The Kolmogorov-Smirnov distance of a sample from the distribution function F.
double ks_distance(std::vector<double> x, const std::function<double(double)>& F) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = F(x[i]);
    d = std::max({d, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

// A correct sampler exceeds this distance with probability 0.1 % (the KS limit 1.95 / sqrt(n));
// the seed is fixed, so the test is repeatable either way.
double ks_limit(std::size_t n) {
  return 1.95 / std::sqrt(static_cast<double>(n));
}

std::vector<double> draws(const SizeDistribution& d, std::size_t n, std::uint64_t seed = 7) {
  InsertionRandom random(seed);
  std::vector<double> r(n);
  for (double& x : r)
    x = draw_radius(d, random);
  return r;
}

double mean_of(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x)
    s += v;
  return s / static_cast<double>(x.size());
}

double volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

} // namespace

TEST(InsertionRandom, IsTheStandardsMersenneTwister) {
  // The C++ standard fixes mt19937_64's 10000th output from the default seed 5489
  // ([rand.predef]): 9981545732273789042. uniform() keeps its top 53 bits.
  InsertionRandom random(5489);
  double u = 0.0;
  for (int k = 0; k < 10000; ++k)
    u = random.uniform();
  EXPECT_EQ(u, static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(InsertionRandom, NormalDrawsFollowTheStandardNormal) {
  InsertionRandom random(11);
  std::vector<double> z(50000);
  for (double& v : z)
    v = random.normal();
  const double d = ks_distance(z, normal_cdf);
  std::printf("standard normal: KS distance %.4f (limit %.4f), mean %.4f\n", d, ks_limit(z.size()),
              mean_of(z));
  EXPECT_LT(d, ks_limit(z.size()));
  EXPECT_LT(std::abs(mean_of(z)), 5.0 / std::sqrt(50000.0)); // 5 standard errors
}

TEST(SizeDistribution, EachDrawsFromItsDistributionFunction) {
  const std::size_t n = 20000;
  SizeDistribution u;
  u.kind = SizeDistribution::Kind::Uniform;
  u.min = 1e-3;
  u.max = 2e-3;
  SizeDistribution g;
  g.kind = SizeDistribution::Kind::Normal;
  g.mean = 2e-3;
  g.std = 3e-4;
  g.min = 1.4e-3; // mean - 2 std
  g.max = 2.9e-3; // mean + 3 std: an asymmetric truncation
  SizeDistribution l;
  l.kind = SizeDistribution::Kind::LogNormal;
  l.median = 1e-3;
  l.sigma = 0.4;
  l.min = l.median * std::exp(-6.0 * l.sigma);
  l.max = l.median * std::exp(6.0 * l.sigma);
  const double za = (g.min - g.mean) / g.std, zb = (g.max - g.mean) / g.std;
  const double mass = normal_cdf(zb) - normal_cdf(za);
  struct Case {
    const char* name;
    const SizeDistribution& d;
    std::function<double(double)> cdf;
    double mean; // the distribution's mean radius
  };
  // The truncated normal's mean: mu + sigma (phi(a) - phi(b)) / (Phi(b) - Phi(a)).
  const auto phi = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); };
  const std::vector<Case> cases = {
      {"uniform", u, [&](double r) { return (r - u.min) / (u.max - u.min); }, 1.5e-3},
      {"normal", g,
       [&](double r) { return (normal_cdf((r - g.mean) / g.std) - normal_cdf(za)) / mass; },
       g.mean + g.std * (phi(za) - phi(zb)) / mass},
      {"log_normal", l, [&](double r) { return normal_cdf(std::log(r / l.median) / l.sigma); },
       l.median * std::exp(0.5 * l.sigma * l.sigma)}};
  for (const Case& c : cases) {
    const std::vector<double> r = draws(c.d, n);
    const double d = ks_distance(r, c.cdf);
    double var = 0.0;
    for (double x : r)
      var += (x - c.mean) * (x - c.mean);
    const double se = std::sqrt(var / static_cast<double>(n)) / std::sqrt(static_cast<double>(n));
    std::printf("%s: KS distance %.4f (limit %.4f); mean %.6g m, expected %.6g m (%.2f standard "
                "errors)\n",
                c.name, d, ks_limit(n), mean_of(r), c.mean, (mean_of(r) - c.mean) / se);
    EXPECT_LT(d, ks_limit(n)) << c.name;
    EXPECT_LT(std::abs(mean_of(r) - c.mean), 5.0 * se) << c.name;
    EXPECT_GE(*std::min_element(r.begin(), r.end()),
              c.d.kind == SizeDistribution::Kind::Uniform ? u.min : c.d.min);
    EXPECT_LE(*std::max_element(r.begin(), r.end()), c.d.max);
  }
}

TEST(SizeDistribution, AListDrawsItsFractionsByNumberOrByVolume) {
  const std::size_t n = 30000;
  SizeDistribution d;
  d.kind = SizeDistribution::Kind::List;
  d.radii = {1e-3, 2e-3, 3e-3};
  d.fractions = {0.2, 0.5, 0.3};
  for (const bool by_volume : {false, true}) {
    d.by_volume = by_volume;
    const std::vector<double> p = d.number_fractions();
    const std::vector<double> r = draws(d, n);
    std::vector<double> count(3, 0.0), vol(3, 0.0);
    for (double x : r)
      for (std::size_t k = 0; k < 3; ++k)
        if (x == d.radii[k]) {
          count[k] += 1.0;
          vol[k] += volume(x);
        }
    EXPECT_EQ(count[0] + count[1] + count[2], static_cast<double>(n)); // only the listed radii
    const double total_volume = vol[0] + vol[1] + vol[2];
    for (std::size_t k = 0; k < 3; ++k) {
      // Each count is binomial (n, p_k): within 5 standard deviations.
      const double sd = std::sqrt(static_cast<double>(n) * p[k] * (1.0 - p[k]));
      std::printf("%s: radius %g m drawn %g times (expected %.1f, sd %.1f), volume share %.4f\n",
                  by_volume ? "by volume" : "by number", d.radii[k], count[k],
                  static_cast<double>(n) * p[k], sd, vol[k] / total_volume);
      EXPECT_LT(std::abs(count[k] - static_cast<double>(n) * p[k]), 5.0 * sd);
    }
    if (!by_volume)
      EXPECT_EQ(p, d.fractions);
    else // the fraction of the volume is what was asked for, to the sampling noise
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_NEAR(vol[k] / total_volume, d.fractions[k], 0.02);
  }
}

namespace {

const std::string kBase = R"(gravity: [0, 0, -9.81]
materials: [{name: glass, density: 2500}, {name: steel, density: 7800}]
contact: {k_n: 1.0e5, e_n: 0.8}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 1.0e-3
)";

Scene scene_with(const std::string& rest, const std::string& name = "insert.yaml") {
  return parse_scene(kBase + rest, name);
}

// No two particles overlap (every pair: O(N^2), for the test's few thousand).
double worst_pair_overlap(const std::vector<ParticleSpec>& p) {
  double worst = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      worst = std::max(worst, p[i].radius + p[j].radius - (p[i].position - p[j].position).norm());
  return worst;
}

} // namespace

TEST(Insert, ABoxBlockPlacesItsCountWholeInsideClearOfWallsAndOfTheListedParticles) {
  // A box cut by a tilted wall, one listed steel sphere in the middle, 3000 glass spheres of
  // 1-2 mm: every one inside the box, on the inner side of the wall, overlapping nothing.
  const Scene s = scene_with(R"(walls:
  - box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}
  - plane: {point: [0.0, 0.0, 0.07], normal: [-1, 0, -2], name: tilted}
particles:
  - {position: [0.05, 0.05, 0.03], radius: 0.01, material: steel}
insert:
  - region: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}
    count: 3000
    radius: {uniform: {min: 0.001, max: 0.002}}
    material: glass
    velocity: [0.1, 0, 0]
    seed: 42
)");
  ASSERT_EQ(s.particles.size(), 3001u);
  EXPECT_EQ(s.particles[0].material, 1); // the listed one first
  const PlaneWall& tilted = s.walls.back();
  double volume_placed = 0.0;
  for (std::size_t i = 1; i < s.particles.size(); ++i) {
    const ParticleSpec& p = s.particles[i];
    ASSERT_EQ(p.material, 0);
    ASSERT_EQ(p.velocity, Vec3(0.1, 0, 0));
    ASSERT_TRUE(p.radius >= 0.001 && p.radius <= 0.002) << p.radius;
    for (int a = 0; a < 3; ++a)
      ASSERT_TRUE(p.position[a] >= p.radius && p.position[a] <= 0.1 - p.radius) << i;
    ASSERT_GE(tilted.signed_distance(p.position), p.radius) << i;
    volume_placed += volume(p.radius);
  }
  const double worst = worst_pair_overlap(s.particles);
  std::printf("3000 spheres placed, solid fraction %.3f; closest pair: gap %.3g m\n",
              volume_placed / 1e-3, -worst);
  EXPECT_LT(worst, 0.0);
  // The run starts (its own start checks pass) and steps.
  Simulation sim = compose(s);
  std::visit([](auto& e) { e.run(1e-4); }, sim);
}

TEST(Insert, ALargeListedObstacleIsAvoidedWithoutLargeCells) {
  // A 3 cm steel ball in a 10 cm box and 4000 spheres of 1 mm around it: none overlaps it (it
  // sits in a grid of its own, so the small spheres' cells stay small).
  const Scene s = scene_with(R"(walls: [{box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}]
particles: [{position: [0.05, 0.05, 0.05], radius: 0.03, material: steel}]
insert:
  - region: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}
    count: 4000
    radius: 0.001
    material: glass
)");
  ASSERT_EQ(s.particles.size(), 4001u);
  double closest = 1.0;
  for (std::size_t i = 1; i < s.particles.size(); ++i)
    closest = std::min(closest, (s.particles[i].position - s.particles[0].position).norm() - 0.031);
  std::printf("closest to the obstacle: gap %.3g m\n", closest);
  EXPECT_GE(closest, 0.0);
}

TEST(Insert, ARegionIsCheckedAgainstTheRadiiDrawnNotTheBounds) {
  // A log-normal's default upper bound here is 1 mm e^(6 x 0.5) = 20 mm, more than the 15 mm
  // half-width of the box; no draw of 200 comes near it, so the block fills.
  const Scene s = scene_with(R"(insert:
  - region: {box: {min: [0, 0, 0], max: [0.03, 0.03, 0.03]}}
    count: 200
    radius: {log_normal: {median: 0.001, sigma: 0.5}}
    material: glass
)");
  EXPECT_EQ(s.particles.size(), 200u);
}

TEST(Insert, ACylinderBlockFillsItsTiltedCylinderUniformly) {
  const Vec3 axis = Vec3(1, 1, 2).normalized(), base(0.1, -0.2, 0.3);
  const double radius = 0.05, length = 0.2, r = 0.002;
  const Scene s = scene_with(fmt::format(R"(insert:
  - region: {{cylinder: {{base: [{}, {}, {}], axis: [1, 1, 2], radius: {}, length: {}}}}}
    count: 800
    radius: {}
    material: glass
    seed: 3
)",
                                         base.x(), base.y(), base.z(), radius, length, r));
  ASSERT_EQ(s.particles.size(), 800u);
  std::vector<double> rho2, h;
  for (const ParticleSpec& p : s.particles) {
    const Vec3 d = p.position - base;
    const double along = d.dot(axis);
    const double radial = (d - along * axis).norm();
    ASSERT_TRUE(along >= r - 1e-15 && along <= length - r + 1e-15) << along;
    ASSERT_LE(radial, radius - r + 1e-15);
    rho2.push_back(radial * radial / ((radius - r) * (radius - r)));
    h.push_back((along - r) / (length - 2 * r));
  }
  EXPECT_LT(worst_pair_overlap(s.particles), 0.0);
  // Uniform in the cylinder: the squared radial distance and the height are uniform in [0, 1].
  // At a solid fraction of 1.7 % the rejected overlaps barely bias that.
  const auto uniform01 = [](double x) { return x; };
  const double d_rho = ks_distance(rho2, uniform01), d_h = ks_distance(h, uniform01);
  std::printf("cylinder: KS distance of rho^2 %.4f, of the height %.4f (limit %.4f)\n", d_rho, d_h,
              ks_limit(800));
  EXPECT_LT(d_rho, ks_limit(800));
  EXPECT_LT(d_h, ks_limit(800));
}

TEST(Insert, ASolidFractionStopsAtTheFirstDrawThatReachesIt) {
  const Scene s = scene_with(R"(insert:
  - region: {box: {min: [0, 0, 0], max: [0.05, 0.05, 0.05]}}
    solid_fraction: 0.25
    radius: {log_normal: {median: 0.0015, sigma: 0.25}}
    material: glass
    seed: 5
)");
  double total = 0.0, largest = 0.0;
  for (const ParticleSpec& p : s.particles) {
    total += volume(p.radius);
    largest = std::max(largest, p.radius);
  }
  const double target = 0.25 * 1.25e-4;
  std::printf("solid fraction 0.25: %zu particles, fraction %.5f\n", s.particles.size(),
              total / 1.25e-4);
  EXPECT_GE(total, target);
  EXPECT_LT(total - volume(largest), target);
  EXPECT_LT(worst_pair_overlap(s.particles), 0.0);
  // The stream replayed: the draws are exactly those up to the first whose volume reaches the
  // target, in draw order (placement sorts them, so compare as sorted lists).
  SizeDistribution d;
  d.kind = SizeDistribution::Kind::LogNormal;
  d.median = 0.0015;
  d.sigma = 0.25;
  d.min = d.median * std::exp(-6.0 * d.sigma);
  d.max = d.median * std::exp(6.0 * d.sigma);
  InsertionRandom random(5);
  std::vector<double> drawn;
  double v = 0.0;
  while (v < target) {
    drawn.push_back(draw_radius(d, random));
    v += volume(drawn.back());
  }
  EXPECT_LT(v - volume(drawn.back()), target); // the last draw is the one that crossed it
  std::vector<double> placed;
  for (const ParticleSpec& p : s.particles)
    placed.push_back(p.radius);
  std::sort(drawn.begin(), drawn.end());
  std::sort(placed.begin(), placed.end());
  EXPECT_EQ(placed, drawn);
}

TEST(Insert, TheSameSeedGivesTheSameSceneAndAnotherSeedAnother) {
  const auto block = [](int seed) {
    return fmt::format(R"(insert:
  - region: {{box: {{min: [0, 0, 0], max: [0.05, 0.05, 0.05]}}}}
    count: 500
    radius: {{normal: {{mean: 0.0015, std: 0.0002}}}}
    material: glass
    seed: {}
)",
                       seed);
  };
  const Scene a = scene_with(block(1)), b = scene_with(block(1)), c = scene_with(block(2));
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    ASSERT_EQ(a.particles[i].position, b.particles[i].position);
    ASSERT_EQ(a.particles[i].radius, b.particles[i].radius);
  }
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  EXPECT_NE(a.particles[0].position, c.particles[0].position);
  EXPECT_NE(a.fingerprint, c.fingerprint);
}

TEST(Insert, BadBlocksAreInputErrorsNamingTheKey) {
  const auto error = [](const std::string& rest) -> std::string {
    try {
      scene_with(rest, "bad.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string region = "  - region: {box: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {region + "    count: 100000\n    radius: 0.001\n    material: glass\n",
       "insert[0]: placed "},
      {region + "    count: 1\n    radius: 0.006\n    material: glass\n",
       "insert[0]: the region is too small for the largest radius drawn, 0.006 m"},
      {region + "    count: 10\n    solid_fraction: 0.1\n    radius: 0.001\n    material: glass\n",
       "insert[0]: must hold exactly one of count or solid_fraction"},
      {region + "    solid_fraction: 0.8\n    radius: 0.001\n    material: glass\n",
       "insert[0].solid_fraction: must be in (0, 0.74), got 0.8"},
      {region + "    count: 0\n    radius: 0.001\n    material: glass\n",
       "insert[0].count: must be from 1 to 100000000, got 0"},
      {region + "    count: 5\n    radius: 0.001\n    material: sand\n",
       "insert[0].material: unknown material 'sand'"},
      {region +
           "    count: 5\n    radius: {uniform: {min: 0.002, max: 0.001}}\n    material: glass\n",
       "insert[0].radius.uniform.max: must exceed min (0.002 m)"},
      {region +
           "    count: 5\n    radius: {normal: {mean: 0.001, std: 0.001}}\n    material: glass\n",
       "insert[0].radius.normal.min: the default -0.002 is not > 0: give min > 0"},
      {region + "    count: 5\n    radius: {list: {radii: [0.001, 0.002], fractions: [0.5, 0.4]}}\n"
                "    material: glass\n",
       "insert[0].radius.list.fractions: must sum to 1, got 0.9"},
      {region + "    count: 5\n    radius: {normal: {mean: 0.001, std: 0.0001, min: 0.0015, "
                "max: 0.002}}\n    material: glass\n",
       "insert[0].radius.normal: [min, max] = [0.0015, 0.002] m holds less than 0.001 of the "
       "distribution"},
      {region + "    count: 5\n    radius: {log_normal: {median: 0.001, sigma: 4}}\n"
                "    material: glass\n",
       "insert[0].radius.log_normal.sigma: 4 spreads the radii over more than 1e15: at most 3"},
      {region + "    count: 5\n    radius: {gamma: {k: 2}}\n    material: glass\n",
       "insert[0].radius.gamma: unknown key"},
      {"  - region: {sphere: {centre: [0, 0, 0]}}\n    count: 5\n    radius: 0.001\n"
       "    material: glass\n",
       "insert[0].region.sphere: unknown key"},
      {region + "    count: 5\n    radius: 0.001\n    material: glass\n    seed: -1\n",
       "insert[0].seed: must be >= 0, got -1"},
  };
  for (const auto& [rest, expected] : cases) {
    const std::string msg = error("insert:\n" + rest);
    EXPECT_NE(msg.find(expected), std::string::npos) << expected << "\n  got: " << msg;
    EXPECT_EQ(msg.rfind("bad.yaml", 0), 0u) << msg;
  }
}

TEST(Insert, ALoaderLimitBoundsTheParticlesOfEveryBlockTogether) {
  // A fuzzer's short input must not ask for minutes of work: SceneLimits bounds the inserted
  // particles in all, the blocks before counted against the next.
  const std::string block = R"(  - region: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}
    count: 60
    radius: 0.001
    material: glass
)";
  const SceneLimits limits{100};
  EXPECT_EQ(parse_scene(kBase + "insert:\n" + block, "one.yaml", limits).particles.size(), 60u);
  try {
    parse_scene(kBase + "insert:\n" + block + block, "two.yaml", limits);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "insert[1].count: must be from 1 to 40, got 60 (100 in all, 60 inserted before)"),
              std::string::npos)
        << e.what();
  }
  // A solid fraction that would take more than the limit stops, named.
  try {
    parse_scene(kBase + R"(insert:
  - region: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}
    solid_fraction: 0.1
    radius: 0.001
    material: glass
)",
                "fraction.yaml", limits);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("insert[0]: a solid fraction of 0.1 takes more than 100 "
                                         "particles of these sizes"),
              std::string::npos)
        << e.what();
  }
}
