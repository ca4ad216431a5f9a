#include "visual/render/allocator_tuning.h"

#include <malloc.h>

#include <mutex>

namespace bondsim::visual {

bool keep_freed_memory_in_process() {
  static std::once_flag once;
  static bool accepted = false;
  std::call_once(once, [] {
    // 1 GiB before trimming the heap top; 32 MiB (glibc's maximum on 64-bit) before a
    // block gets its own mmap, so a 640x480 frame's buffers stay in the heap.
    const int trim = mallopt(M_TRIM_THRESHOLD, 1 << 30);
    const int mmap = mallopt(M_MMAP_THRESHOLD, 32 << 20);
    accepted = trim == 1 && mmap == 1;
  });
  return accepted;
}

}  // namespace bondsim::visual
