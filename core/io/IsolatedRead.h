#pragma once

#include "core/io/ByteMessage.h"

#include <filesystem>
#include <functional>
#include <string>

namespace inertialab {

/// Reads a file with a library that may crash on damaged input (libhdf5 1.10.8,
/// tests/fuzz/upstream/) in a child process (IsolatedCall), so that a crash is the file's error
/// and not the end of the program.
class IsolatedRead {
public:
    /// Runs `read` in the child; it writes its result into the writer. Returns those bytes.
    /// An Error the child throws is thrown here again (FormatError, same sentence and
    /// position); a crash becomes a FormatError naming the file and `library`.
    static std::string run(const std::filesystem::path& file, const std::string& library,
                           const std::function<void(ByteWriter&)>& read);
};

} // namespace inertialab
