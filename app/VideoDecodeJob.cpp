#include "app/VideoDecodeJob.h"

#include "core/Error.h"

#include <QElapsedTimer>

namespace inertialab {

class VideoDecodeJob::Worker : public QObject {
public:
    explicit Worker(VideoDecodeJob* job)
        : job_(job)
    {
    }

    void open(const QString& file)
    {
        reader_.reset();
        try {
            reader_ = std::make_unique<VideoReader>(file.toStdString());
            auto video = std::make_shared<OpenedVideo>();
            video->info = reader_->info();
            video->frameTimes = reader_->frameTimes();
            video->endTime = reader_->endTime();
            for (const std::string& w : reader_->warnings()) {
                video->warnings << QString::fromStdString(w);
            }
            emit job_->opened(video);
        } catch (const Error& e) {
            emit job_->failed(QString::fromStdString(e.what()));
        }
    }

    void decodePending()
    {
        job_->scheduled_ = false;
        const qint64 index = job_->pending_.exchange(-1);
        if (index < 0 || !reader_) {
            return;
        }
        QElapsedTimer clock;
        clock.start();
        try {
            auto frame = reader_->frame(static_cast<std::size_t>(index));
            // The QImage shares the decoded buffer; the last QImage copy frees the holder.
            auto* holder = new std::shared_ptr<const VideoFrame>(frame);
            const QImage image(
                frame->rgb.data(), frame->width, frame->height, frame->width * 3,
                QImage::Format_RGB888,
                [](void* h) { delete static_cast<std::shared_ptr<const VideoFrame>*>(h); },
                holder);
            emit job_->frameReady(index, image, static_cast<double>(clock.nsecsElapsed()) / 1e6);
        } catch (const Error& e) {
            emit job_->failed(QString::fromStdString(e.what()));
        }
    }

private:
    VideoDecodeJob* job_;
    std::unique_ptr<VideoReader> reader_;
};

VideoDecodeJob::VideoDecodeJob(QObject* parent)
    : QObject(parent)
    , worker_(new Worker(this))
{
    static const int registered = qRegisterMetaType<std::shared_ptr<const OpenedVideo>>();
    (void)registered;
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    thread_.start();
}

VideoDecodeJob::~VideoDecodeJob()
{
    thread_.quit();
    thread_.wait();
}

void VideoDecodeJob::open(const QString& file)
{
    pending_ = -1;
    QMetaObject::invokeMethod(worker_, [w = worker_, file] { w->open(file); }, Qt::QueuedConnection);
}

void VideoDecodeJob::request(std::size_t index)
{
    pending_ = static_cast<qint64>(index);
    if (!scheduled_.exchange(true)) {
        QMetaObject::invokeMethod(worker_, [w = worker_] { w->decodePending(); },
                                  Qt::QueuedConnection);
    }
}

} // namespace inertialab
