// place_heap_on_huge_page, in a process of its own (the layout it relies on is that of a fresh
// heap at `main`): what the process allocates afterwards starts on the advised 2 MiB boundary,
// and touching 1.5 MB of new blocks takes a handful of page faults instead of one per 4 KiB page.
// Exit code 0: passed; 1: failed (with the reason on stderr); 77: skipped (this host's kernel
// has no transparent huge pages to give, or the allocator is not glibc's).
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "telos/startup_heap.hpp"

namespace {

constexpr int kSkip = 77;

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// A counter of /proc/vmstat (0 when absent).
long vmstat(const std::string& name) {
  std::ifstream in("/proc/vmstat");
  std::string key;
  long value = 0;
  while (in >> key >> value) {
    if (key == name) return value;
  }
  return 0;
}

bool huge_pages_possible() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  return line.find("[always]") != std::string::npos || line.find("[madvise]") != std::string::npos;
}

int fail(const char* what) {
  std::fprintf(stderr, "startup_heap_check: %s\n", what);
  return 1;
}

}  // namespace

int main() {
  // Static initialisers have allocated and freed before `main` in the real program: so here.
  // Every other block freed, none of them next to another free one or large enough for a block
  // below: what follows must come from the top of the heap.
  std::vector<std::string> before;
  before.reserve(200);
  for (int i = 0; i < 200; ++i) before.push_back(std::string(static_cast<std::size_t>(i) * 7, 'x'));
  for (std::size_t i = 0; i < before.size(); i += 2) {
    before[i].clear();
    before[i].shrink_to_fit();
  }

  constexpr std::size_t kBlock = 4000;
  constexpr int kBlocks = 384;  // 1.5 MB: one page fault each on 4 KiB pages
  std::vector<char*> blocks;
  blocks.reserve(kBlocks);
  // Read before the heap is laid out: reading a file allocates.
  const bool possible = huge_pages_possible();
  const long fallbacks = vmstat("thp_fault_fallback");

  const auto outcome = telos::cli::place_heap_on_huge_page();
  if (outcome == telos::cli::HugeHeapOutcome::kUnsupported || !possible) return kSkip;
  if (outcome == telos::cli::HugeHeapOutcome::kRefused) return kSkip;
  if (outcome != telos::cli::HugeHeapOutcome::kPlaced) return fail("the heap was not laid out");

  const long faults = minor_faults();
  for (int i = 0; i < kBlocks; ++i) {
    auto* block = static_cast<char*>(std::malloc(kBlock));
    std::memset(block, 1, kBlock);
    blocks.push_back(block);
  }
  const long taken = minor_faults() - faults;
  const auto first = reinterpret_cast<std::uintptr_t>(blocks.front());
  const auto last = reinterpret_cast<std::uintptr_t>(blocks.back());
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  // The first block starts on the boundary (16 bytes past it: its chunk's header), and every
  // block after it lies in the same 2 MiB range.
  if (first % kHuge != 16) return fail("the first block is not on a 2 MiB boundary");
  if ((first & ~(kHuge - 1)) != (last & ~(kHuge - 1))) return fail("the blocks leave the range");
  if (vmstat("thp_fault_fallback") != fallbacks) return kSkip;  // no free huge page just now
  if (taken > 16) {
    std::fprintf(stderr, "startup_heap_check: %ld page faults for %d blocks\n", taken, kBlocks);
    return 1;
  }
  for (char* block : blocks) std::free(block);
  return 0;
}
