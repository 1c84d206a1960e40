#include "scene/insertion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <numeric>

namespace vdem {

double InsertionRandom::uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double InsertionRandom::normal() {
  if (spare_) {
    const double z = *spare_;
    spare_.reset();
    return z;
  }
  // 1 - u is in (0, 1]: the logarithm stays finite.
  const double r = std::sqrt(-2.0 * std::log(1.0 - uniform()));
  const double t = 2.0 * std::numbers::pi * uniform();
  spare_ = r * std::sin(t);
  return r * std::cos(t);
}

std::vector<double> SizeDistribution::number_fractions() const {
  std::vector<double> p(fractions);
  if (by_volume) // f_k of the volume is f_k / r_k^3 of the count, normalised
    for (std::size_t k = 0; k < p.size(); ++k)
      p[k] /= radii[k] * radii[k] * radii[k];
  const double sum = std::accumulate(p.begin(), p.end(), 0.0);
  for (double& x : p)
    x /= sum;
  return p;
}

namespace {

// Tries before a truncated distribution is declared too narrow to draw from (the reader refuses
// bounds that leave less than 1e-3 of the probability: 1e6 misses in a row then have a chance of
// e^-1000).
constexpr int kTruncationTries = 1000000;

template <class Draw> double truncated(Draw draw, double lo, double hi) {
  for (int k = 0; k < kTruncationTries; ++k)
    if (const double r = draw(); r >= lo && r <= hi)
      return r;
  throw InsertionError(
      fmt::format("no radius in [{}, {}] m after {} draws: the bounds leave almost none of the "
                  "distribution",
                  lo, hi, kTruncationTries));
}

} // namespace

double draw_radius(const SizeDistribution& d, InsertionRandom& random) {
  using Kind = SizeDistribution::Kind;
  switch (d.kind) {
  case Kind::Constant:
    return d.radius;
  case Kind::Uniform:
    return d.min + (d.max - d.min) * random.uniform();
  case Kind::Normal:
    return truncated([&] { return d.mean + d.std * random.normal(); }, d.min, d.max);
  case Kind::LogNormal:
    return truncated([&] { return d.median * std::exp(d.sigma * random.normal()); }, d.min, d.max);
  case Kind::List: {
    // The weights by number, summed and scanned without a vector: a draw allocates nothing.
    const auto weight = [&](std::size_t k) {
      const double r = d.radii[k];
      return d.by_volume ? d.fractions[k] / (r * r * r) : d.fractions[k];
    };
    double sum = 0.0;
    for (std::size_t k = 0; k < d.radii.size(); ++k)
      sum += weight(k);
    double u = random.uniform() * sum;
    std::size_t last = 0; // the last radius of nonzero weight: rounding never lands on a zero
    for (std::size_t k = 0; k < d.radii.size(); ++k) {
      if (weight(k) > 0.0)
        last = k;
      if (u < weight(k))
        return d.radii[k];
      u -= weight(k);
    }
    return d.radii[last];
  }
  }
  return d.radius;
}

double InsertRegion::volume() const {
  if (kind == Kind::Box)
    return (max - min).prod();
  return std::numbers::pi * radius * radius * length;
}

namespace {

// A uniform position in the region where a sphere of radius r lies whole inside it.
Vec3 draw_position(const InsertRegion& g, double r, InsertionRandom& random) {
  if (g.kind == InsertRegion::Kind::Box) {
    Vec3 x;
    for (int a = 0; a < 3; ++a)
      x[a] = g.min[a] + r + (g.max[a] - g.min[a] - 2.0 * r) * random.uniform();
    return x;
  }
  // Uniform in the disc of radius R - r: the radius as R sqrt(u), the angle uniform; along the
  // axis in [r, length - r].
  const Vec3 e1 = g.axis.unitOrthogonal(), e2 = g.axis.cross(e1);
  const double rho = (g.radius - r) * std::sqrt(random.uniform());
  const double phi = 2.0 * std::numbers::pi * random.uniform();
  const double h = r + (g.length - 2.0 * r) * random.uniform();
  return g.base + h * g.axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
}

// The region's bounding box.
void bounds(const InsertRegion& g, Vec3& lo, Vec3& hi) {
  if (g.kind == InsertRegion::Kind::Box) {
    lo = g.min;
    hi = g.max;
    return;
  }
  // A disc of radius R with normal a spans R sqrt(1 - a_i^2) along axis i.
  const Vec3 ext = g.radius * (Vec3::Ones() - g.axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  const Vec3 top = g.base + g.length * g.axis;
  lo = g.base.cwiseMin(top) - ext;
  hi = g.base.cwiseMax(top) + ext;
}

// A uniform grid of cells over a box, each listing the spheres whose centre lies in it (linked
// lists through `next`): with cells at least twice the largest radius, a new sphere can only
// touch spheres in its own cell and the 26 around it.
class Grid {
public:
  Grid(const Vec3& lo, const Vec3& hi, double cell, std::size_t expected) : lo_(lo) {
    // At most some 4 cells a sphere (and 2^24 in all), so a grid of tiny cells in a large box
    // does not take the memory: larger cells only list more spheres each.
    // Each axis has at least one cell, so a thin slab can need more than the volume says:
    // the cells are enlarged until their count fits.
    const double budget = std::min(4.0 * static_cast<double>(expected) + 64.0, 16777216.0);
    cell_ = std::max(cell, std::cbrt((hi - lo).prod() / budget));
    while (true) {
      double count = 1.0;
      for (int a = 0; a < 3; ++a)
        count *= std::max(1.0, std::ceil((hi[a] - lo[a]) / cell_));
      if (count <= budget)
        break;
      cell_ *= 1.25;
    }
    for (int a = 0; a < 3; ++a)
      n_[a] = std::max<long>(1, static_cast<long>(std::ceil((hi[a] - lo[a]) / cell_)));
    head_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]), -1);
  }
  void add(const Vec3& x, double r) {
    const long c = index(cell_of(x));
    x_.push_back(x);
    r_.push_back(r);
    next_.push_back(head_[static_cast<std::size_t>(c)]);
    head_[static_cast<std::size_t>(c)] = static_cast<long>(x_.size()) - 1;
  }
  bool overlaps(const Vec3& x, double r) const {
    const std::array<long, 3> c = cell_of(x);
    for (long i = std::max(0L, c[0] - 1); i <= std::min(n_[0] - 1, c[0] + 1); ++i)
      for (long j = std::max(0L, c[1] - 1); j <= std::min(n_[1] - 1, c[1] + 1); ++j)
        for (long k = std::max(0L, c[2] - 1); k <= std::min(n_[2] - 1, c[2] + 1); ++k)
          for (long q = head_[static_cast<std::size_t>(index({i, j, k}))]; q >= 0;
               q = next_[static_cast<std::size_t>(q)]) {
            const auto u = static_cast<std::size_t>(q);
            const double d = r + r_[u];
            if ((x - x_[u]).squaredNorm() < d * d)
              return true;
          }
    return false;
  }

private:
  std::array<long, 3> cell_of(const Vec3& x) const {
    std::array<long, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<long>(std::floor((x[a] - lo_[a]) / cell_)), 0L, n_[a] - 1);
    return c;
  }
  long index(const std::array<long, 3>& c) const { return (c[0] * n_[1] + c[1]) * n_[2] + c[2]; }

  Vec3 lo_;
  double cell_ = 1.0;
  std::array<long, 3> n_{};
  std::vector<long> head_, next_;
  std::vector<Vec3> x_;
  std::vector<double> r_;
};

} // namespace

