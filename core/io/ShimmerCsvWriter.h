#pragma once

#include "core/io/RawStream.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace inertialab {

/// Streams samples to a SHIMMER CSV file (the format ShimmerCsvReader reads) without holding
/// them in memory. Written to a temporary file beside the target; close() fsyncs and renames it
/// into place, so a crash never leaves a half-written node file. Throws Error on I/O failure.
class ShimmerCsvWriter {
public:
    explicit ShimmerCsvWriter(std::filesystem::path target);
    ~ShimmerCsvWriter();
    ShimmerCsvWriter(const ShimmerCsvWriter&) = delete;
    ShimmerCsvWriter& operator=(const ShimmerCsvWriter&) = delete;

    void append(std::uint16_t counter, const AdcSample& sample);
    void close();

    static void write(const RawStream& stream, const std::filesystem::path& target);

private:
    void flush();

    std::filesystem::path target_;
    std::filesystem::path temp_;
    std::FILE* file_ = nullptr;
    std::string buffer_;
};

} // namespace inertialab
