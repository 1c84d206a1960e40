#pragma once
// Scene files in YAML. Every problem in a file is reported as a one-line error naming the file, the
// key and what is wrong (with the line number where yaml-cpp knows it).
#include "scene/insertion.hpp"
#include "scene/scene.hpp"

#include "io/yaml_reader.hpp"

#include <string>

namespace vdem {

// Every problem in a scene file is an InputError (io/yaml_reader.hpp).
using SceneError = InputError;

// Bounds on what a scene file may ask the loader to build, beyond each key's own range: the
// particles its `insert:` blocks place, in all (scene/insertion.hpp's kMaxInserted for a user; a
// fuzzer, whose inputs are short, lowers it so that a few bytes cannot ask for minutes of work).
struct SceneLimits {
  long max_inserted = kMaxInserted;
};

Scene load_scene(const std::string& path, const SceneLimits& limits = {});
Scene parse_scene(const std::string& yaml_text, const std::string& source_name,
                  const SceneLimits& limits = {});
// Checks what cannot be seen key by key: particles inside the walls and clear of them, a usable
// time step. Throws SceneError. load_scene calls it; call it again after editing a Scene.
void validate_scene(const Scene& scene);

} // namespace vdem
