#include "core/io/BodyLocationLabel.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace inertialab {
namespace {

/// Lower-case words of a label: split at anything not a letter or digit and where a capital
/// follows a lower-case letter ("RightUpperLeg" -> right, upper, leg).
std::vector<std::string> words(std::string_view label)
{
    std::vector<std::string> out;
    std::string word;
    auto flush = [&] {
        if (!word.empty()) {
            out.push_back(word);
            word.clear();
        }
    };
    char previous = 0;
    for (const char c : label) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) == 0) {
            flush();
        } else {
            if (std::isupper(u) != 0 && std::islower(static_cast<unsigned char>(previous)) != 0) {
                flush();
            }
            word.push_back(static_cast<char>(std::tolower(u)));
        }
        previous = c;
    }
    flush();
    return out;
}

} // namespace

std::optional<BodyLocation> bodyLocationFromLabel(std::string_view label)
{
    const std::vector<std::string> w = words(label);
    auto has = [&](std::string_view word) {
        return std::find(w.begin(), w.end(), word) != w.end();
    };
    const bool left = has("left") || has("l") || has("lt");
    const bool right = has("right") || has("r") || has("rt");
    const bool upper = has("upper") || has("up");
    const bool lower = has("lower") || has("low");
    auto sided = [&](BodyLocation l, BodyLocation r) -> std::optional<BodyLocation> {
        if (left == right) {
            return std::nullopt; // no side, or both: not for us to guess
        }
        return left ? l : r;
    };

    if (has("foot") || has("feet") || has("ankle")) {
        return sided(BodyLocation::LeftFoot, BodyLocation::RightFoot);
    }
    if (has("shank") || has("calf") || has("shin") || has("tibia") || (has("leg") && lower)) {
        return sided(BodyLocation::LeftCalf, BodyLocation::RightCalf);
    }
    if (has("thigh") || has("femur") || (has("leg") && upper)) {
        return sided(BodyLocation::LeftThigh, BodyLocation::RightThigh);
    }
    if (has("hand")) {
        return sided(BodyLocation::LeftHand, BodyLocation::RightHand);
    }
    if (has("wrist")) {
        return sided(BodyLocation::LeftWrist, BodyLocation::RightWrist);
    }
    if (has("forearm") || (has("arm") && lower) || (has("fore") && has("arm"))) {
        return sided(BodyLocation::LeftLowerArm, BodyLocation::RightLowerArm);
    }
    if (has("arm") && upper) {
        return sided(BodyLocation::LeftUpperArm, BodyLocation::RightUpperArm);
    }
    if (left || right) {
        return std::nullopt; // a sided place we have no node for (shoulder, hip, knee...)
    }
    if (has("head") || has("forehead")) {
        return BodyLocation::Head;
    }
    if (has("sternum") || has("chest") || has("t8") || has("thorax") || (has("trunk") && upper)) {
        return BodyLocation::Sternum;
    }
    if (has("lumbar") || has("sacrum") || has("pelvis") || has("l5") || has("s1") ||
        (has("lower") && has("back"))) {
        return BodyLocation::Pelvis;
    }
    if (has("waist") || has("belt")) {
        return BodyLocation::Waist;
    }
    if (has("back") || has("spine")) {
        return BodyLocation::Back;
    }
    return std::nullopt;
}

} // namespace inertialab
