#pragma once

#include "core/io/RecordingReader.h"

namespace inertialab {

/// Shimmer Consensys export: tab separated, first line `"sep=<TAB>"`, then a names row
/// (`<name>_Timestamp_Unix_CAL`, `<name>_Accel_LN_X_CAL` .. `<name>_Gyro_Z_CAL`; other columns
/// such as the magnetometer are ignored), a units row (ms, m/(s^2), deg/s) and the data, already
/// calibrated by Consensys. Typical rate 51.2 Hz.
class ConsensysReader : public RecordingReader {
public:
    std::string name() const override { return "Shimmer Consensys export"; }
    std::vector<std::string> extensions() const override { return {"csv", "txt", "tsv"}; }
    int score(const std::filesystem::path& file, std::string_view head) const override;
    NodeRecording read(const std::filesystem::path& file) const override;

    /// Parses export text already in memory; `file` only names it in errors. A last row cut
    /// off mid-write (no line ending, too few cells) is left out (NodeRecording::cutOffLine).
    static NodeRecording parse(std::string_view text, const std::filesystem::path& file);
};

} // namespace inertialab
