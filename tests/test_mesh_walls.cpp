// Triangle mesh walls (walls/triangle_mesh.hpp, io/stl_reader.hpp). A flat triangulated floor
// is the plane it tiles, wherever a sphere touches it (a face, an edge, a vertex) and however
// large the sphere is against the triangles: one contact, the plane's overlap and normal. So a
// sphere bounces on it and rolls across it as on the plane, and a contact that moves onto the
// next triangle keeps its tangential history. A concave corner pushes from both faces, a convex
// ridge from one. STL files are read in both formats, and bad meshes are refused with their key.
#include "io/scene_yaml.hpp"
#include "io/stl_reader.hpp"
#include "io/vtk_output.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"
#include "test_vtk_helpers.hpp"

#include <vtkCellData.h>
#include <vtkDataArray.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace vdem;

namespace {

std::string vec(const Vec3& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z());
}

// The square [-h, h]^2 at z = 0 in n x n cells, each cut into two triangles along alternating
// diagonals, the interior vertices but the centre moved in the plane by up to `jitter` of a cell
// (so the triangles are irregular; some vertices hold 4 triangles, others 8, as the centre does
// for even n).
TriangleMesh floor_mesh(double h, int n, double jitter, unsigned seed = 7) {
  TriangleMesh m;
  m.name = "floor";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double cell = 2.0 * h / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n && !(2 * i == n && 2 * j == n);
      m.vertices.emplace_back(-h + cell * (i + (inner ? u(rng) : 0.0)),
                              -h + cell * (j + (inner ? u(rng) : 0.0)), 0.0);
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        m.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        m.faces.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        m.faces.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  return m;
}

// The mesh moved rigidly: x -> R x + t.
TriangleMesh moved(TriangleMesh m, const Eigen::Matrix3d& rot, const Vec3& t) {
  for (Vec3& v : m.vertices)
    v = rot * v + t;
  return m;
}

// The triangles of `walls` whose contact acts on the sphere (x, r).
std::vector<std::size_t> acting(const TriangleWalls& walls, const Vec3& x, double r) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < walls.size(); ++t)
    if (walls.overlap(t, x, r) > 0.0)
      out.push_back(t);
  return out;
}

} // namespace

// The nearest point of a triangle is in it, and nothing of the triangle is nearer: (x - q) .
// (v - q) <= 0 for each corner v (the projection onto a convex set), checked on random triangles
// and points all round them (every face, edge and vertex region), to rounding (1e-12).
TEST(MeshGeometry, TheNearestPointIsTheProjectionOntoTheTriangle) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int on_face = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 x = 2.0 * Vec3(u(rng), u(rng), u(rng));
    const NearestOnTriangle q = nearest_on_triangle(x, a, b, c);
    on_face += q.on_face();
    // Barycentric coordinates of q: all in [0, 1].
    const Vec3 n = (b - a).cross(c - a);
    const double area = n.squaredNorm();
    const double beta = (q.point - a).cross(c - a).dot(n) / area;
    const double gamma = (b - a).cross(q.point - a).dot(n) / area;
    ASSERT_GT(beta, -1e-9);
    ASSERT_GT(gamma, -1e-9);
    ASSERT_LT(beta + gamma, 1.0 + 1e-9);
    ASSERT_LT(std::abs((q.point - a).dot(n)) / std::sqrt(area), 1e-12); // in the plane
    for (const Vec3& v : {a, b, c})
      ASSERT_LT((x - q.point).dot(v - q.point), 1e-12) << k;
  }
  EXPECT_GT(on_face, 500); // every region was visited
  EXPECT_LT(on_face, 19000);
}

