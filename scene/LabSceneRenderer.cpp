#include "scene/LabSceneRenderer.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkLight.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "scene/LabMannequin.h"
#include "scene/WindowPixels.h"
#include <cstring>

namespace inertialab {
namespace {

constexpr double kTile = 0.5; // floor tiles, m

/// A rectangle from `origin` spanned by `a` and `b` in tiles of kTile, alternating two colours.
vtkSmartPointer<vtkActor> tiled(const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b, const unsigned char light[3],
                                const unsigned char dark[3])
{
    auto plane = vtkSmartPointer<vtkPlaneSource>::New();
    plane->SetOrigin(origin.x(), origin.y(), origin.z());
    const Eigen::Vector3d p1 = origin + a;
    const Eigen::Vector3d p2 = origin + b;
    plane->SetPoint1(p1.x(), p1.y(), p1.z());
    plane->SetPoint2(p2.x(), p2.y(), p2.z());
    const int na = std::max(1, static_cast<int>(std::lround(a.norm() / kTile)));
    const int nb = std::max(1, static_cast<int>(std::lround(b.norm() / kTile)));
    plane->SetResolution(na, nb);
    plane->Update();
    vtkPolyData* poly = plane->GetOutput();
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(static_cast<vtkIdType>(na) * nb);
    for (int j = 0; j < nb; ++j) {
        for (int i = 0; i < na; ++i) {
            const unsigned char* c = ((i + j) % 2 == 0) ? light : dark;
            colours->SetTypedTuple(static_cast<vtkIdType>(j) * na + i, c);
        }
    }
    poly->GetCellData()->SetScalars(colours);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetAmbient(0.35);
    actor->GetProperty()->SetDiffuse(0.65);
    return actor;
}

} // namespace

struct LabSceneRenderer::Impl {
    int width;
    int height;
    LabMannequin mannequin;
    vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
    vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
    vtkSmartPointer<vtkTextActor> caption = vtkSmartPointer<vtkTextActor>::New();
    std::vector<vtkSmartPointer<vtkActor>> room;
    vtkSmartPointer<vtkUnsignedCharArray> pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();

    Impl(const BodyModel& model, int w, int h)
        : width(w)
        , height(h)
        , mannequin(model)
    {
    }
};

LabSceneRenderer::LabSceneRenderer(const BodyModel& model, int width, int height)
    : impl_(std::make_unique<Impl>(model, width, height))
{
    Impl& d = *impl_;
    d.window->SetOffScreenRendering(1);
    d.window->SetSize(width, height);
    d.window->SetMultiSamples(0);
    d.window->AddRenderer(d.renderer);
    d.renderer->SetBackground(0.93, 0.93, 0.90); // the ceiling and beyond the walls
    d.renderer->RemoveAllLights();
    auto ceiling = vtkSmartPointer<vtkLight>::New();
    ceiling->SetLightTypeToSceneLight();
    ceiling->SetPosition(1.0, -1.0, 6.0);
    ceiling->SetFocalPoint(0.0, 0.0, 0.0);
    ceiling->SetIntensity(0.75);
    d.renderer->AddLight(ceiling);
    auto head = vtkSmartPointer<vtkLight>::New();
    head->SetLightTypeToHeadlight();
    head->SetIntensity(0.45);
    d.renderer->AddLight(head);
    d.mannequin.addTo(d.renderer);

    d.caption->GetTextProperty()->SetFontSize(std::max(12, height / 30));
    d.caption->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
    d.caption->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
    d.caption->GetTextProperty()->SetBackgroundOpacity(0.6);
    d.caption->GetTextProperty()->SetFontFamilyToCourier();
    d.caption->SetPosition(height / 60.0, height / 60.0);
    d.renderer->AddActor2D(d.caption);
    setRoom(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

LabSceneRenderer::~LabSceneRenderer() = default;

void LabSceneRenderer::setRoom(const Eigen::Vector3d& hipMin, const Eigen::Vector3d& hipMax)
{
    Impl& d = *impl_;
    for (const auto& a : d.room) {
        d.renderer->RemoveActor(a);
    }
    d.room.clear();
    using V = Eigen::Vector3d;
    const double back = std::floor((hipMin.x() - 2.5) / kTile) * kTile; // wall behind, x
    const double left = std::ceil((hipMax.y() + 2.5) / kTile) * kTile;  // wall on the left, y
    constexpr double kSize = 30.0;                                      // floor, m
    const unsigned char floorLight[3] = {205, 203, 196};
    const unsigned char floorDark[3] = {170, 168, 160};
    const unsigned char wallLight[3] = {196, 208, 222};
    const unsigned char wallDark[3] = {186, 198, 212};
    const unsigned char sideLight[3] = {224, 214, 194};
    const unsigned char sideDark[3] = {214, 204, 184};
    d.room.push_back(
        tiled(V(back, left - kSize, 0.0), V(kSize, 0, 0), V(0, kSize, 0), floorLight, floorDark));
    d.room.push_back(
        tiled(V(back, left - kSize, 0.0), V(0, kSize, 0), V(0, 0, 3.0), wallLight, wallDark));
    d.room.push_back(tiled(V(back, left, 0.0), V(kSize, 0, 0), V(0, 0, 3.0), sideLight, sideDark));
    for (const auto& a : d.room) {
        d.renderer->AddActor(a);
    }
}

void LabSceneRenderer::setCamera(const LabCamera& camera)
{
    vtkCamera* c = impl_->renderer->GetActiveCamera();
    c->SetPosition(camera.position.x(), camera.position.y(), camera.position.z());
    c->SetFocalPoint(camera.focalPoint.x(), camera.focalPoint.y(), camera.focalPoint.z());
    c->SetViewUp(0.0, 0.0, 1.0);
    c->SetViewAngle(camera.viewAngleDeg);
    impl_->renderer->ResetCameraClippingRange();
}

VideoFrame LabSceneRenderer::render(const BodyPose& pose, const std::string& caption)
{
    Impl& d = *impl_;
    d.mannequin.setPose(pose);
    d.caption->SetInput(caption.c_str());
    d.renderer->ResetCameraClippingRange();
    d.window->Render();
    return windowPixels(d.window, d.pixels);
}

} // namespace inertialab
