#include "tests/support/TestSessionWriter.h"

#include "core/calibration/NodeCalibration.h"
#include "tests/support/SyntheticRecording.h"

#include <fstream>

namespace inertialab::test {

nlohmann::json TestSessionWriter::write(const std::filesystem::path& folder, int nodes,
                                        double seconds, bool withCalibration)
{
    std::filesystem::create_directories(folder / "nodes");
    std::filesystem::create_directories(folder / "calibration");
    nlohmann::json nodeArray = nlohmann::json::array();
    for (int i = 0; i < nodes; ++i) {
        const BodyLocation location = kThesisBodyLocations[static_cast<std::size_t>(i % 10)];
        const int id = thesisSensorNumber(location);
        const auto start = static_cast<std::uint16_t>(i * 13107); // 0.4 s of 32768 Hz ticks
        SyntheticRecording rec(50.0, static_cast<std::uint32_t>(100 + i), start);
        rec.hold({2048, 2048, 2311, 1843, 1843, 1843}, seconds, 1.0);
        const std::string data = "nodes/node" + std::to_string(id) + ".csv";
        SyntheticRecording::writeCsv(rec.stream(), folder / data);
        nlohmann::json node = {{"id", id},
                               {"serial", "SH-" + std::to_string(1000 + id)},
                               {"location", std::string(toKey(location))},
                               {"data", data}};
        if (withCalibration) {
            NodeCalibration c = NodeCalibration::factory();
            c.factoryDefaults = false;
            c.source = "test calibration";
            c.gyroZero = {1843.0 + i, 1842.0, 1844.0};
            const std::string cal = "calibration/node" + std::to_string(id) + ".json";
            c.save(folder / cal);
            node["calibration"] = cal;
        }
        nodeArray.push_back(node);
    }
    nlohmann::json manifest = {
        {"schema_version", 1},
        {"subject", {{"id", "S01"}, {"segment_lengths_cm", {{"trunk", 53}, {"right_calf", 42.5}}}}},
        {"sampling_rate_hz", 50},
        {"protocol", {{"adl", 6}, {"description", "reach forward, right hand"}}},
        {"nodes", nodeArray}};
    writeManifest(folder, manifest);
    return manifest;
}

void TestSessionWriter::writeManifest(const std::filesystem::path& folder,
                                      const nlohmann::json& manifest)
{
    std::ofstream(folder / "session.json") << manifest.dump(2) << '\n';
}

} // namespace inertialab::test
