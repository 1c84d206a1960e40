#include "io/trajectory_csv.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace vdem {

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path) : path_(path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty())
    std::filesystem::create_directories(parent, ec);
  file_ = std::fopen(path.c_str(), "w");
  if (!file_)
    throw std::runtime_error(
        fmt::format("{}: cannot be created for writing: {}", path, std::strerror(errno)));
}

void TrajectoryCsvWriter::write_header(bool rotating) {
  // Spin goes after the columns every trajectory has, so a reader by column index still works.
  fmt::print(file_, "time,id,x,y,z,vx,vy,vz,contacts{}\n", rotating ? ",wx,wy,wz" : "");
  header_written_ = true;
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() {
  if (file_)
    std::fclose(file_);
}

void TrajectoryCsvWriter::write(double time, const Particles& p) {
  try {
    if (!header_written_)
      write_header(p.rotates());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.position[i];
      const Vec3& v = p.velocity[i];
      fmt::print(file_, "{:.12g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}", time,
                 p.id[i], x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), p.contacts[i]);
      if (p.rotates()) {
        const Vec3& w = p.angular_velocity[i];
        fmt::print(file_, ",{:.17g},{:.17g},{:.17g}", w.x(), w.y(), w.z());
      }
      std::fputc('\n', file_);
    }
  } catch (const std::system_error& e) { // fmt's "cannot write to file" names no file
    throw std::runtime_error(
        fmt::format("{}: cannot be written: {}", path_, std::strerror(e.code().value())));
  }
  if (std::ferror(file_))
    throw std::runtime_error(fmt::format("{}: cannot be written", path_));
}

void TrajectoryCsvWriter::close() {
  if (!file_)
    return;
  if (!header_written_)
    write_header(false);
  std::FILE* f = std::exchange(file_, nullptr);
  errno = 0;
  int error = 0;
  if (std::fflush(f) != 0 || std::ferror(f))
    error = errno != 0 ? errno : EIO;
  if (std::fclose(f) != 0 && error == 0)
    error = errno;
  if (error != 0)
    throw std::runtime_error(fmt::format("{}: cannot be written: {}", path_, std::strerror(error)));
}

} // namespace vdem
