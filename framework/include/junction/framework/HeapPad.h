#pragma once
// The heap's spare room at its top (glibc's M_TOP_PAD). An evaluation allocates and frees a few
// hundred KB; with glibc's default pad (128 KB) the heap is trimmed back after it and grown again by
// the next, and each page grown again is a page fault (about 60 per time-aware evaluation on
// cross-24, 4 % of its time: docs/performance.md). The command-line tool keeps more room.

#include <cstddef>

namespace junction
{
    /** Asks malloc to keep `bytes` spare at the top of the heap when it grows and when it trims,
        and to serve blocks up to 32 MB from the heap; false where the C library has no such
        settings (nothing changes then). */
    bool padHeap(std::size_t bytes);
} // namespace junction
