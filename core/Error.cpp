#include "Error.h"

namespace inertialab {
namespace {

std::string compose(const std::string& sentence, const std::filesystem::path& file,
                    std::int64_t position, Error::Where where)
{
    std::string text;
    if (!file.empty()) {
        text = file.string();
        if (where == Error::Where::Line) {
            text += ", line " + std::to_string(position);
        } else if (where == Error::Where::Sample) {
            text += ", sample " + std::to_string(position);
        }
        text += ": ";
    }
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
