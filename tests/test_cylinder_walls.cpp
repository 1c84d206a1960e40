// Cylinder walls (walls/cylinder.hpp): a drum or pipe holds its particles inside, a post keeps
// them outside, and either may turn about its axis. A sphere bouncing on the inside or the
// outside of a cylinder, across its axis, is the sphere bouncing on a plane (the distance to the
// wall and the normal are the plane's along that line); a frictionless drum keeps the angular
// momentum about its axis; a turning drum carries what friction holds on its wall round with it,
// and its work closes the energy balance.
#include "io/scene_yaml.hpp"
#include "io/vtk_output.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"
#include "test_vtk_helpers.hpp"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

using namespace vdem;

namespace {

// The cylinders' axis and the direction across it that gravity pulls against: neither along a
// coordinate axis, so no rounding is spared.
const Vec3 kAxis = Vec3(1, 2, 2) / 3.0;
const Vec3 kUp = Vec3(2, 1, -2) / 3.0; // kAxis . kUp = 0
const Vec3 kSide = kAxis.cross(kUp);
const Vec3 kBase(0.01, -0.02, 0.03); // the floor's point: the drum's bottom, the post's top
constexpr double kG = 9.81, kRadius = 0.005, kWallRadius = 0.05;
constexpr double kPi = std::numbers::pi;

std::string vec(const Vec3& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z());
}

// The wall as a plane, a drum whose bottom is that plane's point, or a post whose top is.
std::string wall_text(const std::string& kind, double omega = 0.0) {
  if (kind == "plane")
    return fmt::format("{{plane: {{point: {}, normal: {}}}}}", vec(kBase), vec(kUp));
  const bool inside = kind == "inside";
  const Vec3 centre = kBase + (inside ? kWallRadius : -kWallRadius) * kUp;
  return fmt::format("{{cylinder: {{point: {}, axis: {}, radius: {}, side: {}, name: drum, "
                     "angular_velocity: {}}}}}",
                     vec(centre), vec(kAxis), kWallRadius, inside ? "inside" : "outside", omega);
}

std::string scene_text(const std::string& walls, const std::string& contact,
                       const std::string& particles, const std::string& integrator, double end_time,
                       const Vec3& gravity, bool energy = false, double dt = 1.0e-6) {
  return fmt::format(R"(gravity: {}
materials: [{{name: glass, density: 2500, youngs_modulus: 7.0e8, poisson_ratio: 0.25}}]
contact: {}
walls: [{}]
particles: [{}]
integrator: {}
time_step: {{value: {}}}
end_time: {}
allow_initial_overlap: true
energy: {}
)",
                     vec(gravity), contact, walls, particles, integrator, dt, end_time,
                     energy ? "true" : "false");
}

std::string particle(const Vec3& x, const Vec3& v, const Vec3& w = Vec3::Zero()) {
  return fmt::format("{{position: {}, velocity: {}, angular_velocity: {}, radius: {}, material: "
                     "glass}}",
                     vec(x), vec(v), vec(w), kRadius);
}

using Sample = test::FirstParticleSample;
using Trace = test::FirstParticleTrace;
Trace run(const std::string& text, const std::string& name) {
  return test::trace_first_particle(text, name);
}

const char* const kLinear = "{k_n: 1.0e5, e_n: 0.8}";
const char* const kHertz = "{law: hertz, e_n: 0.8}";

using Combination = std::tuple<std::string, std::string, std::string>; // law, integrator, side

class CylinderBounce : public ::testing::TestWithParam<Combination> {};

