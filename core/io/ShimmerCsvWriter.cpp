#include "core/io/ShimmerCsvWriter.h"

#include "core/Error.h"
#include "core/io/ShimmerCsvReader.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <unistd.h>

namespace inertialab {
namespace {
constexpr std::size_t kFlushBytes = 1 << 20;
}

ShimmerCsvWriter::ShimmerCsvWriter(std::filesystem::path target)
    : target_(std::move(target))
    , temp_(target_.string() + ".partial")
{
    file_ = std::fopen(temp_.c_str(), "wb");
    if (file_ == nullptr) {
        throw Error(std::string("cannot create the file (") + std::strerror(errno) + ").", temp_);
    }
    buffer_.reserve(kFlushBytes + 64);
    buffer_ = ShimmerCsvReader::header() + "\n";
}

ShimmerCsvWriter::~ShimmerCsvWriter()
{
    if (file_ != nullptr) { // not closed: an exception is unwinding; leave no partial file
        std::fclose(file_);
        std::remove(temp_.c_str());
    }
}

void ShimmerCsvWriter::append(std::uint16_t counter, const AdcSample& sample)
{
    char line[64];
    char* p = line;
    char* const end = line + sizeof line;
    p = std::to_chars(p, end, counter).ptr;
    for (std::uint16_t v : sample) {
        *p++ = ',';
        p = std::to_chars(p, end, v).ptr;
    }
    *p++ = '\n';
    buffer_.append(line, p);
    if (buffer_.size() >= kFlushBytes) {
        flush();
    }
}

void ShimmerCsvWriter::flush()
{
    if (!buffer_.empty() &&
        std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
        throw Error(std::string("cannot write the file (") + std::strerror(errno) + ").", temp_);
    }
    buffer_.clear();
}

void ShimmerCsvWriter::close()
{
    flush();
    const bool ok = std::fflush(file_) == 0 && ::fsync(fileno(file_)) == 0;
    const int err = errno;
    std::fclose(file_);
    file_ = nullptr;
    if (!ok || std::rename(temp_.c_str(), target_.c_str()) != 0) {
        std::remove(temp_.c_str());
        throw Error(std::string("cannot save the file (") + std::strerror(ok ? errno : err) + ").",
                    target_);
    }
}

void ShimmerCsvWriter::write(const RawStream& stream, const std::filesystem::path& target)
{
    ShimmerCsvWriter writer(target);
    for (std::size_t i = 0; i < stream.size(); ++i) {
        writer.append(stream.counter[i], stream.adc[i]);
    }
    writer.close();
}

} // namespace inertialab
