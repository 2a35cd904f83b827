#include "app/WorkbenchDocument.h"

#include "app/MountingEditCommand.h"
#include "core/Error.h"
#include "core/body/MountingSettings.h"
#include "core/video/VideoSyncSettings.h"

#include <QUndoStack>

namespace inertialab {

WorkbenchDocument::WorkbenchDocument(QObject* parent)
    : QObject(parent)
    , undo_(new QUndoStack(this))
{
    connect(undo_, &QUndoStack::indexChanged, this, &WorkbenchDocument::modifiedChanged);
}

WorkbenchDocument::~WorkbenchDocument()
{
    // The stack says "index changed" as it goes with unsaved edits; nobody is left to hear it.
    undo_->disconnect(this);
}

QStringList WorkbenchDocument::open(std::shared_ptr<const SessionDocument> processed,
                                    const QString& folder)
{
    processed_ = std::move(processed);
    folder_ = folder;
    undo_->clear();
    QStringList problems;
    settings_.corrections.clear();
    settings_.videoOffsets.clear();
    const std::filesystem::path sessionFolder = processed_->session.folder();
    try {
        settings_.corrections =
            MountingSettings::load(MountingSettings::pathIn(sessionFolder)).corrections;
    } catch (const Error& e) {
        problems << tr("Mounting corrections not read: %1").arg(e.what());
    }
    std::map<std::string, TimeNs> saved;
    try {
        saved = VideoSyncSettings::load(VideoSyncSettings::pathIn(sessionFolder)).offsets;
    } catch (const Error& e) {
        problems << tr("Video offsets not read: %1").arg(e.what());
    }
    // Each camera at its saved offset, else at the manifest's.
    for (const ManifestVideo& v : processed_->session.manifest().videos) {
        const auto it = saved.find(v.file.generic_string());
        settings_.videoOffsets[v.file.generic_string()] = it != saved.end() ? it->second : v.offset;
    }
    saved_ = settings_;
    emit opened();
    emit modifiedChanged();
    return problems;
}

void WorkbenchDocument::setPoseChoice(const std::string& estimator, RootMotion root)
{
    settings_.estimator = estimator;
    settings_.root = root;
}

void WorkbenchDocument::editCorrection(int nodeId, const MountingCorrection& correction, bool final)
{
    auto after = settings_.corrections;
    if (correction.isZero()) {
        after.erase(nodeId);
    } else {
        after[nodeId] = correction;
    }
    if (after == settings_.corrections) {
        return; // a slider clicked without moving: nothing to undo
    }
    undo_->push(new MountingEditCommand(
        settings_.corrections, after, [this](const auto& c) { setCorrections(c); }, nodeId,
        !final));
}

void WorkbenchDocument::resetCorrections()
{
    if (settings_.corrections.empty()) {
        return;
    }
    undo_->push(new MountingEditCommand(
        settings_.corrections, {}, [this](const auto& c) { setCorrections(c); }, -1, false));
}

void WorkbenchDocument::setCorrections(const std::map<int, MountingCorrection>& corrections)
{
    settings_.corrections = corrections;
    emit correctionsChanged();
    emit modifiedChanged();
}

void WorkbenchDocument::setVideoOffset(const std::string& file, TimeNs offset)
{
    settings_.videoOffsets[file] = offset;
    emit videoOffsetsChanged();
    emit modifiedChanged();
}

bool WorkbenchDocument::isModified() const
{
    return processed_ && (settings_.corrections != saved_.corrections ||
                          settings_.videoOffsets != saved_.videoOffsets);
}

void WorkbenchDocument::save()
{
    if (!processed_) {
        return;
    }
    const std::filesystem::path folder = processed_->session.folder();
    MountingSettings{settings_.corrections}.save(MountingSettings::pathIn(folder));
    if (!settings_.videoOffsets.empty()) {
        VideoSyncSettings{settings_.videoOffsets}.save(VideoSyncSettings::pathIn(folder));
    }
    saved_ = settings_;
    emit modifiedChanged();
}

} // namespace inertialab
