// Heap allocations counted by interposing malloc & co. in pathcast_bench
// (glibc's __libc_* entry points do the work): shows that rendering a frame
// allocates a fixed handful of blocks, none per ray or per pixel.
#pragma once

#include <cstdint>

namespace pathcast::bench {

void count_allocations(bool on);
std::int64_t allocations();  // calls to malloc/calloc/realloc/memalign/... while counting was on

}  // namespace pathcast::bench
