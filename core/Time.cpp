#include "Time.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace inertialab {

std::string formatTime(TimeNs t)
{
    const bool negative = t < 0;
    // Round to the nearest millisecond, away from zero for halves.
    const std::uint64_t magnitude =
        negative ? static_cast<std::uint64_t>(-(t + 1)) + 1 : static_cast<std::uint64_t>(t);
    const std::uint64_t ms = (magnitude + kNanosPerMilli / 2) / kNanosPerMilli;
    const std::uint64_t hours = ms / 3'600'000;
    const std::uint64_t minutes = (ms / 60'000) % 60;
    const std::uint64_t seconds = (ms / 1000) % 60;
    const std::uint64_t millis = ms % 1000;
    char buffer[48];
    if (hours > 0) {
        std::snprintf(
            buffer, sizeof buffer, "%s%llu:%02llu:%02llu.%03llu", negative ? "-" : "",
            static_cast<unsigned long long>(hours), static_cast<unsigned long long>(minutes),
            static_cast<unsigned long long>(seconds), static_cast<unsigned long long>(millis));
    } else {
        std::snprintf(buffer, sizeof buffer, "%s%llu:%02llu.%03llu", negative ? "-" : "",
                      static_cast<unsigned long long>(minutes),
                      static_cast<unsigned long long>(seconds),
                      static_cast<unsigned long long>(millis));
    }
    return buffer;
}

std::string utcNowIso8601()
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return buffer;
}

} // namespace inertialab
