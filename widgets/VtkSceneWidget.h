#pragma once

#include <QOpenGLWidget>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

namespace inertialab {

/// The workbench's 3D view: VTK rendering inside a Qt6 QOpenGLWidget (Debian's VTK Qt module is
/// built for Qt5, so QVTKOpenGLNativeWidget cannot be used). Shows the lab floor (1 m grid, 0.25 m
/// minor lines) and the world axes (x red, y green, z up blue), metres; mouse rotates/zooms.
class VtkSceneWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit VtkSceneWidget(QWidget* parent = nullptr);
    ~VtkSceneWidget() override;

    vtkRenderer* renderer() const;
    void resetCamera();

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int width, int height) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void buildScene();
    void forwardMouse(QMouseEvent* event, unsigned long vtkEvent);

    vtkNew<vtkGenericOpenGLRenderWindow> window_;
    vtkNew<vtkRenderer> renderer_;
    vtkNew<vtkGenericRenderWindowInteractor> interactor_;
};

} // namespace inertialab
