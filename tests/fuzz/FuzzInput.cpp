#include "tests/fuzz/FuzzInput.h"

#include "core/Error.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <unistd.h>

namespace inertialab::fuzz {
namespace {

[[noreturn]] void finding(const std::string& what)
{
    std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
    std::abort();
}

/// /dev/shm when there is one: libFuzzer writes an input per run, and memory is faster.
std::filesystem::path makeFolder()
{
    const std::filesystem::path shm = "/dev/shm";
    const std::filesystem::path base =
        std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
    std::string pattern = (base / "inertialab-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
        finding("cannot make a temporary folder in " + base.string());
    }
    return pattern;
}

const std::filesystem::path& folder()
{
    static const std::filesystem::path made = makeFolder();
    static const bool cleanedAtExit = [] {
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(folder(), ignored);
        });
        return true;
    }();
    (void)cleanedAtExit;
    return made;
}

} // namespace

std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size,
                                 const std::string& name)
{
    std::filesystem::path file = folder() / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
        finding("cannot write the input to " + file.string());
    }
    return file;
}

void expectSentence(const std::function<void()>& parse, const std::filesystem::path& file)
{
    try {
        parse();
    } catch (const Error& e) {
        const std::string text = e.what();
        if (text.find(file.filename().string()) == std::string::npos) {
            finding("an error that does not name " + file.filename().string() + ": " + text);
        }
    } catch (const std::exception& e) {
        finding(std::string("not an inertialab::Error: ") + e.what());
    }
}

} // namespace inertialab::fuzz