// A sphere dropped onto the bottom of a drum, or onto the top of a post, along the line across
// the axis through its centre, bounces as on the plane tangent there: along that line the
// distance to the wall is the plane's and the normal is the plane's, so the runs differ by the
// rounding of the two distance formulas only (sqrt of a square against a dot product, some
// 1e-17 m per evaluation). Every step, 0.25 s of bounces (four impacts), the sphere stays on
// the line to 1e-12 m, and the height above the wall and the velocity along the normal agree
// within what that rounding can make of them:
// - linear law: 1e-12 m and 1e-9 m/s (measured up to 1.0e-14 m and 6.2e-11 m/s);
// - Hertz, fixed steps: 1e-10 m and 1e-7 m/s (measured up to 1.5e-11 m and 1.8e-8 m/s; the plane
//   moved by 3e-17 m differs from itself by as much, 3.2e-11 m and 3.9e-8 m/s for velocity
//   Verlet);
// - Hertz, event_rk4: 1e-8 m and 1e-4 m/s (measured 1.7e-9 m and 2.8e-5 m/s). Its first stage
//   after a located contact start evaluates the dashpot, c delta^(1/4) d(delta)/dt, at an
//   overlap of the order of the distance's rounding, where delta^(1/4) turns 1e-17 m into a
//   velocity change of 3e-8 m/s in that step (the plane's rounding there is some 1e-20 m); a
//   later impact then starts some 2e-9 s apart, at 1e4 m/s^2.
TEST_P(CylinderBounce, IsTheBounceOnThePlaneTangentToIt) {
  const auto& [law, integrator, side] = GetParam();
  const char* contact = law == "linear" ? kLinear : kHertz;
  const Vec3 x0 = kBase + 0.02 * kUp;
  const std::string p = particle(x0, Vec3::Zero());
  const double end = 0.25;
  const Trace plane =
      run(scene_text(wall_text("plane"), contact, p, integrator, end, -kG * kUp), "plane.yaml");
  const Trace cyl =
      run(scene_text(wall_text(side), contact, p, integrator, end, -kG * kUp), side + ".yaml");
  ASSERT_EQ(plane.steps.size(), cyl.steps.size());
  ASSERT_GT(plane.steps.size(), 200000u);
  double dh = 0, dv = 0, off = 0, lowest = 1.0;
  for (std::size_t k = 0; k < cyl.steps.size(); ++k) {
    const Sample &a = cyl.steps[k], &b = plane.steps[k];
    const double h = (a.x - kBase).dot(kUp);
    dh = std::max(dh, std::abs(h - (b.x - kBase).dot(kUp)));
    dv = std::max(dv, std::abs((a.v - b.v).dot(kUp)));
    off = std::max(off, (a.x - kBase - h * kUp).norm());
    lowest = std::min(lowest, h);
  }
  std::printf("%s %s %s: max |h - h_plane| %.3g m, |v_n - v_n,plane| %.3g m/s, off the line "
              "%.3g m; lowest centre %.6g m (radius %g)\n",
              law.c_str(), integrator.c_str(), side.c_str(), dh, dv, off, lowest, kRadius);
  EXPECT_LT(lowest, kRadius); // it did touch
  const bool hertz = law == "hertz", located = integrator == "event_rk4";
  EXPECT_LT(dh, !hertz ? 1e-12 : located ? 1e-8 : 1e-10);
  EXPECT_LT(dv, !hertz ? 1e-9 : located ? 1e-4 : 1e-7);
  EXPECT_LT(off, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, CylinderBounce,
                         ::testing::Combine(::testing::Values("linear", "hertz"),
                                            ::testing::Values("symplectic_euler", "velocity_verlet",
                                                              "adams_bashforth_mfix", "event_rk4"),
                                            ::testing::Values("inside", "outside")),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param) + "_" +
                                  std::get<2>(info.param);
                         });

