#include "widgets/VtkSceneWidget.h"

#include "widgets/SceneGlWindow.h"

#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "scene/WorkbenchFloor.h"
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertialab {
namespace {

} // namespace

VtkSceneWidget::VtkSceneWidget(QWidget* parent)
    : QWidget(parent)
    , gl_(new SceneGlWindow)
{
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    gl_->setFormat(format);
    gl_->onInitialize = [this] { initializeScene(); };
    gl_->onPaint = [this] { paintScene(); };
    gl_->onResize = [this](int w, int h) { resizeScene(w, h); };
    gl_->onInput = [this](QEvent* event) { handleInput(event); };
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    QWidget* container = QWidget::createWindowContainer(gl_, this);
    container->setFocusPolicy(Qt::NoFocus);
    layout->addWidget(container);
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);

    window_->AddRenderer(renderer_);
    // No multisampling: under software rendering (Mesa llvmpipe, Xvfb) 8 samples cost most of a
    // frame; the shaded capsules read well without.
    window_->SetMultiSamples(0);
    interactor_->SetRenderWindow(window_);
    throttle_.setSingleShot(true);
    connect(&throttle_, &QTimer::timeout, this, [this] { redraw(); });
    // Renders only happen in paintScene; the interactor asks for them through redraw().
    interactor_->EnableRenderOff();
    auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
    interactor_->SetInteractorStyle(style);
    buildScene();
}

VtkSceneWidget::~VtkSceneWidget()
{
    // The GL window outlives this widget's part until its container goes: no more calls here.
    gl_->onInitialize = nullptr;
    gl_->onPaint = nullptr;
    gl_->onResize = nullptr;
    gl_->onInput = nullptr;
    gl_->makeCurrent(); // does nothing if the window never had a context
    avatar_.reset();
    ghost_.reset();
    window_->Finalize();
    gl_->doneCurrent();
    // The container, a child, deletes gl_ after this.
}

void VtkSceneWidget::redraw()
{
    gl_->update();
}

QImage VtkSceneWidget::grabFramebuffer()
{
    return gl_->renderToImage();
}

vtkRenderer* VtkSceneWidget::renderer() const
{
    return renderer_.Get();
}

void VtkSceneWidget::buildScene()
{
    addWorkbenchFloor(renderer_);
    // The ghost avatar is translucent: depth peeling sorts its fragments, but only while it
    // is shown (setGhostPose), since the extra passes cost most of a software-rendered frame.
    renderer_->SetMaximumNumberOfPeels(4);
    auto axes = vtkSmartPointer<vtkAxesActor>::New();
    axes->SetTotalLength(0.5, 0.5, 0.5); // m
    axes->SetShaftTypeToCylinder();
    axes->SetCylinderRadius(0.02);
    axes->AxisLabelsOff();
    renderer_->AddActor(axes);
    resetCamera();
}

void VtkSceneWidget::resetCamera()
{
    // The joints' box, widened by the head, hands and feet beyond them (m); a standing
    // subject at the origin without an avatar.
    constexpr double kBeyondJoints = 0.25;
    Eigen::AlignedBox3d box(Eigen::Vector3d(-0.3, -0.3, 0.0), Eigen::Vector3d(0.3, 0.3, 1.8));
    if (avatar_) {
        box.setEmpty();
        for (Segment s : kAllSegments) {
            box.extend(avatar_->segmentOrigin(s));
        }
        box.min().array() -= kBeyondJoints;
        box.max().array() += kBeyondJoints;
    }
    // Far enough that a sphere around the box fits the 40-degree view, from the front right
    // and a little above; no closer than the three-quarter preset (3.9 m), which a standing
    // subject fits with room (and which keeps a software-rendered frame as cheap as it was).
    constexpr double kViewAngleDeg = 40.0;
    constexpr double kNearestM = 3.9;
    const double radius = std::max(0.9, 0.5 * box.diagonal().norm());
    const double distance =
        std::max(kNearestM, radius / std::sin(0.5 * kViewAngleDeg * std::numbers::pi / 180.0));
    const Eigen::Vector3d f = box.center();
    const Eigen::Vector3d from = f + distance * Eigen::Vector3d(0.72, -0.62, 0.31).normalized();
    vtkCamera* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(f.x(), f.y(), f.z());
    camera->SetPosition(from.x(), from.y(), from.z());
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(kViewAngleDeg);
    if (follow_) {
        centre();
    }
    renderer_->ResetCameraClippingRange();
    redraw();
}

