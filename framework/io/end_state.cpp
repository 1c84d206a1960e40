#include "io/end_state.hpp"

#include "io/atomic_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <filesystem>
#include <string_view>

namespace vdem {

std::vector<std::string> end_state_columns(const Particles& p) {
  std::vector<std::string> c = {"x", "y", "z", "r", "vx", "vy", "vz"};
  if (p.rotates())
    c.insert(c.end(), {"wx", "wy", "wz"});
  c.insert(c.end(), {"material", "fixed"});
  return c;
}

bool writable_material_name(const std::string& name) {
  // The NUL too (a YAML "\0"): the reader refuses a line holding one.
  constexpr std::string_view separators(" \t\r\n,#\0", 7);
  return !name.empty() && name.size() <= 256 && name.find_first_of(separators) == std::string::npos;
}

void write_end_state(AtomicFile& f, const std::string& source,
                     const std::vector<Material>& materials, const PeriodicBox& periodic, long step,
                     double time, const Particles& p) {
  const std::vector<std::string> columns = end_state_columns(p);
  // The file's name as a YAML single-quoted scalar (a ' doubled), whatever it holds.
  std::string name = std::filesystem::path(f.path()).filename().string();
  for (std::size_t k = name.find('\''); k != std::string::npos; k = name.find('\'', k + 2))
    name.insert(k, 1, '\'');
  // "{}" is fmt's shortest representation that reads back to the same double.
  f.print("{}{} at t = {} s (step {}): {} particle{}\n", kEndStateFirstLine,
          source.empty() ? std::string("a scene built in code") : source, time, step, p.size(),
          p.size() == 1 ? "" : "s");
  if (p.size() == 0)
    f.print("# no particle is left (they all went through outlets): no scene can start from it, "
            "as a particle file must hold one\n");
  f.print("# read it with  particles: {{file: '{}', columns: [{}]}}\n", name,
          fmt::join(columns, ", "));
  // Particles in contact overlap: the start checks refuse that unless the scene allows it.
  f.print("# particles in contact overlap: a scene that reads it needs allow_initial_overlap: "
          "true\n");
  f.print("# {}\n", fmt::join(columns, " "));
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec3 x = p.position[i];
    std::array<int, 3> image{};
    periodic.wrap(x, image); // what a scene reading it would do: the file is its result
    const Vec3& v = p.velocity[i];
    f.print("{} {} {} {} {} {} {}", x.x(), x.y(), x.z(), p.radius[i], v.x(), v.y(), v.z());
    if (p.rotates()) {
      const Vec3& w = p.angular_velocity[i];
      f.print(" {} {} {}", w.x(), w.y(), w.z());
    }
    f.print(" {} {}\n", materials[static_cast<std::size_t>(p.material[i])].name,
            p.fixed(i) ? 1 : 0);
  }
}

} // namespace vdem
