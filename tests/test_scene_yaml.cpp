// Scene loading: a good file loads; every kind of bad input is one InputError whose one-line
// message names the file, the key and the problem.
#include "io/scene_yaml.hpp"
#include "scene/material_pairs.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

using namespace vdem;

namespace {

const std::string kGood = R"(gravity: [0, 0, -9.81]
materials:
  - {name: glass, density: 2600}
contact:
  law: linear_spring_dashpot
  k_n: 5.0e5
  e_n: 0.9
  end_of_contact: pull
walls:
  - box: {min: [0, 0, 0], max: [1, 1, 1]}
particles:
  - {position: [0.5, 0.5, 0.5], velocity: [0, 0, 0], radius: 0.1, material: glass}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.01}
end_time: 1.0
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the base scene";
  if (at != std::string::npos)
    text.replace(at, from.size(), to);
  return text;
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* key;     // must appear in the message
  const char* problem; // must appear in the message
};

} // namespace

TEST(SceneYaml, GoodSceneLoads) {
  const Scene s = parse_scene(kGood, "good.yaml");
  EXPECT_EQ(s.walls.size(), 6u);
  ASSERT_EQ(s.particles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.particles[0].radius, 0.1);
  EXPECT_DOUBLE_EQ(wall_parameters(s, 0).k_n, 5.0e5); // no "wall" block: the pair values
  EXPECT_DOUBLE_EQ(wall_parameters(s, 0).e_n, 0.9);
  EXPECT_EQ(s.integrator, IntegratorKind::VelocityVerlet);
  EXPECT_EQ(s.time_step.kind, TimeStepSpec::Kind::FractionOfCollisionTime);
  // One particle: the step is a fraction of the particle-wall contact's undamped half-period
  // pi sqrt(m / k) (m* = m).
  const double m = 2600.0 * 4.0 / 3.0 * M_PI * 1e-3;
  EXPECT_NEAR(resolve_time_step(s), 0.01 * M_PI * std::sqrt(m / 5e5), 1e-15);
}

TEST(SceneYaml, GasBlockLoads) {
  const Scene none = parse_scene(kGood, "good.yaml");
  EXPECT_FALSE(none.gas.has_value());
  const Scene s = parse_scene(
      replace(kGood, "end_time: 1.0\n",
              "end_time: 1.0\ngas: {density: 1.2, viscosity: 1.8e-5, velocity: [0, 0.4, 0.1], "
              "drag: schiller_naumann}\n"),
      "gas.yaml");
  ASSERT_TRUE(s.gas.has_value());
  EXPECT_EQ(s.gas->density, 1.2);
  EXPECT_EQ(s.gas->viscosity, 1.8e-5);
  EXPECT_EQ(s.gas->velocity, Vec3(0, 0.4, 0.1));
  EXPECT_EQ(s.gas->drag, DragLaw::SchillerNaumann);
  // The gas at rest and the law by default.
  const Scene still = parse_scene(
      replace(kGood, "end_time: 1.0\n", "end_time: 1.0\ngas: {density: 1.2, viscosity: 1.8e-5}\n"),
      "gas.yaml");
  EXPECT_EQ(still.gas->velocity, Vec3::Zero());
}

