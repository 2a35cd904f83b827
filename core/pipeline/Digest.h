#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace inertialab {

/// A 64-bit fingerprint of bytes, for cache keys and checksums (not for security): words of
/// eight bytes folded with a multiply and rotate, then a final mix. Written here because none
/// of our dependencies offers a fast non-cryptographic hash (a byte-wise FNV-1a would spend
/// ~5 ms on a ten-node session's inputs; this spends about one).
class Digest {
public:
    void add(const void* data, std::size_t bytes);
    void add(std::string_view text) { add(text.data(), text.size()); }
    template <typename T> void addValue(const T& value) { add(&value, sizeof value); }

    std::uint64_t value() const;
    std::string hex() const; ///< 16 lowercase hex digits

private:
    std::uint64_t state_ = 0x9e3779b97f4a7c15ULL;
    std::uint64_t length_ = 0;
};

} // namespace inertialab
