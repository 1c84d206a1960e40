#pragma once
// Triangle mesh walls (from STL files or written in the scene). A mesh is a two-sided surface: a
// sphere is pushed away from the nearest point of each triangle it overlaps, whether that point
// lies on the triangle's face, on an edge or at a vertex.
//
// Where triangles meet, a sphere overlaps several of them, and summing one contact per triangle
// would push it twice: on a flat triangulated floor, once from the face under it and again from
// the edges and vertices of its neighbours. A triangle's contact is therefore dropped (shadowed)
// when a triangle sharing a vertex with it (its ring) is nearer to the centre and its nearest
// point lies on or behind that neighbour's contact plane (the plane through the neighbour's
// nearest point, normal to the centre's offset from it), up to the mesh's flat angle:
// - a point on a shared edge or vertex always lies behind the nearer neighbour's plane (a
//   triangle lies wholly behind the plane through its nearest point), so each edge and vertex
//   pushes once, and a flat floor acts as the plane it tiles;
// - a point across a convex edge lies behind it too: a sphere on a ridge feels one contact;
// - a point across a concave edge (floor and side wall, a groove) lies in front: both faces act,
//   as they must.
// Ties (a shared vertex or edge point, which its triangles find at the same distance to the bit)
// go to the lower index, so exactly one of them acts, the same one as the sphere moves. The
// order is strict: the nearest triangle within reach is never shadowed.
//
// The flat angle treats a concave kink flatter than it as flat (one contact): a floor written in
// single precision (binary STL) has kinks of about 1e-7 / edge length from rounding alone, and
// two contacts there would each carry almost the whole overlap.
#include "base/particles.hpp"
#include "walls/motion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace vdem {

struct TriangleMesh {
  std::string name;
  std::string source;                              // the file it was read from, or "inline"
  std::vector<Vec3> vertices;                      // m, shared between faces
  std::vector<std::array<std::uint32_t, 3>> faces; // vertex indices
  double flat_angle = 1.0e-4;                      // rad: kinks below it count as flat
  // A prescribed rigid motion, translation and rotation (walls/motion.hpp): the vertices are
  // its pose at t = 0.
  WallMotion motion = {};
};

// Corners in facet order, three a facet, into mesh's vertices and faces: corners with equal
// coordinates (to the bit) are one vertex, so that the mesh knows which faces meet.
void weld_corners(const std::vector<Vec3>& corners, TriangleMesh& mesh);

// The point of triangle (a, b, c) nearest to x, and which feature holds it, found from the
// Voronoi region of x (the method of Ericson, Real-Time Collision Detection, 2005, section 5.1.5).
struct NearestOnTriangle {
  enum Feature : std::uint8_t { kFace, kEdgeAB, kEdgeBC, kEdgeCA, kVertexA, kVertexB, kVertexC };
  Vec3 point;
  Feature feature;
  // On an edge, the fraction along it from its first corner; on the face, the barycentric
  // weights of a, b, c.
  double s = 0.0;
  Vec3 weights = Vec3::Zero();
  bool on_face() const { return feature == kFace; }
};
[[gnu::always_inline]] inline NearestOnTriangle nearest_on_triangle(const Vec3& x, const Vec3& a,
                                                                    const Vec3& b, const Vec3& c) {
  using N = NearestOnTriangle;
  const Vec3 ab = b - a, ac = c - a, ax = x - a;
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0.0 && d2 <= 0.0)
    return {a, N::kVertexA};
  const Vec3 bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0.0 && d4 <= d3)
    return {b, N::kVertexB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double s = d1 / (d1 - d3);
    return {a + s * ab, N::kEdgeAB, s};
  }
  const Vec3 cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0.0 && d5 <= d6)
    return {c, N::kVertexC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double s = d2 / (d2 - d6); // from a to c: the edge c -> a read backwards
    return {a + s * ac, N::kEdgeCA, 1.0 - s};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + s * (c - b), N::kEdgeBC, s};
  }
  const double k = 1.0 / (va + vb + vc);
  return {a + (vb * k) * ab + (vc * k) * ac, N::kFace, 0.0, Vec3(va * k, vb * k, vc * k)};
}

