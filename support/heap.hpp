#pragma once
// How the process's heap treats freed memory. footlab's planners and generators allocate and free
// buffers of several MB many times a second (a sampled motion is ~336 B per 5 ms sample); with
// glibc's defaults, freed space at the top of the heap is returned to the kernel and every next
// buffer faults its pages in again (measured: ~200,000 minor faults in one repair benchmark, half
// of its time). A control loop must not page-fault, so a real-time process keeps its memory, as
// the usual real-time Linux practice does.
namespace footlab::support {

// Called once at the start of a program (footlab, the benchmarks): freed memory stays in the
// process for reuse (no trimming of the heap's top, a padded growth, buffers up to 32 MB served
// from the heap rather than by a fresh mmap each). No effect where the C library is not glibc.
void keep_freed_memory();

}  // namespace footlab::support
