#include "core/io/ApdmReader.h"

#include "core/Error.h"
#include "core/io/Hdf5Table.h"
#include "core/io/IsolatedRead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace inertialab {
namespace {

constexpr std::string_view kHdf5Signature{"\x89HDF\r\n\x1a\n", 8};
/// Time stamps are microseconds since the Unix epoch; a later one than this overflows ns.
constexpr std::int64_t kMaxUnixUs = std::numeric_limits<std::int64_t>::max() / 1000;

std::string sensorName(const NodeRecording& r)
{
    return r.label.empty() ? "'" + r.sensor + "'" : "'" + r.sensor + "' (" + r.label + ")";
}

NodeRecording readSensor(hid_t h5, const std::string& id, const std::filesystem::path& file)
{
    const std::string group = "Sensors/" + id;
    auto spec = [&](const char* name, unsigned columns) {
        return hdf5::TableSpec{group + "/" + name, columns, ApdmReader::kMaxRows,
                               "sensor '" + id + "' has no dataset \"" + group + "/" + name +
                                   "\" (an APDM sensor has Accelerometer, Gyroscope and Time)."};
    };
    unsigned long long rows = 0;
    const std::vector<double> acc = hdf5::readDoubles(h5, spec("Accelerometer", 3), file, rows);
    const unsigned long long samples = rows;
    auto sameLength = [&](const char* name) {
        if (rows != samples) {
            throw FormatError("dataset \"" + group + "/" + name + "\" has " + std::to_string(rows) +
                                  " rows but \"" + group + "/Accelerometer\" has " +
                                  std::to_string(samples) + ".",
                              file);
        }
    };
    const std::vector<double> gyr = hdf5::readDoubles(h5, spec("Gyroscope", 3), file, rows);
    sameLength("Gyroscope");
    const std::vector<std::int64_t> time = hdf5::readIntegers(h5, spec("Time", 1), file, rows);
    sameLength("Time");

    NodeRecording r;
    r.file = file;
    r.format = "APDM HDF5";
    r.fileUnits = "m/s^2, rad/s";
    r.sensor = id;
    std::optional<double> rate;
    if (H5Lexists(h5, (group + "/Configuration").c_str(), H5P_DEFAULT) > 0) {
        const hdf5::Handle config(H5Oopen(h5, (group + "/Configuration").c_str(), H5P_DEFAULT),
                                  H5Oclose);
        if (config.ok()) {
            r.label = hdf5::stringAttribute(config.get(), "Label 0").value_or("");
            rate = hdf5::numberAttribute(config.get(), "Sample Rate");
        }
    }

    CalibratedStream s;
    s.reserve(static_cast<std::size_t>(samples));
    for (std::size_t i = 0; i < samples; ++i) {
        const std::int64_t us = time[i];
        if (us <= 0 || us > kMaxUnixUs) {
            throw FormatError("sensor '" + id + "': the time stamp " + std::to_string(us) +
                                  " is not microseconds since 1970 (before 2262).",
                              file, static_cast<std::int64_t>(i), Error::Where::Sample);
        }
        if (i > 0 && us <= time[i - 1]) {
            throw FormatError("sensor '" + id +
                                  "': the time stamps do not advance at this "
                                  "sample (" +
                                  std::to_string(time[i - 1]) + " then " + std::to_string(us) +
                                  " us).",
                              file, static_cast<std::int64_t>(i), Error::Where::Sample);
        }
        const Eigen::Vector3d a(acc[3 * i], acc[3 * i + 1], acc[3 * i + 2]);
        const Eigen::Vector3d w(gyr[3 * i], gyr[3 * i + 1], gyr[3 * i + 2]);
        if (!a.allFinite() || !w.allFinite()) {
            throw FormatError("sensor '" + id +
                                  "': the accelerometer or gyroscope is not a "
                                  "finite number (NaN or Inf) at this sample.",
                              file, static_cast<std::int64_t>(i), Error::Where::Sample);
        }
        s.time.push_back((us - time[0]) * 1000);
        s.acc.push_back(a);
        s.gyr.push_back(w);
    }
    if (!s.time.empty()) {
        r.clockStartNs = time[0] * 1000;
    }
    if (rate) {
        if (!(*rate >= 1.0 && *rate <= 10000.0)) {
            throw FormatError("sensor '" + id + "': the attribute \"Sample Rate\" is " +
                                  std::to_string(*rate) + " Hz; an IMU samples at 1 to 10000 Hz.",
                              file);
        }
        r.nominalRateHz = *rate;
    } else if (s.size() > 1) {
        // No rate stated: the median step of the time stamps.
        std::vector<TimeNs> steps(s.size() - 1);
        for (std::size_t i = 1; i < s.size(); ++i) {
            steps[i - 1] = s.time[i] - s.time[i - 1];
        }
        std::nth_element(steps.begin(),
                         steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                         steps.end());
        r.nominalRateHz = 1e9 / static_cast<double>(steps[steps.size() / 2]);
    }
    r.physical = std::move(s);
    return r;
}

void encode(const std::vector<NodeRecording>& all, ByteWriter& w)
{
    w.put<std::uint64_t>(all.size());
    for (const NodeRecording& r : all) {
        w.putText(r.sensor);
        w.putText(r.label);
        w.put(r.nominalRateHz);
        w.put(r.clockStartNs);
        w.putAll(r.physical->time);
        w.putAll(r.physical->acc);
        w.putAll(r.physical->gyr);
    }
}

std::vector<NodeRecording> decode(std::string_view bytes, const std::filesystem::path& file)
{
    ByteReader r(bytes);
    std::vector<NodeRecording> all(r.get<std::uint64_t>());
    for (NodeRecording& n : all) {
        n.file = file;
        n.format = "APDM HDF5";
        n.fileUnits = "m/s^2, rad/s";
        n.sensor = r.getText();
        n.label = r.getText();
        n.nominalRateHz = r.get<double>();
        n.clockStartNs = r.get<std::int64_t>();
        CalibratedStream s;
        s.time = r.getAll<TimeNs>();
        s.acc = r.getAll<Eigen::Vector3d>();
        s.gyr = r.getAll<Eigen::Vector3d>();
        n.physical = std::move(s);
    }
    return all;
}

} // namespace

