#include "core/pipeline/ProcessingSettings.h"

#include "core/Error.h"
#include "core/body/MountingSettings.h"
#include "core/io/VersionedJsonFile.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/video/VideoSyncSettings.h"

#include <nlohmann/json.hpp>

namespace inertialab {
namespace {
constexpr int kSchemaVersion = 1;

std::string rootKey(RootMotion root)
{
    return root == RootMotion::FootContact ? "feet" : "fixed";
}
} // namespace

SyncParams ProcessingSettings::syncParams() const
{
    SyncParams p;
    p.reference = syncReference;
    return p;
}

SessionPoseOptions ProcessingSettings::poseOptions() const
{
    SessionPoseOptions o;
    o.estimator = estimator;
    o.root = root;
    o.estimateMounting = estimateMounting;
    o.hingeHeading = hingeHeading;
    o.corrections = corrections;
    return o;
}

ProcessingSettings ProcessingSettings::ofSession(const std::filesystem::path& sessionFolder)
{
    ProcessingSettings s;
    s.corrections = MountingSettings::load(MountingSettings::pathIn(sessionFolder)).corrections;
    s.videoOffsets = VideoSyncSettings::load(VideoSyncSettings::pathIn(sessionFolder)).offsets;
    return s;
}

void ProcessingSettings::save(const std::filesystem::path& file) const
{
    VersionedJsonFile::save(file, kSchemaVersion,
                            {{"sync_reference", std::string(toKey(syncReference))},
                             {"estimator", estimator},
                             {"root", rootKey(root)},
                             {"estimate_mounting", estimateMounting},
                             {"hinge_heading", hingeHeading},
                             {"mounting", MountingSettings{corrections}.toJson()},
                             {"video_offsets", VideoSyncSettings{videoOffsets}.toJson()}});
}

ProcessingSettings ProcessingSettings::load(const std::filesystem::path& file)
{
    ProcessingSettings s;
    const bool found =
        VersionedJsonFile::load(file, kSchemaVersion, "settings", [&](const nlohmann::json& j) {
            const std::string reference = j.value("sync_reference", "waist");
            const auto location = bodyLocationFromKey(reference);
            if (!location) {
                throw FormatError("sync_reference should be a body location (" +
                                      allBodyLocationKeys() + "), not \"" + reference + "\".",
                                  file);
            }
            s.syncReference = *location;
            s.estimator = j.value("estimator", s.estimator);
            try {
                (void)EstimatorRegistry::create(s.estimator, 0.02);
            } catch (const Error& e) {
                throw FormatError("estimator: " + e.sentence(), file);
            }
            const std::string root = j.value("root", rootKey(s.root));
            if (root != "fixed" && root != "feet") {
                throw FormatError(R"(root should be "fixed" or "feet", not ")" + root + "\".",
                                  file);
            }
            s.root = root == "feet" ? RootMotion::FootContact : RootMotion::FixedHip;
            s.estimateMounting = j.value("estimate_mounting", s.estimateMounting);
            s.hingeHeading = j.value("hinge_heading", s.hingeHeading);
            s.corrections =
                MountingSettings::fromJson(j.value("mounting", nlohmann::json::array()), file)
                    .corrections;
            s.videoOffsets =
                VideoSyncSettings::fromJson(j.value("video_offsets", nlohmann::json::array()), file)
                    .offsets;
        });
    if (!found) {
        throw SessionError("the settings file does not exist.", file);
    }
    return s;
}

} // namespace inertialab