// Without gravity or friction a drum's force on a sphere is along the sphere's offset from the
// axis, so it exerts no torque about the axis: the angular momentum about it is conserved. A
// sphere launched across the drum, off the centre and along the axis too, bounces off the wall
// about 20 times; velocity Verlet keeps the axial angular momentum x_n x v_n exactly in exact
// arithmetic (for a force across the axis, x_n x v_n = x_n x v_{n+1/2}, which the drift keeps):
// here to the rounding of 1.5e6 steps of positions of 0.05 m (limit 1e-10 of it, where one
// tangential part of the wall force of 1e-6 of it would change it by some 1e-3). The energy of an
// elastic run returns to its start after each impact within the scheme's error at omega_n dt =
// 0.28 (measured 2e-5 of it; limit 1e-4).
TEST(CylinderDrum, AFrictionlessDrumKeepsTheAngularMomentumAboutItsAxis) {
  const Vec3 centre = kBase + kWallRadius * kUp;
  const Vec3 x0 = centre + 0.01 * kSide, v0 = 1.0 * kUp + 0.25 * kSide + 0.05 * kAxis;
  const std::string text = scene_text(wall_text("inside"), "{k_n: 1.0e5, e_n: 1.0}",
                                      particle(x0, v0), "velocity_verlet", 1.5, Vec3::Zero());
  const Trace r = run(text, "drum_gas.yaml");
  const auto axial = [&](const Sample& s) { return (s.x - centre).cross(s.v).dot(kAxis); };
  const double l0 = (x0 - centre).cross(v0).dot(kAxis), e0 = v0.squaredNorm();
  double dl = 0, de = 0, rim = 0;
  int impacts = 0;
  bool touching = false;
  for (const Sample& s : r.steps) {
    dl = std::max(dl, std::abs(axial(s) - l0));
    const double d = (s.x - centre - (s.x - centre).dot(kAxis) * kAxis).norm();
    rim = std::max(rim, d);
    const bool now = d > kWallRadius - kRadius;
    impacts += now && !touching;
    touching = now;
    if (!touching)
      de = std::max(de, std::abs(s.v.squaredNorm() - e0) / e0);
  }
  std::printf("%d impacts: |L_axis - L0| / |L0| = %.3g, free-flight |v^2 - v0^2| / v0^2 = %.3g, "
              "deepest reach %.6g m of %.6g\n",
              impacts, dl / std::abs(l0), de, rim, kWallRadius - kRadius);
  EXPECT_GE(impacts, 15);
  EXPECT_LT(dl, 1e-10 * std::abs(l0));
  EXPECT_LT(de, 1e-4);
  // The axial velocity never changes, the normal being across the axis, but for the rounding of
  // the normal (1e-16 of 18 velocity jumps of 2 m/s: measured 8.8e-15 m/s; limit 1e-13).
  EXPECT_NEAR(r.steps.back().v.dot(kAxis), 0.05, 1e-13);
}

// Frictionless, a turning drum is a drum at rest, bit for bit: its surface's motion enters no
// frictionless contact.
TEST(CylinderDrum, AFrictionlessTurningDrumIsADrumAtRestToTheBit) {
  const Vec3 x0 = kBase + 0.02 * kUp + 0.01 * kSide;
  const std::string p = particle(x0, 0.1 * kSide);
  const Trace turning =
      run(scene_text(wall_text("inside", 30.0), kLinear, p, "velocity_verlet", 0.1, -kG * kUp),
          "turning.yaml");
  const Trace still =
      run(scene_text(wall_text("inside", 0.0), kLinear, p, "velocity_verlet", 0.1, -kG * kUp),
          "still.yaml");
  ASSERT_EQ(turning.steps.size(), still.steps.size());
  for (std::size_t k = 0; k < still.steps.size(); ++k) {
    ASSERT_EQ(turning.steps[k].x, still.steps[k].x) << "step " << k;
    ASSERT_EQ(turning.steps[k].v, still.steps[k].v) << "step " << k;
  }
}

