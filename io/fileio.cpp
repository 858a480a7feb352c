#include "io/fileio.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

namespace rheo {

namespace fs = std::filesystem;

void throw_io(const std::string& verb, const fs::path& path, int err) {
  throw IoError("cannot " + verb + " " + path.string() + ": " + std::strerror(err));
}

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return !tail.empty() && s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Writes all of `data` to fd; returns 0 or the errno of the write that failed.
int write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (w == 0) return EIO;
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return 0;
}

int close_fd(int fd) { return ::close(fd) == 0 ? 0 : errno; }

}  // namespace

void rename_file(const fs::path& from, const fs::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    const int err = errno;
    ::unlink(from.c_str());
    throw IoError("cannot rename " + from.string() + " to " + to.string() + ": " + std::strerror(err));
  }
}

void sync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw_io("open", path, errno);
  const int err = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  // A folder on a file system that cannot sync folders reports EINVAL: nothing to do there.
  if (err != 0 && err != EINVAL) throw_io("sync", path, err);
}

void write_atomically(const fs::path& path, std::string_view data, bool sync) {
  test_hooks::before_write(path);
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw_io("write", path, errno);
  int err = 0;
  if (test_hooks::die_in_write(path)) {
    write_all(fd, data.data(), data.size() / 2);
    std::_Exit(137);
  }
  err = write_all(fd, data.data(), data.size());
  if (err == 0 && sync && ::fsync(fd) != 0) err = errno;
  const int cerr = close_fd(fd);
  if (err == 0) err = cerr;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw_io("write", path, err);
  }
  rename_file(tmp, path);
  if (sync) sync_path(path.has_parent_path() ? path.parent_path() : fs::path("."));
}

AppendFile::AppendFile(fs::path path, bool append) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd_ < 0) throw_io("write", path_, errno);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int err = errno;
    ::close(fd_);
    throw_io("write", path_, err);
  }
  size_ = static_cast<long long>(st.st_size);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view data) {
  const int err = write_all(fd_, data.data(), data.size());
  if (err != 0) {
    // Cut a partial piece off again (best effort: it needs no new space).
    if (::ftruncate(fd_, static_cast<off_t>(size_)) != 0) { /* the error below is the one to report */ }
    throw_io("write", path_, err);
  }
  size_ += static_cast<long long>(data.size());
}

void AppendFile::sync() {
  if (::fsync(fd_) != 0) throw_io("sync", path_, errno);
}

namespace test_hooks {

namespace {

struct Names {
  std::vector<std::string> names;
  std::vector<bool> fired;
};

Names read_names(const char* var) {
  Names n;
  const char* v = std::getenv(var);
  if (!v) return n;
  std::string s(v);
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    const std::string name = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!name.empty()) n.names.push_back(name);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  n.fired.assign(n.names.size(), false);
  return n;
}

std::mutex g_mutex;

}  // namespace

void before_write(const fs::path& path) {
  static Names stop = read_names("RHEO_TEST_STOP_BEFORE");
  if (stop.names.empty()) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  const std::string p = path.string();
  for (std::size_t k = 0; k < stop.names.size(); ++k)
    if (!stop.fired[k] && ends_with(p, stop.names[k])) {
      stop.fired[k] = true;
      std::raise(SIGSTOP);
    }
}

bool die_in_write(const fs::path& path) {
  static Names die = read_names("RHEO_TEST_DIE_IN_WRITE");
  for (const auto& name : die.names)
    if (ends_with(path.string(), name)) return true;
  return false;
}

}  // namespace test_hooks

}  // namespace rheo
