#include "app/VideoWorkspace.h"

#include "app/VideoOffsetCommand.h"
#include "app/VideoPanel.h"
#include "app/WorkbenchDocument.h"
#include "widgets/TimelineController.h"

#include <QUndoStack>

#include <algorithm>

namespace inertialab {

VideoWorkspace::VideoWorkspace(QWidget* window, WorkbenchDocument* document,
                               TimelineController* timeline)
    : QObject(window)
    , document_(document)
    , timeline_(timeline)
    , panel_(new VideoPanel(window))
{
    panel_->setObjectName("videoPanel");
    connect(document_, &WorkbenchDocument::opened, this, &VideoWorkspace::onOpened);
    connect(panel_, &VideoPanel::offsetEdited, this, &VideoWorkspace::onOffsetEdited);
    connect(timeline_, &TimelineController::cursorChanged, panel_, &VideoPanel::showTime);
    connect(timeline_, &TimelineController::playingChanged, panel_, &VideoPanel::setPlaying);
}

void VideoWorkspace::onOffsetEdited(int camera, qint64 before, qint64 after)
{
    document_->undoStack()->push(
        new VideoOffsetCommand(camera, before, after, [this](int c, TimeNs offset) {
            panel_->setOffset(c, offset);
            document_->setVideoOffset(files_.at(static_cast<std::size_t>(c)), offset);
        }));
}

void VideoWorkspace::onOpened()
{
    const SessionDocument& session = *document_->processed();
    files_.clear();
    std::vector<VideoPanel::Source> sources;
    for (const ManifestVideo& v : session.session.manifest().videos) {
        VideoPanel::Source s;
        s.view = QString::fromStdString(v.view);
        s.file = v.file.generic_string();
        s.path = QString::fromStdString((session.session.folder() / v.file).string());
        s.offset = document_->settings().videoOffsets.at(s.file);
        files_.push_back(s.file);
        sources.push_back(std::move(s));
    }
    std::vector<VideoPanel::Event> events;
    TimeNs origin = 0;
    if (session.sync) {
        const SyncReport& r = *session.sync;
        origin = r.commonBeginTime();
        for (const NodeSyncReport& n : r.nodes) {
            if (!n.moves) {
                continue; // quiet standing: nothing to align a video on
            }
            const TimeNs t = r.motionStartTime(n);
            events.push_back({tr("%1 (node %2) starts moving, %3")
                                  .arg(QString::fromStdString(toLabel(n.location)))
                                  .arg(n.id)
                                  .arg(QString::fromStdString(formatTime(t - origin))),
                              t});
        }
        std::sort(events.begin(), events.end(),
                  [](const auto& a, const auto& b) { return a.sessionTime < b.sessionTime; });
        if (!events.empty()) {
            events.front().label += tr(" (the first)");
        }
    }
    panel_->setSession(sources, origin, std::move(events));
    panel_->showTime(timeline_->cursor());
}

} // namespace inertialab
