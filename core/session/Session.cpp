#include "core/session/Session.h"

#include "core/Error.h"
#include "core/io/GenericCsvReader.h"
#include "core/io/ReaderRegistry.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace inertialab {
namespace {

std::string nodeName(const ManifestNode& n)
{
    return "node " + std::to_string(n.id) + " (" + toLabel(n.location) + ")";
}

/// Files of several sensors (APDM) already read, so that each is read once for all its nodes.
using SensorFiles = std::map<std::filesystem::path, std::vector<NodeRecording>>;

/// By the manifest's CSV layout when it has one, else by the reader registry's choice.
NodeRecording readRecording(const ManifestNode& entry, const std::filesystem::path& file,
                            SensorFiles& sensorFiles)
{
    if (!entry.sensor.empty()) {
        auto at = sensorFiles.find(file);
        if (at == sensorFiles.end()) {
            at = sensorFiles.emplace(file, ReaderRegistry::instance().readAll(file)).first;
        }
        return ReaderRegistry::pick(at->second, entry.sensor, file);
    }
    if (!entry.csvLayout) {
        return ReaderRegistry::instance().read(file);
    }
    TextFile::requireFile(file);
    return GenericCsvReader::parse(TextFile::readAll(file), file, *entry.csvLayout);
}

} // namespace

std::vector<std::filesystem::path> Session::rawFiles() const
{
    std::vector<std::filesystem::path> files{folder_ / kManifestName};
    auto add = [&](const std::filesystem::path& relative) {
        try {
            files.push_back(resolve(relative));
        } catch (const Error&) {
            // outside the folder: open() refused it already, or it is not there
        }
    };
    for (const ManifestNode& n : manifest_.nodes) {
        add(n.dataFile);
        if (n.calibrationFile) {
            add(*n.calibrationFile);
        }
    }
    for (const ManifestVideo& v : manifest_.videos) {
        add(v.file);
    }
    if (manifest_.annotationsFile) {
        add(*manifest_.annotationsFile);
    }
    return files;
}

std::filesystem::path Session::resolve(const std::filesystem::path& relative) const
{
    const std::filesystem::path manifestFile = folder_ / kManifestName;
    std::filesystem::path joined = folder_ / relative;
    std::error_code ec;
    const std::filesystem::path real = std::filesystem::weakly_canonical(joined, ec);
    if (ec) {
        // A link to itself, or a loop of links, cannot be resolved at all (ELOOP): say so
        // rather than that it leads outside.
        throw SessionError("'" + relative.generic_string() + "' cannot be followed (" +
                               ec.message() + "); if it is a link, it may lead to itself.",
                           manifestFile);
    }
    const std::filesystem::path root = std::filesystem::weakly_canonical(folder_, ec);
    const auto mismatch = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
    if (mismatch.first != root.end()) {
        throw SessionError("'" + relative.generic_string() +
                               "' leads outside the session folder (through a link); a session "
                               "may only refer to files inside it.",
                           manifestFile);
    }
    return joined;
}

std::filesystem::path Session::folderOf(const std::filesystem::path& folderOrManifest)
{
    std::error_code ec;
    if (std::filesystem::is_regular_file(folderOrManifest, ec)) {
        const std::filesystem::path parent = folderOrManifest.parent_path();
        return parent.empty() ? std::filesystem::path(".") : parent;
    }
    return folderOrManifest;
}

Session Session::open(const std::filesystem::path& folderOrManifest, const Progress& progress)
{
    Session s;
    std::error_code ec;
    s.folder_ = folderOf(folderOrManifest);
    if (!std::filesystem::is_directory(s.folder_, ec)) {
        throw SessionError("no session folder here.", folderOrManifest);
    }
    const std::filesystem::path manifestFile = s.folder_ / kManifestName;
    if (!std::filesystem::exists(manifestFile, ec)) {
        throw SessionError("the folder has no session.json, so it is not an InertiaLab session.",
                           s.folder_);
    }
    s.manifest_ = SessionManifest::load(manifestFile);

    const std::size_t total = s.manifest_.nodes.size();
    SensorFiles sensorFiles;
    for (const ManifestNode& entry : s.manifest_.nodes) {
        const std::filesystem::path dataFile = s.resolve(entry.dataFile);
        if (!std::filesystem::exists(dataFile, ec)) {
            throw SessionError("the data file of " + nodeName(entry) + " named in session.json ('" +
                                   entry.dataFile.generic_string() + "') does not exist.",
                               dataFile);
        }
        SessionNode node{entry, readRecording(entry, dataFile, sensorFiles),
                         NodeCalibration::factory()};
        if (node.recording.raw) {
            node.recording.nominalRateHz = s.manifest_.samplingRateHz;
        }
        if (entry.calibrationFile) {
            const std::filesystem::path calibrationFile = s.resolve(*entry.calibrationFile);
            if (!std::filesystem::exists(calibrationFile, ec)) {
                throw SessionError(
                    "the calibration file of " + nodeName(entry) + " named in session.json ('" +
                        entry.calibrationFile->generic_string() + "') does not exist.",
                    calibrationFile);
            }
            node.calibration = NodeCalibration::load(calibrationFile);
        } else if (node.recording.raw) {
            s.warnings_.push_back(nodeName(entry) +
                                  " has no calibration file; using factory defaults (zero level "
                                  "2048 counts and 0.0038 g per count for the accelerometer, 1843 "
                                  "counts and 2.731 counts per deg/s for the gyroscope).");
        }
        if (node.recording.physical &&
            std::abs(node.recording.nominalRateHz - s.manifest_.samplingRateHz) >
                0.05 * s.manifest_.samplingRateHz) {
            s.warnings_.push_back(nodeName(entry) + " was recorded at " +
                                  std::to_string(node.recording.nominalRateHz) +
                                  " Hz, not the session's " +
                                  std::to_string(s.manifest_.samplingRateHz) +
                                  " Hz; it is resampled to the session's rate when "
                                  "synchronized.");
        }
        if (node.recording.cutOffLine > 0) {
            s.warnings_.push_back(nodeName(entry) + ": the last line of " +
                                  entry.dataFile.generic_string() + " (line " +
                                  std::to_string(node.recording.cutOffLine) +
                                  ") was cut off mid-write, as when a battery dies while "
                                  "logging; the node is read without it.");
        }
        s.nodes_.push_back(std::move(node));
        if (progress) {
            progress(s.nodes_.size(), total);
        }
    }
    return s;
}

} // namespace inertialab