TEST(SceneYaml, MfixRuleUsesTheParticleParticleCollisionTime) {
  Scene s = parse_scene(replace(kGood, "{fraction_of_collision_time: 0.01}", "{rule: mfix}"), "s");
  const double m = 2600.0 * 4.0 / 3.0 * M_PI * 1e-3;
  EXPECT_NEAR(resolve_time_step(s),
              collision_time(5e5, damping_from_restitution(0.9, m / 2, 5e5), m / 2) / 50.0, 1e-15);
  // MFIX DEM02's TCOLL/50 (doc/physics.md section 3): for e_n = 1, dt = 2.07e-4 s at k_n = 5e5.
  s.contact.e_n = s.contact.e_n_wall = 1.0;
  EXPECT_NEAR(resolve_time_step(s), 2.07e-4, 0.005e-4);
}

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, GivesOneLineErrorNamingFileAndKey) {
  const BadCase& c = GetParam();
  const std::string text = replace(kGood, c.from, c.to);
  try {
    parse_scene(text, "bad_scene.yaml");
    FAIL() << "no error for " << c.name;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("bad_scene.yaml", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.problem), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, BadScene,
    ::testing::Values(
        BadCase{"missing_key", "end_time: 1.0\n", "", "end_time", "missing required key"},
        BadCase{"missing_nested_key", "  k_n: 5.0e5\n", "", "contact.k_n", "missing"},
        BadCase{"wrong_type_number", "k_n: 5.0e5", "k_n: stiff", "contact.k_n", "must be a number"},
        BadCase{"wrong_type_vector", "gravity: [0, 0, -9.81]", "gravity: down", "gravity",
                "three numbers"},
        BadCase{"wrong_type_map", "time_step: {fraction_of_collision_time: 0.01}",
                "time_step: 0.01", "time_step", "mapping"},
        BadCase{"unknown_top_key", "end_time: 1.0", "end_time: 1.0\nend_tmie: 2", "end_tmie",
                "unknown key"},
        BadCase{"unknown_nested_key", "  e_n: 0.9", "  e_n: 0.9\n  mu: 0.3", "contact.mu",
                "unknown key"},
        BadCase{"negative_radius", "radius: 0.1", "radius: -0.1", "particles[0].radius", "> 0"},
        BadCase{"zero_radius", "radius: 0.1", "radius: 0", "particles[0].radius", "> 0"},
        BadCase{"negative_density", "density: 2600", "density: -2600", "materials[0].density",
                "> 0"},
        BadCase{"restitution_zero", "e_n: 0.9", "e_n: 0", "contact.e_n", "(0, 1]"},
        BadCase{"restitution_above_one", "e_n: 0.9", "e_n: 1.01", "contact.e_n", "(0, 1]"},
        BadCase{"restitution_negative", "e_n: 0.9", "e_n: -0.5", "contact.e_n", "(0, 1]"},
        BadCase{"stiffness_zero", "k_n: 5.0e5", "k_n: 0", "contact.k_n", "> 0"},
        BadCase{"stiffness_negative", "k_n: 5.0e5", "k_n: -5.0e5", "contact.k_n", "> 0"},
        BadCase{"wall_stiffness_negative", "  e_n: 0.9", "  e_n: 0.9\n  wall: {k_n: -1}",
                "contact.wall.k_n", "> 0"},
        BadCase{"particle_outside_box", "position: [0.5, 0.5, 0.5]", "position: [0.5, 0.5, 1.5]",
                "particles[0].position", "outside the walls"},
        BadCase{"particle_overlaps_wall", "position: [0.5, 0.5, 0.5]", "position: [0.5, 0.5, 0.05]",
                "particles[0].position", "overlaps wall 'z_min'"},
        BadCase{"unknown_integrator", "integrator: velocity_verlet", "integrator: rk45",
                "integrator", "unknown integrator 'rk45'"},
        BadCase{"unknown_material", "material: glass}", "material: steel}", "particles[0].material",
                "unknown material"},
        BadCase{"unknown_end_of_contact", "end_of_contact: pull", "end_of_contact: maybe",
                "contact.end_of_contact", "'pull' or 'clamp'"},
        BadCase{"inverted_box", "max: [1, 1, 1]", "max: [1, -1, 1]", "walls[0].box",
                "max must exceed min"},
        BadCase{"two_time_steps", "{fraction_of_collision_time: 0.01}",
                "{fraction_of_collision_time: 0.01, value: 1e-5}", "time_step", "exactly one"},
        BadCase{"step_longer_than_run", "end_time: 1.0", "end_time: 1.0e-6", "time_step",
                "not shorter than end_time"},
        BadCase{"syntax_error", "materials:\n", "materials: [\n", "(syntax)", ""},
        BadCase{"non_finite", "k_n: 5.0e5", "k_n: .nan", "contact.k_n", "finite"},
        BadCase{"gas_density_negative", "end_time: 1.0\n",
                "end_time: 1.0\ngas: {density: -1.2, viscosity: 1.8e-5}\n", "gas.density",
                "must be > 0"},
        BadCase{"gas_viscosity_missing", "end_time: 1.0\n", "end_time: 1.0\ngas: {density: 1.2}\n",
                "gas.viscosity", "missing required key"},
        BadCase{"gas_unknown_key", "end_time: 1.0\n",
                "end_time: 1.0\ngas: {density: 1.2, viscosity: 1.8e-5, temperature: 300}\n",
                "gas.temperature", "unknown key"},
        BadCase{"gas_unknown_drag", "end_time: 1.0\n",
                "end_time: 1.0\ngas: {density: 1.2, viscosity: 1.8e-5, drag: stokes}\n", "gas.drag",
                "unknown drag law 'stokes' (known: schiller_naumann)"},
        BadCase{"gas_velocity_wrong_type", "end_time: 1.0\n",
                "end_time: 1.0\ngas: {density: 1.2, viscosity: 1.8e-5, velocity: up}\n",
                "gas.velocity", "three numbers"},
        // Hostile input (issue 12). Duplicate keys: yaml-cpp keeps both entries and a lookup
        // finds the first, so the second (here invalid) would be ignored without a word.
        BadCase{"duplicate_top_key", "end_time: 1.0", "end_time: 1.0\nend_time: -2", "end_time",
                "given twice, on lines 15 and 16"},
        BadCase{"duplicate_gravity", "gravity: [0, 0, -9.81]",
                "gravity: [0, 0, -9.81]\ngravity: up", "gravity", "given twice, on lines 1 and 2"},
        BadCase{"duplicate_integrator", "integrator: velocity_verlet",
                "integrator: velocity_verlet\nintegrator: rk45", "integrator", "given twice"},
        BadCase{"duplicate_nested_key", "  k_n: 5.0e5", "  k_n: 5.0e5\n  k_n: -1", "contact.k_n",
                "given twice, on lines 6 and 7"},
        BadCase{"duplicate_in_flow_map", "radius: 0.1,", "radius: 0.1, radius: -1,",
                "particles[0].radius", "given twice on line 12 (columns 54 and 67)"},
        BadCase{"duplicate_time_step", "{fraction_of_collision_time: 0.01}",
                "{value: 1e-5, value: 1e-300}", "time_step.value", "given twice"},
        // Threads: bounded before OpenMP tries to start them (100,000 crashed a run); a count
        // beyond int is not wrapped into range by a cast.
        BadCase{"threads_too_many", "end_time: 1.0", "end_time: 1.0\nthreads: 1025", "threads",
                "must be from 1 to 1024, got 1025"},
        BadCase{"threads_beyond_int", "end_time: 1.0", "end_time: 1.0\nthreads: 4294967297",
                "threads", "must be from 1 to 1024, got 4294967297"},
        // Step counts that cannot be counted or would take too long (these ran 0 steps, exit 0).
        BadCase{"end_time_1e19", "end_time: 1.0", "end_time: 1.0e19", "time_step",
                "steps, more than the 1e+12 a run may take"},
        BadCase{"end_time_1e308", "end_time: 1.0", "end_time: 1.0e308", "time_step",
                "more steps than a double can count"},
        BadCase{"step_1e_minus_300", "{fraction_of_collision_time: 0.01}", "{value: 1.0e-300}",
                "time_step", "is 1e+300 steps, more than the 1e+12"},
        BadCase{"stiffness_1e308", "k_n: 5.0e5", "k_n: 1.0e308", "time_step",
                "steps, more than the 1e+12"},
        BadCase{"fraction_1e_minus_320", "{fraction_of_collision_time: 0.01}",
                "{fraction_of_collision_time: 1.0e-320}", "time_step",
                "more steps than a double can count"},
        BadCase{"step_underflows", "{fraction_of_collision_time: 0.01}",
                "{fraction_of_collision_time: 1.0e-323}", "time_step",
                "the step underflows to 0 s"},
        // Numbers a run cannot compute with, named by their key.
        BadCase{"density_subnormal", "density: 2600", "density: 1.0e-320", "materials[0].density",
                "below the smallest normal double"},
        BadCase{"mass_underflows", "radius: 0.1", "radius: 1.0e-200", "particles[0].radius",
                "gives a mass of 0 kg, which underflows"},
        BadCase{"mass_overflows", "radius: 0.1", "radius: 1.0e110", "particles[0].radius",
                "which overflows"},
        BadCase{"position_beyond_resolution", "position: [0.5, 0.5, 0.5]",
                "position: [0.5, 0.5, 1.0e308]", "particles[0].position",
                "a coordinate of 1e+308 m is too far from the origin for a radius of 0.1 m"},
        // Outputs.
        BadCase{"every_time_below_resolution", "end_time: 1.0",
                "end_time: 1.0\noutputs: {vtk: {folder: out/x, every_time: 1.0e-17}}",
                "outputs.vtk.every_time", "below the resolution of the times the run reaches"},
        BadCase{"empty_vtk_folder", "end_time: 1.0",
                "end_time: 1.0\noutputs: {vtk: {folder: '', every_steps: 1}}", "outputs.vtk.folder",
                "must not be empty"},
        BadCase{"empty_csv_file", "end_time: 1.0",
                "end_time: 1.0\noutputs: {trajectory_csv: {file: '', every_steps: 1}}",
                "outputs.trajectory_csv.file", "must not be empty"},
        // One policy for initial overlaps; the old key says what replaced it.
        BadCase{
            "pair_overlap", "material: glass}\n",
            "material: glass}\n  - {position: [0.5, 0.5, 0.35], radius: 0.1, material: glass}\n",
            "particles[1].position", "overlaps particles[0] at start by 0.05 m"},
        BadCase{"old_overlap_key", "end_time: 1.0",
                "end_time: 1.0\nallow_initial_wall_overlap: true", "allow_initial_wall_overlap",
                "replaced by allow_initial_overlap"},
        BadCase{"overlap_key_not_boolean", "end_time: 1.0",
                "end_time: 1.0\nallow_initial_overlap: sometimes", "allow_initial_overlap",
                "must be true or false"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SceneYaml, UnreadableFileIsAnInputError) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml: (file): cannot be opened"),
              std::string::npos)
        << e.what();
  }
}

