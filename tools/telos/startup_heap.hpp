#pragma once
// A trial process's heap on one transparent huge page (docs/performance.md, start-up).

namespace telos::cli {

/// How `place_heap_on_huge_page` ended.
enum class HugeHeapOutcome {
  kPlaced,       ///< the heap's next 2 MiB lie on a range advised as a huge page
  kUnsupported,  ///< not glibc's allocator (a sanitizer's, another C library): nothing changed
  kLayout,       ///< the allocator did not carve the blocks where expected: nothing advised
  kRefused,      ///< the kernel refused the advice (no transparent huge pages): nothing advised
};

/// Lays the main heap out so that what the process allocates from now on falls on one 2 MiB
/// range the kernel is advised to back with a transparent huge page (`madvise(MADV_HUGEPAGE)`),
/// taken with one page fault instead of one per 4 KiB page. A trial process allocates about
/// 0.6 MB between `main` and its first tick, ~150 fresh pages; on a virtual machine each fault
/// costs some 11 µs, the huge page's one fault about 0.2 ms (zeroing 2 MiB).
///
/// How: with glibc's allocator, a block is carved from the top of the heap up to the next 2 MiB
/// boundary and kept (address space only: its pages are never touched), so the next block starts
/// on the boundary; the heap is first grown past the range without touching it, and the range
/// advised before anything is written there. It also keeps the heap from shrinking (trim
/// threshold 64 MiB, top pad 4 MiB) and takes blocks under 32 MiB from the heap instead of their
/// own mappings, so the range is neither given back nor bypassed. For a process that lives for
/// one trial: its heap's address space and 2 MiB of memory are what it costs.
/// Call it once, first thing in `main`, on the main thread. Never throws.
HugeHeapOutcome place_heap_on_huge_page() noexcept;

}  // namespace telos::cli
