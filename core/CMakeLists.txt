# inertialab_core: the science. C++20, Eigen, nlohmann-json, HDF5, FFmpeg, pugixml and the standard library;
# tests/core/check_core_includes.cmake fails the suite if anything here includes Qt or VTK.
add_library(inertialab_core STATIC
  Error.cpp
  annotate/AnnotationCsv.cpp
  annotate/AnnotationExport.cpp
  annotate/AnnotationFile.cpp
  annotate/AnnotationImport.cpp
  annotate/AnnotationProposals.cpp
  annotate/AnnotationSet.cpp
  annotate/AnnotationVocabulary.cpp
  annotate/ElanFile.cpp
  Time.cpp
  body/BodyModel.cpp
  body/Segment.cpp
  body/BodyTracker.cpp
  body/JointHeadingCorrection.cpp
  body/JointAngles.cpp
  body/MountingCalibration.cpp
  body/MountingCorrection.cpp
  body/MountingSettings.cpp
  body/NodePlacement.cpp
  body/FloorLevels.cpp
  body/RootPlacement.cpp
  body/SegmentAngles.cpp
  body/SessionPose.cpp
  body/StanceSequence.cpp
  body/StandingWindowFinder.cpp
  export/CsvExport.cpp
  export/ExportFrames.cpp
  export/OpenSimExport.cpp
  io/AtomicFile.cpp
  io/NewFolder.cpp
  io/ApdmReader.cpp
  io/ApdmWriter.cpp
  io/BroadTrial.cpp
  io/Hdf5Table.cpp
  io/IsolatedRead.cpp
  io/BvhFile.cpp
  io/BodyLocation.cpp
  io/BodyLocationLabel.cpp
  io/ConsensysReader.cpp
  io/CounterClock.cpp
  io/JsonText.cpp
  io/CsvLayout.cpp
  io/GenericCsvReader.cpp
  io/IsolatedCall.cpp
  io/ReaderRegistry.cpp
  io/XsensDotReader.cpp
  io/MvnxReader.cpp
  io/SegmentLengths.cpp
  io/ShimmerCsvReader.cpp
  io/ConsensysWriter.cpp
  io/ShimmerCsvWriter.cpp
  io/TextFile.cpp
  io/VersionedJsonFile.cpp
  session/OutputCheck.cpp
  session/AdlProtocol.cpp
  session/Session.cpp
  session/SessionManifest.cpp
  session/SessionCreator.cpp
  session/RecordingScan.cpp
  calibration/CalibrationEstimator.cpp
  calibration/NodeCalibration.cpp
  calibration/StaticWindowFinder.cpp
  calibration/StreamCalibrator.cpp
  analysis/BroadEvaluation.cpp
  analysis/SessionOrientationEvaluation.cpp
  analysis/PoseEvaluation.cpp
  analysis/NearFallDetector.cpp
  analysis/RepetitionSegmenter.cpp
  analysis/RestPhases.cpp
  analysis/SessionNearFalls.cpp
  analysis/TruthAlignedSession.cpp
  analysis/DriftAnalysis.cpp
  analysis/OrientationError.cpp
  analysis/RecordingInspection.cpp
  orientation/EstimatorRegistry.cpp
  orientation/ExactIntegrator.cpp
  orientation/GravityFilter.cpp
  orientation/InitialAttitude.cpp
  orientation/OptimalOrderEstimator.cpp
  orientation/OrientationEstimator.cpp
  orientation/RecordingSmoother.cpp
  orientation/SessionOrientation.cpp
  orientation/RotationOrder.cpp
  orientation/SingleOrderEstimator.cpp
  pipeline/CacheFile.cpp
  pipeline/Digest.cpp
  pipeline/ProcessedSession.cpp
  pipeline/ProcessingSettings.cpp
  pipeline/ProcessingVersion.cpp
  pipeline/ResultCache.cpp
  simulate/AdlLibrary.cpp
  simulate/BalanceLoss.cpp
  simulate/BvhMotion.cpp
  simulate/GroundTruth.cpp
  simulate/LabCameraRig.cpp
  simulate/NodeClock.cpp
  simulate/NodeErrorModel.cpp
  simulate/NodeMount.cpp
  simulate/NodeOrientationMotion.cpp
  simulate/Posture.cpp
  simulate/PosturalSway.cpp
  simulate/ProceduralMotion.cpp
  simulate/SessionSimulator.cpp
  simulate/VirtualNodeSampler.cpp
  sync/MotionOnsetDetector.cpp
  sync/SessionSynchronizer.cpp
  sync/RateConverter.cpp
  sync/SlotGrid.cpp
  sync/SyncReport.cpp
  sync/ZeroErrorCompensation.cpp
  video/ClipLayout.cpp
  video/ClipMargins.cpp
  video/FFmpegText.cpp
  video/FrameCounterStamp.cpp
  video/VideoFrameCache.cpp
  video/VideoMotionOnset.cpp
  video/VideoReader.cpp
  video/VideoScaler.cpp
  video/VideoSyncSettings.cpp
  video/VideoWriter.cpp
  video/YuvConverter.cpp
  video/YuvFrame.cpp
)
# Headers are included as "core/...", so the include root is the source root.
target_include_directories(inertialab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(inertialab_core PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(inertialab_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                             Threads::Threads)
# BROAD trials are HDF5; Debian's serial flavour (not the MPI one VTK pulls in).
target_link_libraries(inertialab_core PRIVATE PkgConfig::HDF5 PkgConfig::FFMPEG pugixml::pugixml)
# The release, in every cached result's key.
set_source_files_properties(pipeline/ProcessingVersion.cpp PROPERTIES
  COMPILE_DEFINITIONS INERTIALAB_VERSION="${PROJECT_VERSION}")
set_target_properties(inertialab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
inertialab_precompile(inertialab_core <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>
  <algorithm> <filesystem> <functional> <map> <memory> <optional> <string> <vector>)
