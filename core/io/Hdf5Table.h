#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <hdf5.h>
#include <optional>
#include <string>
#include <vector>

namespace inertialab::hdf5 {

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

/// Opens a file read-only with HDF5's own error printing off (errors are ours to report, in a
/// sentence); throws FormatError when it is not HDF5.
hid_t openReadOnly(const std::filesystem::path& file);

/// A table to read: `columns` values per row (1 for a vector), at most `maxRows` rows.
struct TableSpec {
    std::string name; ///< dataset path in the file, e.g. "Sensors/1234/Gyroscope"
    unsigned columns = 1;
    unsigned long long maxRows = 0;
    std::string missing; ///< the sentence when the dataset is not there
};

/// Reads a dataset converted to double, row by row, after checking its shape, its row limit and
/// that the file stores the bytes it declares (libhdf5 1.10 reads such a dataset past its
/// buffers and crashes: found by tests/fuzz, docs/fuzzing.md). Throws FormatError naming the
/// dataset. `rows` gets the row count.
std::vector<double> readDoubles(hid_t file, const TableSpec& spec,
                                const std::filesystem::path& path, unsigned long long& rows);
/// The same for integers, e.g. time stamps (uint64 converts to int64 by value).
std::vector<std::int64_t> readIntegers(hid_t file, const TableSpec& spec,
                                       const std::filesystem::path& path, unsigned long long& rows);

/// Rows of three as vectors.
std::vector<Eigen::Vector3d> vectors(const std::vector<double>& flat);

/// An attribute holding one number, when `object` has it and it is one.
std::optional<double> numberAttribute(hid_t object, const char* name);
/// An attribute holding a string (fixed-length or variable), when `object` has it; trailing
/// NULs and spaces removed. At most 4096 bytes are taken.
std::optional<std::string> stringAttribute(hid_t object, const char* name);
/// The names of the links directly under a group, in name order; at most `limit`.
std::vector<std::string> childNames(hid_t group, std::size_t limit);

} // namespace inertialab::hdf5