// Over a flat floor, on an irregular triangulation, exactly one triangle acts, with the plane's
// overlap (to 1e-15 m) and normal, for random centres and for centres exactly above vertices and
// edge midpoints (where several triangles are equally near), for spheres smaller than a triangle
// and three times larger. The floor turned and moved (its corners rounded to doubles, so it is
// flat only to some 1e-16) acts once too, with the plane's overlap to 1e-14 m.
TEST(MeshGeometry, AFlatTriangulatedFloorActsOnceAsItsPlane) {
  const TriangleMesh flat = floor_mesh(1.0, 12, 0.3);
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  const Vec3 shift(0.3, -0.2, 1.1);
  for (bool turned : {false, true}) {
    const TriangleMesh m = turned ? moved(flat, rot, shift) : flat;
    const TriangleWalls walls({m});
    const Vec3 up = turned ? Vec3(rot * Vec3::UnitZ()) : Vec3::UnitZ();
    const Vec3 origin = turned ? shift : Vec3::Zero();
    std::vector<Vec3> spots; // in the floor's plane
    for (const Vec3& v : flat.vertices)
      if (std::abs(v.x()) < 0.5 && std::abs(v.y()) < 0.5)
        spots.push_back(v);
    for (const auto& f : flat.faces)
      for (int e = 0; e < 3; ++e)
        spots.push_back(0.5 * (flat.vertices[f[e]] + flat.vertices[f[(e + 1) % 3]]));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    for (int k = 0; k < 2000; ++k)
      spots.emplace_back(u(rng), u(rng), 0.0);
    double worst = 0.0;
    for (double r : {0.05, 0.5}) {
      for (const Vec3& s : spots) {
        if (std::abs(s.x()) > 1.0 - r || std::abs(s.y()) > 1.0 - r)
          continue; // the sphere would reach past the floor's edge
        const double h = 0.8 * r;
        const Vec3 x =
            turned ? Vec3(rot * (s + h * Vec3::UnitZ()) + shift) : Vec3(s + h * Vec3::UnitZ());
        const std::vector<std::size_t> on = acting(walls, x, r);
        ASSERT_EQ(on.size(), 1u) << "turned " << turned << " r " << r << " at " << s.transpose();
        const double plane = r - up.dot(x - origin);
        worst = std::max(worst, std::abs(walls.overlap(on[0], x, r) - plane));
        EXPECT_LT((walls.normal(on[0], x) - up).norm(), 1e-12);
      }
    }
    std::printf("turned %d: largest |overlap - plane's| %.3g m\n", turned, worst);
    EXPECT_LT(worst, turned ? 1e-14 : 1e-15);
  }
}

