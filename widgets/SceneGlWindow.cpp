#include "widgets/SceneGlWindow.h"

#include <QImage>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>

namespace inertialab {

SceneGlWindow::SceneGlWindow()
    : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate)
{
    // Keyboard focus stays with the widgets, so the workbench's shortcuts keep working after
    // a click in the 3D view.
    setFlag(Qt::WindowDoesNotAcceptFocus, true);
}

QImage SceneGlWindow::renderToImage()
{
    if (!isValid() || !onPaint) {
        return {};
    }
    makeCurrent();
    QOpenGLFunctions* gl = context()->functions();
    gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    onPaint();
    const QSize size = this->size() * devicePixelRatio();
    QImage image(size, QImage::Format_RGBA8888);
    gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl->glReadPixels(0, 0, size.width(), size.height(), GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
    doneCurrent();
    // OpenGL's rows run bottom-up; the scene is opaque.
    return image.mirrored().convertToFormat(QImage::Format_RGB32);
}

void SceneGlWindow::initializeGL()
{
    if (onInitialize) {
        onInitialize();
    }
}

void SceneGlWindow::paintGL()
{
    if (onPaint) {
        onPaint();
    }
}

void SceneGlWindow::resizeGL(int width, int height)
{
    if (onResize) {
        const qreal ratio = devicePixelRatio();
        onResize(static_cast<int>(width * ratio), static_cast<int>(height * ratio));
    }
}

void SceneGlWindow::forward(QEvent* event)
{
    if (onInput) {
        onInput(event);
    }
}

void SceneGlWindow::mousePressEvent(QMouseEvent* event)
{
    forward(event);
}
void SceneGlWindow::mouseReleaseEvent(QMouseEvent* event)
{
    forward(event);
}
void SceneGlWindow::mouseMoveEvent(QMouseEvent* event)
{
    forward(event);
}
void SceneGlWindow::wheelEvent(QWheelEvent* event)
{
    forward(event);
}

} // namespace inertialab
