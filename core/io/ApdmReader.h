#pragma once

#include "core/io/RecordingReader.h"

#include <cstdint>

namespace inertialab {

/// APDM Opal recordings as Mobility Lab and Moveo Explorer export them (HDF5, file format
/// version 5): each sensor a group /Sensors/<id> holding Accelerometer (N x 3, m/s^2), Gyroscope
/// (N x 3, rad/s) and Time (N, microseconds since the Unix epoch, from the one clock the
/// sensors share wirelessly), with its label ("Label 0", e.g. "Left Foot") and rate ("Sample
/// Rate", Hz) as attributes of /Sensors/<id>/Configuration. Magnetometer, barometer and the
/// /Processed orientations are left alone. One file holds the whole set, so readAll() gives one
/// recording a sensor. libhdf5 reads the file in a child process (IsolatedRead): a damaged file
/// that crashes it is an error. docs/session-format.md.
class ApdmReader : public RecordingReader {
public:
    static constexpr std::size_t kMaxSensors = 64;
    static constexpr unsigned long long kMaxRows = 43'200'000; ///< a day at 500 Hz

    std::string name() const override { return "APDM HDF5"; }
    std::vector<std::string> extensions() const override { return {"h5", "hdf5"}; }
    /// 60 for an HDF5 file named .h5 or .hdf5, 30 for one named otherwise, 0 for anything that
    /// does not start with the HDF5 signature.
    int score(const std::filesystem::path& file, std::string_view head) const override;
    /// The file's only sensor; with several, a FormatError listing them (read one with
    /// ReaderRegistry::read(file, sensor)).
    NodeRecording read(const std::filesystem::path& file) const override;
    std::vector<NodeRecording> readAll(const std::filesystem::path& file) const override;

    /// readAll() without the child process, for the fuzzing harness; a damaged file may crash.
    static std::vector<NodeRecording> readInProcess(const std::filesystem::path& file);
};

} // namespace inertialab