// A floor and a side wall meeting at a right angle (a concave edge), each of two triangles: a
// sphere in the corner touching both is pushed by both faces, along their normals; one that
// touches the floor only, near the edge, by the floor alone. Two roof faces meeting at a ridge
// (a convex edge): a sphere above the ridge is pushed once, from the ridge line, and the push
// turns smoothly from one face's normal to the other's as the sphere moves across.
TEST(MeshGeometry, AConcaveCornerPushesFromBothFacesAConvexRidgeOnce) {
  TriangleMesh corner;
  corner.vertices = {{0, -1, 0}, {2, -1, 0}, {2, 1, 0}, {0, 1, 0}, {0, -1, 2}, {0, 1, 2}};
  corner.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  const TriangleWalls c({corner});
  const double r = 0.1;
  auto on = acting(c, Vec3(0.09, 0.3, 0.08), r);
  ASSERT_EQ(on.size(), 2u);
  EXPECT_LT((c.normal(on[0], Vec3(0.09, 0.3, 0.08)) - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((c.normal(on[1], Vec3(0.09, 0.3, 0.08)) - Vec3::UnitX()).norm(), 1e-15);
  EXPECT_EQ(acting(c, Vec3(0.12, 0.3, 0.08), r).size(), 1u);

  TriangleMesh roof; // faces sloping down both ways from the ridge along y at z = 0
  roof.vertices = {{-1, -1, -0.5}, {0, -1, 0},    {0, 1, 0},
                   {-1, 1, -0.5},  {1, -1, -0.5}, {1, 1, -0.5}};
  roof.faces = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  const TriangleWalls ridge({roof});
  Vec3 last = Vec3::Zero();
  for (int k = -50; k <= 50; ++k) {
    const Vec3 x(0.002 * k, 0.1, 0.06);
    const auto a = acting(ridge, x, r);
    ASSERT_EQ(a.size(), 1u) << x.transpose();
    const Vec3 n = ridge.normal(a[0], x);
    if (k > -50) {
      EXPECT_LT((n - last).norm(), 0.05) << "the push jumped at x = " << x.x();
    }
    last = n;
  }
}

namespace {

// A scene of one sphere on a floor under gravity: the plane z = 0, or the triangulated floor
// (written inline, as floor_mesh gives it, turned by `rot` about the origin with gravity turned
// likewise).
std::string mesh_yaml(const TriangleMesh& m) {
  std::string v, f;
  for (const Vec3& p : m.vertices)
    v += (v.empty() ? "" : ", ") + vec(p);
  for (const auto& t : m.faces)
    f += fmt::format("{}[{}, {}, {}]", f.empty() ? "" : ", ", t[0], t[1], t[2]);
  return fmt::format("{{mesh: {{name: {}, vertices: [{}], faces: [{}]}}}}", m.name, v, f);
}

constexpr double kRadius = 0.005, kG = 9.81;

std::string floor_scene(bool mesh, const Eigen::Matrix3d& rot, const std::string& contact,
                        const Vec3& x0, const Vec3& v0, const Vec3& w0,
                        const std::string& integrator, double end) {
  const std::string wall =
      mesh ? mesh_yaml(moved(floor_mesh(0.05, 8, 0.3), rot, Vec3::Zero()))
           : fmt::format("{{plane: {{point: [0, 0, 0], normal: {}}}}}", vec(rot * Vec3::UnitZ()));
  return fmt::format(R"(gravity: {}
materials: [{{name: glass, density: 2500, youngs_modulus: 7.0e8, poisson_ratio: 0.25}}]
contact: {}
walls: [{}]
particles: [{{position: {}, velocity: {}, angular_velocity: {}, radius: {}, material: glass}}]
integrator: {}
time_step: {{value: 1.0e-6}}
end_time: {}
allow_initial_overlap: true
)",
                     vec(rot * Vec3(0, 0, -kG)), contact, wall, vec(rot * x0), vec(rot * v0),
                     vec(rot * w0), kRadius, integrator, end);
}

using Trace = test::FirstParticleTrace;

// The largest differences between two traces: position, velocity, spin.
struct Apart {
  double x = 0, v = 0, w = 0;
};
Apart apart(const Trace& a, const Trace& b) {
  Apart d;
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    d.x = std::max(d.x, (a.steps[k].x - b.steps[k].x).norm());
    d.v = std::max(d.v, (a.steps[k].v - b.steps[k].v).norm());
    d.w = std::max(d.w, (a.steps[k].w - b.steps[k].w).norm());
  }
  return d;
}

const Eigen::Matrix3d kTurn =
    Eigen::AngleAxisd(0.4, Vec3(2.0, 1.0, 0.0).normalized()).toRotationMatrix();

} // namespace

using BounceCase = std::tuple<std::string, std::string>; // law, integrator
class MeshBounce : public ::testing::TestWithParam<BounceCase> {};

