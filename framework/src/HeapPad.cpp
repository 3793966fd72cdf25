#include "junction/framework/HeapPad.h"

#include <algorithm>
#include <climits>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace junction
{
    bool padHeap(std::size_t bytes)
    {
#if defined(__GLIBC__)
        // Setting the pad also stops glibc raising its mmap threshold with the blocks freed (from
        // 128 KB up to 32 MB on 64 bits): it is set to that top, so that large vectors stay in the
        // heap as they did. mallopt takes an int: a larger pad is clamped.
        const int pad = static_cast<int>(std::min<std::size_t>(bytes, INT_MAX));
        return ::mallopt(M_TOP_PAD, pad) == 1 && ::mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
#else
        (void)bytes;
        return false;
#endif
    }
} // namespace junction
