#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace inertialab {

/// Base of every error core reports. Carries the file, the line (text files) or sample (data
/// streams) where the problem was found, and a sentence a clinician can act on. what() joins
/// them: "nodes/n1.csv, line 12: expected 7 values but found 6."
class Error : public std::runtime_error {
public:
    enum class Where { None, Line, Sample, Frame };

    explicit Error(const std::string& sentence, std::filesystem::path file = {},
                   std::int64_t position = 0, Where where = Where::None);

    const std::string& sentence() const { return sentence_; }
    const std::filesystem::path& file() const { return file_; }
    /// 1-based line, or 0-based sample or video frame index, as given by where(); 0 with
    /// Where::None.
    std::int64_t position() const { return position_; }
    Where where() const { return where_; }

private:
    std::string sentence_;
    std::filesystem::path file_;
    std::int64_t position_;
    Where where_;
};

/// A data or text file whose content does not follow its format.
class FormatError : public Error {
public:
    using Error::Error;
};

/// A session folder or manifest that cannot be opened as a session.
class SessionError : public Error {
public:
    using Error::Error;
};

/// Node recordings that cannot be put on one time base (thesis 6.1.1).
class SyncError : public Error {
public:
    using Error::Error;
};

/// A recording from which no valid calibration can be derived.
class CalibrationError : public Error {
public:
    using Error::Error;
};

/// A video that cannot be opened or decoded (missing, empty, truncated, an unknown codec).
class VideoError : public Error {
public:
    using Error::Error;
};

} // namespace inertialab
