// The VTK series read back with VTK's own readers: points, arrays and times must be the
// simulation state that was written, in both encodings; the walls are polygons on their planes.
#include "io/scene_outputs.hpp"
#include "io/scene_yaml.hpp"
#include "io/vtk_output.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"
#include "test_vtk_helpers.hpp"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace vdem;

namespace {

Particles sample_particles() {
  Particles p;
  p.add(Vec3(0.1, 0.2, 0.3), Vec3(1.0, -2.0, 0.5), 0.01, 2500.0, 0, 7);
  p.add(Vec3(-0.4, 0.25, 1.125), Vec3(0.0, 0.0, -3.0), 0.02, 2500.0, 0, 3);
  p.add(Vec3(1.0 / 3.0, 2.0 / 3.0, 1e-7), Vec3(1e-9, 0.0, 0.0), 0.005, 1000.0, 0, 11);
  p.force[1] = Vec3(0.0, 0.0, 12.5);
  p.contacts[1] = 2;
  return p;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vdem_test_" + name);
  fs::remove_all(d);
  return d;
}

} // namespace

class VtkRoundTrip : public ::testing::TestWithParam<VtkEncoding> {};

TEST_P(VtkRoundTrip, FramesHoldTheStateAndThePvdTheTimes) {
  const fs::path dir = fresh_dir(GetParam() == VtkEncoding::Ascii ? "vtk_ascii" : "vtk_binary");
  VtkSeriesWriter w(dir.string(), GetParam());
  Particles p = sample_particles();
  w.write_frame(0.0, p);
  p.position[0].x() += 0.125;
  w.write_frame(0.25, p);

  // The collection lists both frames with their times, and the files exist.
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile(w.collection_path().c_str()));
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* coll = root->GetNestedElement(0);
  ASSERT_EQ(coll->GetNumberOfNestedElements(), 2);
  const double times[] = {0.0, 0.25};
  for (int k = 0; k < 2; ++k) {
    vtkXMLDataElement* ds = coll->GetNestedElement(k);
    EXPECT_DOUBLE_EQ(std::stod(ds->GetAttribute("timestep")), times[k]);
    EXPECT_TRUE(fs::exists(dir / ds->GetAttribute("file")));
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".part") << "a temporary file was left behind";

  const auto data = test::read_vtp(dir / coll->GetNestedElement(1)->GetAttribute("file"));
  ASSERT_EQ(data->GetNumberOfPoints(), 3);
  EXPECT_EQ(data->GetNumberOfVerts(), 3);
  vtkPointData* pd = data->GetPointData();
  for (const char* name : {"radius", "velocity", "speed", "force", "id", "contact_count"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  for (vtkIdType i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    double x[3];
    data->GetPoint(i, x);
    // Doubles are written at full precision in both encodings.
    EXPECT_EQ(Vec3(x[0], x[1], x[2]), p.position[k]);
    EXPECT_EQ(pd->GetArray("radius")->GetTuple1(i), p.radius[k]);
    const double* v = pd->GetArray("velocity")->GetTuple3(i);
    EXPECT_EQ(Vec3(v[0], v[1], v[2]), p.velocity[k]);
    EXPECT_DOUBLE_EQ(pd->GetArray("speed")->GetTuple1(i), p.velocity[k].norm());
    const double* f = pd->GetArray("force")->GetTuple3(i);
    EXPECT_EQ(Vec3(f[0], f[1], f[2]), p.force[k]);
    EXPECT_EQ(pd->GetArray("id")->GetTuple1(i), p.id[k]);
    EXPECT_EQ(pd->GetArray("contact_count")->GetTuple1(i), p.contacts[k]);
  }
  EXPECT_EQ(data->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 0.25);
}

TEST(VtkRotation, RotatingParticlesCarryTheirSpinAndTorque) {
  // Written only where particles rotate (a scene with friction): a frictionless frame has
  // neither array, a rotating one has both, read back exactly.
  const fs::path dir = fresh_dir("vtk_rotation");
  VtkSeriesWriter w(dir.string(), VtkEncoding::Binary);
  Particles p = sample_particles();
  w.write_frame(0.0, p);
  p.enable_rotation();
  p.angular_velocity[2] = Vec3(3.0, -4.0, 1.0 / 3.0);
  p.torque[1] = Vec3(0.0, 2e-6, -1e-7);
  w.write_frame(0.5, p);
  const auto still = test::read_vtp(dir / "particles_000000.vtp");
  EXPECT_EQ(still->GetPointData()->GetArray("angular_velocity"), nullptr);
  EXPECT_EQ(still->GetPointData()->GetArray("torque"), nullptr);
  const auto spun = test::read_vtp(dir / "particles_000001.vtp");
  vtkDataArray* w_arr = spun->GetPointData()->GetArray("angular_velocity");
  vtkDataArray* t_arr = spun->GetPointData()->GetArray("torque");
  ASSERT_NE(w_arr, nullptr);
  ASSERT_NE(t_arr, nullptr);
  for (vtkIdType i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double* a = w_arr->GetTuple3(i);
    EXPECT_EQ(Vec3(a[0], a[1], a[2]), p.angular_velocity[k]);
    const double* t = t_arr->GetTuple3(i);
    EXPECT_EQ(Vec3(t[0], t[1], t[2]), p.torque[k]);
  }
}

TEST(VtkPeriodic, WrappedParticlesCarryTheirImageCounts) {
  // Only with periodic boundaries (Particles::image sized): the counts, read back exactly.
  const fs::path dir = fresh_dir("vtk_periodic");
  VtkSeriesWriter w(dir.string(), VtkEncoding::Binary);
  Particles p = sample_particles();
  w.write_frame(0.0, p);
  p.image.assign(p.size(), {0, 0, 0});
  p.image[1] = {-2, 0, 7};
  w.write_frame(0.5, p);
  EXPECT_EQ(test::read_vtp(dir / "particles_000000.vtp")->GetPointData()->GetArray("image"),
            nullptr);
  const auto wrapped = test::read_vtp(dir / "particles_000001.vtp");
  vtkDataArray* im = wrapped->GetPointData()->GetArray("image");
  ASSERT_NE(im, nullptr);
  ASSERT_EQ(im->GetNumberOfComponents(), 3);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(p.size()); ++i) {
    const double* k = im->GetTuple3(i);
    const auto& want = p.image[static_cast<std::size_t>(i)];
    EXPECT_EQ(Vec3(k[0], k[1], k[2]), Vec3(want[0], want[1], want[2]));
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, VtkRoundTrip,
                         ::testing::Values(VtkEncoding::Binary, VtkEncoding::Ascii));

TEST(VtkWalls, BoxFacesArePolygonsOnTheirPlanes) {
  const fs::path dir = fresh_dir("vtk_walls");
  VtkSeriesWriter w(dir.string(), VtkEncoding::Ascii);
  const auto box = make_box(Vec3(0, 0, 0), Vec3(1, 2, 3));
  const std::vector<PlaneWall> walls(box.begin(), box.end());
  w.write_walls(walls, sample_particles());
  const auto data = test::read_vtp(dir / "walls.vtp");
  ASSERT_EQ(data->GetNumberOfPolys(), 6);
  vtkNew<vtkIdList> ids;
  data->GetPolys()->InitTraversal();
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(data->GetPolys()->GetNextCell(ids));
    ASSERT_EQ(ids->GetNumberOfIds(), 4);
    for (vtkIdType j = 0; j < 4; ++j) {
      double x[3];
      data->GetPoint(ids->GetId(j), x);
      EXPECT_NEAR(walls[static_cast<std::size_t>(k)].signed_distance(Vec3(x[0], x[1], x[2])), 0.0,
                  1e-12);
      // Corners of the box, up to the tiny pad that keeps faces off the clipping box's edges.
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(x[c], std::round(x[c]), 1e-8);
    }
  }
}

