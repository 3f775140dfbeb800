#include "telos/startup_heap.hpp"

#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TELOS_FOREIGN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define TELOS_FOREIGN_ALLOCATOR 1
#endif
#endif

namespace telos::cli {

#if defined(__GLIBC__) && !defined(TELOS_FOREIGN_ALLOCATOR) && defined(MADV_HUGEPAGE)

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
constexpr std::uintptr_t kChunkHeader = 16;  // glibc: a block's address is its chunk's + 16
constexpr std::uintptr_t kSizeField = 8;     // what a request adds to a chunk (its size field)

// The block before the boundary: kept for the life of the process, never touched past its
// header, so it costs address space only. A reachable pointer, not a leak.
void* heap_filler = nullptr;

// The request whose chunk spans exactly [from, to) (both 16-byte aligned).
std::size_t request_spanning(std::uintptr_t from, std::uintptr_t to) {
  return static_cast<std::size_t>(to - from - kSizeField);
}

}  // namespace

HugeHeapOutcome place_heap_on_huge_page() noexcept {
  // Blocks up to 32 MiB from the heap (the two below are larger than the default 128 KiB
  // threshold); no shrinking, so the range stays mapped; growth in 4 MiB steps.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_TOP_PAD, 4 << 20);
  // The top chunk, the free end of the heap that new blocks are carved from, ends at the break;
  // glibc reports its size. (At `main` the heap exists: static initialisers have allocated.)
  const std::uintptr_t top = reinterpret_cast<std::uintptr_t>(::sbrk(0)) -
                             static_cast<std::uintptr_t>(mallinfo2().keepcost);
  std::uintptr_t boundary = (top + kHugePage - 1) & ~(kHugePage - 1);
  if (boundary - top < 4096) boundary += kHugePage;  // room for the filler's own header page
  // Grow the heap past the range with one block covering it: its header lies below the range
  // and the next chunk's above it, so no page of the range is touched before the advice.
  void* span = std::malloc(request_spanning(top, boundary + kHugePage + 4096));
  if (reinterpret_cast<std::uintptr_t>(span) != top + kChunkHeader) {
    std::free(span);
    return HugeHeapOutcome::kLayout;
  }
  const bool advised = ::madvise(reinterpret_cast<void*>(boundary), kHugePage, MADV_HUGEPAGE) == 0;
  std::free(span);  // back into the top chunk, which starts at `top` again
  if (!advised) return HugeHeapOutcome::kRefused;
  void* filler = std::malloc(request_spanning(top, boundary));
  if (reinterpret_cast<std::uintptr_t>(filler) != top + kChunkHeader) {
    std::free(filler);
    return HugeHeapOutcome::kLayout;
  }
  heap_filler = filler;
  return HugeHeapOutcome::kPlaced;
}

#else

HugeHeapOutcome place_heap_on_huge_page() noexcept { return HugeHeapOutcome::kUnsupported; }

#endif

}  // namespace telos::cli
