#include "junction/framework/HeapPad.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>

// AddressSanitizer brings its own allocator, which has no such settings (its mallopt does nothing).
#if defined(__SANITIZE_ADDRESS__)
#define JUNCTION_OWN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JUNCTION_OWN_ALLOCATOR 1
#endif
#endif

#if defined(__GLIBC__) && !defined(JUNCTION_OWN_ALLOCATOR)
#include <malloc.h>
#include <unistd.h>

// Its own process under ctest (one test case per run): the settings are the process's.
TEST_CASE("padHeap keeps the pages of a freed block at the heap's top", "[heap]")
{
    REQUIRE(junction::padHeap(16u << 20));
    // 4 MB: above glibc's default mmap threshold (128 KB), below the 32 MB padHeap sets, so it comes
    // from the heap; freed, it is at the top, larger than the default trim threshold (128 KB).
    const std::size_t bytes = 4u << 20;
    const std::size_t mappedBefore = mallinfo2().hblkhd;
    char *block = static_cast<char *>(std::malloc(bytes));
    REQUIRE(block != nullptr);
    std::memset(block, 1, bytes);              // touched: resident
    CHECK(mallinfo2().hblkhd == mappedBefore); // not a separate mapping
    std::free(block);
    // Trimmed to the pad at most: the block's pages are still the heap's, where the next evaluation
    // finds them resident. With glibc's default pad (128 KB) the heap would end below its end.
    CHECK(static_cast<char *>(sbrk(0)) >= block + bytes);
}
#endif
