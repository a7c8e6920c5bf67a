#pragma once
// The process's memory: what it holds resident, and how the heap allocator is set up.

#include <cstddef>

namespace saphari::core {

/// Resident memory of this process, and its peak, in bytes (0 where /proc is missing).
std::size_t current_rss_bytes();
std::size_t peak_rss_bytes();

/// Returns the heap's free memory to the system: after a phase that freed many small blocks (grounding), the
/// allocator keeps them resident, and the memory limit counts resident memory.
void release_free_memory();

/// Sets the heap allocator up for the tools' workload, many small blocks and a few large tables: with mimalloc
/// (the build's default), its segments use 2 MiB pages, which makes a first touch of fresh memory one page
/// fault per 2 MiB instead of per 4 KiB (on a virtual machine, faults were a quarter of a 40 ms run). Called
/// first thing in main; a no-op with the system allocator.
void configure_allocator();

}  // namespace saphari::core
