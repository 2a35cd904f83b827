#include "core/io/IsolatedCall.h"

#include "core/Error.h"

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace inertialab {
namespace {

bool writeAll(int fd, const char* data, std::size_t size)
{
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            return false;
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

} // namespace

IsolatedCall::Outcome IsolatedCall::run(const std::function<std::string()>& work)
{
    int channel[2];
    if (::pipe2(channel, O_CLOEXEC) != 0) {
        throw Error(std::string("cannot start a reading process (") + std::strerror(errno) + ").");
    }
    const pid_t child = ::fork();
    if (child < 0) {
        const int error = errno;
        ::close(channel[0]);
        ::close(channel[1]);
        throw Error(std::string("cannot start a reading process (") + std::strerror(error) + ").");
    }
    if (child == 0) {
        ::close(channel[0]);
        // A crash here is the outcome the parent reads, not the parent's to handle: its
        // handlers (QtTest's stack printer, which attaches gdb; a sanitizer's report) would run
        // in the child and could do what the parent does on a crash.
        for (const int crash : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) {
            std::signal(crash, SIG_DFL);
        }
        const std::string bytes = work();
        // The length first: a child that dies mid-write leaves a message the parent sees short.
        const std::uint64_t size = bytes.size();
        const bool sent = writeAll(channel[1], reinterpret_cast<const char*>(&size), sizeof size) &&
                          writeAll(channel[1], bytes.data(), bytes.size());
        ::_exit(sent ? 0 : 1);
    }
    ::close(channel[1]);
    std::string received;
    char buffer[65536];
    while (true) {
        const ssize_t n = ::read(channel[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            break;
        }
        received.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(channel[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    Outcome out;
    out.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    std::uint64_t size = 0;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && received.size() >= sizeof size) {
        std::memcpy(&size, received.data(), sizeof size);
        if (received.size() - sizeof size == size) {
            out.completed = true;
            out.bytes = received.substr(sizeof size);
        }
    }
    return out;
}

} // namespace inertialab
