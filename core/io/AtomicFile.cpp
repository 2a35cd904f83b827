#include "core/io/AtomicFile.h"

#include "core/Error.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <unistd.h>

namespace inertialab {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& file, int err)
{
    throw Error(what + " (" + std::strerror(err) + ").", file);
}

/// Renames the complete, flushed temporary over the target and makes the rename durable.
void replace(const std::filesystem::path& temporary, const std::filesystem::path& target)
{
    if (::rename(temporary.c_str(), target.c_str()) != 0) {
        const int err = errno;
        ::unlink(temporary.c_str());
        fail("cannot replace the file", target, err);
    }
    const std::filesystem::path folder =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    const int dirFd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        ::fsync(dirFd); // makes the rename durable; failure here leaves a complete file anyway
        ::close(dirFd);
    }
}

/// Removes temporaries of earlier saves of `target` that a killed process left behind. Only
/// those unwritten for 10 minutes: a save in progress elsewhere (a long video export among
/// them) keeps writing to its own, and a save takes well under that.
void removeStaleTemporaries(const std::filesystem::path& target)
{
    constexpr auto kStaleAfter = std::chrono::minutes(10);
    std::string prefix("."); // piece by piece, as in temporaryFor (GCC 12's -Wrestrict)
    prefix.append(target.filename().string()).append(".tmp-");
    const std::filesystem::path folder =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    const auto now = std::filesystem::file_time_type::clock::now();
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code entryEc;
        if (name.rfind(prefix, 0) == 0 && it->is_regular_file(entryEc) &&
            now - it->last_write_time(entryEc) > kStaleAfter && !entryEc) {
            std::filesystem::remove(it->path(), entryEc); // best effort: the save itself is done
        }
    }
}

} // namespace

std::filesystem::path AtomicFile::temporaryFor(const std::filesystem::path& target)
{
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::symlink_status(target, ec);
    if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
        !std::filesystem::is_symlink(st)) {
        throw Error(std::filesystem::is_directory(st)
                        ? "is a folder; name a file to save into."
                        : "is not a file (a device, a pipe or a socket); InertiaLab saves only "
                          "into files, and will not replace it.",
                    target);
    }
    const std::filesystem::path folder =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::random_device entropy;
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "." + name + ...
    std::string name(".");
    name.append(target.filename().string()).append(".tmp-").append(std::to_string(entropy()));
    return folder / name;
}

void AtomicFile::write(const std::filesystem::path& target, std::string_view content)
{
    const std::filesystem::path temp = temporaryFor(target);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        fail("cannot create a file in the folder to save into", target, errno);
    }
    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            const int err = n == 0 ? EIO : errno; // write() returning 0 sets no errno
            ::close(fd);
            ::unlink(temp.c_str());
            fail("cannot write the file", target, err);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const int err = errno;
        ::unlink(temp.c_str());
        fail("cannot flush the file to disk", target, err);
    }
    replace(temp, target);
    removeStaleTemporaries(target);
}

void AtomicFile::commit(const std::filesystem::path& temporary, const std::filesystem::path& target)
{
    const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int err = errno;
        if (fd >= 0) {
            ::close(fd);
        }
        ::unlink(temporary.c_str());
        fail("cannot flush the file to disk", target, err);
    }
    ::close(fd);
    replace(temporary, target);
    removeStaleTemporaries(target);
}

} // namespace inertialab
