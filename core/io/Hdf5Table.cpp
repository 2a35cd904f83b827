#include "core/io/Hdf5Table.h"

#include "core/Error.h"

#include <algorithm>
#include <cstdint>

namespace inertialab::hdf5 {
namespace {

/// Refuses a dataset whose stored bytes cannot hold the `values` it declares.
void requireStorage(hid_t file, hid_t set, const std::string& name, hsize_t values,
                    const std::filesystem::path& path)
{
    const Handle type(H5Dget_type(set), H5Tclose);
    const Handle creation(H5Dget_create_plist(set), H5Pclose);
    if (!type.ok() || !creation.ok()) {
        throw FormatError("dataset \"" + name + "\" cannot be read.", path);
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
        throw FormatError("dataset \"" + name + "\" declares " + std::to_string(values) +
                              " values, more than the file stores: it is damaged.",
                          path);
    }
}

template <typename T>
std::vector<T> readRows(hid_t file, const TableSpec& spec, hid_t memType,
                        const std::filesystem::path& path, unsigned long long& rows)
{
    const Handle set(H5Dopen2(file, spec.name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.ok()) {
        throw FormatError(spec.missing, path);
    }
    const Handle space(H5Dget_space(set.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
        throw FormatError("dataset \"" + spec.name + "\" is not a table.", path);
    }
    const hsize_t cols = rank == 2 ? dims[1] : 1;
    if (cols != spec.columns) {
        throw FormatError("dataset \"" + spec.name + "\" has " + std::to_string(cols) +
                              " columns, expected " + std::to_string(spec.columns) + ".",
                          path);
    }
    rows = dims[0];
    if (rows > spec.maxRows) {
        throw FormatError("dataset \"" + spec.name + "\" declares " + std::to_string(rows) +
                              " rows, more than the " + std::to_string(spec.maxRows) +
                              " InertiaLab reads (a day at 500 Hz).",
                          path);
    }
    requireStorage(file, set.get(), spec.name, rows * cols, path);
    std::vector<T> out(static_cast<std::size_t>(rows * cols));
    if (rows > 0 && H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
        throw FormatError("dataset \"" + spec.name + "\" could not be read.", path);
    }
    return out;
}

/// The attribute, or -1 when `object` has none of that name (H5Aopen would push an error).
hid_t openAttribute(hid_t object, const char* name)
{
    return H5Aexists(object, name) > 0 ? H5Aopen(object, name, H5P_DEFAULT) : hid_t{-1};
}

} // namespace

hid_t openReadOnly(const std::filesystem::path& file)
{
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (h5 < 0) {
        throw FormatError("is not an HDF5 file.", file);
    }
    return h5;
}

std::vector<double> readDoubles(hid_t file, const TableSpec& spec,
                                const std::filesystem::path& path, unsigned long long& rows)
{
    return readRows<double>(file, spec, H5T_NATIVE_DOUBLE, path, rows);
}

std::vector<std::int64_t> readIntegers(hid_t file, const TableSpec& spec,
                                       const std::filesystem::path& path, unsigned long long& rows)
{
    return readRows<std::int64_t>(file, spec, H5T_NATIVE_INT64, path, rows);
}

std::vector<Eigen::Vector3d> vectors(const std::vector<double>& flat)
{
    std::vector<Eigen::Vector3d> out(flat.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    }
    return out;
}

std::optional<double> numberAttribute(hid_t object, const char* name)
{
    const Handle attr(openAttribute(object, name), H5Aclose);
    if (!attr.ok()) {
        return std::nullopt;
    }
    const Handle space(H5Aget_space(attr.get()), H5Sclose);
    const Handle type(H5Aget_type(attr.get()), H5Tclose);
    const H5T_class_t kind = H5Tget_class(type.get());
    double value = 0.0;
    if (H5Sget_simple_extent_npoints(space.get()) != 1 ||
        (kind != H5T_INTEGER && kind != H5T_FLOAT) ||
        H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) {
        return std::nullopt;
    }
    return value;
}

std::optional<std::string> stringAttribute(hid_t object, const char* name)
{
    constexpr std::size_t kMaxBytes = 4096;
    const Handle attr(openAttribute(object, name), H5Aclose);
    if (!attr.ok()) {
        return std::nullopt;
    }
    const Handle space(H5Aget_space(attr.get()), H5Sclose);
    const Handle type(H5Aget_type(attr.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1) {
        return std::nullopt;
    }
    std::string text;
    if (H5Tis_variable_str(type.get()) > 0) {
        const Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(memory.get(), H5T_VARIABLE);
        char* value = nullptr;
        if (H5Aread(attr.get(), memory.get(), &value) < 0 || value == nullptr) {
            return std::nullopt;
        }
        text.assign(value, std::min(std::char_traits<char>::length(value), kMaxBytes));
        H5free_memory(value);
    } else {
        const std::size_t size = H5Tget_size(type.get());
        if (size == 0 || size > kMaxBytes) {
            return std::nullopt;
        }
        const Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(memory.get(), size);
        text.assign(size, '\0');
        if (H5Aread(attr.get(), memory.get(), text.data()) < 0) {
            return std::nullopt;
        }
    }
    while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) {
        text.pop_back();
    }
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        text.resize(nul);
    }
    return text;
}

std::vector<std::string> childNames(hid_t group, std::size_t limit)
{
    H5G_info_t info{};
    if (H5Gget_info(group, &info) < 0) {
        return {};
    }
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks && names.size() < limit; ++i) {
        const ssize_t length =
            H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        if (length <= 0 || length > 1024) {
            continue;
        }
        std::string name(static_cast<std::size_t>(length) + 1, '\0');
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                           H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(length));
        names.push_back(std::move(name));
    }
    return names;
}

} // namespace inertialab::hdf5
