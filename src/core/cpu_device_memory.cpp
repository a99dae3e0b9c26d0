// keepFreedHeapMapped (engine.h): glibc's malloc thresholds for a process that runs a CPU Vulkan
// device. Mesa's lavapipe allocates each frame's scene (64 KiB bin blocks, the vertex shader's
// outputs) with malloc on its own threads and frees it when the frame ends. With glibc's defaults
// (M_TRIM_THRESHOLD 128 KiB) the thread arena then hands the top of its heap back to the kernel
// (madvise MADV_DONTNEED), and the next frame faults every page in again, zeroed: measured on
// lavapipe (docs/benchmarks.md, "lavapipe, 2026-12-25 13:20-14:10 UTC") as a fixed 10 to 15 ms a
// frame at 7,680 triangles with unified's 26 flat varyings, whatever the resolution.
#include <cstddef>  // any C library header: it defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "unilight/engine.h"

namespace unilight {

bool keepFreedHeapMapped() {
#if defined(__GLIBC__)
  // Free memory above the trim threshold goes back to the kernel; 64 MiB holds a 1920x1080 frame's
  // bins. Setting it turns glibc's dynamic mmap threshold off, so the mmap threshold is set too:
  // blocks below 16 MiB come from the heap (and are reused), larger ones are mapped on their own.
  constexpr int kTrimThreshold = 64 << 20;
  constexpr int kMmapThreshold = 16 << 20;
  return mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1 && mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
#else
  return false;
#endif
}

}  // namespace unilight
