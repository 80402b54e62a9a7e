// Counts the bytes live on the heap through the global operator new and
// delete, which heap_counter.cpp replaces (so every allocation of the
// program is seen: OpenMesh's shared library resolves them to it). Linked
// into one test executable only. Under valgrind, which replaces operator
// new and delete itself, the counters stay at 0. The replacements live in
// their own file so that no call site inlines them (valgrind would then
// see a delete it did not allocate).
#pragma once

#include <cstddef>

namespace lqapp::test {

std::size_t heap_live();
std::size_t heap_peak();
// Restarts the peak from the bytes live now.
void reset_heap_peak();

}  // namespace lqapp::test