TEST(SceneYaml, EmptyDocumentIsAnInputError) {
  EXPECT_THROW(parse_scene("", "empty.yaml"), InputError);
  EXPECT_THROW(parse_scene("just a string", "scalar.yaml"), InputError);
}

TEST(SceneYaml, ErrorCarriesTheLineNumber) {
  try {
    parse_scene(replace(kGood, "k_n: 5.0e5", "k_n: -1"), "f.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.yaml:6: contact.k_n", 0), 0u) << e.what();
  }
}

namespace {

// The message of the InputError that f throws, or "" if it throws none.
template <class F> std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("vdem_test_scene_yaml_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// A scene in `dir` reading its particles from `file` (relative to the scene, or absolute).
std::string particle_file_scene(const std::filesystem::path& dir, const std::string& file) {
  const std::string text = replace(
      kGood, "  - {position: [0.5, 0.5, 0.5], velocity: [0, 0, 0], radius: 0.1, material: glass}\n",
      "  {file: " + file + ", material: glass}\n");
  const std::string path = (dir / "scene.yaml").string();
  std::ofstream(path) << text;
  return path;
}

} // namespace

TEST(SceneYaml, ShownValuesAreCappedAndStayOnOneLine) {
  EXPECT_EQ(shown("rk45"), "rk45");
  EXPECT_EQ(shown("a\nb\tc"), "a\\x0ab\\x09c");
  const std::string s = shown(std::string(1000, 'x'));
  EXPECT_EQ(s, std::string(kShownLength, 'x') + "... (1000 characters)");
  // Cut before a UTF-8 character, not inside it: 79 ASCII characters, then two-byte ones.
  std::string utf8(79, 'a');
  for (int i = 0; i < 10; ++i)
    utf8 += "\xc3\xa9"; // e acute
  EXPECT_EQ(shown(utf8), std::string(79, 'a') + "... (99 characters)");
}

TEST(SceneYaml, LongValuesAreNotEchoedWhole) {
  // A 1 MB integrator name, key (explicit: a plain key has at most 1024 characters), material
  // name and number: each message stays short.
  const std::string huge(1'000'000, 'x');
  for (const auto& edit : std::vector<std::pair<std::string, std::string>>{
           {"integrator: velocity_verlet", "integrator: " + huge},
           {"end_time: 1.0", "end_time: 1.0\n? " + huge + "\n: 1"},
           {"material: glass}", "material: " + huge + "}"},
           {"k_n: 5.0e5", "k_n: " + huge}}) {
    const std::string& from = edit.first; // not a structured binding: clang < 16 cannot
    const std::string& to = edit.second;  // capture one in a lambda
    const std::string msg = error_of([&] { parse_scene(replace(kGood, from, to), "s.yaml"); });
    EXPECT_LT(msg.size(), 400u) << msg.substr(0, 400);
    EXPECT_NE(msg.find("... (1000000 characters)"), std::string::npos) << msg.substr(0, 400);
  }
}

TEST(SceneYaml, PlaneNormalsOfAnyMagnitudeNormalise) {
  // |n| of [1e308, 0, 1e308] overflows and of [1e-320, ...] underflows: scaled first, both
  // give the unit normal (to the rounding of one division and a square root).
  for (const auto& [normal, expected] : std::vector<std::pair<std::string, Vec3>>{
           {"[1.0e308, 0, 1.0e308]", Vec3(1, 0, 1) / std::sqrt(2.0)},
           {"[0, 0, 1.0e-320]", Vec3(0, 0, 1)},
           {"[-3.0e-310, 4.0e-310, 0]", Vec3(-0.6, 0.8, 0)}}) {
    const Scene s = parse_scene(replace(kGood, "  - box: {min: [0, 0, 0], max: [1, 1, 1]}",
                                        "  - plane: {point: [0, 0, -5], normal: " + normal + "}"),
                                "plane.yaml");
    ASSERT_EQ(s.walls.size(), 1u);
    EXPECT_LT((s.walls[0].normal - expected).norm(), 4e-16) << normal;
  }
  EXPECT_NE(error_of([&] {
              parse_scene(replace(kGood, "  - box: {min: [0, 0, 0], max: [1, 1, 1]}",
                                  "  - plane: {point: [0, 0, 0], normal: [0, 0, 0]}"),
                          "zero.yaml");
            }).find("walls[0].plane.normal: must not be the zero vector"),
            std::string::npos);
}

TEST(SceneYaml, APlaneSurfaceMovesInItsPlaneOnly) {
  const auto with = [&](const std::string& plane) {
    return parse_scene(
        replace(kGood, "  - box: {min: [0, 0, 0], max: [1, 1, 1]}", "  - plane: " + plane),
        "belt.yaml");
  };
  // A tilted belt: the velocity written with three decimals keeps a normal part of its
  // rounding only, and the plane gets the velocity projected on it.
  const Scene s =
      with("{point: [0, 0, 0], normal: [1, 0, 1], surface_velocity: [-0.5, 0.25, 0.5]}");
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].surface_velocity.dot(s.walls[0].normal), 0.0);
  EXPECT_LT((s.walls[0].surface_velocity - Vec3(-0.5, 0.25, 0.5)).norm(), 1e-15);
  // A source of energy only where friction lets the surface drive particles.
  EXPECT_FALSE(scene_has_moving_surfaces(s));
  Scene rough = s;
  rough.contact.tangential.law = TangentialLaw::Linear;
  EXPECT_TRUE(scene_has_moving_surfaces(rough));
  rough.walls[0].surface_velocity = Vec3::Zero();
  EXPECT_FALSE(scene_has_moving_surfaces(rough));
  EXPECT_EQ(with("{point: [0, 0, 0], normal: [0, 0, 1]}").walls[0].surface_velocity, Vec3::Zero());
  // Along the normal (a piston), even by a little, or of a size that overflows |u|: refused.
  for (const char* u : {"[0, 0, 1]", "[1, 0, 1.0e-6]", "[1.0e308, 1.0e308, 1.0e308]"}) {
    const std::string msg = error_of([&] {
      with(std::string("{point: [0, 0, 0], normal: [0, 0, 1], "
                       "surface_velocity: ") +
           u + "}");
    });
    EXPECT_NE(msg.find("walls[0].plane.surface_velocity: must lie in the plane"), std::string::npos)
        << u << ": " << msg;
  }
  EXPECT_NE(error_of([&] {
              with("{point: [0, 0, 0], normal: [0, 0, 1], surface_velocity: [1, 0]}");
            }).find("walls[0].plane.surface_velocity: must be a list of three numbers"),
            std::string::npos);
}

