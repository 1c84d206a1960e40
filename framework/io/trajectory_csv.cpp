#include "io/trajectory_csv.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace vdem {

namespace fs = std::filesystem;

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path,
                                         std::optional<long long> resume_at)
    : path_(path) {
  if (!resume_at) {
    file_ = std::make_unique<AtomicFile>(path);
    return;
  }
  header_written_ = true;
  const std::string part = AtomicFile::temp_name(path);
  std::error_code ec;
  if (fs::is_regular_file(path, ec) || fs::is_regular_file(part, ec)) {
    // A run that stopped cleanly renamed its trajectory; one that crashed left the temporary.
    const std::string from = fs::is_regular_file(part, ec) ? part : path;
    const auto size = static_cast<long long>(fs::file_size(from, ec));
    if (ec || size < *resume_at)
      throw std::runtime_error(fmt::format(
          "{}: holds {} bytes, fewer than the {} the checkpoint counted: not the trajectory of "
          "the checkpointed run",
          from, ec ? 0 : size, *resume_at));
    if (from != part)
      fs::rename(from, part);
    fs::resize_file(part, static_cast<std::uintmax_t>(*resume_at));
    file_ = std::make_unique<AtomicFile>(path, "a");
    return;
  }
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) { // a device: write on
    file_ = std::make_unique<AtomicFile>(path, "a");
    return;
  }
  throw std::runtime_error(
      fmt::format("{}: the trajectory to resume is missing (nor is there {})", path, part));
}

void TrajectoryCsvWriter::write_header(bool rotating) {
  // Spin goes after the columns every trajectory has, so a reader by column index still works.
  fmt::print(file_->get(), "time,id,x,y,z,vx,vy,vz,contacts{}\n", rotating ? ",wx,wy,wz" : "");
  header_written_ = true;
}

void TrajectoryCsvWriter::write(double time, const Particles& p) {
  std::FILE* f = file_->get();
  try {
    if (!header_written_)
      write_header(p.rotates());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.position[i];
      const Vec3& v = p.velocity[i];
      fmt::print(f, "{:.12g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}", time, p.id[i],
                 x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), p.contacts[i]);
      if (p.rotates()) {
        const Vec3& w = p.angular_velocity[i];
        fmt::print(f, ",{:.17g},{:.17g},{:.17g}", w.x(), w.y(), w.z());
      }
      std::fputc('\n', f);
    }
  } catch (const std::system_error& e) { // fmt's "cannot write to file" names no file
    throw std::runtime_error(file_->failure(e.code().value()));
  }
  file_->check();
}

long long TrajectoryCsvWriter::flush() {
  return file_->flush();
}

void TrajectoryCsvWriter::close() {
  if (!file_)
    return;
  if (!header_written_)
    write_header(false);
  std::exchange(file_, nullptr)->commit(true);
}

} // namespace vdem
