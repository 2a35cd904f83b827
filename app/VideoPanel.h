#pragma once

#include "app/VideoDecodeJob.h"
#include "core/Time.h"

#include <QImage>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QToolButton;

namespace inertialab {

class VideoView;

/// The Video dock: the session's cameras (front, side) side by side or stacked, each showing the
/// frame for the timeline's cursor, with its offset to the sensors: typed, nudged a frame at a
/// time, or aligned on an event (the frame now shown is the moment a motion start of the sync
/// report happened). Offsets are on the session time base (docs/video.md); the timeline's 0 is
/// `timelineOrigin` on it. Edits are reported with offsetEdited() so the window can make them
/// undoable; setOffset() applies one.
class VideoPanel : public QWidget {
    Q_OBJECT
public:
    struct Source {
        QString view;      ///< "front", "side"
        std::string file;  ///< as session.json names it (the key of the saved offsets)
        QString path;      ///< absolute
        TimeNs offset = 0; ///< session time of the first frame, ns
    };
    struct Event {
        QString label;
        TimeNs sessionTime = 0;
    };

    explicit VideoPanel(QWidget* parent = nullptr);
    ~VideoPanel() override;

    void setSession(const std::vector<Source>& sources, TimeNs timelineOrigin,
                    std::vector<Event> events);
    /// No videos: shows `message` instead.
    void clear(const QString& message);
    /// Shows, in every camera, the frame on screen at this timeline time.
    void showTime(TimeNs timelineTime);

    int cameraCount() const { return static_cast<int>(cameras_.size()); }
    VideoView* view(int camera) const;
    TimeNs offset(int camera) const;
    void setOffset(int camera, TimeNs offset);
    /// Every camera's offset by its file (what processing/video-sync.json keeps).
    std::map<std::string, TimeNs> offsets() const;
    /// The typical frame interval of a camera's video, ns (0 until it is open).
    TimeNs frameInterval(int camera) const;
    /// The frame the cursor asks for, and the one last painted.
    std::optional<std::size_t> wantedFrame(int camera) const;
    std::optional<std::size_t> shownFrame(int camera) const;
    /// True when every open camera paints the frame the cursor asks for (tests wait on it).
    bool isSettled() const;
    /// "Align on event": the offset that puts the frame now shown at `sessionEventTime`; empty
    /// while no frame is shown.
    std::optional<TimeNs> offsetAlignedOn(int camera, TimeNs sessionEventTime) const;
    const std::vector<Event>& events() const { return events_; }
    void setStacked(bool stacked);
    /// Decoding priority: VideoDecodeJob::setPlaying.
    void setPlaying(bool playing);
    /// Frames painted and decode times since the session opened (the playback benchmark).
    struct Statistics {
        std::size_t painted = 0;
        std::size_t skipped = 0; ///< frames the cursor passed while the decoder was busy
        std::vector<double> decodeMs;
    };
    const Statistics& statistics(int camera) const;

signals:
    void offsetEdited(int camera, qint64 before, qint64 after);
    void frameShown(int camera, qint64 index);

private:
    struct Camera;
    struct DecodedFrame {
        std::size_t index = 0;
        QImage image;
        QImage fitted; ///< scaled to the view on the decoding thread
    };
    void layoutCameras();
    void request(Camera& c);
    /// Asks for the frame after the one shown, so that playing finds it ready.
    void prefetch(Camera& c);
    void paint(Camera& c, int camera, const DecodedFrame& d);
    void edit(int camera, TimeNs after);

    std::vector<std::unique_ptr<Camera>> cameras_;
    std::vector<Event> events_;
    TimeNs origin_ = 0;
    TimeNs cursor_ = 0;
    bool stacked_ = false;
    bool playing_ = false;
    QLabel* note_;
    QComboBox* layoutChoice_;
    QWidget* grid_;
    QGridLayout* gridLayout_;
};

} // namespace inertialab
