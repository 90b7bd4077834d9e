#pragma once
// Where glibc's malloc serves the heap (Linux desktops, not Android's or Apple's C libraries), a
// process that fills a few hundred MB of fresh heap, as a first rig does, spends about a sixth of
// its time in page faults: the kernel hands the heap out 4 KiB at a time. glibc backs its heap with
// transparent huge pages (2 MiB) when its `glibc.malloc.hugetlb=1` tunable is set, which it reads
// only when a process starts; a program that wants it set restarts itself with it, once. Page
// faults then halve and a first rig of 50k to 100k vertices takes about a tenth less time, at the
// same peak memory; the restart costs about 6 ms.

namespace posable {

/// Called first thing in main(): where the C library is glibc and the tunable is not yet in the
/// environment, adds it to GLIBC_TUNABLES (after whatever the user set there) and executes the
/// program again with the same arguments. Returns, having done nothing, under another C library,
/// under a sanitizer (which brings its own allocator), where the user named the tunable already
/// (their value stands) and after the restart; if the restart itself fails, the environment is
/// put back and the program goes on as it is.
void restart_with_huge_page_heap(char** argv);

}  // namespace posable
