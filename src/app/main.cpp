/// @file main.cpp
/// @brief The loci executable: parse, run, map errors to exit statuses (0, 1, 2: README, "Exit
/// statuses").
#include <limits.h>
#include <malloc.h>
#include <sys/auxv.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "app/cli.hpp"

// Builds whose sanitizer brings its own allocator: glibc's tunables mean nothing there. GCC
// defines __SANITIZE_ADDRESS__, clang answers __has_feature.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LOCI_OWN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define LOCI_OWN_ALLOCATOR 1
#endif
#endif

namespace {

/// The value of NAME in the environment `envp`, or nullptr. (In .preinit_array, `environ` is not
/// set up yet, so getenv cannot be used.)
const char* findInEnvironment(char** envp, const char* name) {
  const std::size_t length = std::strlen(name);
  for (char** entry = envp; entry != nullptr && *entry != nullptr; ++entry)
    if (std::strncmp(*entry, name, length) == 0 && (*entry)[length] == '=')
      return *entry + length + 1;
  return nullptr;
}

/// `loci render` asks glibc's malloc for transparent huge pages (the tunable
/// glibc.malloc.hugetlb=1, glibc 2.35 and later, with the kernel's THP setting `madvise` or
/// `always`): Mesa's framebuffers and vertex buffers and VTK's arrays are allocated afresh for
/// every figure, and with 4 KiB pages their first touch is tens of thousands of page faults a
/// figure — 0.3 s of a one-figure run and 0.55 s of the 12-figure batch on a virtual machine,
/// where a fault is dear (BENCHMARKS.md). glibc reads tunables only when a process starts, so
/// loci starts itself again, once, with the tunable added to GLIBC_TUNABLES: from
/// .preinit_array, before the libraries' constructors run: 0.07 s (0.09 s from main()).
///
/// Left as it is: a GLIBC_TUNABLES that already sets glibc.malloc.hugetlb (=0 turns this off),
/// a process with a preloaded library (valgrind, heaptrack, another malloc: it is in charge,
/// and valgrind would not follow the exec), a set-user-ID or capability-raised start (glibc
/// drops tunables there, which would restart loci without end), a start through the dynamic
/// loader (`ld.so loci ...`: /proc/self/exe is the loader), and builds with a sanitizer.
/// If the exec fails, loci goes on as started.
void restartWithHugePagesForRender(int argc, char** argv, char** envp) {
#if !defined(LOCI_OWN_ALLOCATOR)
  if (argc < 2 || std::strcmp(argv[1], "render") != 0) return;
  if (getauxval(AT_SECURE) != 0 || getauxval(AT_BASE) == 0) return;
  const char* preload = findInEnvironment(envp, "LD_PRELOAD");
  if (preload != nullptr && *preload != '\0') return;
  const char* tunables = findInEnvironment(envp, "GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) return;
  std::string entry = "GLIBC_TUNABLES=";
  if (tunables != nullptr && *tunables != '\0') entry += std::string(tunables) + ":";
  entry += "glibc.malloc.hugetlb=1";
  std::vector<char*> environment{entry.data()};
  for (char** e = envp; e != nullptr && *e != nullptr; ++e)
    if (std::strncmp(*e, "GLIBC_TUNABLES=", 15) != 0) environment.push_back(*e);
  environment.push_back(nullptr);
  // The executable's own path rather than /proc/self/exe, whose name the process would take
  // (ps, top would show "exe").
  std::array<char, PATH_MAX> self{};
  if (readlink("/proc/self/exe", self.data(), self.size() - 1) > 0)
    execve(self.data(), argv, environment.data());  // returns only on failure: go on as started
#else
  (void)argc;
  (void)argv;
  (void)envp;
#endif
}

// Run by the dynamic loader once every library is mapped, before any of their constructors.
[[gnu::used, gnu::section(".preinit_array")]] void (*const restartEarly)(int, char**, char**) =
    restartWithHugePagesForRender;

/// `loci render` keeps blocks of up to 32 MiB (glibc's largest mmap threshold) in malloc's heap
/// when they are freed, instead of unmapping them: a figure's framebuffers, image and arrays,
/// freed, are reused by the next figure without a page fault, rather than mapped afresh and
/// zeroed by the kernel (`clear_page` was a third of the main thread's time in the 12-figure
/// batch; with this, 1.62 → 1.45 s, five interleaved runs, peak memory the same: BENCHMARKS.md).
/// A fixed threshold also stops glibc from raising it itself as blocks are freed.
void keepLargeBlocksForRender(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "render") == 0) mallopt(M_MMAP_THRESHOLD, 32 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  keepLargeBlocksForRender(argc, argv);
  return loci::runCli(argc, argv);
}
