/// @file main.cpp
/// @brief The loci executable: parse, run, map errors to exit statuses (SPEC: 0, 1, 2).
#include <limits.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <string>

#include "app/cli.hpp"

namespace {

/// `loci render` asks glibc's malloc for transparent huge pages (the tunable
/// glibc.malloc.hugetlb=1): Mesa's framebuffers and vertex buffers and VTK's arrays are
/// allocated afresh for every figure, and with 4 KiB pages their first touch is tens of
/// thousands of page faults a figure — 0.6 s of the 12-figure batch on a virtual machine,
/// where a fault is dear (BENCHMARKS.md). glibc reads tunables only when a process starts, so
/// loci starts itself again, once, with the tunable added to GLIBC_TUNABLES. A GLIBC_TUNABLES
/// that already sets glibc.malloc.hugetlb is left as it is (=0 turns this off); if the exec
/// fails, loci goes on without. Builds with AddressSanitizer, whose allocator replaces
/// glibc's, skip it.
void restartWithHugePagesForRender(int argc, char** argv) {
#if !defined(__SANITIZE_ADDRESS__)
  if (argc < 2 || std::strcmp(argv[1], "render") != 0) return;
  const char* inherited = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = inherited == nullptr ? "" : inherited;
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  const std::string hugePages = "glibc.malloc.hugetlb=1";
  const std::string value = tunables.empty() ? hugePages : tunables + ":" + hugePages;
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  // The executable's own path rather than /proc/self/exe, whose name the process would take
  // (ps, top would show "exe").
  std::array<char, PATH_MAX> self{};
  const ssize_t length = readlink("/proc/self/exe", self.data(), self.size() - 1);
  if (length > 0) execv(self.data(), argv);  // returns only on failure: go on as started
  if (inherited == nullptr)
    unsetenv("GLIBC_TUNABLES");
  else
    setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
#else
  (void)argc;
  (void)argv;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  restartWithHugePagesForRender(argc, argv);
  return loci::runCli(argc, argv);
}