std::vector<ParticleSpec> insert_particles(const InsertSpec& spec,
                                           const std::vector<ParticleSpec>& existing,
                                           const std::vector<PlaneWall>& walls,
                                           const PeriodicBox& box,
                                           const std::vector<CylinderWall>& cylinders,
                                           const std::vector<TriangleMesh>& meshes) {
  const TriangleWalls triangles(meshes);
  const InsertRegion& g = spec.region;
  InsertionRandom random(spec.seed);
  // The radii first, so that the count of a solid fraction does not depend on placement.
  std::vector<double> radii;
  if (spec.count) {
    radii.reserve(static_cast<std::size_t>(*spec.count));
    for (long k = 0; k < *spec.count; ++k)
      radii.push_back(draw_radius(spec.size, random));
  } else {
    const double target = *spec.solid_fraction * g.volume();
    double volume = 0.0;
    while (volume < target) {
      if (radii.size() >= static_cast<std::size_t>(spec.max_count))
        throw InsertionError(
            fmt::format("a solid fraction of {} takes more than {} particles of these sizes",
                        *spec.solid_fraction, spec.max_count));
      const double r = draw_radius(spec.size, random);
      radii.push_back(r);
      volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
  }
  // Largest first: a large sphere finds room more easily while the region is empty.
  std::stable_sort(radii.begin(), radii.end(), std::greater<>());
  if (!radii.empty()) {
    const double largest = radii.front();
    const bool fits = g.kind == InsertRegion::Kind::Box
                          ? ((g.max - g.min).array() > 2.0 * largest).all()
                          : g.radius > largest && g.length > 2.0 * largest;
    if (!fits)
      throw InsertionError(
          fmt::format("the region is too small for the largest radius drawn, {:.6g} m", largest));
  }

  Vec3 lo, hi;
  bounds(spec.region, lo, hi);
  // Periodic axes: positions are tested and kept inside the box, whatever the region spans.
  for (int a = 0; a < 3; ++a)
    if (box.periodic[static_cast<std::size_t>(a)]) {
      lo[a] = std::min(lo[a], box.lo[a]);
      hi[a] = std::max(hi[a], box.hi[a]);
    }
  const auto inside = [&](Vec3 x) {
    std::array<int, 3> image{0, 0, 0};
    box.wrap(x, image);
    return x;
  };
  const double r_new = radii.empty() ? 0.0 : radii.front();
  // Listed particles that could touch the region: those no larger than the largest new one in
  // the grid of the new ones (cells of 2 r_new), larger ones in a grid of their own (cells of
  // twice the largest of them), so that one large obstacle does not make every cell large.
  std::vector<const ParticleSpec*> small, large;
  double r_large = 0.0;
  for (const ParticleSpec& p : existing) {
    const Vec3 x = inside(p.position);
    const Vec3 pad = Vec3::Constant(p.radius + r_new);
    if ((x.array() >= (lo - pad).array()).all() && (x.array() <= (hi + pad).array()).all()) {
      if (p.radius <= r_new) {
        small.push_back(&p);
      } else {
        large.push_back(&p);
        r_large = std::max(r_large, p.radius);
      }
    }
  }
  Grid grid(lo - Vec3::Constant(r_new), hi + Vec3::Constant(r_new), 2.0 * r_new,
            radii.size() + small.size());
  for (const ParticleSpec* p : small)
    grid.add(inside(p->position), p->radius);
  Grid obstacles(lo - Vec3::Constant(r_large), hi + Vec3::Constant(r_large), 2.0 * r_large,
                 large.size());
  for (const ParticleSpec* p : large)
    obstacles.add(inside(p->position), p->radius);

  // x and, along each periodic axis whose face it is within reach of, its image across it.
  const double reach = r_new + std::max(r_new, r_large);
  const auto overlaps_any = [&](const Vec3& x, double r) {
    const auto one = [&](const Vec3& y) {
      return grid.overlaps(y, r) || (!large.empty() && obstacles.overlaps(y, r));
    };
    if (!box.any())
      return one(x);
    std::array<std::array<double, 2>, 3> shifts{}; // per axis: 0 and one shift, or 0 twice
    for (int a = 0; a < 3; ++a) {
      const auto sa = static_cast<std::size_t>(a);
      shifts[sa] = {0.0, 0.0};
      if (!box.periodic[sa])
        continue;
      if (x[a] - box.lo[a] < reach)
        shifts[sa][1] = box.length(a);
      else if (box.hi[a] - x[a] < reach)
        shifts[sa][1] = -box.length(a);
    }
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k) {
          if ((i && shifts[0][1] == 0.0) || (j && shifts[1][1] == 0.0) ||
              (k && shifts[2][1] == 0.0))
            continue;
          if (one(x + Vec3(shifts[0][static_cast<std::size_t>(i)],
                           shifts[1][static_cast<std::size_t>(j)],
                           shifts[2][static_cast<std::size_t>(k)])))
            return true;
        }
    return false;
  };

  std::vector<ParticleSpec> out;
  out.reserve(radii.size());
  for (std::size_t n = 0; n < radii.size(); ++n) {
    const double r = radii[n];
    bool placed = false;
    for (long attempt = 0; attempt < spec.attempts && !placed; ++attempt) {
      const Vec3 x = inside(draw_position(spec.region, r, random));
      const bool clear =
          std::all_of(walls.begin(), walls.end(),
                      [&](const PlaneWall& w) { return w.distance(x) >= r; }) &&
          std::all_of(cylinders.begin(), cylinders.end(),
                      [&](const CylinderWall& c) { return c.signed_distance(x) >= r; }) &&
          triangles.distance(x) >= r;
      if (!clear || overlaps_any(x, r))
        continue;
      grid.add(x, r);
      ParticleSpec p;
      p.position = x;
      p.velocity = spec.velocity;
      p.radius = r;
      p.material = spec.material;
      p.fixed = spec.fixed;
      out.push_back(p);
      placed = true;
    }
    if (!placed) {
      double volume = 0.0;
      for (const ParticleSpec& p : out)
        volume += 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
      throw InsertionError(fmt::format(
          "placed {} of {} particles (a solid fraction of {:.3g}), then found no free place for "
          "one of radius {:.6g} m in {} tries: the region is too full for random placement "
          "(equal spheres jam near a solid fraction of 0.38), or walls cut it",
          out.size(), radii.size(), volume / spec.region.volume(), r, spec.attempts));
    }
  }
  return out;
}

} // namespace vdem