// A drum turning at omega with omega^2 rho = 4 g (rho = R - r, the centre's circle) holds a
// sphere on its wall all the way round: the tangential force it needs, g sin(theta) / (omega^2
// rho + g cos(theta)) of the normal force, peaks at 0.258, below mu = 0.5. That force's torque
// about the centre would roll the sphere down the wall: a rolling resistance of mu_r = 0.5 (EPSD,
// its torque capped at mu_r r F_n) holds that too. Set at the bottom moving with the wall, the
// sphere turns with it, three turns: its centre keeps to the angle omega t within the springs'
// give (the tangential stretch F_t / k_t, the rolling spring's r M / k_r and the normal overlap's
// swing 2 m g / k_n, some 8e-7 m together here; limit 2e-6 m over rho) and its spin to the
// drum's (limit 1e-3 of it). Without the rolling resistance the sphere rolls back down the
// turning wall, and without friction it slides back: the test sees both.
TEST(CylinderDrum, ASphereOnTheWallOfATurningDrumTurnsWithIt) {
  const double rho = kWallRadius - kRadius, omega = std::sqrt(4.0 * kG / rho);
  const double mass = 2500.0 * 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const Vec3 centre = kBase + kWallRadius * kUp;
  const double delta = mass * (omega * omega * rho + kG) / 1.0e5; // pressed at the bottom
  const Vec3 x0 = centre - (rho + delta) * kUp;
  const Vec3 v0 = omega * kAxis.cross(x0 - centre);
  const double period = 2.0 * kPi / omega, end = 3.0 * period;
  const auto text = [&](const std::string& contact) {
    return scene_text(wall_text("inside", omega), contact, particle(x0, v0, omega * kAxis),
                      "velocity_verlet", end, -kG * kUp);
  };
  const std::string rough = "{k_n: 1.0e5, e_n: 0.5, tangential: {law: linear, k_t_ratio: 0.8, "
                            "damping: 0.5, friction: 0.5}";
  const Trace held =
      run(text(rough + ", rolling: {law: epsd, friction: 0.5, damping: 0.3}}"), "drum_rough.yaml");
  const auto angle_error = [&](const Trace& r) {
    double worst = 0.0;
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
      const double t = static_cast<double>(k + 1) * 1.0e-6;
      const Vec3 d = r.steps[k].x - centre;
      const Vec3 start = (x0 - centre).normalized();
      const Vec3 expected = std::cos(omega * t) * start + std::sin(omega * t) * kAxis.cross(start);
      worst = std::max(worst, (d - d.dot(kAxis) * kAxis).normalized().cross(expected).norm());
    }
    return worst;
  };
  double spin = 0.0;
  for (const Sample& s : held.steps)
    spin = std::max(spin, (s.w - omega * kAxis).norm());
  const double lag = angle_error(held);
  std::printf("omega %.6g rad/s, %zu steps: largest angle off omega t %.3g rad (give / rho = "
              "%.3g), spin off the drum's %.3g rad/s\n",
              omega, held.steps.size(), lag, 2e-6 / rho, spin);
  EXPECT_LT(lag, 2e-6 / rho);
  EXPECT_LT(spin, 1e-3 * omega);
  const Trace rolled = run(text(rough + "}"), "drum_rolling.yaml");
  EXPECT_GT(angle_error(rolled), 0.1);
  const Trace slid = run(scene_text(wall_text("inside", omega), "{k_n: 1.0e5, e_n: 0.5}",
                                    particle(x0, v0), "velocity_verlet", end, -kG * kUp),
                         "drum_smooth.yaml");
  EXPECT_GT(angle_error(slid), 0.1);
}