// A sphere dropped onto a vertex of the triangulated floor (where eight triangles meet at the
// floor's centre), the floor and gravity turned off the axes, bounces as on the plane: 0.2 s,
// three impacts, every step. Both see the same overlap up to the rounding of the turned corners
// (some 1e-17 m); the sphere drifts off the line by rounding (1e-13 m on the plane), and within
// 5e-12 m of the vertex its contact is taken at the vertex (TriangleWalls::kSnap), whose normal
// pushes that drift outwards: measured 2.7e-12 m and 4.7e-11 m/s apart (linear), 2.7e-12 m and
// 1.6e-10 m/s (Hertz, event_rk4 included). Bounds 1e-11 m and 1e-9 m/s.
TEST_P(MeshBounce, IsTheBounceOnThePlane) {
  // Not a structured binding: clang 14 (the sanitizer build) cannot capture one in a lambda.
  const std::string law = std::get<0>(GetParam()), integrator = std::get<1>(GetParam());
  const std::string contact = law == "linear" ? "{k_n: 1.0e5, e_n: 0.8}" : "{law: hertz, e_n: 0.8}";
  const Vec3 x0(0.0, 0.0, 0.02);
  const auto trace = [&](bool mesh) {
    return test::trace_first_particle(
        floor_scene(mesh, kTurn, contact, x0, Vec3::Zero(), Vec3::Zero(), integrator, 0.2),
        mesh ? "mesh_bounce.yaml" : "plane_bounce.yaml");
  };
  const Trace plane = trace(false), mesh = trace(true);
  ASSERT_EQ(plane.steps.size(), mesh.steps.size());
  double lowest = 1.0;
  for (const auto& s : mesh.steps)
    lowest = std::min(lowest, (kTurn.transpose() * s.x).z());
  const Apart d = apart(plane, mesh);
  std::printf("%s %s: |x - x_plane| %.3g m, |v - v_plane| %.3g m/s; lowest centre %.6g m\n",
              law.c_str(), integrator.c_str(), d.x, d.v, lowest);
  EXPECT_LT(lowest, kRadius);
  EXPECT_LT(d.x, 1e-11);
  EXPECT_LT(d.v, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, MeshBounce,
                         ::testing::Combine(::testing::Values("linear", "hertz"),
                                            ::testing::Values("symplectic_euler", "velocity_verlet",
                                                              "adams_bashforth_mfix", "event_rk4")),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

class MeshRoll : public ::testing::TestWithParam<std::string> {};

// With friction, a sphere set down rolling (v = w r) on the triangulated floor crosses edges and,
// along the floor's diagonal, vertices: it keeps its speed and spin and rests at the plane's
// height, as on the plane, to rounding (measured up to 2.3e-15 m, 1.6e-12 m/s, 5.3e-12 rad/s;
// bounds 1e-11 m, 1e-9 m/s, 1e-6 rad/s). Its tangential spring, stretched as the contact
// settles, is handed on from triangle to triangle: started afresh at each edge instead, the spin
// differed from the plane's by 4.2e-6 to 5.2e-6 rad/s and the velocity by 8.4e-9 to 1.0e-8 m/s
// (measured once with the hand-over switched off), which these bounds refuse. Launched sliding
// instead (no spin), friction turns the slide into rolling at 5/7 of its speed while it crosses
// the triangles, as on the plane (measured up to 1.2e-14 m, 2.5e-12 m/s, 1.2e-9 rad/s).
TEST_P(MeshRoll, ASphereRollsAndSlidesAcrossEdgesAndVerticesAsOnThePlane) {
  const std::string& integrator = GetParam();
  const std::string contact = "{k_n: 1.0e5, e_n: 0.5, tangential: {law: linear, k_t_ratio: 0.8, "
                              "damping: 0.5, friction: 0.3}}";
  const double mass = 2500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double rest = kRadius - mass * kG / 1.0e5; // the static overlap under the weight
  const Vec3 diagonal = Vec3(1.0, 1.0, 0.0).normalized();
  const Vec3 x0 = -0.035 * diagonal + Vec3(0, 0, rest);
  for (bool rolling : {true, false}) {
    const double speed = 0.4;
    const Vec3 v0 = speed * diagonal;
    const Vec3 w0 = rolling ? Vec3(Vec3::UnitZ().cross(v0) / kRadius) : Vec3::Zero();
    const auto trace = [&](bool mesh) {
      return test::trace_first_particle(
          floor_scene(mesh, kTurn, contact, x0, v0, w0, integrator, 0.15), "roll.yaml");
    };
    const Trace plane = trace(false), mesh = trace(true);
    ASSERT_EQ(plane.steps.size(), mesh.steps.size());
    const Apart d = apart(plane, mesh);
    const Vec3 end = kTurn.transpose() * mesh.steps.back().x;
    const double v_end = mesh.steps.back().v.norm();
    std::printf("%s %s: |x - x_plane| %.3g m, |v - v_plane| %.3g m/s, |w - w_plane| %.3g rad/s; "
                "travelled to %.4f, %.4f; speed %.6g m/s\n",
                integrator.c_str(), rolling ? "rolling" : "sliding", d.x, d.v, d.w, end.x(),
                end.y(), v_end);
    EXPECT_GT(end.x(), 0.005); // across the floor's centre vertex and a dozen edges
    EXPECT_LT(d.x, 1e-11);
    EXPECT_LT(d.v, 1e-9);
    EXPECT_LT(d.w, 1e-6);
    if (rolling) // no bump slowed it (on the plane the contact's settling takes 1.5e-6 m/s)
      EXPECT_NEAR(v_end, speed, 1e-5);
    else
      EXPECT_NEAR(v_end, 5.0 / 7.0 * speed, 2e-3); // rolling at 5/7 of the slide's speed
  }
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, MeshRoll,
                         ::testing::Values("symplectic_euler", "velocity_verlet",
                                           "adams_bashforth_mfix", "event_rk4"));

// Spheres settling on a triangulated floor inside a box of planes: every search gives the same
// bed (to 1e-12 m), and the bed rests on the floor.
TEST(MeshBed, EverySearchFindsTheSameMeshContacts) {
  std::string ps;
  for (int k = 0; k < 24; ++k) {
    const double a = 0.9 * k;
    const Vec3 x(0.025 * std::cos(a), 0.025 * std::sin(a), 0.008 + 0.0035 * k);
    ps += fmt::format("{}{{position: {}, velocity: [0, 0, 0], radius: {}, material: glass}}",
                      k ? ", " : "", vec(x), 0.003 + 0.001 * (k % 3));
  }
  std::vector<std::vector<Vec3>> finals;
  for (const char* method : {"all_pairs", "cell_list", "verlet_list"}) {
    const std::string text = fmt::format(
        R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e4, e_n: 0.5, tangential: {{law: linear, k_t_ratio: 0.8, friction: 0.3}}}}
walls: [{}, {{plane: {{point: [-0.05, 0, 0], normal: [1, 0, 0]}}}}, {{plane: {{point: [0.05, 0, 0], normal: [-1, 0, 0]}}}}, {{plane: {{point: [0, -0.05, 0], normal: [0, 1, 0]}}}}, {{plane: {{point: [0, 0.05, 0], normal: [0, -1, 0]}}}}]
particles: [{}]
integrator: velocity_verlet
time_step: {{value: 2.0e-5}}
end_time: 0.4
neighbor_search: {{method: {}}}
)",
        mesh_yaml(floor_mesh(0.05, 8, 0.3)), ps, method);
    finals.push_back(test::final_positions(text, "mesh_bed.yaml"));
  }
  for (std::size_t m = 1; m < finals.size(); ++m)
    for (std::size_t i = 0; i < finals[0].size(); ++i)
      EXPECT_LT((finals[m][i] - finals[0][i]).norm(), 1e-12) << "search " << m << " sphere " << i;
  double lowest = 1.0;
  for (const Vec3& x : finals[0]) {
    EXPECT_GT(x.z(), 0.0025);
    lowest = std::min(lowest, x.z());
  }
  EXPECT_LT(lowest, 0.0032); // the smallest spheres rest on the floor
}

