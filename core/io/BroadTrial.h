#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace inertialab {

/// One trial of the BROAD benchmark (Laidig et al., Data 6(7), 2021; ../shared/data/broad): a
/// hand-moved IMU with an optical reference orientation. Read with the HDF5 C library.
struct BroadTrial {
    std::filesystem::path file;
    double rateHz = 0.0;                       ///< attribute `sampling_rate`
    std::vector<Eigen::Vector3d> acc;          ///< m/s^2, sensor frame (`imu_acc`)
    std::vector<Eigen::Vector3d> gyr;          ///< rad/s, sensor frame (`imu_gyr`)
    std::vector<Eigen::Quaterniond> reference; ///< sensor to ENU earth (`opt_quat`, w x y z)
    std::vector<std::uint8_t> referenceValid;  ///< 0 where the optical reference is NaN
    std::vector<std::uint8_t> movement;        ///< 1 where errors are counted (`movement`)

    std::size_t size() const { return gyr.size(); }

    /// Plausibility limits, checked before anything they size is allocated: IMUs sample at
    /// 1 Hz to 10 kHz (BROAD's at 286 Hz), and a trial is at most a day at 500 Hz.
    static constexpr double kMinRateHz = 1.0;
    static constexpr double kMaxRateHz = 10000.0;
    static constexpr std::uint64_t kMaxRows = 43'200'000;

    /// Throws FormatError naming the file and the dataset or attribute that is missing, of the
    /// wrong shape, outside the limits above, or whose length differs from `imu_gyr`'s. The file
    /// is read in a child process (IsolatedCall): a file that crashes libhdf5 is an error too.
    static BroadTrial load(const std::filesystem::path& file);
    /// load() without the child process, for the fuzzing harness (whose coverage a child
    /// would hide); a damaged file may crash it.
    static BroadTrial readInProcess(const std::filesystem::path& file);

private:
    /// Reads an open HDF5 file (an hid_t, kept out of this header).
    static BroadTrial read(std::int64_t h5File, const std::filesystem::path& file);
};

} // namespace inertialab
