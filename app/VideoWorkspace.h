#pragma once

#include <QObject>

#include <string>
#include <vector>

class QWidget;

namespace inertialab {

class TimelineController;
class VideoPanel;
class WorkbenchDocument;

/// The lab's videos in the workbench, observing the document: the Video panel showing each
/// camera's frame at the timeline's cursor, its offsets from the document (saved, else the
/// manifest's), their edits made undoable and kept in the document, and the events of the
/// synchronization report to align a video on (each node's first motion start, eq 6.1).
class VideoWorkspace : public QObject {
    Q_OBJECT
public:
    VideoWorkspace(QWidget* window, WorkbenchDocument* document, TimelineController* timeline);

    VideoPanel* panel() const { return panel_; }

private:
    void onOpened();
    void onOffsetEdited(int camera, qint64 before, qint64 after);

    WorkbenchDocument* document_;
    TimelineController* timeline_;
    VideoPanel* panel_;
    std::vector<std::string> files_; ///< each camera's video as session.json names it
};

} // namespace inertialab
