// session.json, the session manifest (core/session/SessionManifest).
#include "core/session/SessionManifest.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file = "session/session.json";
    fuzz::expectSentence([&] { SessionManifest::parse(fuzz::text(data, size), file); }, file);
    return 0;
}
