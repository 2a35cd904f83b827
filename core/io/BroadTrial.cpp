#include "core/io/BroadTrial.h"

#include "core/Error.h"
#include "core/io/IsolatedCall.h"

#include <cmath>
#include <cstring>
#include <hdf5.h>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace inertialab {
namespace {

/// Closes an HDF5 handle when it goes out of scope.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t))
        : id_(id)
        , close_(close)
    {
    }
    ~Handle()
    {
        if (id_ >= 0) {
            close_(id_);
        }
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    hid_t get() const { return id_; }
    bool ok() const { return id_ >= 0; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

/// Refuses a dataset whose stored bytes cannot hold the `values` it declares: libhdf5 1.10
/// reads such a dataset past its buffers and crashes (found by tests/fuzz, docs/fuzzing.md).
void requireStorage(hid_t file, hid_t set, const char* name, hsize_t values,
                    const std::filesystem::path& path)
{
    const Handle type(H5Dget_type(set), H5Tclose);
    const Handle creation(H5Dget_create_plist(set), H5Pclose);
    if (!type.ok() || !creation.ok()) {
        throw FormatError(std::string("dataset \"") + name + "\" cannot be read.", path);
    }
    const hsize_t needed = values * H5Tget_size(type.get());
    const H5D_layout_t layout = H5Pget_layout(creation.get());
    hsize_t fileSize = 0;
    bool fits = H5Fget_filesize(file, &fileSize) >= 0;
    if (fits && layout == H5D_CONTIGUOUS) {
        const haddr_t offset = H5Dget_offset(set);
        // Never written (HADDR_UNDEF) reads as the fill value, which is safe.
        fits = offset == HADDR_UNDEF || (offset <= fileSize && needed <= fileSize - offset);
    } else if (fits && layout == H5D_COMPACT) {
        fits = H5Dget_storage_size(set) >= needed;
    }
    if (!fits) {
        throw FormatError(std::string("dataset \"") + name + "\" declares " +
                              std::to_string(values) +
                              " values, more than the file stores: it is damaged.",
                          path);
    }
}

/// A dataset of `columns` values per row (1 for a vector), converted to T on reading.
template <typename T>
std::vector<T> readRows(hid_t file, const char* name, hsize_t columns, hid_t memType,
                        const std::filesystem::path& path, hsize_t& rows)
{
    const Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
    if (!set.ok()) {
        throw FormatError(std::string("has no dataset \"") + name + "\" (a BROAD trial has " +
                              "imu_acc, imu_gyr, opt_quat and movement).",
                          path);
    }
    const Handle space(H5Dget_space(set.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
        throw FormatError(std::string("dataset \"") + name + "\" is not a table.", path);
    }
    const hsize_t cols = rank == 2 ? dims[1] : 1;
    if (cols != columns) {
        throw FormatError(std::string("dataset \"") + name + "\" has " + std::to_string(cols) +
                              " columns, expected " + std::to_string(columns) + ".",
                          path);
    }
    rows = dims[0];
    if (rows > BroadTrial::kMaxRows) {
        throw FormatError(std::string("dataset \"") + name + "\" declares " + std::to_string(rows) +
                              " rows, more than the " + std::to_string(BroadTrial::kMaxRows) +
                              " a trial can have (a day at 500 Hz).",
                          path);
    }
    requireStorage(file, set.get(), name, rows * cols, path);
    std::vector<T> out(static_cast<std::size_t>(rows * cols));
    if (rows > 0 && H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
        throw FormatError(std::string("dataset \"") + name + "\" could not be read.", path);
    }
    return out;
}

std::vector<Eigen::Vector3d> vectors(const std::vector<double>& flat)
{
    std::vector<Eigen::Vector3d> out(flat.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    }
    return out;
}

} // namespace

namespace {

/// The child's answer to the parent (IsolatedCall): 'T' and the trial, or 'E' and the error.
class Message {
public:
    template <typename T> void put(const T& value)
    {
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
    template <typename T> void putAll(const std::vector<T>& values)
    {
        put<std::uint64_t>(values.size());
        bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    }
    std::string take() { return std::move(bytes_); }

private:
    std::string bytes_;
};

class Reply {
public:
    explicit Reply(std::string_view bytes)
        : bytes_(bytes)
    {
    }
    template <typename T> T get()
    {
        T value{};
        take(&value, sizeof value);
        return value;
    }
    template <typename T> std::vector<T> getAll()
    {
        std::vector<T> values(get<std::uint64_t>());
        take(values.data(), values.size() * sizeof(T));
        return values;
    }
    std::string rest() { return std::string(bytes_.substr(std::exchange(at_, bytes_.size()))); }

private:
    void take(void* out, std::size_t size)
    {
        if (bytes_.size() - at_ < size) {
            throw std::length_error("short reply");
        }
        std::memcpy(out, bytes_.data() + at_, size);
        at_ += size;
    }
    std::string_view bytes_;
    std::size_t at_ = 0;
};

std::string encode(const BroadTrial& t)
{
    Message m;
    m.put('T');
    m.put(t.rateHz);
    m.putAll(t.acc);
    m.putAll(t.gyr);
    m.putAll(t.reference);
    m.putAll(t.referenceValid);
    m.putAll(t.movement);
    return m.take();
}

std::string encode(const Error& e)
{
    Message m;
    m.put('E');
    m.put(e.position());
    m.put(e.where());
    return m.take() + e.sentence();
}

BroadTrial decode(std::string_view bytes, const std::filesystem::path& file)
{
    Reply r(bytes);
    if (r.get<char>() == 'E') {
        const auto position = r.get<std::int64_t>();
        const auto where = r.get<Error::Where>();
        throw FormatError(r.rest(), file, position, where);
    }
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
    const IsolatedCall::Outcome outcome = IsolatedCall::run([&]() -> std::string {
        try {
            return encode(readInProcess(file));
        } catch (const Error& e) {
            return encode(e);
        } catch (const std::exception& e) {
            return encode(FormatError(std::string("cannot be read (") + e.what() + ").", file));
        }
    });
    if (!outcome.completed) {
        throw FormatError(
            "crashed the HDF5 library while it was read" +
                (outcome.signal != 0 ? " (signal " + std::to_string(outcome.signal) + ")"
                                     : std::string()) +
                ": it is damaged in a way libhdf5 does not check for. Nothing else was affected.",
            file);
    }
    return decode(outcome.bytes, file);
}

BroadTrial BroadTrial::readInProcess(const std::filesystem::path& file)
{
    // Errors are ours to report, in a sentence; HDF5 would print its stack to stderr.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!h5.ok()) {
        throw FormatError("is not an HDF5 file.", file);
    }
    return read(h5.get(), file);
}

static_assert(std::is_same_v<hid_t, std::int64_t>, "BroadTrial.h passes hid_t as int64_t");

BroadTrial BroadTrial::read(std::int64_t h5File, const std::filesystem::path& file)
{
    BroadTrial t;
    t.file = file;
    {
        const Handle attr(H5Aopen_by_name(h5File, "/", "sampling_rate", H5P_DEFAULT, H5P_DEFAULT),
                          H5Aclose);
        if (!attr.ok()) {
            throw FormatError("has no attribute \"sampling_rate\".", file);
        }
        const Handle space(H5Aget_space(attr.get()), H5Sclose);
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
    hsize_t n = 0;
    t.gyr = vectors(readRows<double>(h5File, "imu_gyr", 3, H5T_NATIVE_DOUBLE, file, n));
    const hsize_t samples = n;
    auto sameLength = [&](const char* name) {
        if (n != samples) {
            throw FormatError(std::string("dataset \"") + name + "\" has " + std::to_string(n) +
                                  " rows but imu_gyr has " + std::to_string(samples) + ".",
                              file);
        }
    };
    t.acc = vectors(readRows<double>(h5File, "imu_acc", 3, H5T_NATIVE_DOUBLE, file, n));
    sameLength("imu_acc");
    const std::vector<double> quat =
        readRows<double>(h5File, "opt_quat", 4, H5T_NATIVE_DOUBLE, file, n);
    sameLength("opt_quat");
    const std::vector<std::int8_t> movement =
        readRows<std::int8_t>(h5File, "movement", 1, H5T_NATIVE_INT8, file, n);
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
        t.movement[i] = movement[i] != 0 ? 1 : 0;
        if (!t.gyr[i].allFinite() || !t.acc[i].allFinite()) {
            throw FormatError("the IMU data is not a finite number (NaN or Inf).", file,
                              static_cast<std::int64_t>(i), Error::Where::Sample);
        }
    }
    return t;
}

} // namespace inertialab