// A sphere set down at rest at the bottom of a turning drum is dragged up its wall, rolls back,
// rocks and settles, with rolling resistance too: the drum's work on it (force times its
// surface's velocity at the contact, rolling torque times its spin) closes the energy balance
// the engine keeps, to the first-order error the friction jump gives at this step (the belt's
// test, test_moving_walls.cpp: below 1e-4 of the work).
TEST(CylinderDrum, TheTurningDrumsWorkClosesTheEnergyBalance) {
  const Vec3 centre = kBase + kWallRadius * kUp;
  const double mass = 2500.0 * 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const double rho = kWallRadius - kRadius - mass * kG / 1.0e5;
  for (const char* rolling : {"", ", rolling: {law: epsd, friction: 0.1}"}) {
    const std::string contact = fmt::format(
        "{{k_n: 1.0e5, e_n: 0.5, tangential: {{law: linear, k_t_ratio: 0.8, damping: 0.5, "
        "friction: 0.4}}{}}}",
        rolling);
    const Trace r = run(scene_text(wall_text("inside", 3.0), contact,
                                   particle(centre - rho * kUp, Vec3::Zero()), "velocity_verlet",
                                   0.3, -kG * kUp, true),
                        "drum_energy.yaml");
    ASSERT_TRUE(r.energy);
    const EnergyBalance& e = *r.energy;
    std::printf("rolling '%s': drum's work %.6g J, kinetic %.6g + %.6g, potential %.6g, "
                "dissipated %.6g (rolling %.3g), error %.3g J\n",
                rolling, e.boundary_work, e.kinetic_translational, e.kinetic_rotational,
                e.potential, e.dissipated(), e.rolling, e.error());
    EXPECT_GT(e.boundary_work, 0.0);
    double climbed = 0.0;
    for (const Sample& s : r.steps)
      climbed = std::max(climbed, (s.x - kBase).dot(kUp) - (kWallRadius - rho));
    EXPECT_GT(climbed, 1e-4); // dragged up the wall
    if (*rolling) {
      EXPECT_GT(e.rolling, 0.0);
    }
    EXPECT_LT(std::abs(e.error()), 1e-4 * e.boundary_work);
  }
}

// With friction the step checks assume a sphere can reach the fastest wall's surface speed,
// omega R.
TEST(CylinderDrum, TheReachableSpeedIncludesTheDrumsSurface) {
  const Vec3 x0 = kBase + 0.02 * kUp;
  const std::string rough =
      "{k_n: 1.0e5, e_n: 0.5, tangential: {law: linear, k_t_ratio: 0.8, friction: 0.5}}";
  const Scene turning =
      parse_scene(scene_text(wall_text("inside", 4.0), rough, particle(x0, Vec3::Zero()),
                             "velocity_verlet", 0.1, -kG * kUp),
                  "turning.yaml");
  const Scene still =
      parse_scene(scene_text(wall_text("inside", 0.0), rough, particle(x0, Vec3::Zero()),
                             "velocity_verlet", 0.1, -kG * kUp),
                  "still.yaml");
  EXPECT_TRUE(scene_has_moving_surfaces(turning));
  EXPECT_FALSE(scene_has_moving_surfaces(still));
  // The drop within the drum is bounded by it alone: from 0.02 m above its bottom to r above.
  EXPECT_NEAR(max_drop(still, x0, kRadius), 0.02 - kRadius, 1e-15);
  EXPECT_DOUBLE_EQ(reachable_speed(turning, turning.particles[0]),
                   reachable_speed(still, still.particles[0]) + 4.0 * kWallRadius);
}

// Many spheres settling in a drum with every search give one result: the wall candidates of a
// search find the cylinder contacts the all-pairs loop finds.
TEST(CylinderDrum, EverySearchFindsTheSameCylinderContacts) {
  const Vec3 centre = kBase + kWallRadius * kUp;
  std::string ps;
  for (int k = 0; k < 12; ++k) {
    const double a = 2.0 * kPi * k / 12.0;
    const Vec3 x =
        centre + 0.03 * (std::cos(a) * kUp + std::sin(a) * kSide) + 0.004 * (k % 3) * kAxis;
    ps += (k ? ", " : "") + particle(x, 0.2 * std::sin(3.0 * a) * kSide);
  }
  std::vector<std::vector<Vec3>> finals;
  for (const char* method : {"all_pairs", "cell_list", "verlet_list"}) {
    std::string text =
        scene_text(wall_text("inside"), kLinear, ps, "velocity_verlet", 0.3, -kG * kUp);
    text += fmt::format("neighbor_search: {{method: {}}}\n", method);
    finals.push_back(test::final_positions(text, "drum_bed.yaml"));
  }
  for (std::size_t m = 1; m < finals.size(); ++m)
    for (std::size_t i = 0; i < finals[0].size(); ++i)
      EXPECT_LT((finals[m][i] - finals[0][i]).norm(), 1e-12) << "search " << m << " sphere " << i;
  // They have settled into the drum: every centre within it, the lowest near its bottom.
  double lowest = 1.0;
  for (const Vec3& x : finals[0]) {
    const Vec3 d = x - centre;
    EXPECT_LT((d - d.dot(kAxis) * kAxis).norm(), kWallRadius - 0.9 * kRadius);
    lowest = std::min(lowest, (x - kBase).dot(kUp));
  }
  EXPECT_LT(lowest, 1.1 * kRadius);
}