TEST(SceneYaml, InitialOverlapsHaveOnePolicyForWallsAndPairs) {
  // Unequal spheres overlapping by 0.1 m, among others that do not touch: the pair is found
  // (by the search's cell grid) and both are named with the overlap.
  const std::string three =
      replace(kGood,
              "  - {position: [0.5, 0.5, 0.5], velocity: [0, 0, 0], radius: 0.1, "
              "material: glass}\n",
              "  - {position: [0.2, 0.2, 0.2], radius: 0.1, material: glass}\n"
              "  - {position: [0.75, 0.5, 0.5], radius: 0.15, material: glass}\n"
              "  - {position: [0.5, 0.5, 0.5], radius: 0.2, material: glass}\n");
  EXPECT_NE(error_of([&] { parse_scene(three, "three.yaml"); })
                .find("particles[2].position: overlaps particles[1] at start by 0.1 m (centres "
                      "0.25 m apart, radii 0.15 + 0.2 m)"),
            std::string::npos)
      << error_of([&] { parse_scene(three, "three.yaml"); });
  // Allowed by the one key, for pairs and walls alike.
  const std::string allowed = three + "allow_initial_overlap: true\n";
  EXPECT_EQ(parse_scene(allowed, "a.yaml").particles.size(), 3u);
  const std::string wall =
      replace(kGood, "position: [0.5, 0.5, 0.5]", "position: [0.5, 0.5, 0.05]");
  EXPECT_NE(error_of([&] { parse_scene(wall, "w.yaml"); })
                .find("overlaps wall 'z_min' at start by 0.05 m (distance 0.05 < radius 0.1); a "
                      "scene that starts compressed says allow_initial_overlap: true"),
            std::string::npos);
  EXPECT_TRUE(parse_scene(wall + "allow_initial_overlap: true\n", "w.yaml").allow_initial_overlap);
  // Touching exactly is no overlap (0.125 + 0.25 = 0.625 - 0.25 in doubles).
  const std::string touching =
      replace(kGood,
              "  - {position: [0.5, 0.5, 0.5], velocity: [0, 0, 0], radius: 0.1, "
              "material: glass}\n",
              "  - {position: [0.25, 0.5, 0.5], radius: 0.125, material: glass}\n"
              "  - {position: [0.625, 0.5, 0.5], radius: 0.25, material: glass}\n");
  EXPECT_EQ(parse_scene(touching, "t.yaml").particles.size(), 2u);
  // Particles that never meet (no search: no pair contacts) may start anywhere.
  EXPECT_EQ(parse_scene(three + "neighbor_search: {method: none}\n", "n.yaml").particles.size(),
            3u);
}

