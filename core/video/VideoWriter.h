#pragma once

#include "core/Time.h"
#include "core/video/VideoFrame.h"
#include "core/video/YuvFrame.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace inertialab {

/// Encodes RGB frames to a video file with libavcodec and libavformat: H.264 (libx264) or MJPEG,
/// in the container the file's extension names (.mp4, .mov, .mkv, .avi). The file appears only
/// when finish() succeeds (written beside it, fsynced, renamed); a writer destroyed before that
/// leaves nothing behind.
class VideoWriter {
public:
    enum class Codec { H264, Mjpeg };

    struct Settings {
        int width = 1280;
        int height = 720;
        int framesPerSecond = 30;
        Codec codec = Codec::H264;
        double keyframeIntervalS = 2.0; ///< a keyframe at least this often
        int quality = 20; ///< H.264: x264's CRF (lower is better); MJPEG: 2..31 qscale
        /// H.264: x264's speed preset ("ultrafast" ... "veryslow").
        std::string preset = "veryfast";
        /// Frames carry their own timestamps (write(frame, t)) on a 1 ms grid, instead of one
        /// frame per 1/framesPerSecond. Not for AVI, which has no timestamps.
        bool variableFrameRate = false;
    };

    /// Throws VideoError naming the file when the container or codec is not available or the
    /// file cannot be created.
    VideoWriter(const std::filesystem::path& file, const Settings& settings);
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    /// Appends the next frame (constant frame rate). The frame must have the settings' size.
    void write(const VideoFrame& frame);
    /// The same from a picture already in YUV 4:2:0 (H.264 only): no conversion.
    void write(const YuvFrame& frame);
    /// Appends a frame shown from `time` (ns from the first frame; variable frame rate only).
    void write(const VideoFrame& frame, TimeNs time);
    /// Flushes the encoder, writes the trailer and moves the file into place.
    void finish();
    std::size_t framesWritten() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace inertialab
