#pragma once

#include "core/io/CsvLayout.h"
#include "core/io/RecordingReader.h"

namespace inertialab {

/// A recording from any CSV logger: time (or a fixed rate), three accelerometer and three
/// gyroscope columns in physical units, read by a CsvLayout. Without one (the registry's way)
/// the layout is guessed from the names and numbers (CsvLayoutGuess), and a file it cannot
/// guess is refused with the sentence saying what to give. docs/session-format.md.
class GenericCsvReader : public RecordingReader {
public:
    std::string name() const override { return "CSV"; }
    std::vector<std::string> extensions() const override { return {"csv", "txt", "tsv"}; }
    /// 50 when the names and numbers give a layout, 5 for a delimited file they do not (so that
    /// its error says what is missing), 0 otherwise. SHIMMER's and Consensys's own headers
    /// score higher.
    int score(const std::filesystem::path& file, std::string_view head) const override;
    NodeRecording read(const std::filesystem::path& file) const override;

    /// Parses text already in memory by `layout`; `file` only names it in errors. A last row
    /// cut off mid-write (no line ending, too few cells) is left out (NodeRecording::cutOffLine).
    static NodeRecording parse(std::string_view text, const std::filesystem::path& file,
                               const CsvLayout& layout);
    /// The same with the layout guessed; throws FormatError with the guess's problem.
    static NodeRecording parse(std::string_view text, const std::filesystem::path& file);
};

} // namespace inertialab
