#include "io/atomic_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <unistd.h>
#include <utility>

namespace vdem {

namespace fs = std::filesystem;

namespace {

bool is_special(const std::string& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  return !ec && fs::exists(s) && !fs::is_regular_file(s) && !fs::is_directory(s);
}

} // namespace

AtomicFile::AtomicFile(std::string path, const char* mode)
    : path_(std::move(path)), temp_(is_special(path_) ? path_ : temp_name(path_)) {
  const fs::path parent = fs::path(path_).parent_path();
  std::error_code ec;
  if (!parent.empty())
    fs::create_directories(parent, ec);
  file_ = std::fopen(temp_.c_str(), mode);
  if (!file_)
    throw std::runtime_error(
        fmt::format("{}: cannot be created for writing: {}", path_, std::strerror(errno)));
}

AtomicFile::~AtomicFile() {
  if (file_)
    std::fclose(file_); // not committed: the temporary stays, under a name that says so
}

std::string AtomicFile::failure(int error) const {
  return fmt::format("{}: cannot be written: {}", path_, std::strerror(error != 0 ? error : EIO));
}

void AtomicFile::check() const {
  if (!file_ || std::ferror(file_))
    throw std::runtime_error(failure(errno));
}

long long AtomicFile::flush() {
  errno = 0;
  if (!file_ || std::fflush(file_) != 0 || std::ferror(file_))
    throw std::runtime_error(failure(errno));
  const long long at = std::ftell(file_);
  return at < 0 ? 0 : at;
}

void AtomicFile::discard() noexcept {
  if (!file_)
    return;
  std::fclose(std::exchange(file_, nullptr));
  if (!in_place()) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit(bool sync) {
  if (!file_)
    throw std::runtime_error(failure(EBADF));
  std::FILE* f = std::exchange(file_, nullptr);
  errno = 0;
  int error = 0;
  if (std::fflush(f) != 0 || std::ferror(f))
    error = errno != 0 ? errno : EIO;
  if (error == 0 && sync && !in_place() && ::fsync(fileno(f)) != 0)
    error = errno;
  if (std::fclose(f) != 0 && error == 0)
    error = errno != 0 ? errno : EIO;
  if (error != 0)
    throw std::runtime_error(failure(error));
  if (in_place())
    return;
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("{}: cannot be renamed to {}: {}", temp_, path_, ec.message()));
}

void write_file_atomically(const std::string& path, const std::string& bytes, bool sync) {
  AtomicFile f(path);
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    throw std::runtime_error(f.failure(errno));
  f.commit(sync);
}

} // namespace vdem
