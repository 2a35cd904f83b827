#include "app/VideoPanel.h"

#include "core/video/VideoClock.h"
#include "widgets/VideoView.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace inertialab {

struct VideoPanel::Camera {
    Source source;
    QWidget* box = nullptr;
    VideoView* view = nullptr;
    QDoubleSpinBox* offsetBox = nullptr;
    QToolButton* alignButton = nullptr;
    VideoDecodeJob* job = nullptr;
    std::shared_ptr<const OpenedVideo> video;
    std::optional<std::size_t> wanted;
    std::optional<std::size_t> requested;
    std::optional<std::size_t> shown;
    std::optional<DecodedFrame> ahead; ///< the frame after the one shown, decoded in advance
    bool broken = false;
    Statistics stats;
};

namespace {

QString titleOf(const QString& view)
{
    return view.isEmpty() ? QObject::tr("Video") : view.left(1).toUpper() + view.mid(1);
}

} // namespace

VideoPanel::VideoPanel(QWidget* parent)
    : QWidget(parent)
    , note_(new QLabel(tr("No session open."), this))
    , layoutChoice_(new QComboBox(this))
    , grid_(new QWidget(this))
    , gridLayout_(new QGridLayout(grid_))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* top = new QHBoxLayout;
    layoutChoice_->setObjectName("videoLayout");
    layoutChoice_->addItem(tr("Side by side"), false);
    layoutChoice_->addItem(tr("Stacked"), true);
    layoutChoice_->setToolTip(tr("How the cameras share the dock"));
    connect(layoutChoice_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { setStacked(layoutChoice_->currentData().toBool()); });
    top->addWidget(new QLabel(tr("Layout:"), this));
    top->addWidget(layoutChoice_);
    top->addStretch(1);
    layout->addLayout(top);
    note_->setObjectName("videoNote");
    note_->setAlignment(Qt::AlignCenter);
    note_->setWordWrap(true);
    layout->addWidget(note_);
    gridLayout_->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(grid_, 1);
    clear(tr("No session open."));
}

VideoPanel::~VideoPanel()
{
    clear({}); // the decoding threads stop before the cameras they report to go
}

void VideoPanel::clear(const QString& message)
{
    for (auto& c : cameras_) {
        delete c->job; // stops its thread first
        delete c->box;
    }
    cameras_.clear();
    events_.clear();
    note_->setText(message);
    note_->setVisible(true);
    layoutChoice_->setEnabled(false);
}

