// returnFreedMemoryToSystem: the free pages malloc keeps go back to the
// system. Not under AddressSanitizer, whose allocator is not glibc's (and
// whose malloc_trim does nothing): there the test is not built, rather than
// counted as passed.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "engine/util/freed_memory.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SKINVIEW_TEST_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SKINVIEW_TEST_UNDER_ASAN 1
#endif

#ifndef SKINVIEW_TEST_UNDER_ASAN
namespace {

// This process's resident anonymous memory (/proc/self/status RssAnon), KiB.
uint64_t residentAnonymousKiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("RssAnon:", 0) == 0) return std::stoull(line.substr(8));
  }
  ADD_FAILURE() << "no RssAnon in /proc/self/status";
  return 0;
}

TEST(FreedMemory, FreePagesInTheHeapGoBackToTheSystem) {
  // 64 MiB in 32 KiB blocks (below malloc's mmap threshold: from the heap),
  // every page written. Every other block is freed: the free blocks lie
  // between used ones, so free() itself cannot shrink the heap.
  constexpr size_t kBlock = 32 * 1024;
  constexpr size_t kBlocks = 2048;
  std::vector<void*> blocks(kBlocks);
  for (void*& b : blocks) {
    b = std::malloc(kBlock);
    ASSERT_NE(b, nullptr);
    std::memset(b, 0x5a, kBlock);
  }
  for (size_t i = 0; i < kBlocks; i += 2) {
    std::free(blocks[i]);
    blocks[i] = nullptr;
  }
  const uint64_t kept = residentAnonymousKiB();
  skinview::returnFreedMemoryToSystem();
  const uint64_t returned = residentAnonymousKiB();
  // Half of 64 MiB was freed; each free block gives back its whole pages
  // (all but about one of its eight).
  EXPECT_GE(kept, returned + 24 * 1024) << "resident before " << kept << " KiB, after " << returned << " KiB";
  // The blocks in use are untouched.
  for (size_t i = 1; i < kBlocks; i += 2) {
    const auto* bytes = static_cast<const uint8_t*>(blocks[i]);
    ASSERT_EQ(bytes[0], 0x5a);
    ASSERT_EQ(bytes[kBlock - 1], 0x5a);
    std::free(blocks[i]);
  }
}

}  // namespace
#endif