TEST(SceneYaml, ParticleFileLinesAreWholeOrRefusedWithFileAndLine) {
  const auto dir = fresh_dir("particle_lines");
  const auto load_with = [&](const std::string& lines) {
    std::ofstream(dir / "p.xyzr", std::ios::binary) << lines;
    return load_scene(particle_file_scene(dir, "p.xyzr"));
  };
  // Comments (whole lines or after the numbers), blank and white lines, CRLF, no final newline.
  const Scene s = load_with("# x y z r\n0.3 0.5 0.5 0.1 # first\n\n   \n\t# indented\r\n"
                            "0.7 0.5 0.5 0.1\r\n0.5 0.2 0.5 0.1");
  ASSERT_EQ(s.particles.size(), 3u);
  EXPECT_EQ(s.particles[2].position, Vec3(0.5, 0.2, 0.5));
  const std::string p = (dir / "p.xyzr").string();
  const auto error = [&](const std::string& lines) { return error_of([&] { load_with(lines); }); };
  EXPECT_NE(error("0.3 0.5 0.5 0.1\n0.7 0.5 0.5 0.1 oops\n")
                .find(p + ":2: 'oops' after 'x y z r' (only a '#' comment may follow)"),
            std::string::npos);
  EXPECT_NE(error("0.3 0.5 0.5 0.1 0.2\n").find(p + ":1: '0.2' after 'x y z r'"),
            std::string::npos);
  EXPECT_NE(error("0.3 0.5 0.5\n").find(p + ":1: expected 'x y z r' with r > 0"),
            std::string::npos);
  EXPECT_NE(error("0.3 0.5 0.5 1e999\n").find(p + ":1: expected 'x y z r'"), std::string::npos);
  EXPECT_NE(error("inf 0.5 0.5 0.1\n").find(p + ":1: expected 'x y z r'"), std::string::npos);
  EXPECT_NE(error("0.3 0.5 0.5 0.1x\n").find(p + ":1: expected 'x y z r'"), std::string::npos);
  EXPECT_EQ(error("+0.3 0.5 0.5 1e-1\n"), ""); // a sign and an exponent, as a stream reads them
  EXPECT_NE(error("+-0.3 0.5 0.5 0.1\n").find(p + ":1: expected 'x y z r'"), std::string::npos);
  EXPECT_EQ(error("0.3 0.5 0.5 0.1#a comment that ends the radius\n"), "");
  EXPECT_NE(error(std::string("0.3 0.5\0 0.5 0.1\n", 17)).find(p + ":1: holds a NUL byte"),
            std::string::npos);
  // The line bound: 1024 characters pass, 1025 do not (a binary file's endless line).
  const std::string padded = "0.3 0.5 0.5 0.1" + std::string(1024 - 15, ' ');
  EXPECT_EQ(error(padded + "\n"), "");
  EXPECT_NE(error(padded + " \n").find(p + ":1: longer than 1024 characters"), std::string::npos);
  EXPECT_NE(error("0.3 0.5 0.5 0.1\n" + std::string(1 << 20, 'x')).find(p + ":2: longer than"),
            std::string::npos);
}

