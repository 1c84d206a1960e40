#include "io/trajectory_csv.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace vdem {

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty())
    std::filesystem::create_directories(parent, ec);
  file_ = std::fopen(path.c_str(), "w");
  if (!file_)
    throw std::runtime_error(
        fmt::format("{}: cannot be created for writing: {}", path, std::strerror(errno)));
  fmt::print(file_, "time,id,x,y,z,vx,vy,vz,contacts\n");
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() {
  if (file_)
    std::fclose(file_);
}

void TrajectoryCsvWriter::write(double time, const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const Vec3& v = p.velocity[i];
    fmt::print(file_, "{:.12g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", time,
               p.id[i], x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), p.contacts[i]);
  }
}

} // namespace vdem
