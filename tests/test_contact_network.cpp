// The contact network (ForceField::contact_network, VtkSeriesWriter::write_contacts): known
// two-sphere and sphere-wall contacts give their line and vertex cells with the forces the run
// applied (Newton's third law: a line's force is the force on i from j), sliding and sticking
// contacts are told apart, reporting changes nothing, and a settled frictional bed's floor
// carries its weight.
#include "io/scene_outputs.hpp"
#include "io/scene_yaml.hpp"
#include "io/vtk_output.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"
#include "test_vtk_helpers.hpp"

#include <gtest/gtest.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace vdem;

namespace {

// Two spheres (r = 5 mm, 2500 kg/m^3), the second above the first overlapping it by 0.1 mm, the
// first also 0.1 mm into a floor and moving along y at u (tangential to both contacts): LSD k_n =
// 1e4 N/m, e_n = 1 (no dashpot), linear friction k_t = k_n, no tangential dashpot, mu = 0.2.
// Symplectic Euler evaluates at the state it reports (velocity Verlet's last evaluation sees the
// half kick).
std::string two_spheres(double u, bool friction) {
  std::ostringstream s;
  s << "materials: [{name: m, density: 2500}]\n"
    << "contact: {law: linear_spring_dashpot, k_n: 1.0e4, e_n: 1.0"
    << (friction ? ", tangential: {law: linear, k_t_ratio: 1.0, damping: 0.0, friction: 0.2}" : "")
    << "}\n"
    << "walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]\n"
    << "particles:\n"
    << "  - {position: [0, 0, 0.0049], velocity: [0, " << u << ", 0], radius: 0.005, material: m}\n"
    << "  - {position: [0, 0, 0.0148], radius: 0.005, material: m}\n"
    << "neighbor_search: {method: all_pairs}\n"
    << "allow_initial_overlap: true\n"
    << "integrator: symplectic_euler\n"
    << "time_step: {value: 1.0e-5}\n"
    << "end_time: 1.0e-4\n";
  return s.str();
}

// The network at the initial state (after the engine's first evaluation), and the particles.
struct Initial {
  ContactNetwork net;
  Particles p;
};
Initial initial_network(const Scene& s) {
  Simulation sim = compose(s);
  Initial out;
  std::visit(
      [&](auto& e) {
        e.forces().contact_network(e.particles(), out.net);
        out.p = e.particles();
      },
      sim);
  return out;
}

} // namespace

TEST(ContactNetwork, TwoSpheresAndAWallGiveTheirContactsAndTheAppliedForces) {
  const double k = 1.0e4, delta = 1.0e-4, r = 0.005, dt = 1.0e-5;
  for (const double u : {0.01, 100.0}) { // sticks: k_t u dt = 1e-3 N < mu F_n; slides: 10 N
    const Initial in = initial_network(parse_scene(two_spheres(u, true), "two.yaml"));
    ASSERT_EQ(in.net.pairs.size(), 1u) << u;
    ASSERT_EQ(in.net.walls.size(), 1u) << u;
    const ContactRecord& c = in.net.pairs[0];
    ASSERT_EQ(c.i, 0u);
    ASSERT_EQ(c.j, 1u);
    // Geometry: the normal from j to i, the point in the middle of the overlap. Exact values
    // to a few ulps of the coordinates (1e-17 m); 1e-15 m and 1e-12 N, relative 1e-10, allow
    // for the rounding of the distance and of k delta.
    const Vec3 d = in.p.position[0] - in.p.position[1];
    EXPECT_NEAR((c.normal - d.normalized()).norm(), 0.0, 1e-15);
    EXPECT_NEAR(c.overlap, delta, 1e-15);
    EXPECT_NEAR((c.point - (in.p.position[0] - (r - 0.5 * delta) * c.normal)).norm(), 0.0, 1e-15);
    EXPECT_NEAR(c.normal_force, k * delta, 1e-10 * k * delta);
    // Newton's third law: the line's force is the force on i from j, all of i's pair force;
    // i's particle force is this plus its wall's; j has only this contact and feels -force.
    const ContactRecord& w = in.net.walls[0];
    EXPECT_LE((c.force() + w.force() - in.p.force[0]).norm(), 1e-12 * in.p.force[0].norm());
    EXPECT_LE((c.force() + in.p.force[1]).norm(), 1e-12 * in.p.force[1].norm());
    // The tangential force opposes the slip of i relative to j (+y) and lies in the plane.
    EXPECT_NEAR(c.tangential_force.dot(c.normal), 0.0, 1e-15);
    EXPECT_LT(c.tangential_force.y(), 0.0);
    const double cap = 0.2 * c.normal_force;
    if (u < 1.0) {
      // Sticking: the spring holds its first step's displacement, |F_t| = k_t u dt.
      EXPECT_FALSE(c.sliding);
      EXPECT_NEAR(c.tangential_force.norm(), k * u * dt, 1e-10 * k * u * dt);
      EXPECT_LT(c.tangential_force.norm(), cap);
    } else {
      EXPECT_TRUE(c.sliding);
      EXPECT_NEAR(c.tangential_force.norm(), cap, 1e-12 * cap); // at the Coulomb limit
    }
    // The wall contact: a vertex at the point r - delta/2 below the centre, the floor's normal,
    // j = the wall's index; sliding on the floor (mu = 0.2 against the same F_n) likewise.
    EXPECT_EQ(w.i, 0u);
    EXPECT_EQ(w.j, 0u);
    EXPECT_EQ(w.normal, Vec3::UnitZ());
    EXPECT_NEAR(w.overlap, delta, 1e-15);
    EXPECT_NEAR((w.point - Vec3(0.0, 0.0, 0.0049 - (r - 0.5 * delta))).norm(), 0.0, 1e-15);
    EXPECT_NEAR(w.normal_force, k * delta, 1e-10 * k * delta);
    EXPECT_EQ(w.sliding, u > 1.0);
  }
}