void VideoPanel::setSession(const std::vector<Source>& sources, TimeNs timelineOrigin,
                            std::vector<Event> events)
{
    clear(sources.empty() ? tr("This session has no videos.") : QString());
    note_->setVisible(sources.empty());
    layoutChoice_->setEnabled(sources.size() > 1);
    origin_ = timelineOrigin;
    events_ = std::move(events);
    for (const Source& s : sources) {
        const int index = static_cast<int>(cameras_.size());
        auto c = std::make_unique<Camera>();
        c->source = s;
        c->box = new QWidget(grid_);
        auto* v = new QVBoxLayout(c->box);
        v->setContentsMargins(0, 0, 0, 0);
        c->view = new VideoView(titleOf(s.view), c->box);
        c->view->setObjectName("videoView_" + s.view);
        c->view->setMessage(tr("Opening %1...").arg(s.path));
        v->addWidget(c->view, 1);

        auto* row = new QHBoxLayout;
        row->addWidget(new QLabel(tr("Starts at"), c->box));
        c->offsetBox = new QDoubleSpinBox(c->box);
        c->offsetBox->setObjectName("videoOffset_" + s.view);
        c->offsetBox->setDecimals(3);
        c->offsetBox->setRange(-3600.0, 3600.0);
        c->offsetBox->setSingleStep(0.001);
        c->offsetBox->setSuffix(tr(" s"));
        c->offsetBox->setKeyboardTracking(false);
        c->offsetBox->setToolTip(tr("When the video's first frame was taken, on the timeline "
                                    "(0:00 is its start): negative when the camera started "
                                    "before it"));
        // Shown on the timeline's time; kept as the offset on the session time base
        // (processing/video-sync.json, docs/video.md), which is the timeline's plus the origin.
        c->offsetBox->setValue(toSeconds(s.offset - origin_));
        connect(c->offsetBox, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                [this, index](double seconds) {
                    edit(index, static_cast<TimeNs>(std::llround(seconds * 1e9)) + origin_);
                });
        row->addWidget(c->offsetBox);
        for (int step : {-1, 1}) {
            auto* nudge = new QToolButton(c->box);
            nudge->setObjectName(
                QString("videoNudge%1_%2").arg(step < 0 ? "Back" : "Ahead", s.view));
            nudge->setText(step < 0 ? tr("-1 frame") : tr("+1 frame"));
            nudge->setToolTip(step < 0 ? tr("Show the video's previous frame at this moment (the "
                                            "video starts one frame later against the data)")
                                       : tr("Show the video's next frame at this moment (the "
                                            "video starts one frame earlier against the data)"));
            connect(nudge, &QToolButton::clicked, this, [this, index, step] {
                const TimeNs interval = frameInterval(index);
                if (interval > 0) {
                    edit(index, offset(index) - step * interval);
                }
            });
            row->addWidget(nudge);
        }
        c->alignButton = new QToolButton(c->box);
        c->alignButton->setObjectName("videoAlign_" + s.view);
        c->alignButton->setText(tr("Align on event"));
        c->alignButton->setToolTip(
            tr("Put the frame now shown at a moment of the data: scrub until the video shows the "
               "event (e.g. the first foot lift), then choose it here"));
        c->alignButton->setPopupMode(QToolButton::InstantPopup);
        auto* menu = new QMenu(c->alignButton);
        for (const Event& e : events_) {
            menu->addAction(e.label, this, [this, index, t = e.sessionTime] {
                if (const auto aligned = offsetAlignedOn(index, t)) {
                    edit(index, *aligned);
                }
            });
        }
        c->alignButton->setMenu(menu);
        c->alignButton->setEnabled(!events_.empty());
        row->addWidget(c->alignButton);
        row->addStretch(1);
        v->addLayout(row);

        c->job = new VideoDecodeJob(this);
        c->job->setPlaying(playing_);
        Camera* cam = c.get();
        // The camera's box is the context: clear() deletes it, and with it any frame still
        // queued from the decoding thread.
        connect(c->job, &VideoDecodeJob::opened, c->box,
                [this, cam](const std::shared_ptr<const OpenedVideo>& video) {
                    cam->video = video;
                    if (!video->warnings.isEmpty()) {
                        cam->view->setToolTip(video->warnings.join("\n"));
                    }
                    showTime(cursor_);
                });
        connect(c->job, &VideoDecodeJob::failed, c->box,
                [cam](const QString& message, bool opening) {
                    // A file that cannot be opened stays dark; a frame that cannot be decoded
                    // (the end of a cut file) says so, and other frames still show.
                    cam->broken = cam->broken || opening;
                    cam->requested.reset();
                    cam->ahead.reset();
                    cam->shown.reset();
                    cam->view->setMessage(message);
                });
        connect(
            c->job, &VideoDecodeJob::frameReady, c->box,
            [this, cam, index](qint64 frame, const QImage& image, const QImage& fitted, double ms) {
                const auto f = static_cast<std::size_t>(frame);
                if (cam->requested == f) {
                    cam->requested.reset();
                }
                cam->stats.decodeMs.push_back(ms);
                if (!cam->wanted || cam->broken) {
                    return; // the cursor left the video while this was decoded
                }
                if (f == *cam->wanted + 1) {
                    // Decoded ahead: painted by the tick that asks for it, together with
                    // the avatar and plots (one window update, not one per camera).
                    cam->ahead = DecodedFrame{f, image, fitted};
                    return;
                }
                if (f != *cam->wanted) {
                    // The cursor moved on while this one was decoded: not painted (the picture
                    // would jump back); the frame it wants is asked for.
                    if (!cam->requested) {
                        request(*cam);
                    }
                    return;
                }
                paint(*cam, index, {f, image, fitted});
                prefetch(*cam);
            });
        c->job->open(s.path);
        cameras_.push_back(std::move(c));
    }
    layoutCameras();
}

void VideoPanel::layoutCameras()
{
    for (int i = 0; i < cameraCount(); ++i) {
        gridLayout_->removeWidget(cameras_[static_cast<std::size_t>(i)]->box);
    }
    for (int i = 0; i < cameraCount(); ++i) {
        gridLayout_->addWidget(cameras_[static_cast<std::size_t>(i)]->box, stacked_ ? i : 0,
                               stacked_ ? 0 : i);
    }
}

void VideoPanel::setStacked(bool stacked)
{
    stacked_ = stacked;
    const int i = layoutChoice_->findData(stacked);
    if (i >= 0 && layoutChoice_->currentIndex() != i) {
        layoutChoice_->setCurrentIndex(i);
    }
    layoutCameras();
}

void VideoPanel::setPlaying(bool playing)
{
    playing_ = playing;
    for (auto& c : cameras_) {
        c->job->setPlaying(playing);
    }
}

