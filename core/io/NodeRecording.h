#pragma once

#include "core/io/CalibratedStream.h"
#include "core/io/RawStream.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace inertialab {

/// What a reader returns for one node file. SHIMMER SD-card logs carry raw counts (calibration is
/// ours to do); Consensys exports are already in physical units with Unix time stamps.
struct NodeRecording {
    std::filesystem::path file;
    std::string format; ///< reader name, e.g. "SHIMMER CSV"
    /// The units the file itself holds, for people ("ADC counts", "g, deg/s"); the samples are
    /// converted to m/s^2 and rad/s on reading.
    std::string fileUnits;
    double nominalRateHz = 50.0; ///< sampling rate the file claims or the manifest states
    std::optional<RawStream> raw;
    std::optional<CalibratedStream> physical;
    /// Time of the first sample on a clock every sensor of the set shares, ns, 0 when unknown:
    /// Unix time (Consensys, APDM, a CSV with Unix time stamps) or the DOT sensors' synced
    /// SampleTimeFine. Synchronization aligns by it when every node has it.
    std::int64_t clockStartNs = 0;
    /// That clock wraps at this many ns (DOT: 2^32 us); 0 when it does not.
    std::int64_t clockWrapNs = 0;
    /// The file's last line, cut off mid-write (no line ending and too few values: a battery
    /// that died while logging), which was left out; 0 when the file ends cleanly.
    std::int64_t cutOffLine = 0;
    /// In a file of several sensors (APDM), which one this is: its id in the file, and the
    /// label the file gives it ("Left Foot"), from which a body location can be proposed.
    /// Empty for a file of one node.
    std::string sensor;
    std::string label;

    std::size_t size() const { return raw ? raw->size() : (physical ? physical->size() : 0); }
};

} // namespace inertialab
