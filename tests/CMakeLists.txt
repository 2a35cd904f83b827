# QtTest suites mirroring the folders they test; GUI suites need an X server (run-tests wraps
# the whole CTest run in xvfb-run).
add_library(inertialab_test_support STATIC
  support/SyntheticRecording.cpp
  support/TestSessionWriter.cpp
  support/CountedVideo.cpp
  support/DotCsvWriter.cpp
  support/JointAngleDifference.cpp
  support/MvnxText.cpp
)
target_link_libraries(inertialab_test_support PUBLIC inertialab_core)

function(inertialab_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE inertialab_test_support Qt6::Test ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}"
    ENVIRONMENT "INERTIALAB_CLI=$<TARGET_FILE:inertialab-cli>;QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
endfunction()

# Qt refuses a runtime directory others may read (and says so in every GUI test's output).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
file(CHMOD ${CMAKE_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

add_test(NAME core_includes_no_qt_or_vtk
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/check_core_includes.cmake)

add_subdirectory(fuzz)

inertialab_add_test(tst_time core/tst_time.cpp LABELS core)
inertialab_add_test(tst_shimmer_csv_reader core/io/tst_shimmer_csv_reader.cpp LABELS core)
inertialab_add_test(tst_consensys_reader core/io/tst_consensys_reader.cpp LABELS core)
inertialab_add_test(tst_generic_csv_reader core/io/tst_generic_csv_reader.cpp LABELS core)
inertialab_add_test(tst_apdm_reader core/io/tst_apdm_reader.cpp LABELS core)
inertialab_add_test(tst_xsens_dot_reader core/io/tst_xsens_dot_reader.cpp LABELS core)
inertialab_add_test(tst_mvnx_reader core/io/tst_mvnx_reader.cpp LABELS core)
target_compile_definitions(tst_apdm_reader PRIVATE INERTIALAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(tst_apdm_reader PRIVATE PkgConfig::HDF5) # writes damaged files by hand
inertialab_add_test(tst_counter_clock core/io/tst_counter_clock.cpp LABELS core)
inertialab_add_test(tst_atomic_file core/io/tst_atomic_file.cpp LABELS core)
inertialab_add_test(tst_isolated_call core/io/tst_isolated_call.cpp LABELS core)
inertialab_add_test(tst_session core/session/tst_session.cpp LABELS core)
inertialab_add_test(tst_session_creator core/session/tst_session_creator.cpp LABELS core)
inertialab_add_test(tst_imported_sessions core/session/tst_imported_sessions.cpp LABELS core)
inertialab_add_test(tst_recording_scan core/session/tst_recording_scan.cpp LABELS core)
inertialab_add_test(tst_calibration core/calibration/tst_calibration.cpp LABELS core)
inertialab_add_test(tst_drift core/analysis/tst_drift.cpp LABELS core)
inertialab_add_test(tst_inspection core/analysis/tst_inspection.cpp LABELS core)
inertialab_add_test(tst_video core/video/tst_video.cpp LABELS core)
inertialab_add_test(tst_annotations core/annotate/tst_annotations.cpp LABELS core)
inertialab_add_test(tst_cli app/tst_cli.cpp LABELS cli)
add_dependencies(tst_cli inertialab-cli demo_session)
target_compile_definitions(tst_cli PRIVATE INERTIALAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
set_property(TEST tst_cli APPEND PROPERTY ENVIRONMENT "INERTIALAB_DEMO=${INERTIALAB_DEMO_DIR}")
inertialab_add_test(tst_export app/tst_export.cpp LABELS cli)
add_dependencies(tst_export inertialab-cli)

# Faults (issue 22): killed saves, a read-only session, a full disk, files changed while open.
add_executable(fault_saver app/fault_saver.cpp)
target_link_libraries(fault_saver PRIVATE inertialab_core)
inertialab_add_test(tst_faults app/tst_faults.cpp LABELS cli)
add_dependencies(tst_faults inertialab-cli fault_saver)
set_property(TEST tst_faults APPEND PROPERTY ENVIRONMENT
  "INERTIALAB_FAULT_SAVER=$<TARGET_FILE:fault_saver>")

if(INERTIALAB_BUILD_GUI)
  # render-video needs the X server xvfb-run provides.
  inertialab_add_test(tst_lab_video app/tst_lab_video.cpp LABELS cli)
  add_dependencies(tst_lab_video inertialab-cli)
  inertialab_add_test(tst_clip_export app/tst_clip_export.cpp LABELS cli)
  set_property(TEST tst_clip_export APPEND PROPERTY ENVIRONMENT
    "INERTIALAB_DEMO=${INERTIALAB_DEMO_DIR}")
  add_dependencies(tst_clip_export inertialab-cli demo_session)
  inertialab_add_test(tst_main_window app/tst_main_window.cpp LIBS inertialab_app LABELS gui)
  # Mesa's llvmpipe driver is unloaded at exit, so LeakSanitizer sees its allocations under an
  # "<unknown module>" that no suppression can name: leak checking is off for GUI processes only
  # (address and UB checks stay on). Core and CLI tests keep full leak checking.
  set_property(TEST tst_main_window APPEND PROPERTY ENVIRONMENT
    "INERTIALAB_GUI=$<TARGET_FILE:inertialab>"
    "INERTIALAB_DEMO=${INERTIALAB_DEMO_DIR}"
    "INERTIALAB_BASELINES=${CMAKE_CURRENT_SOURCE_DIR}/data/baselines"
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  add_dependencies(tst_main_window inertialab demo_session)
  inertialab_add_test(tst_new_session_dialog app/tst_new_session_dialog.cpp
                      LIBS inertialab_app LABELS gui)
  set_property(TEST tst_new_session_dialog APPEND PROPERTY ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  inertialab_add_test(tst_workbench_document app/tst_workbench_document.cpp
                      LIBS inertialab_app LABELS gui)
  inertialab_add_test(tst_annotation_workbench app/tst_annotation_workbench.cpp
                      LIBS inertialab_app LABELS gui)
  set_property(TEST tst_annotation_workbench APPEND PROPERTY ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  add_dependencies(tst_annotation_workbench inertialab-cli)
  # Both suites type keys into an active window, and all tests share xvfb-run's one X server:
  # a window the other suite activates takes the keyboard focus, and a shortcut sent in that
  # moment goes nowhere. One at a time, then.
  set_tests_properties(tst_main_window tst_annotation_workbench tst_new_session_dialog PROPERTIES
    RESOURCE_LOCK keyboard_focus)
endif()

if(INERTIALAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_readers benchmarks/bench_readers.cpp)
  target_link_libraries(bench_readers PRIVATE inertialab_test_support benchmark::benchmark)
  add_executable(bench_simulator benchmarks/bench_simulator.cpp)
  target_link_libraries(bench_simulator PRIVATE inertialab_core benchmark::benchmark)
  add_executable(bench_orientation benchmarks/bench_orientation.cpp)
  target_link_libraries(bench_orientation PRIVATE inertialab_core benchmark::benchmark)
  add_executable(bench_pose benchmarks/bench_pose.cpp)
  target_link_libraries(bench_pose PRIVATE inertialab_core benchmark::benchmark)
  add_executable(bench_video benchmarks/bench_video.cpp)
  target_link_libraries(bench_video PRIVATE inertialab_test_support benchmark::benchmark)
  add_executable(bench_clip benchmarks/bench_clip.cpp)
  target_link_libraries(bench_clip PRIVATE inertialab_test_support inertialab_scene
                        benchmark::benchmark)
  add_executable(bench_sync benchmarks/bench_sync.cpp)
  target_link_libraries(bench_sync PRIVATE inertialab_core benchmark::benchmark)
  add_executable(bench_export benchmarks/bench_export.cpp)
  target_link_libraries(bench_export PRIVATE inertialab_core benchmark::benchmark)
endif()

# The include check itself must be able to fail: run it on a fixture that includes <QString>.
add_test(NAME core_include_check_catches_qt
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/core/fixtures/leaky_core
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/check_core_includes.cmake)
set_tests_properties(core_include_check_catches_qt PROPERTIES WILL_FAIL TRUE)

inertialab_add_test(tst_virtual_nodes core/simulate/tst_virtual_nodes.cpp LABELS core)
inertialab_add_test(tst_error_model core/simulate/tst_error_model.cpp LABELS core)
inertialab_add_test(tst_session_simulator core/simulate/tst_session_simulator.cpp LABELS core)
inertialab_add_test(tst_bvh core/io/tst_bvh.cpp LABELS core)
set_property(TEST tst_bvh APPEND PROPERTY ENVIRONMENT "INERTIALAB_CMU_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu")
set_property(TEST tst_session_simulator APPEND PROPERTY ENVIRONMENT "INERTIALAB_CMU_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu")
inertialab_add_test(tst_synchronizer core/sync/tst_synchronizer.cpp LABELS core)
inertialab_add_test(tst_session_sync core/sync/tst_session_sync.cpp LABELS core)
inertialab_add_test(tst_orientation core/orientation/tst_orientation.cpp LABELS core)
target_compile_definitions(tst_orientation PRIVATE
  INERTIALAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# It writes malformed BROAD trials itself.
target_link_libraries(tst_orientation PRIVATE PkgConfig::HDF5)
inertialab_add_test(tst_body core/body/tst_body.cpp LABELS core)
inertialab_add_test(tst_session_pose core/body/tst_session_pose.cpp LABELS core)
inertialab_add_test(tst_node_sets core/body/tst_node_sets.cpp LABELS core)
inertialab_add_test(tst_session_orientation core/analysis/tst_session_orientation.cpp LABELS core)
inertialab_add_test(tst_rest_phases core/analysis/tst_rest_phases.cpp LABELS core)
inertialab_add_test(tst_near_falls core/analysis/tst_near_falls.cpp LABELS core)
inertialab_add_test(tst_repetitions core/analysis/tst_repetitions.cpp LABELS core)
inertialab_add_test(tst_processed_session core/pipeline/tst_processed_session.cpp LABELS core)
inertialab_add_test(tst_result_cache core/pipeline/tst_result_cache.cpp LABELS core)
inertialab_add_test(tst_processing_settings core/pipeline/tst_processing_settings.cpp LABELS core)
# The timeline's pixel <-> time mapping is header-only and Qt-free: no GUI needed.
inertialab_add_test(tst_time_axis widgets/tst_time_axis.cpp LABELS core)
set_property(TEST tst_session_orientation APPEND PROPERTY ENVIRONMENT "INERTIALAB_CMU_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu")
set_property(TEST tst_session_sync tst_session_pose APPEND PROPERTY ENVIRONMENT
  "INERTIALAB_CMU_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu")
# Thirty simulated sessions, or ten minutes of walking, in one function: room for a slow
# machine under the address sanitizer.
set_property(TEST tst_session_orientation tst_session_pose APPEND PROPERTY ENVIRONMENT
  "QTEST_FUNCTION_TIMEOUT=1200000")
# 200 simulated sessions per ADL row: allow each row more than QtTest's default 5 minutes.
set_property(TEST tst_session_sync APPEND PROPERTY ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=1200000")
