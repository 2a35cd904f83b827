#pragma once

class vtkRenderer;

namespace inertialab {

/// The workbench's 3D backdrop, shared by its view and the exported clips: a dark gradient
/// and the lab floor (a 10 m grid, 1 m lines over 0.25 m minor lines, z = 0).
void addWorkbenchFloor(vtkRenderer* renderer);

} // namespace inertialab
