#pragma once
// Scene files in YAML. Every problem in a file is reported as a one-line error naming the file, the
// key and what is wrong (with the line number where yaml-cpp knows it).
#include "scene/scene.hpp"

#include "io/yaml_reader.hpp"

#include <string>

namespace vdem {

// Every problem in a scene file is an InputError (io/yaml_reader.hpp).
using SceneError = InputError;

Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& yaml_text, const std::string& source_name);
// Checks what cannot be seen key by key: particles inside the walls and clear of them, a usable
// time step. Throws SceneError. load_scene calls it; call it again after editing a Scene.
void validate_scene(const Scene& scene);

} // namespace vdem
