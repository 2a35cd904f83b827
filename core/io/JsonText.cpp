#include "core/io/JsonText.h"

#include "core/Error.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace inertialab {

nlohmann::json JsonText::load(const std::filesystem::path& file)
{
    return parse(TextFile::readAll(file), file);
}

nlohmann::json JsonText::parse(std::string_view text, const std::filesystem::path& file)
{
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        const std::size_t byte = std::min(e.byte, text.size());
        const auto line =
            1 + std::count(text.begin(),
                           text.begin() + static_cast<std::ptrdiff_t>(byte > 0 ? byte - 1 : 0),
                           '\n');
        std::string detail = e.what();
        const std::size_t colon = detail.rfind(": ");
        if (colon != std::string::npos) {
            detail = detail.substr(colon + 2);
        }
        throw FormatError("the file is not valid JSON (" + detail + ").", file, line,
                          Error::Where::Line);
    } catch (const nlohmann::json::exception& e) {
        // A number beyond a double (1e400) throws out_of_range with no position.
        std::string detail = e.what();
        const std::size_t bracket = detail.find("] ");
        if (bracket != std::string::npos) {
            detail = detail.substr(bracket + 2);
        }
        throw FormatError("the file cannot be read as JSON (" + detail + ").", file);
    }
}

} // namespace inertialab
