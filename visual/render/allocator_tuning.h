#pragma once
// llvmpipe allocates and frees large scratch buffers every frame.  With glibc's
// defaults the freed memory goes back to the kernel (trim / munmap) and comes back as
// fresh zeroed pages on the next frame; stopping that gives about 35 % more frames per
// second (docs/rendering.md, "Memory").  This raises glibc's trim and mmap thresholds
// once per process.

namespace bondsim::visual {

// Idempotent and thread-safe; affects the whole process (by design: the memory is
// llvmpipe's).  Returns false if glibc refused a setting (e.g. under a sanitizer's
// allocator, where it does not apply).
bool keep_freed_memory_in_process();

}  // namespace bondsim::visual
