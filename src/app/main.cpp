/// @file main.cpp
/// @brief The loci executable: parse, run, map errors to exit statuses (0, 1, 2: README, "Exit
/// statuses").
#include <limits.h>
#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "app/cli.hpp"

// Builds whose sanitizer brings its own allocator: glibc's malloc settings mean nothing there. GCC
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

/// `loci render` draws from a heap of transparent huge pages that it keeps for the whole batch.
///
/// Mesa's framebuffers and vertex buffers and VTK's arrays are allocated afresh for every
/// figure; with 4 KiB pages their first touch is tens of thousands of page faults a figure,
/// dear on a virtual machine, and glibc's malloc hands large freed blocks back to the kernel,
/// to be mapped and zeroed again for the next figure (`clear_page` was a third of the main
/// thread's time in the 12-figure batch). So, before anything is drawn, loci takes all of
/// malloc's memory from the heap (no mmap'd blocks), never trims it, and grows it once by
/// kReservedHeap of address space advised for transparent huge pages (the kernel's THP setting
/// `madvise` or `always`), freed at once: nothing is resident until it is touched, and every
/// block freed stays to be reused without a fault. It replaces a restart of the process with
/// glibc's tunable glibc.malloc.hugetlb=1, which cost 0.07 s and did not keep the blocks
/// (BENCHMARKS.md: the 12-figure batch 1.86 → 1.68 s, five interleaved runs; peak memory the
/// same).
///
/// Left as it is: a GLIBC_TUNABLES that sets glibc.malloc.hugetlb (glibc is then in charge:
/// `=0` turns huge pages off), a process with a preloaded library (valgrind, heaptrack, another
/// malloc: the reservation would be its largest block), builds with a sanitizer, and a heap
/// that cannot grow by kReservedHeap (the batch then runs on 4 KiB pages).
constexpr std::size_t kReservedHeap = std::size_t{1} << 30;
constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;

void keepAHugePageHeapForRender(int argc, char** argv) {
#if !defined(LOCI_OWN_ALLOCATOR)
  if (argc < 2 || std::strcmp(argv[1], "render") != 0) return;
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && *preload != '\0') return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) return;
  mallopt(M_MMAP_MAX, 0);              // every block from the heap, reused when freed
  mallopt(M_TRIM_THRESHOLD, INT_MAX);  // and never handed back
  void* block = std::malloc(kReservedHeap);
  if (block == nullptr) return;
  const auto start = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (start + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (start + kReservedHeap) & ~(kHugePage - 1);
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(block);
#else
  (void)argc;
  (void)argv;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  keepAHugePageHeapForRender(argc, argv);
  return loci::runCli(argc, argv);
}