void VideoPanel::showTime(TimeNs timelineTime)
{
    cursor_ = timelineTime;
    for (auto& c : cameras_) {
        if (!c->video || c->broken) {
            continue;
        }
        const TimeNs t = VideoClock{c->source.offset}.videoTime(timelineTime + origin_);
        const std::vector<TimeNs>& times = c->video->frameTimes;
        if (t < 0 || t >= c->video->endTime) {
            c->wanted.reset();
            c->shown.reset();
            c->ahead.reset();
            c->view->setMessage(t < 0 ? tr("The %1 video starts %2 s later.")
                                            .arg(c->source.view)
                                            .arg(toSeconds(-t), 0, 'f', 3)
                                      : tr("The %1 video ended %2 s earlier.")
                                            .arg(c->source.view)
                                            .arg(toSeconds(t - c->video->endTime), 0, 'f', 3));
            continue;
        }
        const auto at = std::upper_bound(times.begin(), times.end(), t);
        c->wanted = static_cast<std::size_t>(at - times.begin()) - 1;
        if (c->wanted == c->shown || c->wanted == c->requested) {
            continue;
        }
        if (c->ahead && c->ahead->index == *c->wanted) {
            const DecodedFrame ready = std::move(*c->ahead);
            paint(*c, static_cast<int>(&c - cameras_.data()), ready);
            prefetch(*c);
        } else {
            request(*c);
        }
    }
}

void VideoPanel::paint(Camera& c, int camera, const DecodedFrame& d)
{
    ++c.stats.painted;
    c.shown = d.index;
    c.ahead.reset();
    QString caption = tr("frame %1, video %2")
                          .arg(d.index)
                          .arg(QString::fromStdString(formatTime(c.video->frameTimes[d.index])));
    if (!c.video->warnings.isEmpty()) {
        caption += tr("  (%1)").arg(c.video->warnings.front());
    }
    c.view->setImage(d.image, caption, d.fitted);
    emit frameShown(camera, static_cast<qint64>(d.index));
}

void VideoPanel::prefetch(Camera& c)
{
    if (c.shown && !c.requested && *c.shown + 1 < c.video->frameTimes.size()) {
        c.requested = *c.shown + 1;
        c.job->request(*c.requested, c.view->pictureSize());
    }
}

void VideoPanel::request(Camera& c)
{
    if (c.requested && (!c.shown || *c.requested != *c.shown + 1)) {
        ++c.stats.skipped; // replaced before it was painted
    }
    c.requested = c.wanted;
    c.job->request(*c.wanted, c.view->pictureSize());
}

VideoView* VideoPanel::view(int camera) const
{
    return cameras_.at(static_cast<std::size_t>(camera))->view;
}

TimeNs VideoPanel::offset(int camera) const
{
    return cameras_.at(static_cast<std::size_t>(camera))->source.offset;
}

void VideoPanel::edit(int camera, TimeNs after)
{
    const TimeNs before = offset(camera);
    if (after != before) {
        emit offsetEdited(camera, before, after);
    }
}

void VideoPanel::setOffset(int camera, TimeNs offset)
{
    Camera& c = *cameras_.at(static_cast<std::size_t>(camera));
    c.source.offset = offset;
    const QSignalBlocker quiet(c.offsetBox);
    c.offsetBox->setValue(toSeconds(offset - origin_));
    showTime(cursor_);
}

std::map<std::string, TimeNs> VideoPanel::offsets() const
{
    std::map<std::string, TimeNs> out;
    for (const auto& c : cameras_) {
        out[c->source.file] = c->source.offset;
    }
    return out;
}

TimeNs VideoPanel::frameInterval(int camera) const
{
    const Camera& c = *cameras_.at(static_cast<std::size_t>(camera));
    if (!c.video || c.video->frameTimes.empty()) {
        return 0;
    }
    return c.video->endTime - c.video->frameTimes.back();
}

std::optional<std::size_t> VideoPanel::wantedFrame(int camera) const
{
    return cameras_.at(static_cast<std::size_t>(camera))->wanted;
}

std::optional<std::size_t> VideoPanel::shownFrame(int camera) const
{
    return cameras_.at(static_cast<std::size_t>(camera))->shown;
}

bool VideoPanel::isSettled() const
{
    return std::all_of(cameras_.begin(), cameras_.end(), [](const auto& c) {
        return c->broken || (c->video && c->wanted == c->shown);
    });
}

std::optional<TimeNs> VideoPanel::offsetAlignedOn(int camera, TimeNs sessionEventTime) const
{
    const Camera& c = *cameras_.at(static_cast<std::size_t>(camera));
    if (!c.video || !c.shown) {
        return std::nullopt;
    }
    return VideoClock::alignedOn(sessionEventTime, c.video->frameTimes[*c.shown]).offset;
}

const VideoPanel::Statistics& VideoPanel::statistics(int camera) const
{
    return cameras_.at(static_cast<std::size_t>(camera))->stats;
}

} // namespace inertialab