// Without pair contacts the engine's fused pass takes each particle's walls on its own, on several
// threads for many particles: 4225 spheres that never meet, dropped onto a triangulated floor,
// come to rest on it alike on 1 and 2 threads, to the bit (each particle's arithmetic is its own;
// a buffer shared between the threads would mix their triangles).
TEST(MeshBed, ThreadsTakeTheirParticlesTrianglesApart) {
  std::string ps;
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i)
      ps += fmt::format("{}{{position: [{}, {}, {}], radius: 0.0005, material: glass}}",
                        ps.empty() ? "" : ", ", -0.048 + 0.0015 * i, -0.048 + 0.0015 * j,
                        0.002 + 0.0001 * ((i * 7 + j * 3) % 11));
  std::vector<std::vector<Vec3>> finals;
  for (int threads : {1, 2}) {
    const std::string text = fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e3, e_n: 0.5}}
walls: [{}]
particles: [{}]
integrator: velocity_verlet
time_step: {{value: 2.0e-5}}
end_time: 0.08
neighbor_search: {{method: none}}
threads: {}
)",
                                         mesh_yaml(floor_mesh(0.05, 8, 0.3)), ps, threads);
    finals.push_back(test::final_positions(text, "mesh_threads.yaml"));
  }
  ASSERT_EQ(finals[0].size(), 4225u);
  int resting = 0;
  for (std::size_t i = 0; i < finals[0].size(); ++i) {
    ASSERT_EQ(finals[1][i], finals[0][i]) << "sphere " << i;
    resting += finals[0][i].z() < 0.00051;
  }
  EXPECT_GT(resting, 4000); // they reached the floor
}

