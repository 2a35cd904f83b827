#pragma once

#include <QImage>
#include <QString>
#include <QWidget>

namespace inertialab {

/// One camera's picture, letterboxed on black, with its name and the frame shown in a strip
/// along the top; or, when there is no picture to show, a sentence saying why (no file, a bad
/// file, before the video starts).
class VideoView : public QWidget {
    Q_OBJECT
public:
    explicit VideoView(QString title, QWidget* parent = nullptr);

    /// Shows a decoded frame; `caption` goes beside the title (frame number, video time).
    /// `fitted`, when given, is the same frame already scaled to pictureSize() (painted as it
    /// is, which keeps scaling off the GUI thread).
    void setImage(const QImage& image, const QString& caption, const QImage& fitted = {});
    /// The device pixels a picture is painted into.
    QSize pictureSize() const;
    /// Shows a sentence instead of a picture (the last picture is dropped).
    void setMessage(const QString& message);
    const QImage& image() const { return image_; }
    const QString& message() const { return message_; }
    QString caption() const { return caption_; }
    QSize sizeHint() const override { return {480, 270}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QString title_;
    QString caption_;
    QString message_;
    QImage image_;
    QImage fitted_;
};

} // namespace inertialab
