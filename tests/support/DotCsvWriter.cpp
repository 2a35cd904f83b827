#include "tests/support/DotCsvWriter.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace inertialab::test {

std::string dotCsv(const CalibratedStream& s, const std::string& deviceTag,
                   std::uint64_t firstTimeUs)
{
    std::string out = "DeviceTag: " + deviceTag +
                      "\nFirmware Version: 2.6.0\nFilter Profile: General\nMeasurement Mode: "
                      "Custom Mode 4\n\nPacketCounter,SampleTimeFine,Quat_W,Quat_X,Quat_Y,Quat_Z,"
                      "Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z,Status\n";
    constexpr double kDeg = 180.0 / std::numbers::pi;
    char line[320];
    for (std::size_t i = 0; i < s.size(); ++i) {
        const std::uint64_t us =
            (firstTimeUs + static_cast<std::uint64_t>(std::llround(s.time[i] / 1e3))) %
            (std::uint64_t{1} << 32);
        std::snprintf(line, sizeof line,
                      "%zu,%llu,1.000000,0.000000,0.000000,0.000000,%.9g,%.9g,%.9g,%.9g,%.9g,"
                      "%.9g,0\n",
                      i % 65536, static_cast<unsigned long long>(us), s.acc[i].x(), s.acc[i].y(),
                      s.acc[i].z(), s.gyr[i].x() * kDeg, s.gyr[i].y() * kDeg, s.gyr[i].z() * kDeg);
        out += line;
    }
    return out;
}

} // namespace inertialab::test
