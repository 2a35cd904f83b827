#include "core/io/ApdmWriter.h"

#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/Hdf5Table.h"

#include <cmath>

namespace inertialab {
namespace {

void writeTable(hid_t group, const char* name, hid_t fileType, hid_t memType, hsize_t rows,
                hsize_t columns, const void* data, const std::filesystem::path& file)
{
    const hsize_t dims[2] = {rows, columns};
    const hdf5::Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
    const hdf5::Handle set(
        H5Dcreate2(group, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Dclose);
    if (!set.ok() || H5Dwrite(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
        throw Error(std::string("cannot be written (dataset ") + name + ").", file);
    }
}

void writeAttribute(hid_t object, const char* name, hid_t fileType, hid_t memType,
                    const void* value, const std::filesystem::path& file)
{
    const hdf5::Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    const hdf5::Handle attr(
        H5Acreate2(object, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.ok() || H5Awrite(attr.get(), memType, value) < 0) {
        throw Error(std::string("cannot be written (attribute ") + name + ").", file);
    }
}

std::vector<double> flat(const std::vector<Eigen::Vector3d>& v)
{
    std::vector<double> out;
    out.reserve(3 * v.size());
    for (const Eigen::Vector3d& x : v) {
        out.insert(out.end(), {x.x(), x.y(), x.z()});
    }
    return out;
}

void writeSensor(hid_t sensors, const ApdmSensor& s, const std::filesystem::path& file)
{
    const hdf5::Handle group(
        H5Gcreate2(sensors, s.id.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!group.ok()) {
        throw Error("cannot be written (sensor " + s.id + ").", file);
    }
    const hsize_t n = s.stream.size();
    writeTable(group.get(), "Accelerometer", H5T_IEEE_F32LE, H5T_NATIVE_DOUBLE, n, 3,
               flat(s.stream.acc).data(), file);
    writeTable(group.get(), "Gyroscope", H5T_IEEE_F32LE, H5T_NATIVE_DOUBLE, n, 3,
               flat(s.stream.gyr).data(), file);
    std::vector<std::uint64_t> us(n);
    for (std::size_t i = 0; i < n; ++i) {
        us[i] = static_cast<std::uint64_t>(
            std::llround(static_cast<double>(s.clockStartNs + s.stream.time[i]) / 1000.0));
    }
    writeTable(group.get(), "Time", H5T_STD_U64LE, H5T_NATIVE_UINT64, n, 1, us.data(), file);

    const hdf5::Handle config(
        H5Gcreate2(group.get(), "Configuration", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    const hdf5::Handle text(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(text.get(), s.label.size() + 1);
    writeAttribute(config.get(), "Label 0", text.get(), text.get(), s.label.c_str(), file);
    const auto rate = static_cast<std::uint32_t>(std::lround(s.rateHz));
    writeAttribute(config.get(), "Sample Rate", H5T_STD_U32LE, H5T_NATIVE_UINT32, &rate, file);
}

} // namespace

void ApdmWriter::write(const std::vector<ApdmSensor>& sensors, const std::filesystem::path& target)
{
    const std::filesystem::path temporary = AtomicFile::temporaryFor(target);
    try {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        const hdf5::Handle h5(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                              H5Fclose);
        if (!h5.ok()) {
            throw Error("cannot be created.", target);
        }
        const std::uint32_t version = 5;
        writeAttribute(h5.get(), "FileFormatVersion", H5T_STD_U32LE, H5T_NATIVE_UINT32, &version,
                       target);
        const hdf5::Handle group(
            H5Gcreate2(h5.get(), "Sensors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        for (const ApdmSensor& s : sensors) {
            writeSensor(group.get(), s, target);
        }
    } catch (const Error&) {
        std::error_code ec;
        std::filesystem::remove(temporary, ec);
        throw;
    }
    AtomicFile::commit(temporary, target);
}

} // namespace inertialab
