/// @file atomic_file.cpp
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <pthread.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace loci {
namespace {

// The temporary file being written, for removePendingTemporary(): set before the file exists,
// cleared once it is renamed or removed.
char pendingPath[4096];
volatile std::sig_atomic_t pending = 0;

}  // namespace

void removePendingTemporary() noexcept {
  if (pending) unlink(pendingPath);
}

std::string temporaryPrefix(const std::filesystem::path& target) {
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  return (dir / ("." + target.filename().string() + ".")).string();
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes) {
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string temporary = temporaryPrefix(target) + "XXXXXX";
  if (temporary.size() >= sizeof pendingPath)
    throw std::runtime_error(target.string() + ": the path is too long");
  // Block SIGINT and SIGTERM while the file comes into being and is registered, so that a
  // handler never misses it.
  sigset_t stop, previous;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, &previous);
  const int fd = mkstemp(temporary.data());
  if (fd >= 0) {
    std::memcpy(pendingPath, temporary.c_str(), temporary.size() + 1);
    pending = 1;
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  // Unregisters the temporary (it has been renamed or removed), signals blocked likewise.
  const auto settle = [&] {
    pthread_sigmask(SIG_BLOCK, &stop, nullptr);
    pending = 0;
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  };
  if (fd < 0)
    throw std::runtime_error(target.string() + ": cannot create a file in " + dir.string() + ": " +
                             std::strerror(errno));
  const auto fail = [&](const char* what) {
    const int error = errno;
    close(fd);
    unlink(temporary.c_str());
    settle();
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
    settle();
    throw std::runtime_error(target.string() + ": cannot write: " + std::strerror(error));
  }
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);  // renamed and unregistered as one step
  const int renamed = std::rename(temporary.c_str(), target.c_str());
  const int error = errno;
  if (renamed != 0) unlink(temporary.c_str());
  pending = 0;
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (renamed != 0)
    throw std::runtime_error(target.string() +
                             ": cannot rename into place: " + std::strerror(error));
}

}  // namespace loci
