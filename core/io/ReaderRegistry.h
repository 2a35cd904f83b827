#pragma once

#include "core/io/RecordingReader.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace inertialab {

/// The node-file readers the application knows. GUI and CLI read files only through here.
class ReaderRegistry {
public:
    /// The registry with every built-in reader.
    static const ReaderRegistry& instance();

    void add(std::unique_ptr<RecordingReader> reader);
    const std::vector<std::unique_ptr<RecordingReader>>& readers() const { return readers_; }

    /// The best reader for a file, or nullptr when none can read it. Throws FormatError when the
    /// file cannot be opened.
    const RecordingReader* find(const std::filesystem::path& file) const;
    /// Reads a file with the best reader; throws FormatError when none fits.
    NodeRecording read(const std::filesystem::path& file) const;

private:
    std::vector<std::unique_ptr<RecordingReader>> readers_;
};

} // namespace inertialab
