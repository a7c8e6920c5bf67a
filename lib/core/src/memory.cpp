#include "saphari/core/memory.hpp"

#if defined(SAPHARI_USE_MIMALLOC)
#include <mimalloc.h>
#elif defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace saphari::core {
namespace {

// Reads one "Name: N kB" field of /proc/self/status.
std::size_t read_status_kilobytes(const char* field) {
  std::FILE* status = std::fopen("/proc/self/status", "r");
  if (status == nullptr) return 0;
  char line[256];
  std::size_t kilobytes = 0;
  std::size_t length = std::strlen(field);
  while (std::fgets(line, sizeof line, status) != nullptr) {
    if (std::strncmp(line, field, length) == 0) {
      kilobytes = std::strtoull(line + length, nullptr, 10);
      break;
    }
  }
  std::fclose(status);
  return kilobytes * 1024;
}

}  // namespace

std::size_t current_rss_bytes() { return read_status_kilobytes("VmRSS:"); }
std::size_t peak_rss_bytes() { return read_status_kilobytes("VmHWM:"); }

void release_free_memory() {
#if defined(SAPHARI_USE_MIMALLOC)
  mi_collect(true);
#elif defined(__GLIBC__)
  malloc_trim(0);
#endif
}

#if defined(SAPHARI_USE_MIMALLOC)
namespace {

// mimalloc reads its options when its library initializer runs, before main. An executable's preinit array
// runs before every library initializer, so the option is set there; it only writes mimalloc's option table,
// which the loader has already relocated, and allocates nothing. MIMALLOC_LARGE_OS_PAGES, when set, wins.
void set_allocator_options(int, char**, char**) {
  if (std::getenv("MIMALLOC_LARGE_OS_PAGES") == nullptr) mi_option_set(mi_option_large_os_pages, 1);
}

[[gnu::used, gnu::section(".preinit_array")]] void (*const preinit_allocator_options)(int, char**,
                                                                                      char**) = &set_allocator_options;

}  // namespace
#endif

void configure_allocator() {
#if defined(SAPHARI_USE_MIMALLOC)
  // Where the preinit array did not run (this object linked into a shared library), from now on at least.
  if (std::getenv("MIMALLOC_LARGE_OS_PAGES") == nullptr) mi_option_enable(mi_option_large_os_pages);
#endif
}

}  // namespace saphari::core
