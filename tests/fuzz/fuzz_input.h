// Turning a fuzzer's byte string into typed inputs: every read consumes
// bytes from the front and yields zeros once the input is exhausted, so
// any byte string is a valid input and a short one is simply mostly zero.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace lqfuzz {

class Input {
public:
    Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::size_t remaining() const { return size_ - pos_; }

    std::uint8_t byte() {
        return pos_ < size_ ? data_[pos_++] : 0;
    }

    // A raw bit pattern: any float or double, NaN payloads and subnormals
    // included, so the contracts are tried on every kind of value.
    template <class T>
    T bits() {
        T value{};
        unsigned char raw[sizeof(T)] = {};
        for (std::size_t i = 0; i < sizeof(T); ++i) raw[i] = byte();
        std::memcpy(&value, raw, sizeof(T));
        return value;
    }

    // A mix of raw bit patterns and "interesting" values (0, ±1, exact
    // boundaries), because raw bits alone almost never hit w = 1 or an
    // exact 180° rotation.
    template <class T>
    T number() {
        const std::uint8_t kind = byte();
        switch (kind % 8) {
            case 0: return T(0);
            case 1: return T(1);
            case 2: return T(-1);
            case 3: return T(static_cast<std::int8_t>(byte())) / T(64);
            default: return bits<T>();
        }
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

// A broken contract: print what and where, then abort so that libFuzzer
// (or the replay driver's test) reports it with the input that caused it.
[[noreturn]] inline void fail(const char* file, int line, const char* what) {
    std::fprintf(stderr, "%s:%d: contract violated: %s\n", file, line, what);
    std::abort();
}

}  // namespace lqfuzz

#define LQFUZZ_CHECK(cond, what)                              \
    do {                                                      \
        if (!(cond)) ::lqfuzz::fail(__FILE__, __LINE__, what); \
    } while (0)