void VtkSceneWidget::centre()
{
    const Eigen::Vector3d f = lookAt();
    vtkCamera* camera = renderer_->GetActiveCamera();
    double p[3];
    double fp[3];
    camera->GetPosition(p);
    camera->GetFocalPoint(fp);
    camera->SetPosition(f.x() + p[0] - fp[0], f.y() + p[1] - fp[1], f.z() + p[2] - fp[2]);
    camera->SetFocalPoint(f.x(), f.y(), f.z());
    renderer_->ResetCameraClippingRange();
}

Eigen::Vector3d VtkSceneWidget::lookAt() const
{
    // The hip centre of the avatar, or a standing subject's at the origin.
    if (avatar_) {
        // A standing person's middle, or higher up on stairs or a stool.
        const Eigen::Vector3d hip = avatar_->segmentOrigin(Segment::Pelvis);
        return {hip.x(), hip.y(), std::max(0.85, hip.z() - 0.05)};
    }
    return {0.0, 0.0, 0.85};
}

void VtkSceneWidget::setCameraPreset(CameraPreset preset)
{
    const Eigen::Vector3d f = lookAt();
    Eigen::Vector3d offset(2.9, -2.5, 0.9); // the three-quarter view
    Eigen::Vector3d up(0, 0, 1);
    switch (preset) {
    case CameraPreset::Front: offset = {3.6, 0.0, 0.2}; break; // the subject faces +x
    case CameraPreset::Side: offset = {0.0, -3.6, 0.2}; break; // from its right
    case CameraPreset::Top:
        offset = {0.0, 0.0, 4.5};
        up = {1, 0, 0};
        break;
    case CameraPreset::Perspective: break;
    }
    vtkCamera* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(f.x(), f.y(), f.z());
    camera->SetPosition(f.x() + offset.x(), f.y() + offset.y(), f.z() + offset.z());
    camera->SetViewUp(up.x(), up.y(), up.z());
    camera->SetViewAngle(40.0);
    renderer_->ResetCameraClippingRange();
    redraw();
}

void VtkSceneWidget::setFollow(bool follow)
{
    follow_ = follow;
    if (follow_) {
        centre();
        redraw();
    }
}

void VtkSceneWidget::showBody(const BodyModel& model,
                              const std::array<bool, kSegmentCount>& tracked,
                              const std::vector<BodyAvatar::NodeBox>& nodes)
{
    clearBody();
    avatar_ = std::make_unique<BodyAvatar>(model);
    avatar_->setTracked(tracked);
    avatar_->setNodes(nodes);
    avatar_->addTo(renderer_);
    ghost_ = std::make_unique<BodyAvatar>(model);
    ghost_->setGhost(Rgb{90, 170, 255}, 0.35);
    ghost_->setVisible(false);
    ghost_->addTo(renderer_);
    redraw();
}

void VtkSceneWidget::clearBody()
{
    avatar_.reset(); // BodyAvatar removes its actors from the renderer
    ghost_.reset();
    renderer_->SetUseDepthPeeling(0);
    redraw();
}

void VtkSceneWidget::setPose(const BodyPose& pose)
{
    if (!avatar_) {
        return;
    }
    avatar_->setPose(pose);
    if (follow_) {
        centre();
    }
    requestRender();
}

void VtkSceneWidget::setGhostPose(const BodyPose* pose)
{
    if (!ghost_) {
        return;
    }
    ghost_->setVisible(pose != nullptr);
    renderer_->SetUseDepthPeeling(pose != nullptr ? 1 : 0);
    if (pose != nullptr) {
        ghost_->setPose(*pose);
    }
    requestRender();
}

