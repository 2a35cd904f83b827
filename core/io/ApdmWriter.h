#pragma once

#include "core/io/CalibratedStream.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace inertialab {

/// One sensor of an APDM file to write.
struct ApdmSensor {
    std::string id;    ///< the group's name under /Sensors, e.g. "XI-001234"
    std::string label; ///< "Label 0", e.g. "Left Foot"
    double rateHz = 128.0;
    CalibratedStream stream;       ///< m/s^2, rad/s; time in ns from the first sample
    std::int64_t clockStartNs = 0; ///< the shared clock at the first sample
};

/// Writes an APDM Opal file in the layout ApdmReader reads (HDF5 file format version 5,
/// float32 samples and uint64 microsecond time stamps as Mobility Lab stores them), for tests
/// and the simulator. Atomic: a temporary file beside the target, then AtomicFile::commit.
class ApdmWriter {
public:
    static void write(const std::vector<ApdmSensor>& sensors, const std::filesystem::path& target);
};

} // namespace inertialab
