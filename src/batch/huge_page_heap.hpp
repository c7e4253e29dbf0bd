/// @file huge_page_heap.hpp
/// @brief The heap a rendering process draws from: transparent huge pages, kept for the batch.
#pragma once

namespace loci {

/// Makes malloc take every block from its heap (no mmap'd blocks) and never trim it, and grows
/// the heap once by 1 GiB of address space advised for transparent huge pages (the kernel's
/// THP setting `madvise` or `always`), freed at once: nothing is resident until it is touched,
/// and every block freed is reused by the next figure without a page fault.
///
/// Why: Mesa's framebuffers and vertex buffers and VTK's arrays are allocated afresh for every
/// figure; with 4 KiB pages their first touch is tens of thousands of page faults a figure,
/// dear on a virtual machine, and glibc's malloc hands large freed blocks back to the kernel,
/// to be mapped and zeroed again (`clear_page` was a third of the main thread's time in the
/// 12-figure batch). Huge pages save a sixth of the batch (BENCHMARKS.md).
///
/// Once per process, and only in the one that draws (each worker of `-j N`, which keeps its own
/// heap). Left as it is: a GLIBC_TUNABLES that sets any of malloc's tunables or a MALLOC_…_
/// variable for the settings used here (the user is then in charge:
/// `GLIBC_TUNABLES=glibc.malloc.hugetlb=0` turns huge pages off), a process with a preloaded
/// library (valgrind, heaptrack, another malloc: the reservation would be its largest block),
/// builds with a sanitizer, and a heap that cannot grow by 1 GiB (malloc's settings are put
/// back to glibc's defaults and the batch runs on 4 KiB pages). Under strict overcommit
/// (vm.overcommit_memory = 2) each drawing process holds the 1 GiB as commit charge.
void keepAHugePageHeap();

}  // namespace loci
