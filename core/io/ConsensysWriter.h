#pragma once

#include "core/io/CalibratedStream.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace inertialab {

/// Writes a Shimmer Consensys export (the format ConsensysReader reads: "sep=<TAB>", names,
/// units, then one tab-separated row per sample, ending in a tab as Consensys does) from a
/// stream in physical units and each sample's Unix time. Atomic (AtomicFile).
class ConsensysWriter {
public:
    /// `device` names the columns ("<device>_Accel_LN_X_CAL"...); `unixNs` has one entry per
    /// sample; written in ms with three decimals.
    static std::string text(const CalibratedStream& stream, const std::vector<std::int64_t>& unixNs,
                            const std::string& device);
    static void write(const CalibratedStream& stream, const std::vector<std::int64_t>& unixNs,
                      const std::string& device, const std::filesystem::path& target);
};

} // namespace inertialab
