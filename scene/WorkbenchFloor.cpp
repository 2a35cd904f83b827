#include "scene/WorkbenchFloor.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cmath>

namespace inertialab {
namespace {

/// Lines of a square floor grid in the z = 0 plane, centred on the origin, metres.
vtkSmartPointer<vtkPolyData> floorGrid(double halfSize, double spacing)
{
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    const auto steps = static_cast<int>(std::lround(2.0 * halfSize / spacing));
    for (int i = 0; i <= steps; ++i) {
        const double v = -halfSize + i * spacing;
        const vtkIdType a = points->InsertNextPoint(v, -halfSize, 0.0);
        const vtkIdType b = points->InsertNextPoint(v, halfSize, 0.0);
        const vtkIdType c = points->InsertNextPoint(-halfSize, v, 0.0);
        const vtkIdType d = points->InsertNextPoint(halfSize, v, 0.0);
        const vtkIdType ab[2] = {a, b};
        const vtkIdType cd[2] = {c, d};
        lines->InsertNextCell(2, ab);
        lines->InsertNextCell(2, cd);
    }
    auto grid = vtkSmartPointer<vtkPolyData>::New();
    grid->SetPoints(points);
    grid->SetLines(lines);
    return grid;
}

vtkSmartPointer<vtkActor> gridActor(double halfSize, double spacing, double gray, double width)
{
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(floorGrid(halfSize, spacing));
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(gray, gray, gray);
    actor->GetProperty()->SetLineWidth(static_cast<float>(width));
    actor->PickableOff();
    return actor;
}

} // namespace

void addWorkbenchFloor(vtkRenderer* renderer)
{
    renderer->SetBackground(0.16, 0.17, 0.19);
    renderer->SetBackground2(0.33, 0.35, 0.39);
    renderer->GradientBackgroundOn();
    renderer->AddActor(gridActor(5.0, 0.25, 0.32, 1.0));
    auto major = gridActor(5.0, 1.0, 0.58, 2.0);
    major->SetPosition(0.0, 0.0, 0.002); // 2 mm above the minor lines, so they never z-fight
    renderer->AddActor(major);
}

} // namespace inertialab
