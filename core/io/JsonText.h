#pragma once

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string_view>

namespace inertialab {

/// Reads JSON files for the session and calibration loaders, turning syntax errors into a
/// FormatError with the file and line.
class JsonText {
public:
    static nlohmann::json load(const std::filesystem::path& file);
    static nlohmann::json parse(std::string_view text, const std::filesystem::path& file);
};

} // namespace inertialab
