#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

// What every harness in tests/fuzz checks (docs/fuzzing.md): given any bytes, a parser returns,
// or throws an inertialab::Error whose text names the file. Anything else is a finding: another
// exception (a library's text with no file), a crash, a sanitizer report, a hang or a huge
// allocation (the last two are caught by libFuzzer's -timeout and -malloc_limit_mb).

namespace inertialab::fuzz {

/// The input as text, for parsers that take text already in memory.
inline std::string_view text(const std::uint8_t* data, std::size_t size)
{
    return {reinterpret_cast<const char*>(data), size};
}

/// Writes the input to `name` in this process's own temporary folder (removed at exit) and
/// returns its path, for parsers that read a file. Each call replaces the last input.
std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size,
                                 const std::string& name);

/// Runs `parse`. Returns when it returns or throws an inertialab::Error whose text names
/// `file`'s name; aborts with the exception's text otherwise.
void expectSentence(const std::function<void()>& parse, const std::filesystem::path& file);

} // namespace inertialab::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
