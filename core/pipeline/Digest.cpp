#include "core/pipeline/Digest.h"

#include <cstdio>
#include <cstring>

namespace inertialab {
namespace {
constexpr std::uint64_t kMultiplier = 0xff51afd7ed558ccdULL;

std::uint64_t rotl(std::uint64_t x, int r)
{
    return (x << r) | (x >> (64 - r));
}

std::uint64_t mix(std::uint64_t h)
{
    // MurmurHash3's 64-bit finaliser: every input bit reaches every output bit.
    h ^= h >> 33;
    h *= kMultiplier;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    h ^= h >> 33;
    return h;
}
} // namespace

void Digest::add(const void* data, std::size_t bytes)
{
    const auto* p = static_cast<const unsigned char*>(data);
    length_ += bytes;
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
        std::uint64_t word = 0;
        std::memcpy(&word, p + i, 8);
        state_ = rotl(state_ ^ (word * kMultiplier), 29) * 0x9e3779b97f4a7c15ULL;
    }
    // The tail, one byte at a time, so that split calls and one call fold the same words only
    // when they split at multiples of eight; keys are always built the same way.
    for (; i < bytes; ++i) {
        state_ = rotl(state_ ^ (p[i] * kMultiplier), 23) * 0x9e3779b97f4a7c15ULL;
    }
}

std::uint64_t Digest::value() const
{
    return mix(state_ ^ length_);
}

std::string Digest::hex() const
{
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value()));
    return text;
}

} // namespace inertialab
