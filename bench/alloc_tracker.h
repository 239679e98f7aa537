// Heap accounting for benchmarks: linking alloc_tracker.cpp replaces the global
// operator new/delete of the executable, so the bytes live on the heap and their peak
// can be read around any piece of work (more precise than the process RSS, which never
// shrinks).
#pragma once

#include <cstddef>

namespace tutrace::bench {

std::size_t heapBytesNow();
std::size_t heapBytesPeak();
// Restarts peak tracking from the current level.
void resetHeapPeak();

}  // namespace tutrace::bench