// Refused with the key: a bad side, a zero axis, a radius that is not positive, a sphere outside
// its drum or overlapping it, a cylinder across a periodic axis.
TEST(CylinderYaml, BadCylindersAreRefusedWithTheirKey) {
  const Vec3 x0 = kBase + 0.02 * kUp;
  const auto refused = [&](const std::string& walls, const std::string& p, const std::string& extra,
                           const std::string& expected) {
    std::string text = scene_text(walls, kLinear, p, "velocity_verlet", 0.1, -kG * kUp) + extra;
    const std::string allow = "allow_initial_overlap: true";
    text.replace(text.find(allow), allow.size(), "allow_initial_overlap: false");
    try {
      const Scene s = parse_scene(text, "bad_cylinder.yaml");
      ADD_FAILURE() << "accepted: " << walls << extra;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  const std::string ok = particle(x0, Vec3::Zero());
  refused("{cylinder: {point: [0, 0, 0], axis: [0, 0, 1], radius: 1, side: within}}", ok, "",
          "walls[0].cylinder.side: must be inside");
  refused("{cylinder: {point: [0, 0, 0], axis: [0, 0, 0], radius: 1, side: inside}}", ok, "",
          "walls[0].cylinder.axis: must not be the zero vector");
  refused("{cylinder: {point: [0, 0, 0], axis: [0, 0, 1], radius: -1, side: inside}}", ok, "",
          "walls[0].cylinder.radius: must be > 0");
  refused("{cylinder: {point: [0, 0, 0], axis: [0, 0, 1], side: inside}}", ok, "",
          "walls[0].cylinder.radius: missing required key");
  refused("{cylinder: {point: [0, 0, 0], axis: [0, 0, 1], radius: 1, side: inside, spin: 2}}", ok,
          "", "walls[0].cylinder.spin: unknown key");
  // The sphere 0.02 m above the post's top is outside a drum of radius 0.01 about that line.
  refused(fmt::format("{{cylinder: {{point: {}, axis: {}, radius: 0.01, side: inside}}}}",
                      vec(kBase - 0.05 * kUp), vec(kAxis)),
          ok, "", "particles[0].position: centre is outside the cylinder 'walls[0]'");
  refused(fmt::format("{{cylinder: {{point: {}, axis: {}, radius: 0.018, side: outside, name: "
                      "post}}}}",
                      vec(kBase), vec(kAxis)),
          ok, "", "particles[0].position: overlaps cylinder 'post' at start");
  refused("{plane: {point: [0, 0, 0], normal: [0, 0, 1], opening: -0.1}}", ok, "",
          "walls[0].plane.opening: must be > 0");
  refused("{cylinder: {point: [0, 0, 0], axis: [0, 0, 1], radius: 1, side: inside, name: pipe}}",
          particle(Vec3(0, 0, 0.5), Vec3::Zero()), "periodic: {x: [-1, 1]}\n",
          "periodic.x: cylinder 'pipe' has an axis (0, 0, 1) not along x");
}

// walls.vtp draws a cylinder as a band of quads on its surface, with its wall index after the
// planes' and its surface velocity.
TEST(CylinderVtk, ACylinderIsDrawnAsABandOfQuadsWithItsSurfaceVelocity) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "vdem_test_cylinder_vtk";
  std::filesystem::remove_all(dir);
  VtkSeriesWriter w(dir.string(), VtkEncoding::Ascii);
  Particles p;
  p.add(Vec3(0.0, 0.0, 0.2), Vec3::Zero(), 0.1, 1000.0, 0, 0);
  CylinderWall c;
  c.point = Vec3(0.0, 0.0, 0.0);
  c.axis = Vec3::UnitX();
  c.radius = 0.5;
  c.angular_velocity = 2.0;
  w.write_walls({PlaneWall{Vec3::Zero(), Vec3::UnitZ(), "floor"}}, p, {c});
  const auto data = test::read_vtp(dir / VtkSeriesWriter::kWallsFile);
  ASSERT_EQ(data->GetNumberOfCells(), 1 + VtkSeriesWriter::kCylinderSides);
  auto* index = data->GetCellData()->GetArray("wall_index");
  auto* surface = data->GetCellData()->GetArray("surface_velocity");
  ASSERT_NE(index, nullptr);
  ASSERT_NE(surface, nullptr);
  for (vtkIdType k = 1; k < data->GetNumberOfCells(); ++k) {
    EXPECT_EQ(index->GetTuple1(k), 1.0);
    vtkCell* cell = data->GetCell(k);
    ASSERT_EQ(cell->GetNumberOfPoints(), 4);
    for (int q = 0; q < 4; ++q) {
      double x[3];
      data->GetPoint(cell->GetPointId(q), x);
      EXPECT_NEAR(std::hypot(x[1], x[2]), 0.5, 1e-12);
    }
    // The surface speed at a quad's centre: omega times its distance from the axis, R cos(pi/n).
    double u[3];
    surface->GetTuple(k, u);
    EXPECT_NEAR(std::hypot(u[0], u[1], u[2]),
                2.0 * 0.5 * std::cos(kPi / VtkSeriesWriter::kCylinderSides), 1e-12);
    EXPECT_NEAR(u[0], 0.0, 1e-15);
  }
  std::filesystem::remove_all(dir);
}

} // namespace