TEST(ContactNetwork, FrictionlessContactsHaveNoTangentialForceAndNeverSlide) {
  const Initial in = initial_network(parse_scene(two_spheres(100.0, false), "two.yaml"));
  ASSERT_EQ(in.net.pairs.size(), 1u);
  ASSERT_EQ(in.net.walls.size(), 1u);
  for (const ContactRecord& c : {in.net.pairs[0], in.net.walls[0]}) {
    EXPECT_EQ(c.tangential_force, Vec3::Zero()); // exactly: nothing computes one
    EXPECT_FALSE(c.sliding);
    EXPECT_NEAR(c.normal_force, 1.0, 1e-10);
  }
  EXPECT_LE((in.net.pairs[0].force() + in.p.force[1]).norm(), 1e-12);
}

TEST(ContactNetwork, ReportingChangesNothing) {
  // A sliding pair reported at every step runs bit for bit as one never reported.
  const Scene s = parse_scene(two_spheres(1.0, true), "two.yaml");
  const auto run = [&](bool report) {
    Simulation sim = compose(s);
    Particles out;
    std::size_t reported = 0;
    std::visit(
        [&](auto& e) {
          ContactNetwork net;
          e.run(s.end_time, [&](const auto& en) {
            if (report) {
              en.forces().contact_network(en.particles(), net);
              reported += net.pairs.size() + net.walls.size();
            }
            return true;
          });
          out = e.particles();
        },
        sim);
    if (report) {
      EXPECT_GT(reported, 0u);
    }
    return out;
  };
  const Particles a = run(false), b = run(true);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
}

TEST(ContactNetwork, WrittenAsLinesAndVerticesWithTheirArrays) {
  const Scene s = parse_scene(two_spheres(100.0, true), "two.yaml");
  const Initial in = initial_network(s);
  const fs::path dir = fs::temp_directory_path() / "vdem_test_contact_network";
  fs::remove_all(dir);
  VtkSeriesWriter w(dir.string(), VtkEncoding::Ascii, VtkSeriesWriter::kContactsBasename);
  w.write_contacts(0.25, in.p, in.net);
  ASSERT_EQ(w.collection_path(), (dir / "contacts.pvd").string());
  const vtkSmartPointer<vtkPolyData> d = test::read_vtp(dir / "contacts_000000.vtp");
  // Points: the two centres, then the wall contact's point. Cells: the vertex, then the line.
  ASSERT_EQ(d->GetNumberOfPoints(), 3);
  ASSERT_EQ(d->GetNumberOfCells(), 2);
  EXPECT_EQ(d->GetCellType(0), VTK_VERTEX);
  EXPECT_EQ(d->GetCellType(1), VTK_LINE);
  vtkCell* line = d->GetCell(1);
  EXPECT_EQ(line->GetPointId(0), 0);
  EXPECT_EQ(line->GetPointId(1), 1);
  double x[3];
  d->GetPoint(1, x);
  EXPECT_EQ(Vec3(x[0], x[1], x[2]), in.p.position[1]);
  d->GetPoint(2, x);
  EXPECT_EQ(Vec3(x[0], x[1], x[2]), in.net.walls[0].point);
  vtkCellData* cd = d->GetCellData();
  const auto value = [&](const char* name, vtkIdType cell, int comp = 0) {
    vtkDataArray* a = cd->GetArray(name);
    EXPECT_NE(a, nullptr) << name;
    return a ? a->GetComponent(cell, comp) : std::nan("");
  };
  const ContactRecord& pc = in.net.pairs[0];
  const ContactRecord& wc = in.net.walls[0];
  // VTK writes doubles in ASCII with 17 significant digits: the values come back to 1e-15
  // (of forces near 1 N; the point and the overlap to their own magnitudes).
  for (vtkIdType cell = 0; cell < 2; ++cell) {
    const ContactRecord* c = cell == 0 ? &wc : &pc;
    EXPECT_NEAR(value("normal_force", cell), c->normal_force, 1e-15 * std::abs(c->normal_force));
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(value("force", cell, k), c->force()[k], 1e-15);
      EXPECT_NEAR(value("tangential_force", cell, k), c->tangential_force[k], 1e-15);
      EXPECT_NEAR(value("normal_force_vector", cell, k), c->normal_force * c->normal[k], 1e-15);
      EXPECT_NEAR(value("normal", cell, k), c->normal[k], 1e-15);
      EXPECT_NEAR(value("contact_point", cell, k), c->point[k], 1e-17);
    }
    EXPECT_NEAR(value("overlap", cell), c->overlap, 1e-19);
    EXPECT_EQ(value("sliding", cell), 1.0);
  }
  EXPECT_EQ(value("id_i", 0), static_cast<double>(in.p.id[0]));
  EXPECT_EQ(value("id_j", 0), -1.0);
  EXPECT_EQ(value("wall", 0), 0.0);
  EXPECT_EQ(value("id_i", 1), static_cast<double>(in.p.id[0]));
  EXPECT_EQ(value("id_j", 1), static_cast<double>(in.p.id[1]));
  EXPECT_EQ(value("wall", 1), -1.0);
  fs::remove_all(dir);
}

