#pragma once

#include <QString>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <sys/mount.h>

namespace inertialab::test {

/// A mount made for one test and detached when it ends.
class TestMount {
public:
    /// A tmpfs of `bytes` at `at`; nullptr with the reason in `why` when this user cannot.
    static std::unique_ptr<TestMount> smallDisk(const std::filesystem::path& at, std::size_t bytes,
                                                QString& why)
    {
        const std::string options = "size=" + std::to_string(bytes);
        if (::mount("tmpfs", at.c_str(), "tmpfs", 0, options.c_str()) != 0) {
            why = QString("cannot mount a small tmpfs (%1)").arg(std::strerror(errno));
            return nullptr;
        }
        return std::unique_ptr<TestMount>(new TestMount(at));
    }
    /// `source` seen read-only at `at`.
    static std::unique_ptr<TestMount> readOnlyView(const std::filesystem::path& source,
                                                   const std::filesystem::path& at, QString& why)
    {
        if (::mount(source.c_str(), at.c_str(), nullptr, MS_BIND, nullptr) != 0) {
            why = QString("cannot bind-mount (%1)").arg(std::strerror(errno));
            return nullptr;
        }
        auto view = std::unique_ptr<TestMount>(new TestMount(at));
        if (::mount(nullptr, at.c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr) != 0) {
            why = QString("cannot make the bind mount read-only (%1)").arg(std::strerror(errno));
            return nullptr;
        }
        return view;
    }
    ~TestMount() { ::umount2(at_.c_str(), MNT_DETACH); }
    TestMount(const TestMount&) = delete;
    TestMount& operator=(const TestMount&) = delete;

private:
    explicit TestMount(std::filesystem::path at)
        : at_(std::move(at))
    {
    }
    std::filesystem::path at_;
};

} // namespace inertialab::test
