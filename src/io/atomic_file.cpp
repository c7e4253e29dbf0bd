/// @file atomic_file.cpp
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace loci {

void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes) {
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string temporary = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temporary.data());
  if (fd < 0)
    throw std::runtime_error(target.string() + ": cannot create a file in " + dir.string() + ": " +
                             std::strerror(errno));
  const auto fail = [&](const char* what) {
    const int error = errno;
    close(fd);
    unlink(temporary.c_str());
    throw std::runtime_error(target.string() + ": " + what + ": " + std::strerror(error));
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write");
    done += static_cast<std::size_t>(n);
  }
  if (fchmod(fd, 0644) != 0) fail("cannot set permissions");
  if (close(fd) != 0) {
    const int error = errno;
    unlink(temporary.c_str());
    throw std::runtime_error(target.string() + ": cannot write: " + std::strerror(error));
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    unlink(temporary.c_str());
    throw std::runtime_error(target.string() +
                             ": cannot rename into place: " + std::strerror(error));
  }
}

}  // namespace loci
