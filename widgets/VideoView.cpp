#include "widgets/VideoView.h"

#include <QPainter>

#include <cstdlib>

namespace inertialab {

VideoView::VideoView(QString title, QWidget* parent)
    : QWidget(parent)
    , title_(std::move(title))
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(160, 90);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

namespace {

int stripHeight(const QWidget* w)
{
    return w->fontMetrics().height() + 6;
}

} // namespace

QSize VideoView::pictureSize() const
{
    return QSize(width(), height() - stripHeight(this)) * devicePixelRatioF();
}

void VideoView::setImage(const QImage& image, const QString& caption, const QImage& fitted)
{
    image_ = image;
    fitted_ = fitted;
    caption_ = caption;
    message_.clear();
    update();
}

void VideoView::setMessage(const QString& message)
{
    image_ = {};
    fitted_ = {};
    caption_.clear();
    message_ = message;
    update();
}

void VideoView::paintEvent(QPaintEvent* /*event*/)
{
    QPainter p(this);
    p.fillRect(rect(), Qt::black);
    const int strip = stripHeight(this);
    const QRect area = rect().adjusted(0, strip, 0, 0);
    if (!image_.isNull()) {
        const QSize size = image_.size().scaled(area.size(), Qt::KeepAspectRatio);
        const QRect target(area.center() - QPoint(size.width() / 2, size.height() / 2), size);
        const qreal dpr = devicePixelRatioF();
        const QSize device = size * dpr;
        if (!fitted_.isNull() && std::abs(fitted_.width() - device.width()) <= 1 &&
            std::abs(fitted_.height() - device.height()) <= 1) {
            p.drawImage(target, fitted_); // already scaled on the decoding thread
        } else {
            // Resized since it was decoded: scale here until the next frame arrives.
            p.setRenderHint(QPainter::SmoothPixmapTransform, true);
            p.drawImage(target, image_);
        }
    } else if (!message_.isEmpty()) {
        p.setPen(QColor(220, 220, 220));
        p.drawText(area.adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, message_);
    }
    p.fillRect(QRect(0, 0, width(), strip), QColor(40, 40, 44));
    p.setPen(Qt::white);
    p.drawText(QRect(8, 0, width() - 16, strip), Qt::AlignVCenter | Qt::AlignLeft, title_);
    p.setPen(QColor(200, 200, 200));
    p.drawText(QRect(8, 0, width() - 16, strip), Qt::AlignVCenter | Qt::AlignRight, caption_);
}

} // namespace inertialab