void VtkSceneWidget::initializeScene()
{
    window_->SetOwnContext(false);
    window_->SetIsCurrent(true);
    window_->SetFrameBlitModeToBlitToCurrent();
    window_->OpenGLInitContext();
}

void VtkSceneWidget::resizeScene(int width, int height)
{
    window_->SetSize(width, height);
    interactor_->SetSize(width, height);
}

void VtkSceneWidget::paintScene()
{
    QElapsedTimer clock;
    clock.start();
    window_->SetIsCurrent(true);
    window_->GetState()->Reset();
    window_->Render();
    renderMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    sinceRender_.start();
    ++renders_;
}

void VtkSceneWidget::requestRender()
{
    // While playing, a new pose at most every 2x the last render's time, so that the 3D view
    // takes at most half of the GUI thread. A pose that comes too soon is drawn by the next one
    // that is not (within the same window update as the plots and videos of that tick), or by
    // the fallback timer when no other comes. With a GPU (about 1 ms a frame) nothing is held
    // back; with Mesa's software renderer (12-25 ms) this leaves time for the videos.
    const auto spacingMs = static_cast<qint64>(std::ceil(2.0 * renderMs_));
    const qint64 sinceMs = sinceRender_.isValid() ? sinceRender_.elapsed() : spacingMs;
    if (sinceMs >= spacingMs) {
        throttle_.stop();
        redraw();
    } else {
        throttle_.start(static_cast<int>(spacingMs - sinceMs) + 40);
    }
}

void VtkSceneWidget::forwardMouse(const QMouseEvent* event, unsigned long vtkEvent)
{
    if (vtkEvent == vtkCommand::NoEvent) {
        return; // a button VTK has no use for
    }
    const qreal ratio = gl_->devicePixelRatio();
    const QPointF p = event->position();
    interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * ratio),
                                          static_cast<int>(p.y() * ratio),
                                          (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
    interactor_->InvokeEvent(vtkEvent);
    redraw();
}

void VtkSceneWidget::handleInput(QEvent* event)
{
    const auto* mouse = dynamic_cast<const QMouseEvent*>(event);
    const auto button = mouse != nullptr ? mouse->button() : Qt::NoButton;
    switch (event->type()) {
    case QEvent::MouseButtonPress:
        // The GL window takes no focus itself: the window and this widget take it, so that
        // the arrows and Space then move the timeline.
        if (!window()->isActiveWindow()) {
            window()->activateWindow();
        }
        setFocus(Qt::MouseFocusReason);
        forwardMouse(mouse, button == Qt::LeftButton     ? vtkCommand::LeftButtonPressEvent
                            : button == Qt::MiddleButton ? vtkCommand::MiddleButtonPressEvent
                            : button == Qt::RightButton  ? vtkCommand::RightButtonPressEvent
                                                         : vtkCommand::NoEvent);
        break;
    case QEvent::MouseButtonRelease:
        forwardMouse(mouse, button == Qt::LeftButton     ? vtkCommand::LeftButtonReleaseEvent
                            : button == Qt::MiddleButton ? vtkCommand::MiddleButtonReleaseEvent
                            : button == Qt::RightButton  ? vtkCommand::RightButtonReleaseEvent
                                                         : vtkCommand::NoEvent);
        break;
    case QEvent::MouseMove:
        // Only drags turn the camera; a hover must not redraw the scene (the GL window gets
        // every move, and a software-rendered frame costs the videos theirs).
        if (mouse->buttons() != Qt::NoButton) {
            forwardMouse(mouse, vtkCommand::MouseMoveEvent);
        }
        break;
    case QEvent::Wheel: {
        const auto* wheel = static_cast<const QWheelEvent*>(event);
        const qreal ratio = gl_->devicePixelRatio();
        const QPointF p = wheel->position();
        interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * ratio),
                                              static_cast<int>(p.y() * ratio));
        interactor_->InvokeEvent(wheel->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                             : vtkCommand::MouseWheelBackwardEvent);
        redraw();
        break;
    }
    default: break;
    }
}

} // namespace inertialab
