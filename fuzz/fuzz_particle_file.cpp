// libFuzzer target: the bytes as a particle file (x y z r a line) named by a fixed scene, read
// by load_scene, which then validates the particles it read: the far-coordinate, mass and
// coincident-centre checks, and, in the second scene, the initial-overlap check with its cell
// grid. Expected refusals are InputError and yaml-cpp's exceptions; anything else is a crash.
#include "fuzz_common.hpp"

#include "base/errors.hpp"
#include "io/scene_yaml.hpp"

#include <yaml-cpp/exceptions.h>

#include <array>
#include <string>

namespace {

std::string scene_text(bool allow_overlap) {
  return std::string("materials: [{name: m, density: 2500}]\n"
                     "contact: {k_n: 1.0e5, e_n: 0.9}\n"
                     "particles: {file: particles.xyzr, material: m}\n"
                     "integrator: velocity_verlet\n"
                     "time_step: {value: 1.0e-5}\n"
                     "end_time: 1.0\n"
                     "allow_initial_overlap: ") +
         (allow_overlap ? "true\n" : "false\n");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::array<std::string, 2> scenes = {
      vdem::fuzz::write_input("allow.yaml", scene_text(true)).string(),
      vdem::fuzz::write_input("refuse.yaml", scene_text(false)).string()};
  vdem::fuzz::write_input("particles.xyzr",
                          std::string_view(reinterpret_cast<const char*>(data), size));
  for (const std::string& scene : scenes) {
    try {
      (void)vdem::load_scene(scene);
    } catch (const vdem::InputError&) {
    } catch (const vdem::InstabilityError&) {
    } catch (const YAML::Exception&) {
    }
  }
  return 0;
}
