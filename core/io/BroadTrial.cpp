#include "core/io/BroadTrial.h"

#include "core/Error.h"
#include "core/io/Hdf5Table.h"
#include "core/io/IsolatedRead.h"

#include <cmath>
#include <string>
#include <type_traits>

namespace inertialab {
namespace {

std::vector<double> readTable(hid_t file, const char* name, unsigned columns,
                              const std::filesystem::path& path, unsigned long long& rows)
{
    return hdf5::readDoubles(
        file,
        {name, columns, BroadTrial::kMaxRows,
         std::string("has no dataset \"") + name +
             "\" (a BROAD trial has imu_acc, imu_gyr, opt_quat and movement)."},
        path, rows);
}

void encode(const BroadTrial& t, ByteWriter& w)
{
    w.put(t.rateHz);
    w.putAll(t.acc);
    w.putAll(t.gyr);
    w.putAll(t.reference);
    w.putAll(t.referenceValid);
    w.putAll(t.movement);
}

BroadTrial decode(std::string_view bytes, const std::filesystem::path& file)
{
    ByteReader r(bytes);
    BroadTrial t;
    t.file = file;
    t.rateHz = r.get<double>();
    t.acc = r.getAll<Eigen::Vector3d>();
    t.gyr = r.getAll<Eigen::Vector3d>();
    t.reference = r.getAll<Eigen::Quaterniond>();
    t.referenceValid = r.getAll<std::uint8_t>();
    t.movement = r.getAll<std::uint8_t>();
    return t;
}

} // namespace

BroadTrial BroadTrial::load(const std::filesystem::path& file)
{
    if (!std::filesystem::is_regular_file(file)) {
        throw FormatError("does not exist or is not a file.", file);
    }
    // libhdf5 1.10.8 crashes on some damaged files (tests/fuzz/upstream/broad_hdf5), inside
    // H5Aopen_by_name and H5Dopen2, where nothing can be checked first: read in a child.
    return decode(
        IsolatedRead::run(file, "HDF5", [&](ByteWriter& w) { encode(readInProcess(file), w); }),
        file);
}

BroadTrial BroadTrial::readInProcess(const std::filesystem::path& file)
{
    const hdf5::Handle h5(hdf5::openReadOnly(file), H5Fclose);
    return read(h5.get(), file);
}

static_assert(std::is_same_v<hid_t, std::int64_t>, "BroadTrial.h passes hid_t as int64_t");

BroadTrial BroadTrial::read(std::int64_t h5File, const std::filesystem::path& file)
{
    BroadTrial t;
    t.file = file;
    {
        const hdf5::Handle attr(
            H5Aopen_by_name(h5File, "/", "sampling_rate", H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!attr.ok()) {
            throw FormatError("has no attribute \"sampling_rate\".", file);
        }
        const hdf5::Handle space(H5Aget_space(attr.get()), H5Sclose);
        if (H5Sget_simple_extent_npoints(space.get()) != 1 ||
            H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &t.rateHz) < 0 || !std::isfinite(t.rateHz)) {
            throw FormatError("attribute \"sampling_rate\" is not one number.", file);
        }
        // An infinite or a tiny rate made the error statistics divide by it (a crash, or a
        // loop that never ended).
        if (t.rateHz < kMinRateHz || t.rateHz > kMaxRateHz) {
            throw FormatError("attribute \"sampling_rate\" is " + std::to_string(t.rateHz) +
                                  " Hz; an IMU samples at 1 to 10000 Hz.",
                              file);
        }
    }
    unsigned long long n = 0;
    t.gyr = hdf5::vectors(readTable(h5File, "imu_gyr", 3, file, n));
    const unsigned long long samples = n;
    auto sameLength = [&](const char* name) {
        if (n != samples) {
            throw FormatError(std::string("dataset \"") + name + "\" has " + std::to_string(n) +
                                  " rows but imu_gyr has " + std::to_string(samples) + ".",
                              file);
        }
    };
    t.acc = hdf5::vectors(readTable(h5File, "imu_acc", 3, file, n));
    sameLength("imu_acc");
    const std::vector<double> quat = readTable(h5File, "opt_quat", 4, file, n);
    sameLength("opt_quat");
    const std::vector<double> movement = readTable(h5File, "movement", 1, file, n);
    sameLength("movement");

    t.reference.resize(t.gyr.size(), Eigen::Quaterniond::Identity());
    t.referenceValid.resize(t.gyr.size(), 0);
    t.movement.resize(t.gyr.size(), 0);
    for (std::size_t i = 0; i < t.gyr.size(); ++i) {
        const Eigen::Quaterniond q(quat[4 * i], quat[4 * i + 1], quat[4 * i + 2], quat[4 * i + 3]);
        const bool valid = std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) &&
                           std::isfinite(q.z()) && q.norm() > 0.5;
        if (valid) {
            t.reference[i] = q.normalized();
        }
        t.referenceValid[i] = valid ? 1 : 0;
        t.movement[i] = movement[i] != 0.0 ? 1 : 0;
        if (!t.gyr[i].allFinite() || !t.acc[i].allFinite()) {
            throw FormatError("the IMU data is not a finite number (NaN or Inf).", file,
                              static_cast<std::int64_t>(i), Error::Where::Sample);
        }
    }
    return t;
}

} // namespace inertialab
