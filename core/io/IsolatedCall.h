#pragma once

#include <functional>
#include <string>

namespace inertialab {

/// Runs work in a forked child process and hands its bytes to the parent. For a library that
/// crashes on damaged input and cannot be checked first (libhdf5 1.10.8 reads past its buffers
/// on some broken files, tests/fuzz/upstream/): the child's crash becomes the caller's error
/// instead of the end of the program. The child runs only `work` and then _exit()s.
class IsolatedCall {
public:
    struct Outcome {
        bool completed = false; ///< the child returned from `work` and sent all its bytes
        int signal = 0;         ///< the signal that ended it, when one did
        std::string bytes;      ///< what `work` returned, when completed
    };

    /// `work` must not throw; encode an error in the bytes instead.
    static Outcome run(const std::function<std::string()>& work);
};

} // namespace inertialab
