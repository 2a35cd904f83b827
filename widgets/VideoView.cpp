#include "widgets/VideoView.h"

#include <QPainter>

namespace inertialab {

VideoView::VideoView(const QString& title, QWidget* parent)
    : QWidget(parent)
    , title_(title)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(160, 90);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void VideoView::setImage(const QImage& image, const QString& caption)
{
    image_ = image;
    caption_ = caption;
    message_.clear();
    update();
}

void VideoView::setMessage(const QString& message)
{
    image_ = {};
    caption_.clear();
    message_ = message;
    update();
}

void VideoView::paintEvent(QPaintEvent* /*event*/)
{
    QPainter p(this);
    p.fillRect(rect(), Qt::black);
    const int strip = fontMetrics().height() + 6;
    const QRect area = rect().adjusted(0, strip, 0, 0);
    if (!image_.isNull()) {
        QSize fitted = image_.size().scaled(area.size(), Qt::KeepAspectRatio);
        const QRect target(area.center() - QPoint(fitted.width() / 2, fitted.height() / 2),
                           fitted);
        // Bilinear when shrinking a 720p frame costs about 2 ms here; nearest looks jagged.
        p.setRenderHint(QPainter::SmoothPixmapTransform, true);
        p.drawImage(target, image_);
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
