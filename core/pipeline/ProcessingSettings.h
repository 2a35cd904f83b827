#pragma once

#include "core/Time.h"
#include "core/body/MountingCorrection.h"
#include "core/body/SessionPose.h"
#include "core/io/BodyLocation.h"
#include "core/sync/SessionSynchronizer.h"

#include <filesystem>
#include <map>
#include <string>

namespace inertialab {

/// Everything a user chooses that changes a result (docs/cache.md, docs/cli.md): the
/// synchronization's reference node, the orientation estimator, the hip's motion, the body
/// step's options, the mounting corrections and the video offsets. One file holds them all
/// (`inertialab-cli export-clip --settings`, which the workbench writes for a clip); in a
/// session folder the corrections and the offsets stay in processing/mounting.json and
/// processing/video-sync.json, where they have always been.
struct ProcessingSettings {
    BodyLocation syncReference = BodyLocation::Waist;
    std::string estimator = "smoother";
    RootMotion root = RootMotion::FixedHip;
    bool estimateMounting = true;
    bool hingeHeading = true;
    std::map<int, MountingCorrection> corrections; ///< by node id
    std::map<std::string, TimeNs> videoOffsets;    ///< by the video's file in session.json

    SyncParams syncParams() const;
    SessionPoseOptions poseOptions() const;

    /// The session's saved corrections and offsets with the other choices at their defaults.
    /// Throws FormatError naming the file that cannot be read.
    static ProcessingSettings ofSession(const std::filesystem::path& sessionFolder);

    /// One JSON file with every field; atomic (write, fsync, rename).
    void save(const std::filesystem::path& file) const;
    /// Throws SessionError for a missing file, FormatError naming the file and what was
    /// expected for a bad one (an unknown estimator, root or location among them).
    static ProcessingSettings load(const std::filesystem::path& file);
};

} // namespace inertialab
