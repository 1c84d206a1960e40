// libFuzzer target: the bytes as a scene file, through everything `vdem run` does before its
// outputs: load_scene (parsing, validate_scene, the start checks), the step check, compose, and
// a few steps. Expected refusals are InputError and InstabilityError (and yaml-cpp's own
// exceptions); anything else escaping, and any sanitizer report, is a crash.
#include "fuzz_common.hpp"

#include "base/errors.hpp"
#include "io/scene_yaml.hpp"
#include "scene/stability.hpp"
#include "simulation/simulation.hpp"

#include <yaml-cpp/exceptions.h>

#include <variant>

namespace {

// Fuzz-only bounds on one execution's work (the loader allows a scene to run for up to 1e12
// steps on up to 1024 threads, which is right for a user and wrong for a fuzzer): a few steps
// exercise compose, the first force evaluations and the health checks, one thread keeps an
// execution inside one process's core. The particles listed are bounded by the input's length
// (-max_len in tools/fuzz.sh), those inserted here (data/scenes/insert_bed.yaml's 2645 pass).
constexpr long kFuzzMaxSteps = 3;
constexpr int kFuzzThreads = 1;
constexpr long kFuzzMaxInserted = 4000;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (vdem::fuzz::names_file_outside(text))
    return -1; // not added to the corpus
  const std::string path = vdem::fuzz::write_input("scene.yaml", text).string();
  try {
    vdem::Scene scene = vdem::load_scene(path, vdem::SceneLimits{kFuzzMaxInserted});
    // As `vdem run`: compose runs the step check under the refuse policy, the command line under
    // warn (once each: the check solves eigenproblems, the costliest part of an execution).
    if (scene.stability_check == vdem::Scene::StabilityPolicy::Warn)
      (void)vdem::stability_problems(scene);
    scene.threads = kFuzzThreads;
    vdem::Simulation sim = vdem::compose(scene);
    std::visit(
        [&](auto& engine) {
          engine.run(scene.end_time, [](const auto& e) { return e.steps() < kFuzzMaxSteps; });
          (void)engine.kinetic_energy();
        },
        sim);
  } catch (const vdem::InputError&) {
  } catch (const vdem::InstabilityError&) {
  } catch (const YAML::Exception&) {
  }
  return 0;
}
