#pragma once
// Writing files so that a failure is reported and never costs what is already on disk.
//
// Every function throws IoError ("cannot write PATH: <strerror>") when the system refuses a
// write (a full disk gives ENOSPC, a file-size limit EFBIG: main() ignores SIGXFSZ so that the
// limit comes back as an error instead of killing the process). Whole files are written to
// `PATH.tmp` and renamed over PATH, so PATH holds either its old or its new content; a failed
// write removes its temporary file (which frees the space it took).
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rheo {

// An I/O failure: the message names the file and the system's reason.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "cannot <verb> PATH: <strerror(err)>" as an IoError.
[[noreturn]] void throw_io(const std::string& verb, const std::filesystem::path& path, int err);

// Writes `data` to PATH.tmp, optionally fsyncs it, and renames it to PATH (with `sync`, the
// folder is fsynced after the rename too, so the new name survives a power cut).
void write_atomically(const std::filesystem::path& path, std::string_view data, bool sync = false);

// rename(2) that throws IoError naming both files; on failure `from` (a temporary file) is removed.
void rename_file(const std::filesystem::path& from, const std::filesystem::path& to);

// fsync(2) of a file or a folder; throws IoError.
void sync_path(const std::filesystem::path& path);

// A file written in appended pieces (log.txt, thermo.csv). Each append() is written whole or
// not at all: a short write (the disk filled up halfway) is cut back to the previous length,
// so the file never ends in half a line.
class AppendFile {
 public:
  AppendFile(std::filesystem::path path, bool append);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  void append(std::string_view data);
  // fsync(2): what was appended is on disk.
  void sync();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  long long size_ = 0;
};

// Test hooks, read from the environment once per process (tests/cli/*.sh use them):
//   RHEO_TEST_STOP_BEFORE=NAME[,NAME...]  before creating a file whose path ends with NAME,
//                                         the process stops itself (SIGSTOP) so that a test can
//                                         act at that exact state (fill the disk, send a signal,
//                                         kill -9) and then send SIGCONT; each NAME fires once.
//   RHEO_TEST_DIE_IN_WRITE=NAME[,NAME...] halfway through writing a file whose path ends with
//                                         NAME (a frame, an index, a checkpoint), the process
//                                         dies as if by kill -9 (exit 137), leaving the partial
//                                         temporary file.
namespace test_hooks {
void before_write(const std::filesystem::path& path);
bool die_in_write(const std::filesystem::path& path);
}  // namespace test_hooks

}  // namespace rheo
