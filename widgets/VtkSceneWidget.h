#pragma once

#include "core/body/BodyModel.h"
#include "core/body/BodyPose.h"

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "scene/BodyAvatar.h"
#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

namespace inertialab {

/// The workbench's 3D view: VTK rendering in a native OpenGL window (SceneGlWindow) that this
/// widget contains (Debian's VTK Qt module is built for Qt5, so QVTKOpenGLNativeWidget cannot be
/// used). Shows the lab floor (1 m grid, 0.25 m
/// minor lines) and the world axes (x red, y green, z up blue), metres; mouse rotates/zooms.
/// Holds the session's avatar and, for comparisons, a ghost avatar.
class SceneGlWindow;

class VtkSceneWidget : public QWidget {
    Q_OBJECT
public:
    enum class CameraPreset { Front, Side, Top, Perspective };

    explicit VtkSceneWidget(QWidget* parent = nullptr);
    ~VtkSceneWidget() override;

    vtkRenderer* renderer() const;
    /// The three-quarter view framing the whole avatar where it is now (a standing subject at
    /// the origin before there is one).
    void resetCamera();
    /// Looks at the avatar from the front (along -x), the right side (+y), above, or the
    /// default three-quarter view, at the avatar's current place.
    void setCameraPreset(CameraPreset preset);
    /// Follow: the camera keeps its direction and distance and stays centred on the hip
    /// (centred at once when turned on).
    void setFollow(bool follow);
    bool follows() const { return follow_; }

    /// A new avatar for a subject (replacing any), tracked segments and node boxes as given.
    void showBody(const BodyModel& model, const std::array<bool, kSegmentCount>& tracked,
                  const std::vector<BodyAvatar::NodeBox>& nodes);
    void clearBody();
    void setPose(const BodyPose& pose);
    /// The comparison avatar (a second estimator or the truth); null pose hides it.
    void setGhostPose(const BodyPose* pose);
    BodyAvatar* avatar() const { return avatar_.get(); }
    BodyAvatar* ghost() const { return ghost_.get(); }

    /// The scene as drawn now, in device pixels (for screenshots and tests: a native window
    /// is not part of QWidget::grab()); empty before the view was first shown.
    QImage grabFramebuffer();
    /// The native window the scene is drawn in (input arrives there).
    SceneGlWindow* glWindow() const { return gl_; }

    /// Renders so far, and how long the last took (the playback benchmark reports them).
    std::size_t renderCount() const { return renders_; }
    double lastRenderMs() const { return renderMs_; }

private:
    void initializeScene();
    void paintScene();
    void resizeScene(int width, int height);
    /// Mouse buttons, moves and the wheel from the GL window, to VTK's trackball camera.
    void handleInput(QEvent* event);
    void buildScene();
    /// Draws at the next frame (the GL window's update()).
    void redraw();
    /// update(), spaced so that rendering takes at most half of the GUI thread.
    void requestRender();
    void forwardMouse(const QMouseEvent* event, unsigned long vtkEvent);

    Eigen::Vector3d lookAt() const;
    /// Puts the focal point at lookAt(), the camera keeping its direction and distance.
    void centre();

    SceneGlWindow* gl_; ///< owned by its window container, a child of this widget
    vtkNew<vtkGenericOpenGLRenderWindow> window_;
    vtkNew<vtkRenderer> renderer_;
    vtkNew<vtkGenericRenderWindowInteractor> interactor_;
    std::unique_ptr<BodyAvatar> avatar_;
    std::unique_ptr<BodyAvatar> ghost_;
    bool follow_ = false;
    double renderMs_ = 0.0; ///< the last render's time
    std::size_t renders_ = 0;
    QElapsedTimer sinceRender_; ///< since the last render
    QTimer throttle_;           ///< a render held back by requestRender()
};

} // namespace inertialab
