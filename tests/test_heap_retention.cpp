// keepFreedHeapMapped (engine.h): after it, memory a thread frees is reused without the kernel
// faulting fresh pages in, which is what lavapipe's per-frame allocations need (no GPU involved:
// the test measures glibc's malloc directly, in a thread of its own as lavapipe's are).
#include <sys/resource.h>

#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include <malloc.h>

#include <gtest/gtest.h>

#include "unilight/unilight.h"

namespace unilight {
namespace {

constexpr size_t kBlock = 64 << 10;  // llvmpipe's scene data block
constexpr int kBlocks = 256;         // 16 MiB, 4,096 pages

// Minor page faults of the calling thread while it allocates, writes and frees kBlocks blocks.
long faultsOfOneRound() {
  rusage before{}, after{};
  getrusage(RUSAGE_THREAD, &before);
  std::vector<char*> blocks(kBlocks);
  for (char*& p : blocks) {
    p = static_cast<char*>(std::malloc(kBlock));
    std::memset(p, 1, kBlock);
    asm volatile("" : : "r"(p) : "memory");  // the writes happen: the compiler may not drop them
  }
  for (char* p : blocks) std::free(p);
  getrusage(RUSAGE_THREAD, &after);
  return after.ru_minflt - before.ru_minflt;
}

// The second of two rounds in a new thread: the first maps the arena's pages.
long faultsOfSecondRound() {
  long second = 0;
  std::thread([&] {
    faultsOfOneRound();
    second = faultsOfOneRound();
  }).join();
  return second;
}

TEST(KeepFreedHeapMapped, FreedBlocksComeBackWithoutPageFaults) {
  // glibc's defaults first (trim above 128 KiB): the freed top of the heap goes back to the kernel,
  // so the second round faults most of its 4,096 pages in again. This is what the call fixes.
  ASSERT_EQ(mallopt(M_TRIM_THRESHOLD, 128 << 10), 1);
  ASSERT_EQ(mallopt(M_MMAP_THRESHOLD, 128 << 10), 1);
  EXPECT_GT(faultsOfSecondRound(), kBlocks);

  ASSERT_TRUE(keepFreedHeapMapped());
  EXPECT_LT(faultsOfSecondRound(), kBlocks / 8);
}

}  // namespace
}  // namespace unilight