TEST(SceneYaml, ParticleFileColumnsCarryVelocitySpinAndMaterial) {
  const auto dir = fresh_dir("particle_columns");
  std::ofstream(dir / "p.csv", std::ios::binary)
      << "# x, y, z, r, material, vx, vy, vz, wy\n"
         "0.3, 0.5, 0.5, 0.1, glass, 1.0, 0, -2.5, 0\n"
         "0.7,0.5,0.5,0.05,steel,0,0.25,0,4.0 # a comment\n";
  const auto scene_text = [&](const std::string& particles, const std::string& contact) {
    const std::string path = (dir / "scene.yaml").string();
    std::ofstream(path) << replace(
        replace(replace(kGood,
                        "  - {position: [0.5, 0.5, 0.5], velocity: [0, 0, 0], radius: 0.1, "
                        "material: glass}\n",
                        "  " + particles + "\n"),
                "  - {name: glass, density: 2600}",
                "  - {name: glass, density: 2600}\n  - {name: steel, density: 7800}"),
        "  end_of_contact: pull", "  end_of_contact: pull\n" + contact);
    return path;
  };
  const std::string friction = "  tangential: {law: linear, k_t_ratio: 1.0, friction: 0.3}";
  const Scene s = load_scene(
      scene_text("{file: p.csv, columns: [x, y, z, r, material, vx, vy, vz, wy]}", friction));
  ASSERT_EQ(s.particles.size(), 2u);
  EXPECT_EQ(s.particles[0].material, 0);
  EXPECT_EQ(s.particles[1].material, 1);
  EXPECT_EQ(s.particles[0].velocity, Vec3(1.0, 0, -2.5));
  EXPECT_EQ(s.particles[1].velocity, Vec3(0, 0.25, 0));
  EXPECT_EQ(s.particles[1].angular_velocity, Vec3(0, 4.0, 0));
  EXPECT_EQ(s.particles[1].radius, 0.05);
  EXPECT_EQ(s.particles[1].position, Vec3(0.7, 0.5, 0.5));
  // Refusals, each naming the key (or the file and line) and the problem.
  const auto error = [&](const std::string& particles, bool with_friction = true) {
    return error_of([&] { load_scene(scene_text(particles, with_friction ? friction : "")); });
  };
  const std::string p = (dir / "p.csv").string();
  for (const auto& [particles, expected] : std::vector<std::pair<std::string, std::string>>{
           {"{file: p.csv, columns: [x, y, z, radius]}",
            "particles.columns[3]: unknown column 'radius' (known: x, y, z, r, vx"},
           {"{file: p.csv, columns: [x, y, z, r, x]}", "particles.columns[4]: 'x' given twice"},
           {"{file: p.csv, columns: [x, y, r, material]}",
            "particles.columns: must include x, y, z and r (no 'z')"},
           {"{file: p.csv, columns: [x, y, z, r, vx]}",
            "particles.material: missing required key (or a material column)"},
           {"{file: p.csv, material: glass, columns: [x, y, z, r, vx, vy, vz, wy]}",
            p + ":2: expected 'x y z r vx vy vz wy' with r > 0, got '0.3, 0.5, 0.5, 0.1, glass"},
           {"{file: p.csv, columns: [x, y, z, r, material, vx, vy, vz]}",
            p + ":2: '0' after 'x y z r material vx vy vz' (only a '#' comment may follow)"},
           {"{file: p.csv, columns: [x, y, z, r, material, vx, vy, vz, wy], material: glass}",
            "particles.material: the file has a material column: give the material there or "
            "here, not both"},
           {"{file: p.csv, columns: [x, y, z, r, vx], material: sand}",
            "particles.material: unknown material 'sand'"}}) {
    const std::string msg = error(particles);
    EXPECT_NE(msg.find(expected), std::string::npos) << expected << "\n  got: " << msg;
  }
  // A spin without a tangential law would never act.
  const std::string no_torque =
      error("{file: p.csv, columns: [x, y, z, r, material, vx, vy, vz, wy]}", false);
  EXPECT_NE(no_torque.find(p + ":3: a spin, but no contact law here exerts torques"),
            std::string::npos)
      << no_torque;
  std::ofstream(dir / "q.csv") << "0.3 0.5 0.5 0.1 sand\n";
  EXPECT_NE(error("{file: q.csv, columns: [x, y, z, r, material]}")
                .find((dir / "q.csv").string() + ":1: unknown material 'sand'"),
            std::string::npos);
}