int ApdmReader::score(const std::filesystem::path& file, std::string_view head) const
{
    if (!head.starts_with(kHdf5Signature)) {
        return 0;
    }
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".h5" || ext == ".hdf5" ? 60 : 30;
}

NodeRecording ApdmReader::read(const std::filesystem::path& file) const
{
    std::vector<NodeRecording> all = readAll(file);
    if (all.size() == 1) {
        return std::move(all.front());
    }
    std::string names;
    for (const NodeRecording& r : all) {
        names += (names.empty() ? "" : ", ") + sensorName(r);
    }
    throw FormatError("holds " + std::to_string(all.size()) + " sensors (" + names +
                          "); name the one for this node as FILE:SENSOR.",
                      file);
}

std::vector<NodeRecording> ApdmReader::readAll(const std::filesystem::path& file) const
{
    if (!std::filesystem::is_regular_file(file)) {
        throw FormatError("does not exist or is not a file.", file);
    }
    return decode(
        IsolatedRead::run(file, "HDF5", [&](ByteWriter& w) { encode(readInProcess(file), w); }),
        file);
}

std::vector<NodeRecording> ApdmReader::readInProcess(const std::filesystem::path& file)
{
    const hdf5::Handle h5(hdf5::openReadOnly(file), H5Fclose);
    if (H5Lexists(h5.get(), "Sensors", H5P_DEFAULT) <= 0) {
        const std::optional<double> version = hdf5::numberAttribute(h5.get(), "FileFormatVersion");
        throw FormatError(
            version && *version < 5.0
                ? "is an APDM file of format version " + std::to_string(std::lround(*version)) +
                      "; InertiaLab reads version 5 and later (Mobility Lab 2): export it "
                      "again from Mobility Lab."
                : std::string("has no group \"Sensors\", so it is not an APDM Opal recording "
                              "(HDF5 file format version 5)."),
            file);
    }
    const hdf5::Handle sensors(H5Gopen2(h5.get(), "Sensors", H5P_DEFAULT), H5Gclose);
    if (!sensors.ok()) {
        throw FormatError("\"Sensors\" is not a group of sensors.", file);
    }
    const std::vector<std::string> ids = hdf5::childNames(sensors.get(), kMaxSensors + 1);
    if (ids.empty()) {
        throw FormatError("has no sensors under \"Sensors\".", file);
    }
    if (ids.size() > kMaxSensors) {
        throw FormatError("has more than " + std::to_string(kMaxSensors) +
                              " sensors under \"Sensors\"; a body-worn set has far fewer.",
                          file);
    }
    std::vector<NodeRecording> all;
    all.reserve(ids.size());
    for (const std::string& id : ids) {
        all.push_back(readSensor(h5.get(), id, file));
    }
    return all;
}

} // namespace inertialab