TEST(VtkWalls, EachWallCarriesItsSurfaceVelocity) {
  const fs::path dir = fresh_dir("vtk_wall_belt");
  VtkSeriesWriter w(dir.string(), VtkEncoding::Binary);
  const auto box = make_box(Vec3(0, 0, 0), Vec3(1, 2, 3));
  std::vector<PlaneWall> walls(box.begin(), box.end());
  walls[4].surface_velocity = Vec3(0.25, -1.5, 0.0); // the floor z = 0 runs as a belt
  w.write_walls(walls, sample_particles());
  const auto data = test::read_vtp(dir / "walls.vtp");
  vtkDataArray* u = data->GetCellData()->GetArray("surface_velocity");
  vtkDataArray* index = data->GetCellData()->GetArray("wall_index");
  ASSERT_NE(u, nullptr);
  ASSERT_NE(index, nullptr);
  ASSERT_EQ(u->GetNumberOfComponents(), 3);
  ASSERT_EQ(u->GetNumberOfTuples(), 6);
  for (vtkIdType c = 0; c < 6; ++c) {
    const auto k = static_cast<std::size_t>(index->GetTuple1(c));
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(u->GetComponent(c, d), walls[k].surface_velocity[d]) << "cell " << c;
  }
}

TEST(ClipPlane, TiltedPlaneThroughTheCubeCentreIsAHexagon) {
  // The plane x + y + z = 1.5 cuts the unit cube in a regular hexagon.
  const PlaneWall w{Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 1).normalized(), "diag"};
  const auto poly = clip_plane_to_box(w, Vec3::Zero(), Vec3::Ones());
  ASSERT_EQ(poly.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(w.signed_distance(poly[i]), 0.0, 1e-14);
    // Neighbours in order are one side apart: sqrt(2)/2 for this hexagon.
    EXPECT_NEAR((poly[i] - poly[(i + 1) % 6]).norm(), std::sqrt(0.5), 1e-12);
  }
  EXPECT_TRUE(
      clip_plane_to_box({Vec3(0, 0, 5), Vec3::UnitZ(), "far"}, Vec3::Zero(), Vec3::Ones()).empty());
}

