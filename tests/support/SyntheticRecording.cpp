#include "tests/support/SyntheticRecording.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace inertialab::test {

SyntheticRecording::SyntheticRecording(double rateHz, std::uint32_t seed,
                                       std::uint16_t counterStart)
    : rateHz_(rateHz)
    , rng_(seed)
    , counterStart_(counterStart)
{
}

void SyntheticRecording::push(const std::array<double, 6>& values)
{
    const auto ticks = static_cast<std::uint64_t>(
        std::llround(static_cast<double>(sampleIndex_) * kCounterHz / rateHz_));
    stream_.counter.push_back(static_cast<std::uint16_t>((counterStart_ + ticks) & 0xFFFFU));
    AdcSample s{};
    for (std::size_t c = 0; c < kChannelCount; ++c) {
        s[c] = static_cast<std::uint16_t>(std::clamp(std::lround(values[c]), 0L, 4095L));
    }
    stream_.adc.push_back(s);
    ++sampleIndex_;
}

void SyntheticRecording::hold(const std::array<double, 6>& level, double seconds, double noise,
                              const std::array<double, 6>& slopePerHour)
{
    std::normal_distribution<double> gauss(0.0, noise);
    const auto n = static_cast<std::size_t>(std::lround(seconds * rateHz_));
    for (std::size_t i = 0; i < n; ++i) {
        const double hours = static_cast<double>(sampleIndex_) / rateHz_ / 3600.0;
        std::array<double, 6> v{};
        for (std::size_t c = 0; c < kChannelCount; ++c) {
            v[c] = level[c] + slopePerHour[c] * hours + (noise > 0.0 ? gauss(rng_) : 0.0);
        }
        push(v);
    }
}

void SyntheticRecording::move(double seconds)
{
    std::uniform_real_distribution<double> swing(-250.0, 250.0);
    const auto n = static_cast<std::size_t>(std::lround(seconds * rateHz_));
    for (std::size_t i = 0; i < n; ++i) {
        push({2048 + swing(rng_), 2048 + swing(rng_), 2048 + swing(rng_), 1843 + swing(rng_),
              1843 + swing(rng_), 1843 + swing(rng_)});
    }
}

void SyntheticRecording::drop(std::size_t samples)
{
    sampleIndex_ += samples;
}

void SyntheticRecording::writeCsv(const RawStream& stream, const std::filesystem::path& file)
{
    std::ofstream out(file, std::ios::binary);
    if (!out) {
        throw std::runtime_error("cannot write " + file.string());
    }
    out << "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z\n";
    for (std::size_t i = 0; i < stream.size(); ++i) {
        out << stream.counter[i];
        for (std::uint16_t v : stream.adc[i]) {
            out << ',' << v;
        }
        out << '\n';
    }
}

} // namespace inertialab::test
