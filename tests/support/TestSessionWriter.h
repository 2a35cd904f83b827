#pragma once

#include "core/session/SessionManifest.h"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace inertialab::test {

/// Writes small, valid session folders for tests: `nodes` nodes at Table 5.2's locations, each
/// standing still (z axis up) for `seconds`, node i starting i*0.4 s later on the shared counter.
/// Tests then break one thing in the manifest or a file.
class TestSessionWriter {
public:
    static nlohmann::json write(const std::filesystem::path& folder, int nodes = 3,
                                double seconds = 12.0, bool withCalibration = true);
    static void writeManifest(const std::filesystem::path& folder, const nlohmann::json& manifest);
};

} // namespace inertialab::test
