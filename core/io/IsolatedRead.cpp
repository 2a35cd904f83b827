#include "core/io/IsolatedRead.h"

#include "core/Error.h"
#include "core/io/IsolatedCall.h"

namespace inertialab {

std::string IsolatedRead::run(const std::filesystem::path& file, const std::string& library,
                              const std::function<void(ByteWriter&)>& read)
{
    // The reply is 'R' and the result, or 'E', the error's position and its sentence.
    auto failure = [](const Error& e) {
        ByteWriter w;
        w.put('E');
        w.put(e.position());
        w.put(e.where());
        w.putText(e.sentence());
        return w.take();
    };
    const IsolatedCall::Outcome outcome = IsolatedCall::run([&]() -> std::string {
        try {
            ByteWriter w;
            w.put('R');
            read(w);
            return w.take();
        } catch (const Error& e) {
            return failure(e);
        } catch (const std::exception& e) {
            return failure(FormatError(std::string("cannot be read (") + e.what() + ").", file));
        }
    });
    if (!outcome.completed) {
        throw FormatError("crashed the " + library + " library while it was read" +
                              (outcome.signal != 0
                                   ? " (signal " + std::to_string(outcome.signal) + ")"
                                   : std::string()) +
                              ": it is damaged in a way " + library +
                              " does not check for. Nothing else was affected.",
                          file);
    }
    ByteReader r(outcome.bytes);
    if (r.get<char>() == 'E') {
        const auto position = r.get<std::int64_t>();
        const auto where = r.get<Error::Where>();
        throw FormatError(r.getText(), file, position, where);
    }
    return outcome.bytes.substr(1);
}

} // namespace inertialab
