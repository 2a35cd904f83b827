#include "core/orientation/SessionOrientation.h"

#include "core/Error.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/orientation/InitialAttitude.h"
#include "core/sync/MotionOnsetDetector.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace inertialab {

std::size_t SessionOrientation::stillSamples(const std::vector<Eigen::Vector3d>& gyr, double rateHz)
{
    // The first motion start lies within the lead-in; two minutes are enough to find it
    // without copying a whole day.
    const std::size_t head =
        std::min(gyr.size(), static_cast<std::size_t>(std::lround(120.0 * rateHz)));
    CalibratedStream s;
    s.gyr.assign(gyr.begin(), gyr.begin() + static_cast<std::ptrdiff_t>(head));
    s.acc.assign(head, Eigen::Vector3d::Zero());
    s.time.assign(head, 0);
    const auto onset = MotionOnsetDetector().find(s);
    const auto minimum = static_cast<std::size_t>(std::lround(0.5 * rateHz));
    // No motion start within the head: the head was still.
    return std::min(gyr.size(), onset ? std::max(onset->sample, minimum) : head);
}

Eigen::Quaterniond SessionOrientation::initialOf(const std::vector<Eigen::Vector3d>& gyr,
                                                 const std::vector<Eigen::Vector3d>& acc,
                                                 double rateHz)
{
    return InitialAttitude::fromStillWindow(acc, 0, stillSamples(gyr, rateHz));
}

std::vector<std::vector<Eigen::Quaterniond>>
SessionOrientation::run(const std::vector<NodeSignals>& nodes, const std::string& estimatorId,
                        double rateHz, const Options& options)
{
    EstimatorRegistry::create(estimatorId, 1.0 / rateHz); // an unknown id fails here, at once
    for (const NodeSignals& n : nodes) {
        if (n.gyr == nullptr || n.acc == nullptr || n.gyr->size() != n.acc->size()) {
            throw Error("node " + std::to_string(n.id) +
                        " has no signals or a different number of gyroscope and accelerometer "
                        "samples.");
        }
    }
    if (!options.initial.empty() && options.initial.size() != nodes.size()) {
        throw Error("one initial orientation per node is needed (" + std::to_string(nodes.size()) +
                    "), not " + std::to_string(options.initial.size()) + ".");
    }
    std::vector<std::vector<Eigen::Quaterniond>> out(nodes.size());
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex mutex;
    std::exception_ptr failure;
    bool cancelled = false;
    auto work = [&] {
        for (;;) {
            const std::size_t i = next++;
            if (i >= nodes.size()) {
                return;
            }
            {
                const std::lock_guard lock(mutex);
                if (failure || cancelled) {
                    return;
                }
                if (options.cancel != nullptr && options.cancel->load()) {
                    cancelled = true;
                    return;
                }
            }
            try {
                const NodeSignals& n = nodes[i];
                const auto estimator = EstimatorRegistry::create(estimatorId, 1.0 / rateHz);
                out[i] =
                    estimator->track(*n.gyr, *n.acc,
                                     options.initial.empty() ? initialOf(*n.gyr, *n.acc, rateHz)
                                                             : options.initial[i]);
                const std::lock_guard lock(mutex);
                ++done;
                if (options.progress) {
                    options.progress(done, nodes.size());
                }
            } catch (const FormatError& e) {
                // Say which node: the estimator only knows the sample.
                const std::lock_guard lock(mutex);
                if (!failure) {
                    failure = std::make_exception_ptr(
                        FormatError("node " + std::to_string(nodes[i].id) + ", " + e.sentence(),
                                    e.file(), e.position(), e.where()));
                }
                return;
            } catch (...) {
                const std::lock_guard lock(mutex);
                if (!failure) {
                    failure = std::current_exception();
                }
                return;
            }
        }
    };
    const unsigned hardware = std::max(1U, std::thread::hardware_concurrency());
    const auto threads = static_cast<std::size_t>(
        std::min<std::size_t>(options.threads == 0 ? hardware : options.threads, nodes.size()));
    {
        // jthreads join when this scope ends, also when starting one of them throws.
        std::vector<std::jthread> workers;
        workers.reserve(threads);
        for (std::size_t t = 1; t < threads; ++t) {
            workers.emplace_back(work);
        }
        work();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    if (cancelled) {
        throw Cancelled();
    }
    return out;
}

} // namespace inertialab
