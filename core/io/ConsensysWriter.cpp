#include "core/io/ConsensysWriter.h"

#include "core/io/AtomicFile.h"

#include <cstdio>
#include <numbers>

namespace inertialab {

std::string ConsensysWriter::text(const CalibratedStream& stream,
                                  const std::vector<std::int64_t>& unixNs,
                                  const std::string& device)
{
    std::string out = "\"sep=\t\"\n";
    for (const char* column : {"_Timestamp_Unix_CAL", "_Accel_LN_X_CAL", "_Accel_LN_Y_CAL",
                               "_Accel_LN_Z_CAL", "_Gyro_X_CAL", "_Gyro_Y_CAL", "_Gyro_Z_CAL"}) {
        out += device + column + '\t';
    }
    out += "\nms\tm/(s^2)\tm/(s^2)\tm/(s^2)\tdeg/s\tdeg/s\tdeg/s\t\n";
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    char line[256];
    for (std::size_t i = 0; i < stream.size() && i < unixNs.size(); ++i) {
        const std::int64_t ns = unixNs[i];
        const std::int64_t micros = ns / 1000;
        const Eigen::Vector3d& a = stream.acc[i];
        const Eigen::Vector3d w = stream.gyr[i] * kDegPerRad;
        const int n = std::snprintf(
            line, sizeof line, "%lld.%03lld\t%.4f\t%.4f\t%.4f\t%.4f\t%.4f\t%.4f\t\n",
            static_cast<long long>(micros / 1000), static_cast<long long>(micros % 1000), a.x(),
            a.y(), a.z(), w.x(), w.y(), w.z());
        out.append(line, static_cast<std::size_t>(n));
    }
    return out;
}

void ConsensysWriter::write(const CalibratedStream& stream, const std::vector<std::int64_t>& unixNs,
                            const std::string& device, const std::filesystem::path& target)
{
    AtomicFile::write(target, text(stream, unixNs, device));
}

} // namespace inertialab