TEST(OutputSchedule, EveryStepsAndEveryTime) {
  OutputSchedule steps({3, 0.0}, 0.1);
  std::vector<long> due;
  for (long s = 0; s <= 10; ++s)
    if (steps.due(s, 0.1 * s))
      due.push_back(s);
  EXPECT_EQ(due, (std::vector<long>{0, 3, 6, 9}));

  // Every 0.01 s with dt = 0.003 s: the first step at or past each multiple, never before it
  // (0.009 is short of 0.01), and 0.03 = 10 * 0.003 up to rounding is at 0.03.
  OutputSchedule times({0, 0.01}, 0.003);
  due.clear();
  for (long s = 0; s <= 12; ++s)
    if (times.due(s, 0.003 * s))
      due.push_back(s);
  EXPECT_EQ(due, (std::vector<long>{0, 4, 7, 10}));
}

// Drives a schedule over steps 0..n of dt and returns the steps it writes.
static std::vector<long> due_steps(Cadence c, double dt, long n, double t0 = 0.0) {
  OutputSchedule sched(c, dt);
  std::vector<long> due;
  for (long s = 0; s <= n; ++s)
    if (sched.due(s, t0 + static_cast<double>(s) * dt))
      due.push_back(s);
  return due;
}

TEST(OutputSchedule, EveryTimeWritesAtTheFirstStepAtOrPastEachMultiple) {
  // Steps that do not divide the interval, and steps that do up to rounding: each frame is the
  // first step whose time is at or past k * every (to 1e-9 relative), one frame per multiple.
  for (const double dt : {7.3e-6, 3e-5, 1e-5, 0.01 / 3.0, 1e-4, 2.5e-3}) {
    const double every = 0.01;
    const long n = static_cast<long>(0.2 / dt);
    const std::vector<long> due = due_steps({0, every}, dt, n);
    std::vector<long> expected;
    for (long k = 0; k * every <= static_cast<double>(n) * dt * (1 + 1e-9); ++k) {
      const double target = static_cast<double>(k) * every;
      long s = 0;
      while (static_cast<double>(s) * dt < target * (1 - 1e-9) - 1e-9 * dt)
        ++s;
      expected.push_back(s);
    }
    EXPECT_EQ(due, expected) << "dt " << dt;
    for (std::size_t i = 0; i < due.size(); ++i) {
      const double t = static_cast<double>(due[i]) * dt;
      const double target = static_cast<double>(i) * every;
      EXPECT_GE(t, target * (1 - 1e-9)) << "early: dt " << dt << " frame " << i;
      EXPECT_LT(t - target, dt) << "late: dt " << dt << " frame " << i;
    }
  }
  // An interval that is a whole number of steps writes exactly every that many steps.
  EXPECT_EQ(due_steps({0, 0.5}, 0.1, 20), (std::vector<long>{0, 5, 10, 15, 20}));
}

TEST(OutputSchedule, TinyIntervalsWriteEveryStepAndDoNotHang) {
  // every_time = 1e-320 (subnormal: time / every_time overflows) and a value below an ulp of
  // the time (adding it to the time changes nothing): each step passes a multiple, so each step
  // writes once, and the schedule returns.
  const double dt = 1e-3;
  const double t0 = 1.0;
  for (const double every : {1e-320, 0x1p-60, dt / 2, dt}) {
    ASSERT_EQ(t0 + 0x1p-60, t0);
    const std::vector<long> due = due_steps({0, every}, dt, 50, t0);
    ASSERT_EQ(due.size(), 51u) << "every " << every;
    for (long s = 0; s <= 50; ++s)
      EXPECT_EQ(due[static_cast<std::size_t>(s)], s);
  }
  // Just over a step: at most one frame per step, and none early.
  const std::vector<long> due = due_steps({0, 1.5 * dt}, dt, 12);
  EXPECT_EQ(due, (std::vector<long>{0, 2, 3, 5, 6, 8, 9, 11, 12}));
}

