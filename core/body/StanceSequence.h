#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace inertialab {

/// Which foot bears the weight, frame by frame, from the ankles' positions relative to the hip
/// (docs/body.md, "Root motion"). The legs alone cannot tell: with either foot planted the
/// other moves against it. What tells is the hip: planting the true stance foot gives a hip
/// that moves smoothly, planting the swinging one throws it back and forth at every step. The
/// sequence chosen is the one whose hip path has the least squared change of velocity over the
/// whole recording (a two-state Viterbi search), plus a price for every change of foot and a
/// small one for moving backwards, which decides gaits that would be as smooth either way.
/// Costs are in m^2 of hip step per frame at 50 Hz; at other rates the terms are scaled so that
/// they weigh the same physical motion (acceleration^2 and backward speed^2 over time).
class StanceSequence {
public:
    /// Time either side the ankles are averaged over before the hip's pace is compared, s
    /// (2 frames at 50 Hz: 0.1 s in all, short against a step's 0.5 s).
    static constexpr double kSmoothingS = 0.04;

    struct Costs {
        /// One change of stance foot: keeps the stance from flickering between two feet that
        /// are both down and noisy. A wrong foot over one step of a slow walk (0.3 m/s) costs
        /// about 7e-5, of a brisk one (1.2 m/s) about 1e-3.
        double switchFoot = 1e-5;
        /// Weight of the squared backward hip step: a gait that is as smooth walked either way
        /// (no double support) goes forward, while a step back that is clearly smoother than
        /// its mirror still goes back.
        double backward = 0.01;
    };

    /// `ankles[t][f]`: ankle f (0 right, 1 left) relative to the hip centre at frame t, m;
    /// `forward[t]`: the pelvis's horizontal forward direction (unit). Returns the stance
    /// foot per frame; frame 0's is frame 1's, the lower ankle if the two are alike.
    static std::vector<std::uint8_t> of(const std::vector<std::array<Eigen::Vector3d, 2>>& ankles,
                                        const std::vector<Eigen::Vector3d>& forward, double rateHz,
                                        const Costs& costs);
    static std::vector<std::uint8_t> of(const std::vector<std::array<Eigen::Vector3d, 2>>& ankles,
                                        const std::vector<Eigen::Vector3d>& forward,
                                        double rateHz = 50.0)
    {
        return of(ankles, forward, rateHz, Costs{});
    }
};

} // namespace inertialab
