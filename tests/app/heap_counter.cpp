#include "heap_counter.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>

namespace {

std::atomic<std::size_t> g_live{0};
std::atomic<std::size_t> g_peak{0};

void* counted(void* p)
{
    if (p) {
        const std::size_t now = g_live += malloc_usable_size(p);
        std::size_t peak = g_peak.load();
        while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
        }
    }
    return p;
}

void uncount(void* p)
{
    if (p) {
        g_live -= malloc_usable_size(p);
        std::free(p);
    }
}

void* allocate(std::size_t n)
{
    void* p = counted(std::malloc(n ? n : 1));
    if (!p)
        throw std::bad_alloc();
    return p;
}

void* allocate_aligned(std::size_t n, std::align_val_t a)
{
    const auto align = static_cast<std::size_t>(a);
    void* p = counted(std::aligned_alloc(align, (std::max<std::size_t>(n, 1) + align - 1) / align * align));
    if (!p)
        throw std::bad_alloc();
    return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted(std::malloc(n ? n : 1)); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted(std::malloc(n ? n : 1)); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void operator delete(void* p) noexcept { uncount(p); }
void operator delete[](void* p) noexcept { uncount(p); }
void operator delete(void* p, std::size_t) noexcept { uncount(p); }
void operator delete[](void* p, std::size_t) noexcept { uncount(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { uncount(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { uncount(p); }
void operator delete(void* p, std::align_val_t) noexcept { uncount(p); }
void operator delete[](void* p, std::align_val_t) noexcept { uncount(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { uncount(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { uncount(p); }

namespace lqapp::test {

std::size_t heap_live() { return g_live.load(); }
std::size_t heap_peak() { return g_peak.load(); }
void reset_heap_peak() { g_peak = g_live.load(); }

}  // namespace lqapp::test
