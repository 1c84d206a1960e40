#pragma once
// What the libFuzzer targets share: a private folder in which each input becomes a file (the
// readers under test read files, not bytes), and the rule that only InputError,
// InstabilityError and yaml-cpp's exceptions are expected; anything else that escapes a target
// reaches libFuzzer, which reports it as a crash.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace vdem::fuzz {

// A folder made once per process under $TMPDIR (or /tmp) and removed at exit.
const std::filesystem::path& work_dir();

// Writes bytes to work_dir()/name and returns the path.
std::filesystem::path write_input(const std::string& name, std::string_view bytes);

// Fuzz-only guard: true if a scene text names a particle file that would leave work_dir() (an
// absolute path, or one with a '..' component). The harness skips such inputs, so a mutated
// scene cannot read /dev/zero or a file elsewhere on the machine; the loader itself must still
// refuse such files with an InputError (tests/data/bad_scenes/particle_file_*.yaml).
bool names_file_outside(std::string_view scene_text);

} // namespace vdem::fuzz
