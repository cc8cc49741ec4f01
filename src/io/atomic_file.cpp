#include "grasp/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace grasp {
namespace {

// umask(2) can only be read by setting it, which races with files that other
// threads create meanwhile; so it is read once, before main runs, and after
// that from /proc/self/status (Linux 4.7+), which does not change it.
mode_t umask_at_startup() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}
const mode_t kUmaskAtStartup = umask_at_startup();

mode_t current_umask() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return kUmaskAtStartup;
  char line[256];
  unsigned mask = 0;
  bool found = false;
  while (!found && std::fgets(line, sizeof line, f))
    found = std::sscanf(line, "Umask: %o", &mask) == 1;
  std::fclose(f);
  return found ? static_cast<mode_t>(mask) : kUmaskAtStartup;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  auto fail = [&](const std::string& what, int err) {
    throw OutputError(path + ": cannot write: " + what + ": " + std::strerror(err));
  };
  std::string tmpl = path + ".tmp.XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) fail("cannot create a temporary file beside it", errno);
  const std::string tmp(name.data());
  auto abandon = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(what, err);
  };
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t w = ::write(fd, contents.data() + done, contents.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      abandon("write failed");
    }
    done += static_cast<size_t>(w);
  }
  // mkstemp makes the file 0600; give it the usual permissions of a new file.
  if (::fchmod(fd, 0666 & ~current_umask()) != 0) abandon("chmod failed");
  if (::fsync(fd) != 0) abandon("fsync failed");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("close failed", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("rename failed", err);
  }
}

}  // namespace grasp
