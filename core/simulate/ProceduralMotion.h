#pragma once

#include "core/simulate/MotionSource.h"
#include "core/simulate/PosturalSway.h"
#include "core/simulate/Posture.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

/// How the legs move while the root travels between two key postures.
enum class Gait {
    None,   ///< the posture blends; feet as the postures put them
    Walk,   ///< level walking, one stride per 1.3 m
    Stairs, ///< stair climbing, one step per 0.28 m going, higher knee lift
    Turn,   ///< stepping on the spot while the heading changes, one stride per 90 degrees
};

/// Key postures joined by minimum-jerk blends (each DOF follows 10u^3 - 15u^4 + 6u^5, so
/// position, velocity and acceleration are continuous and zero-velocity at every key: C2 with
/// human bell-shaped speed), with a gait pattern laid over travelling blends.
class ProceduralMotion : public MotionSource {
public:
    struct Key {
        double time = 0.0; ///< s from the start
        Posture posture;
        Gait gaitToNext = Gait::None;
        std::string labelToNext; ///< phase label of the blend that starts here
        bool fromRest = false;   ///< the blend that starts here follows a hold: the whole body
                                 ///< makes a postural adjustment as it sets off
    };

    /// A voluntary movement from rest starts with a small whole-body postural adjustment
    /// (anticipatory postural adjustments: trunk, pelvis and legs move within ~0.1 s of the
    /// prime mover, Massion 1992), a sin^2 excursion of a few degrees over this time, s.
    static constexpr double kPosturalAdjustmentS = 1.0;

    /// `model` keeps the body above the floor: where a blend would push a point below it (knees
    /// bending while the hips rise, say), the whole body is lifted, as the person pushes up.
    ProceduralMotion(std::vector<Key> keys, std::string description, BodyModel model);

    double duration() const override;
    BodyPose pose(double t) const override;
    std::vector<MotionPhase> phases() const override;
    std::string description() const override { return description_; }

    /// The posture (joint angles) at time t, gait and sway included.
    Posture posture(double t) const;
    /// Sway laid over every posture (none by default: the thesis's still subject).
    void setSway(std::optional<PosturalSway> sway) { sway_ = std::move(sway); }
    /// Segments start each movement from rest at different moments, as people's do (0.25-0.45 s
    /// apart in the laboratory trials of issue 19): for every blend that leaves rest, the
    /// pelvis, trunk, head, each arm and each leg set off after their own delay, drawn in
    /// [0, maxS] (at most a quarter of the blend, which still ends on time, so a late segment
    /// moves at most 1.8 times as briskly). 0 (the default): all
    /// together.
    void setOnsetStagger(double maxS, std::uint64_t seed);

private:
    Posture blended(double t) const; ///< the keys' blend, gait and postural adjustments
    /// DOF i's delay at the blend starting at key k, s (0 without a stagger).
    double delayOf(std::size_t key, std::size_t dof) const;
    std::vector<Key> keys_;
    /// Per key, per body group (pelvis and root, trunk, head, arms, legs): onset delay, s.
    std::vector<std::array<double, 7>> onsetDelays_;
    std::optional<PosturalSway> sway_;
    std::string description_;
    BodyModel model_;
};

/// Builds a ProceduralMotion one step at a time.
class MotionBuilder {
public:
    MotionBuilder(const BodyModel& model, const Posture& start);

    MotionBuilder& hold(double seconds, const std::string& label);
    MotionBuilder& moveTo(const Posture& target, double seconds, const std::string& label,
                          Gait gait = Gait::None);
    /// moveTo with the target's feet planted where the current posture's are.
    MotionBuilder& moveInPlace(Posture target, double seconds, const std::string& label);
    /// Voluntary movements take `tempo` times their stated time (a brisk person < 1, a slow
    /// one > 1); holds keep theirs. 1 by default.
    void setTempo(double tempo) { tempo_ = tempo; }
    double tempo() const { return tempo_; }
    const Posture& current() const { return keys_.back().posture; }
    double time() const { return keys_.back().time; }
    const BodyModel& model() const { return model_; }
    ProceduralMotion build(const std::string& description) const;

private:
    const BodyModel& model_;
    std::vector<ProceduralMotion::Key> keys_;
    double tempo_ = 1.0;
};

} // namespace inertialab
