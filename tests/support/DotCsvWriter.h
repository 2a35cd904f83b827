#pragma once

#include "core/io/CalibratedStream.h"

#include <cstdint>
#include <string>

namespace inertialab::test {

/// A Movella DOT export as the DOT app writes it (XsensDotReader's format): "Key: value" lines,
/// the row of names, then PacketCounter, SampleTimeFine (a 32-bit us counter from
/// `firstTimeUs`, wrapping), a quaternion, Acc (m/s^2), Gyr (deg/s) and Status.
std::string dotCsv(const CalibratedStream& stream, const std::string& deviceTag,
                   std::uint64_t firstTimeUs);

} // namespace inertialab::test
