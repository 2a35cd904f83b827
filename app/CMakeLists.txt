# The command line tool: core only, no Qt.
add_executable(inertialab-cli
  cli/main.cpp
  cli/AnnotationsCommand.cpp
  cli/BenchmarkCommand.cpp
  cli/CalibrateCommand.cpp
  cli/DriftCommand.cpp
  cli/EvaluateCommand.cpp
  cli/ExportCommand.cpp
  cli/InspectCommand.cpp
  cli/NearFallsCommand.cpp
  cli/NewSessionCommand.cpp
  cli/SimulateCommand.cpp
  cli/SyncCommand.cpp
  cli/TextTable.cpp
)
target_link_libraries(inertialab-cli PRIVATE inertialab_core CLI11::CLI11)
if(INERTIALAB_BUILD_GUI)
  # render-video draws with VTK off screen (no Qt).
  target_sources(inertialab-cli PRIVATE cli/RenderVideoCommand.cpp cli/ExportClipCommand.cpp)
  target_link_libraries(inertialab-cli PRIVATE inertialab_scene)
  target_compile_definitions(inertialab-cli PRIVATE INERTIALAB_HAVE_LAB_SCENE)
endif()

if(INERTIALAB_BUILD_GUI)
  # Everything of the GUI but main(), so tests can drive the real window.
  add_library(inertialab_app STATIC
    AnnotationController.cpp
    AnnotationWorkspace.cpp
    BodyPlots.cpp
    ClipExportDialog.cpp
    ComparisonJob.cpp
    CsvLayoutDialog.cpp
    CsvLayoutMemory.cpp
    EstimatorScores.cpp
    ManualDialog.cpp
    MainWindow.cpp
    MountingEditCommand.cpp
    NewSessionDialog.cpp
    NodeTable.cpp
    ScreenshotTaker.cpp
    SessionWarningsDialog.cpp
    ShortcutListDialog.cpp
    OpenBenchmark.cpp
    ScrubBenchmark.cpp
    SyncReportDialog.cpp
    VideoDecodeJob.cpp
    VideoOffsetCommand.cpp
    VideoPanel.cpp
    VideoWorkspace.cpp
    WorkbenchCommandLine.cpp
    PlaybackBenchmark.cpp
    PoseJob.cpp
    PoseWorkspace.cpp
    SessionLoader.cpp
    WorkbenchDocument.cpp
  )
  target_link_libraries(inertialab_app PUBLIC inertialab_widgets Qt6::Concurrent PkgConfig::AVUTIL)
  # Help > User manual shows docs/workbench.md from inside the program.
  qt_add_resources(inertialab_app manual PREFIX "/docs" BASE "${PROJECT_SOURCE_DIR}/docs"
    FILES "${PROJECT_SOURCE_DIR}/docs/workbench.md")
  target_compile_definitions(inertialab_app PUBLIC INERTIALAB_VERSION="${PROJECT_VERSION}")
  inertialab_precompile(inertialab_app <QMainWindow> <QWidget> <QString> <QFutureWatcher>
    <QtConcurrent/QtConcurrentRun> <Eigen/Geometry> <nlohmann/json.hpp> <memory> <vector>)

  add_executable(inertialab main.cpp)
  target_link_libraries(inertialab PRIVATE inertialab_app)
  target_compile_definitions(inertialab PRIVATE INERTIALAB_DEMO_SESSION="${INERTIALAB_DEMO_DIR}")
  # The workbench runs inertialab-cli export-clip for clips.
  add_dependencies(inertialab demo_session inertialab-cli)
endif()
