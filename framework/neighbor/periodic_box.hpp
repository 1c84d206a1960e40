#pragma once
// Periodic boundaries: along each periodic axis the domain is the interval [lo, hi), and a
// particle leaving it at one face comes back at the other. A pair interacts through its nearest
// image (the minimum-image convention), which is unique when the box is longer than twice the
// longest pair reach along that axis (checked when the scene is read).
//
// The neighbour lists store, with each candidate pair, the image shift found when the list was
// built; the contact loops subtract it from x_i - x_j and so never round or branch per pair.
// The shifts stay valid as long as no position is wrapped, so positions are wrapped back into
// the box only when the list is rebuilt anyway (as LAMMPS remaps atoms at reneighbouring); in
// between a particle can stand up to half a skin outside its box.
#include "base/particles.hpp"

#include <array>
#include <cmath>

namespace vdem {

struct PeriodicBox {
  std::array<bool, 3> periodic{false, false, false};
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); // m, along the periodic axes only

  bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
  double length(int axis) const { return hi[axis] - lo[axis]; }

  // The shift s such that d - s is the nearest image of d = x_i - x_j: a whole number of box
  // lengths along each periodic axis, zero along the others.
  Vec3 image_shift(const Vec3& d) const {
    Vec3 s = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) {
        const double l = length(a);
        s[a] = l * std::nearbyint(d[a] / l);
      }
    return s;
  }

  // Brings x back into [lo, hi) along the periodic axes and counts the box lengths it was moved
  // by in image (x + image * L is the unwrapped position). True when x changed.
  bool wrap(Vec3& x, std::array<int, 3>& image) const {
    bool moved = false;
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a] || (x[a] >= lo[a] && x[a] < hi[a]))
        continue;
      const double l = length(a);
      double k = std::floor((x[a] - lo[a]) / l);
      // A non-finite or runaway position is left for the engine's health checks to report.
      if (!(std::abs(k) < 1e6))
        continue;
      double y = x[a] - k * l;
      // Rounding can leave y a hair outside [lo, hi): y == hi, or just below lo.
      if (y >= hi[a]) {
        y -= l;
        k += 1.0;
      }
      if (y < lo[a]) {
        y += l;
        k -= 1.0;
        if (y >= hi[a]) // x was below lo by less than hi's rounding
          y = std::nextafter(hi[a], lo[a]);
      }
      x[a] = y;
      image[static_cast<std::size_t>(a)] += static_cast<int>(k);
      moved = true;
    }
    return moved;
  }

  // Every particle of p back into the box, its image counts (sized here) kept; true when any
  // position changed.
  bool wrap_all(Particles& p) const {
    if (p.image.size() != p.size())
      p.image.assign(p.size(), {0, 0, 0});
    bool moved = false;
    for (std::size_t i = 0; i < p.size(); ++i)
      moved = wrap(p.position[i], p.image[i]) || moved;
    return moved;
  }

  // The position x would have had without wrapping.
  Vec3 unwrapped(const Vec3& x, const std::array<int, 3>& image) const {
    Vec3 u = x;
    for (int a = 0; a < 3; ++a)
      if (periodic[a])
        u[a] += image[static_cast<std::size_t>(a)] * length(a);
    return u;
  }
};

} // namespace vdem
