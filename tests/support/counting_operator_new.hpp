#pragma once
// Replaces the global operator new with one that counts every allocation in g_allocations, so a test
// can assert that a call allocates nothing (docs/architecture.md, "The per-worker loop allocates nothing").
// Include it from exactly one file of a test program: replacement allocation functions are defined
// here, not declared inline, as the standard requires ([replacement.functions]). A test file that includes
// it is built as a program of its own (tests/CMakeLists.txt), not into its layer's program, so including it
// there is enough.
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Neither is inlined: GCC 12's -Wmismatched-new-delete, seeing only one of the pair inlined into a caller,
// warns of free() on a pointer from operator new (GoogleTest's test factory, sanitize preset at -O1) or of
// operator delete on a pointer from malloc (std::vector at -O3), though the pair matches; under the presets'
// -Werror that is an error.
[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t /*size*/) noexcept { std::free(p); }