namespace {

// A plate: a plane with a circular opening (PlaneWall::opening), two-sided. Its distance and
// normal are continuous across the rim (the face's |h| and +-n meet the rim's as rho -> a), and
// it holds on either side.
TEST(Plate, DistanceAndNormalAreContinuousAcrossTheRim) {
  PlaneWall w{Vec3(0.1, 0.2, 0.3), kUp, "plate"};
  w.opening = 0.02;
  for (const double h : {0.003, -0.004}) {
    const Vec3 out = w.point + 0.02 * kSide + h * kUp;
    const Vec3 in = w.point + (0.02 - 1e-9) * kSide + h * kUp;
    EXPECT_NEAR(w.distance(out), std::abs(h), 1e-15);
    EXPECT_NEAR(w.distance(in), std::abs(h), 1e-12);
    EXPECT_LT((w.normal_at(out) - w.normal_at(in)).norm(), 1e-6);
    EXPECT_LT((w.normal_at(out) - (h > 0 ? kUp : Vec3(-kUp))).norm(), 1e-15);
  }
  // Inside the opening, the rim: a centre on the plate's plane at rho from the opening's centre
  // is a - rho from it, pushed toward the axis.
  const Vec3 x = w.point + 0.015 * kAxis;
  EXPECT_NEAR(w.distance(x), 0.005, 1e-15);
  EXPECT_LT((w.normal_at(x) + kAxis).norm(), 1e-12);
}

// On the plate's face, away from the opening, a sphere bounces as on the plane (to the rounding
// of |h| against the plane's formula: limits as for the cylinders'); through an opening wider than
// it, it falls freely and touches nothing; thrown up at the plate from below, it bounces back.
TEST(Plate, BouncesOnItsFaceFallsThroughItsOpeningAndHoldsFromBelow) {
  const auto plate = [](double opening) {
    return fmt::format("{{plane: {{point: {}, normal: {}, opening: {}}}}}", vec(kBase), vec(kUp),
                       opening);
  };
  const Vec3 above = kBase + 0.03 * kSide + 0.02 * kUp; // over the face, 0.03 m from the centre
  const std::string p = particle(above, Vec3::Zero());
  const Trace on_plane =
      run(scene_text(wall_text("plane"), kLinear, p, "velocity_verlet", 0.25, -kG * kUp), "p.yaml");
  const Trace on_plate =
      run(scene_text(plate(0.02), kLinear, p, "velocity_verlet", 0.25, -kG * kUp), "q.yaml");
  ASSERT_EQ(on_plane.steps.size(), on_plate.steps.size());
  double dh = 0.0, lowest = 1.0;
  for (std::size_t k = 0; k < on_plate.steps.size(); ++k) {
    const double h = (on_plate.steps[k].x - kBase).dot(kUp);
    dh = std::max(dh, std::abs(h - (on_plane.steps[k].x - kBase).dot(kUp)));
    lowest = std::min(lowest, h);
  }
  EXPECT_LT(lowest, kRadius);
  EXPECT_LT(dh, 1e-12);
  // Through the middle of a 0.02 m opening: a free fall, h = 0.02 - g t^2 / 2, to the rounding of
  // 2e5 steps of positions of 0.2 m (measured 3.5e-13 m).
  const Trace through =
      run(scene_text(plate(0.02), kLinear, particle(kBase + 0.02 * kUp, Vec3::Zero()),
                     "velocity_verlet", 0.2, -kG * kUp),
          "through.yaml");
  double fall = 0.0;
  for (std::size_t k = 0; k < through.steps.size(); ++k) {
    const double t = static_cast<double>(k + 1) * 1.0e-6;
    fall =
        std::max(fall, std::abs((through.steps[k].x - kBase).dot(kUp) - (0.02 - 0.5 * kG * t * t)));
  }
  EXPECT_LT((through.steps.back().x - kBase).dot(kUp), -0.1); // well below the plate
  EXPECT_LT(fall, 1e-12);
  // From below at 0.5 m/s, no gravity: back down at e_n of it (the linear law's restitution,
  // within velocity Verlet's error at dt = 0.09 of the collision time: measured 1.0e-3 of it).
  const Trace below = run(scene_text(plate(0.02), "{k_n: 1.0e5, e_n: 0.8}",
                                     particle(kBase + 0.03 * kSide - 0.01 * kUp, 0.5 * kUp),
                                     "velocity_verlet", 0.05, Vec3::Zero()),
                          "below.yaml");
  EXPECT_NEAR(below.steps.back().v.dot(kUp), -0.4, 3e-3 * 0.4);
  EXPECT_LT((below.steps.back().x - kBase).dot(kUp), -0.01);
}

// walls.vtp draws a plate as quads around its opening, none over it.
TEST(Plate, IsDrawnAroundItsOpening) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vdem_test_plate_vtk";
  std::filesystem::remove_all(dir);
  VtkSeriesWriter w(dir.string(), VtkEncoding::Ascii);
  Particles p;
  p.add(Vec3(0.0, 0.0, 0.5), Vec3::Zero(), 0.1, 1000.0, 0, 0);
  p.add(Vec3(1.0, 1.0, 0.5), Vec3::Zero(), 0.1, 1000.0, 0, 1);
  p.add(Vec3(-1.0, -1.0, 0.5), Vec3::Zero(), 0.1, 1000.0, 0, 2);
  PlaneWall plate{Vec3::Zero(), Vec3::UnitZ(), "floor"};
  plate.opening = 0.3;
  w.write_walls({plate}, p);
  const auto data = test::read_vtp(dir / VtkSeriesWriter::kWallsFile);
  ASSERT_EQ(data->GetNumberOfCells(), VtkSeriesWriter::kCylinderSides);
  double inner = 1e9, outer = 0.0;
  for (vtkIdType k = 0; k < data->GetNumberOfPoints(); ++k) {
    double x[3];
    data->GetPoint(k, x);
    EXPECT_NEAR(x[2], 0.0, 1e-12);
    inner = std::min(inner, std::hypot(x[0], x[1]));
    outer = std::max(outer, std::hypot(x[0], x[1]));
  }
  EXPECT_NEAR(inner, 0.3, 1e-12);
  EXPECT_GT(outer, 1.0);
  std::filesystem::remove_all(dir);
}

} // namespace
