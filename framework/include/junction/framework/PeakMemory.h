#pragma once
// Peak resident memory of this process over a stretch of work (Linux): the kernel's high-water
// mark VmHWM, which writing "5" to /proc/self/clear_refs resets to the current resident size.
// One stretch at a time: with several threads at work, the figure covers all of them.

namespace junction
{
    /** Hands malloc's free memory back to the kernel (malloc_trim), then resets the high-water mark
        to what is still resident; false where the kernel does not allow it (the mark then covers
        the process's whole life so far). */
    bool resetPeakMemory();
    /** VmHWM in MB (2^20 bytes) since the last reset (or the start); NaN where it cannot be read. */
    double peakMemoryMegabytes();
} // namespace junction