namespace {

void write_ascii_stl(const std::string& path, const TriangleMesh& m, const char* header = "demo") {
  std::ofstream out(path);
  out << "solid " << header << "\n";
  for (const auto& f : m.faces) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (std::uint32_t v : f)
      out << fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", m.vertices[v].x(),
                         m.vertices[v].y(), m.vertices[v].z());
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << header << "\n";
}

void write_binary_stl(const std::string& path, const TriangleMesh& m) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = {};
  std::strncpy(header, "solid but binary (as some CAD exporters write)", 79);
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(m.faces.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : m.faces) {
    float data[12] = {};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        data[3 + 3 * c + k] = static_cast<float>(m.vertices[f[c]][k]);
    out.write(reinterpret_cast<const char*>(data), 48);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

} // namespace

// The same triangles written as ASCII (with 17 digits) and as binary STL (whose header begins
// with "solid", as some exporters write) read as the same mesh: its corners welded into the
// grid's vertices, ASCII keeping the doubles exactly, binary their floats; a mesh file in a scene
// is scaled and moved as asked, relative to the scene's folder.
TEST(MeshStl, AsciiAndBinaryFilesReadAsTheSameWeldedMesh) {
  const TriangleMesh m = floor_mesh(0.1, 4, 0.3);
  const std::string dir = test::temp_path("vdem_test_mesh_stl", "");
  write_ascii_stl(dir + "/floor_ascii.stl", m);
  write_binary_stl(dir + "/floor_binary.stl", m);
  const TriangleMesh a = read_stl(dir + "/floor_ascii.stl");
  const TriangleMesh b = read_stl(dir + "/floor_binary.stl");
  ASSERT_EQ(a.faces.size(), m.faces.size());
  ASSERT_EQ(b.faces.size(), m.faces.size());
  EXPECT_EQ(a.vertices.size(), m.vertices.size()); // welded: 25, not 96 corners
  EXPECT_EQ(b.vertices.size(), m.vertices.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const Vec3& want = m.vertices[m.faces[f][static_cast<std::size_t>(c)]];
      EXPECT_EQ(a.vertices[a.faces[f][static_cast<std::size_t>(c)]], want);
      EXPECT_EQ(b.vertices[b.faces[f][static_cast<std::size_t>(c)]],
                want.cast<float>().cast<double>());
    }
  const Scene s = parse_scene(fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: m, density: 1000}}]
contact: {{k_n: 1.0e4, e_n: 0.5}}
walls: [{{mesh: {{file: floor_ascii.stl, scale: 1000, translate: [0, 0, -5], name: floor}}}}]
particles: [{{position: [0, 0, 1], velocity: [0, 0, 0], radius: 0.5, material: m}}]
integrator: velocity_verlet
time_step: {{value: 1.0e-4}}
end_time: 0.1
)"),
                              dir + "/scene.yaml");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].name, "floor");
  EXPECT_EQ(s.meshes[0].vertices[0], Vec3(-100.0, -100.0, -5.0));
}

// Refused with the key and what is wrong: a face index past the vertices, a face without area,
// a file that is missing, cut short or neither format, both a file and vertices, a bad flat
// angle, a sphere overlapping the mesh at start, a mesh with periodic boundaries.
TEST(MeshYaml, BadMeshesAreRefusedWithTheirKey) {
  const std::string dir = test::temp_path("vdem_test_mesh_yaml", "");
  {
    std::ofstream(dir + "/short.stl") << "solid x\n facet normal 0 0 1\n outer loop\n"
                                         " vertex 0 0 0\n vertex 1 0 0\n endloop\n";
    std::ofstream(dir + "/junk.stl") << "this is not a mesh\n";
    std::ofstream(dir + "/cut.stl") << "solid x\n facet normal 0 0 1\n outer loop\n"
                                       " vertex 0 0 0\n vertex 1 0 0\n vertex 0 1 0\n"
                                       " endloop\n endfacet\n";
    std::ofstream(dir + "/nan.stl") << "solid x\n facet normal 0 0 1\n outer loop\n"
                                       " vertex 0 0 0\n vertex 1 0 zero\n";
  }
  const auto refused = [&](const std::string& wall, const std::string& extra,
                           const std::string& expected, double z = 1.0) {
    const std::string text = fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: m, density: 1000}}]
