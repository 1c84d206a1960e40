#include "walls/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vdem {

// The corners in facet order, three per facet, into shared vertices: equal coordinates (to the
// bit) are one vertex.
void weld_corners(const std::vector<Vec3>& corners, TriangleMesh& mesh) {
  std::vector<std::uint32_t> order(corners.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = corners[a], &q = corners[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> vertex_of(corners.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || corners[order[k]] != corners[order[k - 1]])
      mesh.vertices.push_back(corners[order[k]]);
    vertex_of[order[k]] = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  }
  for (std::size_t f = 0; f < corners.size() / 3; ++f)
    mesh.faces.push_back({vertex_of[3 * f], vertex_of[3 * f + 1], vertex_of[3 * f + 2]});
}

TriangleWalls::TriangleWalls(const std::vector<TriangleMesh>& meshes) {
  double longest = 0.0; // edge, squared
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const TriangleMesh& mesh = meshes[m];
    const auto first = static_cast<std::uint32_t>(tris_.size());
    mesh_first_.push_back(first);
    double radius = 0.0;
    for (const Vec3& v : mesh.vertices)
      radius = std::max(radius, (v - mesh.motion.center).norm());
    mesh_radius_.push_back(radius);
    // The faces around each vertex, then each face's ring: the faces around its corners.
    std::vector<std::vector<std::uint32_t>> around(mesh.vertices.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      const auto& v = mesh.faces[f];
      const Vec3 &a = mesh.vertices[v[0]], &b = mesh.vertices[v[1]], &c = mesh.vertices[v[2]];
      const Vec3 cross = (b - a).cross(c - a);
      const Vec3 n = cross.normalized();
      const double area2 = cross.norm(); // twice the area
      const std::array<double, 3> length2{(b - a).squaredNorm(), (c - b).squaredNorm(),
                                          (a - c).squaredNorm()};
      tris_.push_back({a,
                       b,
                       c,
                       n,
                       n.dot(a),
                       static_cast<std::uint32_t>(m),
                       std::sin(mesh.flat_angle),
                       {area2 / std::sqrt(length2[1]), area2 / std::sqrt(length2[2]),
                        area2 / std::sqrt(length2[0])},
                       length2});
      longest = std::max({longest, length2[0], length2[1], length2[2]});
      for (int k = 0; k < 3; ++k) {
        around[v[k]].push_back(first + static_cast<std::uint32_t>(f));
        max_abs_ = std::max(max_abs_, mesh.vertices[v[k]].cwiseAbs().maxCoeff());
      }
    }
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      ring_offset_.push_back(static_cast<std::uint32_t>(ring_.size()));
      std::vector<std::uint32_t> ring;
      for (std::uint32_t v : mesh.faces[f])
        ring.insert(ring.end(), around[v].begin(), around[v].end());
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      for (std::uint32_t s : ring)
        if (s != first + f)
          ring_.push_back(s);
    }
  }
  ring_offset_.push_back(static_cast<std::uint32_t>(ring_.size()));
  longest_edge_ = std::sqrt(longest);
  snap_ = kSnap * std::max(max_abs_, longest_edge_);
}

void TriangleWalls::move_to(const std::vector<WallMotion>& motions, double t) {
  if (start_.empty())
    start_ = tris_;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const WallMotion& w = motions[m];
    if (!w.moves())
      continue;
    const std::size_t end = m + 1 < mesh_first_.size() ? mesh_first_[m + 1] : tris_.size();
    const Vec3 d = w.displacement(t);
    if (!w.rotates()) {
      for (std::size_t k = mesh_first_[m]; k < end; ++k) {
        Tri& tr = tris_[k];
        tr.a = start_[k].a + d;
        tr.b = start_[k].b + d;
        tr.c = start_[k].c + d;
        tr.offset = tr.n.dot(tr.a);
      }
      continue;
    }
    const Eigen::Matrix3d rot = w.rotation(t);
    const Vec3 shift = w.center + d;
    for (std::size_t k = mesh_first_[m]; k < end; ++k) {
      const Tri& s0 = start_[k];
      Tri& tr = tris_[k];
      tr.a = shift + rot * (s0.a - w.center);
      tr.b = shift + rot * (s0.b - w.center);
      tr.c = shift + rot * (s0.c - w.center);
      tr.n = rot * s0.n;
      tr.offset = tr.n.dot(tr.a);
    }
  }
  // The rounding margins follow the corners where they now stand.
  max_abs_ = 0.0;
  for (const Tri& tr : tris_)
    max_abs_ = std::max({max_abs_, tr.a.cwiseAbs().maxCoeff(), tr.b.cwiseAbs().maxCoeff(),
                         tr.c.cwiseAbs().maxCoeff()});
  snap_ = kSnap * std::max(max_abs_, longest_edge_);
}

std::pair<double, std::size_t> TriangleWalls::nearest(const Vec3& x) const {
  std::pair<double, std::size_t> best{std::numeric_limits<double>::infinity(), 0};
  for (std::size_t t = 0; t < tris_.size(); ++t)
    best = std::min(best, {contact(t, x).distance, t});
  return best;
}

bool TriangleWalls::adjacent(std::size_t s, std::size_t t) const {
  return std::binary_search(ring_begin(t), ring_end(t), static_cast<std::uint32_t>(s));
}

bool TriangleWalls::shadowed(std::size_t t, const Vec3& x, double r, const Contact& c) const {
  // Rounding of the nearest points (products of coordinates of the size of x and the corners).
  const double eta = 1e-12 * (x.cwiseAbs().maxCoeff() + r + max_abs_);
  const double flat = tris_[t].flat_sin;
  for (const std::uint32_t* s = ring_begin(t); s != ring_end(t); ++s) {
    const Contact o = contact(*s, x);
    // Nearer: a strict order, so the nearest acts. A point two triangles share they find at the
    // same distance to the bit (contact()), and it goes to the lower index.
    if (o.distance > c.distance || (o.distance == c.distance && *s > t))
      continue;
    const Vec3 d = c.point - o.point;
    if (d.dot(o.normal) <= flat * d.norm() + eta)
      return true;
  }
  return false;
}

} // namespace vdem
