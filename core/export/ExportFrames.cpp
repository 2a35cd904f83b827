#include "core/export/ExportFrames.h"

#include "core/Error.h"

#include <array>
#include <cstdio>
#include <string>

namespace inertialab {
namespace {

std::string secondsText(double s)
{
    std::array<char, 32> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.2f", s);
    return buffer.data();
}

} // namespace

std::pair<std::size_t, std::size_t> exportFrames(const std::vector<TimeNs>& time,
                                                 const std::optional<std::pair<double, double>>& r)
{
    if (time.empty()) {
        throw Error("the session has no synchronized samples to export.");
    }
    if (!r) {
        return {0, time.size()};
    }
    const double begin = toSeconds(time.front());
    const double end = toSeconds(time.back());
    const double slack = time.size() > 1 ? 0.5 * toSeconds(time[1] - time[0]) : 0.0;
    if (!(r->first < r->second) || r->first < begin - slack || r->second > end + slack) {
        throw Error("the range " + secondsText(r->first) + " to " + secondsText(r->second) +
                    " s is not inside the session's synchronized " + secondsText(begin) + " to " +
                    secondsText(end) + " s.");
    }
    std::size_t first = 0;
    while (first < time.size() && toSeconds(time[first]) < r->first - 1e-9) {
        ++first;
    }
    std::size_t last = first;
    while (last < time.size() && toSeconds(time[last]) <= r->second + 1e-9) {
        ++last;
    }
    return {first, last};
}

} // namespace inertialab