contact: {{k_n: 1.0e4, e_n: 0.5}}
walls: [{}]
particles: [{{position: [0.2, 0.2, {}], velocity: [0, 0, 0], radius: 0.1, material: m}}]
integrator: velocity_verlet
time_step: {{value: 1.0e-4}}
end_time: 0.1
{})",
                                         wall, z, extra);
    try {
      const Scene s = parse_scene(text, dir + "/bad_mesh.yaml");
      ADD_FAILURE() << "accepted: " << wall << extra;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  const std::string tri = "vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]";
  refused("{mesh: {" + tri + ", faces: [[0, 1, 3]]}}", "",
          "walls[0].mesh.faces[0]: index 3 is not one of the 3 vertices");
  refused("{mesh: {vertices: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], faces: [[0, 1, 2]]}}", "",
          "walls[0].mesh: face 0 has no area");
  refused("{mesh: {" + tri + ", faces: [[0, 1, 1]]}}", "", "are not distinct");
  refused("{mesh: {file: none.stl}}", "", "walls[0].mesh.file:");
  refused("{mesh: {file: short.stl}}", "",
          "short.stl': line 6: expected 'vertex' (2 of the facet's 3 read), found 'endloop'");
  refused("{mesh: {file: cut.stl}}", "", "cut.stl': ends before 'endsolid' (line 8)");
  refused("{mesh: {file: junk.stl}}", "", "is neither a binary STL file");
  refused("{mesh: {file: nan.stl}}", "", "line 5: 'zero' is not a finite number");
  refused("{mesh: {file: short.stl, " + tri + ", faces: [[0, 1, 2]]}}", "",
          "walls[0].mesh: takes either a file or vertices and faces, not both");
  refused("{mesh: {" + tri + ", faces: [[0, 1, 2]], flat_angle: 0.5}}", "",
          "walls[0].mesh.flat_angle: must be at least 1e-6 and below 0.1 rad");
  refused("{mesh: {" + tri + ", faces: [[0, 1, 2]], name: ramp}}", "",
          "particles[0].position: overlaps mesh 'ramp' at start by 0.05 m", 0.05);
  refused("{mesh: {" + tri + ", faces: [[0, 1, 2]], name: ramp}}", "periodic: {x: [-1, 2]}\n",
          "periodic.x: mesh wall 'ramp' with a periodic axis");
}

// walls.vtp holds each mesh's triangles, numbered on from the planes and cylinders.
TEST(MeshVtk, AMeshIsDrawnAsItsTriangles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vdem_test_mesh_vtk";
  std::filesystem::remove_all(dir);
  VtkSeriesWriter w(dir.string(), VtkEncoding::Ascii);
  Particles p;
  p.add(Vec3(0.0, 0.0, 0.2), Vec3::Zero(), 0.1, 1000.0, 0, 0);
  const TriangleMesh m = floor_mesh(1.0, 2, 0.0);
  w.write_walls({PlaneWall{Vec3(-1, 0, 0), Vec3::UnitX(), "side"}}, p, {}, {m});
  const auto data = test::read_vtp(dir / VtkSeriesWriter::kWallsFile);
  ASSERT_EQ(data->GetNumberOfCells(), 1 + 8);
  auto* index = data->GetCellData()->GetArray("wall_index");
  for (vtkIdType c = 1; c < data->GetNumberOfCells(); ++c) {
    EXPECT_EQ(index->GetTuple1(c), static_cast<double>(c));
    EXPECT_EQ(data->GetCell(c)->GetNumberOfPoints(), 3);
  }
}
