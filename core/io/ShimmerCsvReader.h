#pragma once

#include "core/io/RecordingReader.h"

#include <array>
#include <string_view>

namespace inertialab {

/// A SHIMMER node's SD-card log as CSV: the header
/// `timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z`, then one line per sample with the
/// 16-bit counter (0..65535) and six 12-bit ADC counts (0..4095). See docs/session-format.md.
class ShimmerCsvReader : public RecordingReader {
public:
    static constexpr std::array<std::string_view, 7> kColumns = {
        "timestamp", "accel_x", "accel_y", "accel_z", "gyro_x", "gyro_y", "gyro_z"};

    std::string name() const override { return "SHIMMER CSV"; }
    std::vector<std::string> extensions() const override { return {"csv"}; }
    int score(const std::filesystem::path& file, std::string_view head) const override;
    NodeRecording read(const std::filesystem::path& file) const override;

    /// Parses CSV text already in memory; `file` only names it in errors. With `cutOffLine`,
    /// a last line cut off mid-write (no line ending, too few values) is left out and its
    /// number kept there; without, it is an error like any other.
    static RawStream parse(std::string_view text, const std::filesystem::path& file,
                           std::int64_t* cutOffLine = nullptr);
    /// The header line this format requires, for messages and writers.
    static std::string header();
};

} // namespace inertialab