TEST(SceneYaml, InputsThatAreNotRegularFilesAreRefusedBeforeReading) {
  const auto dir = fresh_dir("not_regular");
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Particle files: an endless device, a FIFO (opening it would wait for a writer), a
  // directory, a missing file.
  for (const auto& item : std::vector<std::pair<std::string, std::string>>{
           {"/dev/zero", "'/dev/zero' is not a regular file"},
           {"fifo", "fifo' is not a regular file"},
           {".", "is a directory"},
           {"none.xyzr", "none.xyzr' cannot be opened for reading"}}) {
    const std::string& file = item.first; // captured below: no structured binding (clang < 16)
    const std::string& problem = item.second;
    const std::string msg = error_of([&] { load_scene(particle_file_scene(dir, file)); });
    EXPECT_NE(msg.find("particles.file: "), std::string::npos) << msg;
    EXPECT_NE(msg.find(problem), std::string::npos) << msg;
  }
  // Scene files alike.
  EXPECT_NE(
      error_of([] { load_scene("/dev/zero"); }).find("/dev/zero: (file): is not a regular file"),
      std::string::npos);
  EXPECT_NE(error_of([&] { load_scene(fifo); }).find("(file): is not a regular file"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load_scene(dir.string()); }).find("(file): is a directory"),
            std::string::npos);
}

TEST(SceneYaml, ThreadsOfAnEditedSceneAreBoundedToo) {
  Scene s = parse_scene(kGood, "s.yaml");
  s.threads = kMaxThreads;
  EXPECT_EQ(resolve_threads(s), kMaxThreads);
  s.threads = kMaxThreads + 1;
  EXPECT_NE(error_of([&] {
              (void)resolve_threads(s);
            }).find("s.yaml: threads: 1025 is more than the 1024 threads a run may use"),
            std::string::npos);
}
