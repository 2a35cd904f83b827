#pragma once

#include <filesystem>

namespace inertialab::test {

/// The largest difference of the lower-body joint angles (hip flexion and abduction, knee
/// flexion, both sides) of two sessions of the same lower-body motion, frame by frame, deg; a
/// huge value (with a line on stderr) when they do not have the same frames, or the pelvis,
/// thighs, shanks or feet are not tracked in both, or the second tracks a trunk it has no node
/// for.
double worstLowerBodyAngleDifference(const std::filesystem::path& a,
                                     const std::filesystem::path& b);

/// The largest difference of every joint angle the first session tracks (both its segments
/// driven by nodes), frame by frame, deg; a huge value (with a line on stderr) when the two do
/// not have the same frames or do not track the same segments.
double worstTrackedAngleDifference(const std::filesystem::path& a, const std::filesystem::path& b);

} // namespace inertialab::test