// Every triangle of a scene's meshes, as the contact loops use them. Triangle t of the scene is
// wall planes + cylinders + t in the force field's wall numbering.
class TriangleWalls {
public:
  TriangleWalls() = default;
  explicit TriangleWalls(const std::vector<TriangleMesh>& meshes);

  std::size_t size() const { return tris_.size(); }
  bool empty() const { return tris_.empty(); }
  std::size_t mesh_of(std::size_t t) const { return tris_[t].mesh; }
  // The index of mesh m's first triangle (its faces follow in order).
  std::size_t first_of_mesh(std::size_t m) const { return mesh_first_[m]; }
  // The triangles sharing a vertex with t.
  const std::uint32_t* ring_begin(std::size_t t) const { return ring_.data() + ring_offset_[t]; }
  const std::uint32_t* ring_end(std::size_t t) const { return ring_.data() + ring_offset_[t + 1]; }
  // Whether triangles s and t share a vertex.
  bool adjacent(std::size_t s, std::size_t t) const;

  // The offset x - q from t's nearest point q, and its length: on the face, the distance along
  // the face normal (the formula a plane uses, so a triangulated floor matches the plane's
  // rounding), with the normal as the direction.
  //
  // A point on an edge or at a corner is computed the same way by every triangle that holds it
  // (an edge's point from its corners in a fixed order), so that its triangles find it at the
  // same distance to the bit, and the lower index acts (shadowed()), stably as the sphere moves.
  // A nearest point within kSnap of the mesh's size of an edge or corner is taken there: a
  // sphere resting on a vertex drifts by rounding from one side of it to another, and with it
  // would its nearest point from face to edge to corner formula (some 1e-13 of the coordinates
  // apart); taken at the corner, the normal turns by at most kSnap x size / distance.
  static constexpr double kSnap = 1e-10;
  struct Contact {
    Vec3 point;  // the nearest point of the triangle
    Vec3 normal; // unit, from the point towards x
    double distance;
  };
  [[gnu::always_inline]] Contact contact(std::size_t t, const Vec3& x) const {
    const Tri& tr = tris_[t];
    const NearestOnTriangle q = nearest_on_triangle(x, tr.a, tr.b, tr.c);
    using N = NearestOnTriangle;
    int edge = -1; // 0: ab, 1: bc, 2: ca
    double s = q.s;
    switch (q.feature) {
    case N::kFace: {
      // The distance to each edge: a barycentric weight times the height over that edge.
      const double to_bc = q.weights[0] * tr.height[0], to_ca = q.weights[1] * tr.height[1],
                   to_ab = q.weights[2] * tr.height[2];
      const double nearest = std::min({to_bc, to_ca, to_ab});
      if (nearest > snap_) [[likely]] {
        const double h = tr.n.dot(x) - tr.offset;
        return {q.point, h < 0.0 ? Vec3(-tr.n) : tr.n, std::abs(h)};
      }
      edge = nearest == to_ab ? 0 : nearest == to_bc ? 1 : 2;
      const Vec3 &p0 = corner(tr, edge), &p1 = corner(tr, (edge + 1) % 3);
      s = (q.point - p0).dot(p1 - p0) / tr.length2[edge];
      break;
    }
    case N::kEdgeAB:
      edge = 0;
      break;
    case N::kEdgeBC:
      edge = 1;
      break;
    case N::kEdgeCA:
      edge = 2;
      break;
    case N::kVertexA:
      return at(x, tr.a, tr.n);
    case N::kVertexB:
      return at(x, tr.b, tr.n);
    case N::kVertexC:
      return at(x, tr.c, tr.n);
    }
    const Vec3 &p0 = corner(tr, edge), &p1 = corner(tr, (edge + 1) % 3);
    const double along = s * std::sqrt(tr.length2[edge]);
    if (along <= snap_)
      return at(x, p0, tr.n);
    if (std::sqrt(tr.length2[edge]) - along <= snap_)
      return at(x, p1, tr.n);
    // The edge's point from its lexicographically first corner: the same for both its triangles.
    const bool forward =
        std::lexicographical_compare(p0.data(), p0.data() + 3, p1.data(), p1.data() + 3);
    const Vec3 &e0 = forward ? p0 : p1, &e1 = forward ? p1 : p0;
    const Vec3 e = e1 - e0;
    const double f = std::clamp((x - e0).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return at(x, Vec3(e0 + f * e), tr.n);
  }
  // The overlap of a sphere (x, r) with triangle t alone: for the candidate lists and the fused
  // pass's clearances (which must see every triangle in reach), and for a frozen contact
  // continued through a step.
  double reach(std::size_t t, const Vec3& x, double r) const { return r - contact(t, x).distance; }
  // The overlap its contact acts with: -infinity where a neighbour shadows it (above).
  double overlap(std::size_t t, const Vec3& x, double r) const {
    const Contact c = contact(t, x);
    const double delta = r - c.distance;
    if (!(delta > 0.0) || !shadowed(t, x, r, c))
      return delta;
    return -std::numeric_limits<double>::infinity();
  }
  Vec3 normal(std::size_t t, const Vec3& x) const { return contact(t, x).normal; }
  // The distance from x to the nearest triangle (infinite without any), and that triangle.
  std::pair<double, std::size_t> nearest(const Vec3& x) const;
  double distance(const Vec3& x) const { return nearest(x).first; }
  // The three corners of triangle t.
  std::array<Vec3, 3> corners(std::size_t t) const { return {tris_[t].a, tris_[t].b, tris_[t].c}; }
  const Vec3& face_normal(std::size_t t) const { return tris_[t].n; }
  // The largest |coordinate| of any corner (for rounding margins).
  double max_abs_coordinate() const { return max_abs_; }
  // Whether t's contact c with a sphere (x, r) that overlaps it is shadowed by a neighbour.
  bool shadowed(std::size_t t, const Vec3& x, double r, const Contact& c) const;

  // The meshes that move (TriangleMesh::motion) to their pose at time t, from their pose at
  // t = 0: each corner moved from its first position, so the corners triangles share stay
  // equal to the bit. motions: of the meshes this was built from, in their order.
  void move_to(const std::vector<WallMotion>& motions, double t);
  // The largest distance of mesh m's corners from its centre of rotation at t = 0, m.
  double radius_about_center(std::size_t m) const { return mesh_radius_[m]; }

private:
  struct Tri {
    Vec3 a, b, c, n; // corners, unit face normal
    double offset;   // n . a
    std::uint32_t mesh;
    double flat_sin;               // sin of the mesh's flat angle
    std::array<double, 3> height;  // of a over bc, b over ca, c over ab
    std::array<double, 3> length2; // |ab|^2, |bc|^2, |ca|^2
  };
  static const Vec3& corner(const Tri& t, int k) { return k == 0 ? t.a : k == 1 ? t.b : t.c; }
  static Contact at(const Vec3& x, const Vec3& q, const Vec3& face_normal) {
    const Vec3 d = x - q;
    const double dist = d.norm();
    return {q, dist > 0.0 ? Vec3(d / dist) : face_normal, dist};
  }
  double snap_ = 0.0;
  std::vector<Tri> tris_;
  std::vector<std::uint32_t> ring_offset_, ring_;
  std::vector<std::size_t> mesh_first_;
  std::vector<double> mesh_radius_; // radius_about_center
  std::vector<Tri> start_;          // the triangles at t = 0, once a mesh has moved
  double max_abs_ = 0.0;
  double longest_edge_ = 0.0; // m, for snap_
};

} // namespace vdem
