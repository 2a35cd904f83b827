# inertialab_scene: the 3D scene in VTK without Qt (the avatar, the lab's cameras, clip
# rendering and export), so inertialab-cli can render videos and clips; the workbench's 3D view
# shows the same avatar.
add_library(inertialab_scene STATIC
  ActorPose.cpp
  BodyAvatar.cpp
  ClipExporter.cpp
  ClipRenderer.cpp
  Rgb.cpp
  WindowPixels.cpp
  WorkbenchFloor.cpp
  LabMannequin.cpp
  LabSceneRenderer.cpp
)
target_link_libraries(inertialab_scene
  PUBLIC inertialab_core
         VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersCore
         VTK::FiltersGeneral VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2
         VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS inertialab_scene MODULES VTK::RenderingOpenGL2
  VTK::RenderingFreeType)
inertialab_precompile(inertialab_scene <vtkActor.h> <vtkPolyData.h> <vtkPolyDataMapper.h>
  <vtkProperty.h> <vtkRenderWindow.h> <vtkRenderer.h> <vtkSmartPointer.h> <Eigen/Geometry>
  <vector>)
