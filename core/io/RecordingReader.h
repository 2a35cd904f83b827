#pragma once

#include "core/io/NodeRecording.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace inertialab {

/// One node-file format. A reader never asks the user anything: it returns data or throws
/// FormatError naming the file and line.
class RecordingReader {
public:
    virtual ~RecordingReader() = default;

    virtual std::string name() const = 0;
    /// File name endings this format usually has, lower case, without the dot.
    virtual std::vector<std::string> extensions() const = 0;
    /// How well this reader fits a file, judged from its name and first bytes: 0 = cannot read
    /// it, higher wins. The registry picks the highest.
    virtual int score(const std::filesystem::path& file, std::string_view head) const = 0;
    bool canRead(const std::filesystem::path& file, std::string_view head) const
    {
        return score(file, head) > 0;
    }
    virtual NodeRecording read(const std::filesystem::path& file) const = 0;
    /// Every sensor in the file, each with NodeRecording::sensor set when the format holds
    /// several (APDM); a one-node format gives read(file).
    virtual std::vector<NodeRecording> readAll(const std::filesystem::path& file) const
    {
        std::vector<NodeRecording> all;
        all.push_back(read(file));
        return all;
    }
};

} // namespace inertialab
