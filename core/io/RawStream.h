#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace inertialab {

/// The six 12-bit ADC channels of a SHIMMER node, in the order the node logs them.
enum class Channel : std::size_t { AccelX, AccelY, AccelZ, GyroX, GyroY, GyroZ };
constexpr std::size_t kChannelCount = 6;
constexpr std::uint16_t kAdcMax = 4095; ///< 12-bit ADC full scale, counts

using AdcSample = std::array<std::uint16_t, kChannelCount>;

/// A node's recording exactly as logged: per sample the 16-bit timestamp counter (32768 Hz clock,
/// wraps every 2 s) and the six ADC readings in counts. Never modified after reading.
struct RawStream {
    std::vector<std::uint16_t> counter;
    std::vector<AdcSample> adc;

    std::size_t size() const { return adc.size(); }
};

constexpr double kCounterHz = 32768.0; ///< SHIMMER timestamp clock, ticks per second

} // namespace inertialab
