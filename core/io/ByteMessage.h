#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace inertialab {

/// Values of plain types (numbers, enums, Eigen's fixed-size vectors and quaternions: bytes
/// with no pointers), vectors of them and strings, packed into bytes for a
/// child process's reply (IsolatedRead): both ends are this program, so no byte order or
/// versioning is needed.
class ByteWriter {
public:
    template <typename T> void put(const T& value)
    {
        static_assert(std::is_standard_layout_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
    template <typename T> void putAll(const std::vector<T>& values)
    {
        static_assert(std::is_standard_layout_v<T>);
        put<std::uint64_t>(values.size());
        bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    }
    void putText(std::string_view text)
    {
        put<std::uint64_t>(text.size());
        bytes_.append(text);
    }
    std::string take() { return std::move(bytes_); }

private:
    std::string bytes_;
};

/// Reads what a ByteWriter wrote, in the same order; throws std::length_error when the bytes
/// end early.
class ByteReader {
public:
    explicit ByteReader(std::string_view bytes)
        : bytes_(bytes)
    {
    }
    template <typename T> T get()
    {
        T value{};
        take(&value, sizeof value);
        return value;
    }
    template <typename T> std::vector<T> getAll()
    {
        const auto n = get<std::uint64_t>();
        if (n > (bytes_.size() - at_) / sizeof(T)) {
            throw std::length_error("short reply");
        }
        std::vector<T> values(n);
        take(values.data(), values.size() * sizeof(T));
        return values;
    }
    std::string getText()
    {
        const auto n = get<std::uint64_t>();
        if (n > bytes_.size() - at_) {
            throw std::length_error("short reply");
        }
        std::string text(bytes_.substr(at_, n));
        at_ += n;
        return text;
    }

private:
    void take(void* out, std::size_t size)
    {
        if (bytes_.size() - at_ < size) {
            throw std::length_error("short reply");
        }
        std::memcpy(out, bytes_.data() + at_, size);
        at_ += size;
    }
    std::string_view bytes_;
    std::size_t at_ = 0;
};

} // namespace inertialab
