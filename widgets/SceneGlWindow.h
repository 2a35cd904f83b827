#pragma once

#include <QOpenGLWindow>

#include <functional>

namespace inertialab {

/// The native OpenGL window the 3D view draws in, embedded through a window container. A
/// QOpenGLWidget would make Qt composite the whole main window through OpenGL on every update
/// of any widget; under Mesa's software renderer that recompositing took most of both cores
/// while two videos played (2 % of their frames dropped). A window of its own is drawn only
/// when the scene changes. Its owner supplies the drawing and takes the input through hooks.
class SceneGlWindow : public QOpenGLWindow {
    Q_OBJECT
public:
    SceneGlWindow();

    std::function<void()> onInitialize;
    std::function<void()> onPaint;
    std::function<void(int, int)> onResize; ///< device pixels
    /// Mouse and wheel events, in this window's logical coordinates.
    std::function<void(QEvent*)> onInput;

    /// Draws the scene once more into the back buffer and reads it back (what the next swap
    /// would show), in device pixels; empty before the window was first exposed.
    QImage renderToImage();

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int width, int height) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void forward(QEvent* event);
};

} // namespace inertialab