TEST(ContactNetwork, SettledFrictionalBedStandsOnItsFloor) {
  // data/scenes/contact_network.yaml: 45 spheres settled in a box with friction. At rest the
  // contact forces on the bed balance its weight; the pair forces cancel (the third law), so
  // what the walls exert does: the floor's normal forces plus the side walls' friction (which
  // carries part of the weight, as in a silo). With frictionless walls the floor's normal
  // forces alone carry it. Rest is measured: the tolerance is the residual sum |sum m a_z|
  // (the bed's momentum still changing), plus 1e-9 M g for the sums' rounding.
  std::ifstream f(std::string(VDEM_DATA_ROOT) + "/data/scenes/contact_network.yaml");
  std::stringstream text;
  text << f.rdbuf();
  for (const double wall_mu : {0.3, 0.0}) {
    std::string yaml = text.str();
    const std::string from = "friction_wall: 0.3";
    yaml.replace(yaml.find(from), from.size(), "friction_wall: " + std::to_string(wall_mu));
    Scene s = parse_scene(yaml, "contact_network.yaml");
    s.outputs = {};
    Simulation sim = compose(s);
    std::visit(
        [&](auto& e) {
          e.run(s.end_time);
          const Particles& p = e.particles();
          double weight = 0.0, residual = 0.0, ke = 0.0;
          for (std::size_t i = 0; i < p.size(); ++i) {
            weight += p.mass[i] * 9.81;
            residual += p.mass[i] * p.acceleration[i].z();
            ke += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
          }
          ContactNetwork net;
          e.forces().contact_network(p, net);
          double floor_normal = 0.0, side_friction = 0.0;
          int sliding = 0;
          for (const ContactRecord& c : net.walls) {
            if (c.j == 0)
              floor_normal += c.normal_force;
            else
              side_friction += c.tangential_force.z();
            sliding += c.sliding;
          }
          for (const ContactRecord& c : net.pairs)
            sliding += c.sliding;
          const double tol = std::abs(residual) + 1e-9 * weight;
          // At rest: a kinetic energy below 1e-6 of M g d (d = 10 mm), 5.8e-9 J; measured at
          // t = 3 s 7.7e-12 J (frictional walls) and 2.2e-10 J (frictionless), a sphere or two
          // still rolling on the floor at 1e-4 m/s, which no rolling resistance stops.
          EXPECT_LT(ke, 1e-6 * weight * 0.01) << "the bed is not at rest; mu_wall " << wall_mu;
          EXPECT_NEAR(floor_normal + side_friction, weight, tol) << wall_mu;
          if (wall_mu == 0.0) {
            EXPECT_EQ(side_friction, 0.0);
          }
          std::printf("bed, mu_wall %.1f: %zu pair and %zu wall contacts, %d sliding; weight "
                      "%.9g N, floor %.9g N, side walls' friction %.9g N, |sum m a_z| %.3g N, "
                      "kinetic energy %.3g J\n",
                      wall_mu, net.pairs.size(), net.walls.size(), sliding, weight, floor_normal,
                      side_friction, std::abs(residual), ke);
        },
        sim);
  }
}
