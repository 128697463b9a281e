#include "support/heap.hpp"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace footlab::support {

void keep_freed_memory() {
#if defined(__GLIBC__)
  constexpr int mib = 1 << 20;
  mallopt(M_MMAP_THRESHOLD, 32 * mib);  // the largest glibc accepts; larger blocks are mmapped
  mallopt(M_TRIM_THRESHOLD, 1024 * mib);
  mallopt(M_TOP_PAD, 64 * mib);
#endif
}

}  // namespace footlab::support
