#include "io/end_state.hpp"

#include "io/atomic_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <filesystem>

namespace vdem {

std::vector<std::string> end_state_columns(const Particles& p) {
  std::vector<std::string> c = {"x", "y", "z", "r", "vx", "vy", "vz"};
  if (p.rotates())
    c.insert(c.end(), {"wx", "wy", "wz"});
  c.insert(c.end(), {"material", "fixed"});
  return c;
}

bool writable_material_name(const std::string& name) {
  return !name.empty() && name.find_first_of(" \t\r\n,#") == std::string::npos;
}

void write_end_state(const std::string& path, const std::string& source,
                     const std::vector<Material>& materials, const PeriodicBox& periodic, long step,
                     double time, const Particles& p) {
  const std::vector<std::string> columns = end_state_columns(p);
  AtomicFile f(path);
  // "{}" is fmt's shortest representation that reads back to the same double.
  f.print("# vdem end state of {} at t = {} s (step {}): {} particle{}\n",
          source.empty() ? std::string("a scene built in code") : source, time, step, p.size(),
          p.size() == 1 ? "" : "s");
  f.print("# read it with  particles: {{file: {}, columns: [{}]}}\n",
          std::filesystem::path(path).filename().string(), fmt::join(columns, ", "));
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
  f.commit();
}

} // namespace vdem
