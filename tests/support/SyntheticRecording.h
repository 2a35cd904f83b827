#pragma once

#include "core/io/RawStream.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

namespace inertialab::test {

/// Builds raw SHIMMER streams with known content for tests: the counter advances by exactly
/// 32768/rate ticks per sample (rounded as a real node's clock does, 655 or 656 at 50 Hz), and
/// ADC values are a known level plus Gaussian noise, rounded and clipped to 0..4095.
class SyntheticRecording {
public:
    explicit SyntheticRecording(double rateHz = 50.0, std::uint32_t seed = 1,
                                std::uint16_t counterStart = 0);

    /// Appends `seconds` of samples at `level` counts with `noise` counts standard deviation and
    /// a linear ramp of `slopePerHour` counts/h on every channel.
    void hold(const std::array<double, 6>& level, double seconds, double noise = 1.0,
              const std::array<double, 6>& slopePerHour = {});
    /// Appends `seconds` of handling motion (large random swings), as between calibration poses.
    void move(double seconds);
    /// Skips `samples` samples: the counter advances, nothing is recorded.
    void drop(std::size_t samples);

    const RawStream& stream() const { return stream_; }
    double rateHz() const { return rateHz_; }

    static void writeCsv(const RawStream& stream, const std::filesystem::path& file);

private:
    void push(const std::array<double, 6>& values);

    double rateHz_;
    std::mt19937 rng_;
    std::uint64_t sampleIndex_ = 0; ///< including dropped samples
    std::uint16_t counterStart_;
    RawStream stream_;
};

} // namespace inertialab::test
