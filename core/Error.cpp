#include "Error.h"

namespace inertialab {
namespace {

std::string compose(const std::string& sentence, const std::filesystem::path& file,
                    std::int64_t position, Error::Where where)
{
    if (file.empty()) {
        return sentence;
    }
    const char* label = where == Error::Where::Line     ? ", line "
                        : where == Error::Where::Sample ? ", sample "
                        : where == Error::Where::Frame  ? ", frame "
                                                        : nullptr;
    std::string text = file.string();
    if (label != nullptr) {
        text.append(label).append(std::to_string(position));
    }
    text.append(": ");
    return text + sentence;
}

} // namespace

Error::Error(const std::string& sentence, std::filesystem::path file, std::int64_t position,
             Where where)
    : std::runtime_error(compose(sentence, file, position, where))
    , sentence_(sentence)
    , file_(std::move(file))
    , position_(position)
    , where_(where)
{
}

} // namespace inertialab