TEST(VtkSeries, RunStoppedByAnErrorLeavesAWholeSeries) {
  // A particle sinking through a very soft floor goes unstable after some 400 steps; every frame
  // written before that is listed in the collection and exists.
  Scene s = parse_scene(R"(gravity: [0, 0, -9.81]
materials: [{name: m, density: 2600}]
contact: {k_n: 1.0, e_n: 0.9}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]
particles: [{position: [0, 0, 0.5], radius: 0.1, material: m}]
integrator: velocity_verlet
time_step: {value: 1.0e-3}
end_time: 5.0
)",
                        "soft_floor");
  const fs::path dir = fresh_dir("vtk_stopped");
  s.outputs.vtk = VtkOutput{dir.string(), {20, 0.0}, VtkEncoding::Binary};
  SceneOutputs outputs(s, resolve_time_step(s), std::nullopt);
  Simulation sim = compose(s);
  EXPECT_THROW(std::visit(
                   [&](auto& e) {
                     outputs.observe(0, e.time(), e.particles());
                     e.run(s.end_time, [&](const auto& en) {
                       outputs.observe(en.steps(), en.time(), en.particles());
                       return true;
                     });
                   },
                   sim),
               InstabilityError);
  ASSERT_GT(outputs.vtk()->frames_written(), 1u);
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(
      vtkXMLUtilities::ReadElementFromFile(outputs.vtk()->collection_path().c_str()));
  vtkXMLDataElement* coll = root->GetNestedElement(0);
  ASSERT_EQ(static_cast<std::size_t>(coll->GetNumberOfNestedElements()),
            outputs.vtk()->frames_written());
  for (int k = 0; k < coll->GetNumberOfNestedElements(); ++k)
    EXPECT_EQ(
        test::read_vtp(dir / coll->GetNestedElement(k)->GetAttribute("file"))->GetNumberOfPoints(),
        1);
}

TEST(OutputSchedule, IntervalsLongerThanAStepButBelowAnUlpOfTheTimeNeverHang) {
  // At t = 1e10 s doubles are 1.9e-6 s apart: every_time 1e-6 s with dt 1e-7 s cannot be told
  // apart from the time itself (a scene is refused such an interval, scene/start_checks.hpp;
  // the schedule must still return). Each call computes the next multiple from its index, at
  // most one frame a step.
  const double t0 = 1e10;
  ASSERT_EQ(t0 + 1e-6, t0 + 0x1p-19); // the spacing of doubles at t0 is 2^-19 s
  const std::vector<long> due = due_steps({0, 1e-6}, 1e-7, 1000, t0);
  EXPECT_LE(due.size(), 1001u);
  EXPECT_EQ(due.front(), 0);
  for (std::size_t i = 1; i < due.size(); ++i)
    EXPECT_GT(due[i], due[i - 1]);
}

TEST(SceneOutputs, ATrajectoryNamedAsAFileOfTheVtkSeriesIsRefused) {
  Scene s = parse_scene(R"(materials: [{name: m, density: 2600}]
contact: {k_n: 1.0e5, e_n: 0.9}
particles: [{position: [0, 0, 0.5], radius: 0.1, material: m}]
integrator: velocity_verlet
time_step: {value: 1.0e-3}
end_time: 1.0
)",
                        "outputs.yaml");
  const fs::path dir = fresh_dir("outputs_clash");
  s.outputs.vtk = VtkOutput{dir.string(), {10, 0.0}, VtkEncoding::Binary};
  const auto error = [&](const std::string& csv, const std::optional<std::string>& output_dir) {
    s.outputs.trajectory_csv = TrajectoryCsvOutput{csv, {10, 0.0}};
    try {
      SceneOutputs outputs(s, 1e-3, output_dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const std::string name : {"particles.pvd", "particles_000003.vtp", "walls.vtp",
                                 "particles.pvd.part", "./particles.pvd"}) {
    const std::string msg = error((dir / name).string(), std::nullopt);
    EXPECT_NE(msg.find("outputs.yaml: outputs.trajectory_csv.file: '"), std::string::npos) << msg;
    EXPECT_NE(msg.find("is a file of the VTK series in"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(dir)); // refused before anything is written
  // Beside the series is fine (data/scenes/dem02.yaml writes out/dem02/trajectory.csv).
  EXPECT_EQ(error((dir / "trajectory.csv").string(), std::nullopt), "");
  EXPECT_EQ(error((dir / "particles.csv").string(), std::nullopt), "");
  // --output-dir puts both in one folder: the file name alone can clash.
  const fs::path other = fresh_dir("outputs_clash_other");
  EXPECT_NE(error("elsewhere/particles.pvd", other.string()).find("is a file of the VTK series"),
            std::string::npos);
  EXPECT_EQ(error("elsewhere/trajectory.csv", other.string()), "");
}
