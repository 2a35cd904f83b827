#pragma once

#include "core/Error.h"

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <utility>

namespace inertialab {

/// A JSON value read as a whole number of type T, or a FormatError naming `file` and `what`
/// ("node 3's id") for a fraction, text or a number T cannot hold. nlohmann's get<T>() would
/// cast 1e30 to an integer (undefined behaviour) and wrap -5 into an unsigned type.
template <typename T>
T jsonInteger(const nlohmann::json& value, const std::string& what,
              const std::filesystem::path& file)
{
    static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
    if (value.is_number_unsigned() && std::in_range<T>(value.get<std::uint64_t>())) {
        return static_cast<T>(value.get<std::uint64_t>());
    }
    if (value.is_number_integer() && !value.is_number_unsigned() &&
        std::in_range<T>(value.get<std::int64_t>())) {
        return static_cast<T>(value.get<std::int64_t>());
    }
    const std::string kind = std::is_signed_v<T> ? "a whole number" : "a whole number, 0 or more,";
    throw FormatError(what + " must be " + kind + " of a plausible size, not " + value.dump() + ".",
                      file);
}

} // namespace inertialab
