#pragma once
// A file that is either whole or absent under its name: written to NAME.part, then flushed,
// closed and renamed to NAME by commit(), every step's status checked (a full disk is an error
// naming the file, never a short file under the final name). A file abandoned before commit()
// (an exception, a crash) stays NAME.part, a name that says it is incomplete. A path that is a
// special file (a device such as /dev/full, a FIFO) is written in place: a rename would replace
// the device node itself.
#include <fmt/format.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace vdem {

class AtomicFile {
public:
  // Creates the parent folders and opens the temporary (mode "w", or "a" to append to an
  // existing temporary); throws std::runtime_error naming the file if that fails.
  explicit AtomicFile(std::string path, const char* mode = "w");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() const { return file_; }
  const std::string& path() const { return path_; }
  // Where the data goes until commit(): NAME.part, or NAME itself for a special file.
  const std::string& temp_path() const { return temp_; }
  bool in_place() const { return temp_ == path_; }

  // fmt::print to the file; a failed write throws naming the file (fmt's own error names none).
  template <class... Args> void print(fmt::format_string<Args...> format, Args&&... args) {
    try {
      fmt::print(file_, format, std::forward<Args>(args)...);
    } catch (const std::system_error& e) {
      throw std::runtime_error(failure(e.code().value()));
    }
  }

  // Throws std::runtime_error "NAME: cannot be written: REASON" if a write has failed.
  void check() const;
  // Flushes what was written to the file and returns its length in bytes (checked).
  long long flush();
  // Flushes, syncs (when `sync`), closes and renames to the final name; throws naming the file.
  void commit(bool sync = false);
  // Closes and removes the temporary (a file opened early that the run never filled), leaving
  // nothing under either name; a special file is only closed. Never throws.
  void discard() noexcept;
  // The message for a failed write with errno-style code `error`.
  std::string failure(int error) const;

  // The temporary name a file at `path` is written under.
  static std::string temp_name(const std::string& path) { return path + ".part"; }

private:
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
};

// Writes `bytes` to `path` whole or not at all (AtomicFile), syncing it to the device first
// when `sync`.
void write_file_atomically(const std::string& path, const std::string& bytes, bool sync = false);

} // namespace vdem
