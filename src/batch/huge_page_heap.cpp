/// @file huge_page_heap.cpp
#include "batch/huge_page_heap.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

// Builds whose sanitizer brings its own allocator: glibc's malloc settings mean nothing there.
// GCC defines __SANITIZE_ADDRESS__, clang answers __has_feature.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LOCI_OWN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define LOCI_OWN_ALLOCATOR 1
#endif
#endif

namespace loci {
#if !defined(LOCI_OWN_ALLOCATOR)
namespace {

constexpr std::size_t kReservedHeap = std::size_t{1} << 30;
constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
// glibc's defaults, put back when the heap cannot grow (with them, glibc no longer slides its
// mmap threshold as blocks are freed: the one way in which malloc is then not as it was).
constexpr int kDefaultMmapMax = 65536, kDefaultTrimThreshold = 128 * 1024;

}  // namespace
#endif

void keepAHugePageHeap() {
#if !defined(LOCI_OWN_ALLOCATOR)
  static bool kept = false;
  if (kept) return;
  kept = true;
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && *preload != '\0') return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.") != nullptr) return;
  for (const char* name :
       {"MALLOC_MMAP_MAX_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TOP_PAD_"})
    if (std::getenv(name) != nullptr) return;
  mallopt(M_MMAP_MAX, 0);              // every block from the heap, reused when freed
  mallopt(M_TRIM_THRESHOLD, INT_MAX);  // and never handed back
  void* block = std::malloc(kReservedHeap);
  if (block == nullptr) {
    mallopt(M_MMAP_MAX, kDefaultMmapMax);
    mallopt(M_TRIM_THRESHOLD, kDefaultTrimThreshold);
    return;
  }
  const auto start = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (start + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (start + kReservedHeap) & ~(kHugePage - 1);
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(block);
#endif
}

}  // namespace loci
