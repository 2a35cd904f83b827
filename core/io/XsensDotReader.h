#pragma once

#include "core/io/RecordingReader.h"

namespace inertialab {

/// A Movella (Xsens) DOT sensor's CSV export, one file a sensor: "Key: value" lines (the
/// DeviceTag among them), then a row of names with PacketCounter and SampleTimeFine, and one row
/// a sample. Read: SampleTimeFine (a 32-bit microsecond counter, unwrapped every 2^32 us =
/// 71.6 min), Acc_X..Z (calibrated specific force, m/s^2) and Gyr_X..Z (deg/s), in the sensor
/// frame, as Movella documents them. A file with only FreeAcc (gravity removed, earth frame) or
/// orientations is refused with a sentence saying which export to make. The label is the
/// DeviceTag, else the file's name, for location proposals. Sensors synced by the DOT app share
/// SampleTimeFine, so it is the set's shared clock (NodeRecording::clockStartNs, wrapping).
/// docs/session-format.md.
class XsensDotReader : public RecordingReader {
public:
    std::string name() const override { return "Movella DOT CSV"; }
    std::vector<std::string> extensions() const override { return {"csv"}; }
    /// 90 when a line of the head names PacketCounter and SampleTimeFine, else 0.
    int score(const std::filesystem::path& file, std::string_view head) const override;
    NodeRecording read(const std::filesystem::path& file) const override;

    /// Parses text already in memory; `file` names it in errors.
    static NodeRecording parse(std::string_view text, const std::filesystem::path& file);
};

} // namespace inertialab
