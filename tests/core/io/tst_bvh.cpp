// BVH reading against forward kinematics computed independently from the file's offsets.
#include "core/Error.h"
#include "core/io/BvhFile.h"
#include "core/simulate/BvhMotion.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>

using namespace inertialab;

namespace {

std::filesystem::path clip(const char* name)
{
    return qEnvironmentVariable("INERTIALAB_CMU_DIR").toStdString() + "/" + name;
}

/// 4x4 homogeneous matrices, rotations built from the channel names directly.
Eigen::Matrix4d localMatrix(const BvhFile::Joint& j, const std::vector<double>& frame)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 3) = j.offset;
    Eigen::Matrix4d rotation = Eigen::Matrix4d::Identity();
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
        const double v = frame[j.firstChannel + c];
        const double r = v * std::numbers::pi / 180.0;
        Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
        switch (j.channels[c]) {
        case BvhFile::Channel::Xposition: m(0, 3) += v; break;
        case BvhFile::Channel::Yposition: m(1, 3) += v; break;
        case BvhFile::Channel::Zposition: m(2, 3) += v; break;
        case BvhFile::Channel::Xrotation:
            step(1, 1) = std::cos(r);
            step(1, 2) = -std::sin(r);
            step(2, 1) = std::sin(r);
            step(2, 2) = std::cos(r);
            break;
        case BvhFile::Channel::Yrotation:
            step(0, 0) = std::cos(r);
            step(0, 2) = std::sin(r);
            step(2, 0) = -std::sin(r);
            step(2, 2) = std::cos(r);
            break;
        case BvhFile::Channel::Zrotation:
            step(0, 0) = std::cos(r);
            step(0, 1) = -std::sin(r);
            step(1, 0) = std::sin(r);
            step(1, 1) = std::cos(r);
            break;
        }
        rotation = rotation * step;
    }
    return m * rotation;
}

Eigen::Matrix4d globalMatrix(const BvhFile& bvh, int joint, const std::vector<double>& frame)
{
    const BvhFile::Joint& j = bvh.joints()[static_cast<std::size_t>(joint)];
    const Eigen::Matrix4d local = localMatrix(j, frame);
    return j.parent < 0 ? local : Eigen::Matrix4d(globalMatrix(bvh, j.parent, frame) * local);
}

} // namespace

class TstBvh : public QObject {
    Q_OBJECT
private slots:
    void readsCmuHierarchy()
    {
        const BvhFile bvh = BvhFile::load(clip("111_10.bvh"));
        QCOMPARE(bvh.joints().size(), std::size_t(31));
        QCOMPARE(bvh.channelCount(), std::size_t(96));
        QCOMPARE(bvh.frameCount(), std::size_t(450));
        QVERIFY(std::abs(bvh.frameTime() - 0.0083333) < 1e-9);
        QCOMPARE(QString::fromStdString(bvh.joints()[0].name), QString("Hips"));
        const int leftUpLeg = bvh.find("LeftUpLeg");
        QCOMPARE(bvh.joints()[static_cast<std::size_t>(leftUpLeg)].parent, bvh.find("LHipJoint"));
        QVERIFY(
            bvh.joints()[static_cast<std::size_t>(bvh.find("LeftToeBase"))].endSite.has_value());
        // With every rotation zero a joint sits at the sum of the offsets down to it.
        BvhFile zeroed = BvhFile::parse(
            "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
            "Zrotation "
            "Yrotation Xrotation\nJOINT A\n{\nOFFSET 2.36090 -1.39315 1.24752\nCHANNELS 3 "
            "Zrotation "
            "Yrotation Xrotation\nJOINT B\n{\nOFFSET 2.06810 -5.68207 0\nCHANNELS 3 Zrotation "
            "Yrotation Xrotation\nEnd Site\n{\nOFFSET 0 -1 0\n}\n}\n}\n}\nMOTION\nFrames: 1\n"
            "Frame Time: 0.01\n1 2 3 0 0 0 0 0 0 0 0 0\n",
            "zero.bvh");
        const Eigen::Vector3d expected = Eigen::Vector3d(1, 2, 3) +
                                         Eigen::Vector3d(2.36090, -1.39315, 1.24752) +
                                         Eigen::Vector3d(2.06810, -5.68207, 0.0);
        QVERIFY((zeroed.globalPositions(0)[2] - expected).norm() < 1e-12);
    }

    void positionsMatchIndependentKinematics_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("111_10 get up from chair") << "111_10.bvh";
        QTest::newRow("115_06 picking up a box") << "115_06.bvh";
    }
    void positionsMatchIndependentKinematics()
    {
        QFETCH(QString, file);
        const BvhFile bvh = BvhFile::load(clip(file.toUtf8().constData()));
        double worst = 0.0;
        for (std::size_t f = 1; f < bvh.frameCount(); f += 23) {
            const auto positions = bvh.globalPositions(f);
            for (std::size_t j = 0; j < bvh.joints().size(); ++j) {
                const Eigen::Matrix4d g = globalMatrix(bvh, static_cast<int>(j), bvh.frame(f));
                worst = std::max(worst, (positions[j] - g.block<3, 1>(0, 3)).norm());
            }
        }
        QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
    }

    void honoursChannelOrder()
    {
        // The same joint with its rotations listed in another order is another rotation.
        const std::string zyx =
            "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
            "JOINT B\n{\nOFFSET 0 1 0\nCHANNELS 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n}\n"
            "MOTION\nFrames: 1\nFrame Time: 0.01\n90 0 90\n";
        std::string xyz = zyx;
        xyz.replace(xyz.find("Zrotation Yrotation Xrotation"), 29, "Xrotation Yrotation Zrotation");
        const Eigen::Vector3d b1 = BvhFile::parse(zyx, "a.bvh").globalPositions(0)[1];
        const Eigen::Vector3d b2 = BvhFile::parse(xyz, "b.bvh").globalPositions(0)[1];
        // Rz(90) Rx(90) y = Rz(90) z = z; Rx(90) Rz(90) y = Rx(90) (-x) = -x.
        QVERIFY((b1 - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
        QVERIFY((b2 - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);
    }

    void rejectsBadFiles_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("phrase");
        const QString head = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Yrotation "
                             "Xrotation\n}\nMOTION\n";
        QTest::newRow("not bvh") << "hello" << 1 << "expected 'HIERARCHY'";
        QTest::newRow("bad channel")
            << "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrotation\n}\n"
            << 5 << "unknown channel 'Wrotation'";
        QTest::newRow("short frame") << head + "Frames: 2\nFrame Time: 0.01\n1 2 3\n4 5\n"
                                     << 11 << "ends in frame 1";
        QTest::newRow("bad number") << head + "Frames: 1\nFrame Time: 0.01\n1 x 3\n"
                                    << 10 << "found 'x'";
        QTest::newRow("extra values") << head + "Frames: 1\nFrame Time: 0.01\n1 2 3 4\n"
                                      << 10 << "more values follow";
        QTest::newRow("bad frame time") << head + "Frames: 1\nFrame Time: 0\n1 2 3\n"
                                        << 9 << "frame time must be a positive number";
        // Issue 22: counts and times that sized allocations of gigabytes, or a bad_alloc.
        QTest::newRow("frames without data") << head + "Frames: 100000000\nFrame Time: 0.0005\n"
                                             << 9 << "more than the rest of the file can hold";
        QTest::newRow("a year of frames") << head + "Frames: 2000000000\nFrame Time: 0.0083\n"
                                          << 9 << "a clip lasts at most 24 hours";
        QTest::newRow("huge frame time") << head + "Frames: 1\nFrame Time: 1e9\n1 2 3\n"
                                         << 9 << "samples every 0.0001 to 1 s";
        QTest::newRow("tiny frame time") << head + "Frames: 1\nFrame Time: 1e-300\n1 2 3\n"
                                         << 9 << "samples every 0.0001 to 1 s";
    }
    void rejectsBadFiles()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, phrase);
        try {
            BvhFile::parse(text.toStdString(), "clip.bvh");
            QFAIL("expected a FormatError");
        } catch (const FormatError& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.contains(phrase), qPrintable(what));
            QCOMPARE(e.position(), std::int64_t(line));
        }
    }

    void mapsCmuJointsToSegments()
    {
        const BvhFile bvh = BvhFile::load(clip("115_06.bvh"));
        const BodyModel model;
        const BvhMotion motion(bvh, model, 2.0, "115_06.bvh");
        QCOMPARE(
            bvh.joints()[static_cast<std::size_t>(motion.mapping()[index(Segment::RightThigh)])]
                .name,
            std::string("RightUpLeg"));
        QCOMPARE(
            bvh.joints()[static_cast<std::size_t>(motion.mapping()[index(Segment::LeftLowerArm)])]
                .name,
            std::string("LeftForeArm"));
        QCOMPARE(bvh.joints()[static_cast<std::size_t>(motion.mapping()[index(Segment::RightHand)])]
                     .name,
                 std::string("RightHand"));
        // Our segments point along the clip's bones: the right calf runs from knee to ankle.
        for (std::size_t f : {std::size_t(1), std::size_t(200), std::size_t(357)}) {
            const auto global = bvh.globalTransforms(f);
            const Eigen::Matrix3d c = BvhMotion::bvhToEarth();
            const Eigen::Vector3d knee =
                c * global[static_cast<std::size_t>(bvh.find("RightLeg"))].translation();
            const Eigen::Vector3d ankle =
                c * global[static_cast<std::size_t>(bvh.find("RightFoot"))].translation();
            const double t = motion.clipStart() + static_cast<double>(f - 1) * bvh.frameTime();
            const BodyPose pose = motion.pose(t);
            const Eigen::Vector3d ours = pose[Segment::RightCalf] * model.axis(Segment::RightCalf);
            const double angle = std::acos(std::clamp(
                ours.normalized().dot(motion.facing() * (ankle - knee).normalized()), -1.0, 1.0));
            // The B-spline smooths frame to frame; allow 3 degrees.
            QVERIFY2(angle < 3.0 * std::numbers::pi / 180.0,
                     qPrintable(QString("frame %1: %2 rad").arg(f).arg(angle)));
            // The hand points along its bone to the index finger, turned by the wrist (CMU's
            // finger base sits on the wrist and flexes the fingers on its own).
            const auto handJoint = static_cast<std::size_t>(bvh.find("RightHand"));
            const Eigen::Vector3d bone =
                c * global[handJoint].linear() *
                bvh.joints()[static_cast<std::size_t>(bvh.find("RightHandIndex1"))].offset;
            const Eigen::Vector3d hand = pose[Segment::RightHand] * model.axis(Segment::RightHand);
            const double handAngle = std::acos(
                std::clamp(hand.normalized().dot(motion.facing() * bone.normalized()), -1.0, 1.0));
            QVERIFY2(handAngle < 3.0 * std::numbers::pi / 180.0,
                     qPrintable(QString("frame %1: hand %2 rad").arg(f).arg(handAngle)));
        }
    }

    void clipStartsFromStandingFacingForward()
    {
        // Like a recording of the protocol: the neutral standing pose for the lead-in, then
        // into the clip's first pose (111_10 starts seated), which faces +x.
        const BvhFile bvh = BvhFile::load(clip("111_10.bvh"));
        const BodyModel model;
        const BvhMotion motion(bvh, model, 3.0, "111_10.bvh");
        const BodyPose still = motion.pose(1.0);
        for (Segment s : kAllSegments) {
            QVERIFY(still[s].angularDistance(Eigen::Quaterniond::Identity()) < 1e-12);
        }
        QVERIFY((still.root - Eigen::Vector3d(0, 0, model.standingHipHeight())).norm() < 1e-12);
        const BodyPose first = motion.pose(motion.clipStart());
        // Facing +x: the pelvis's left axis points along +y on the floor (the clip starts
        // seated with the pelvis tilted back, so its own x axis is no guide).
        const Eigen::Vector3d left = first[Segment::Pelvis] * Eigen::Vector3d::UnitY();
        QVERIFY2(std::abs(std::atan2(-left.x(), left.y())) < 2.0 * std::numbers::pi / 180.0,
                 qPrintable(QString::number(std::atan2(-left.x(), left.y()))));
        // Seated: the hip well below standing height, the thighs near horizontal.
        QVERIFY(first.root.z() < model.standingHipHeight() - 0.2);
        // Continuous at every join (into the pose, the clip, its end held, back to standing,
        // the rest, the next repetition): no jump between samples 10 ms apart outside the
        // clip itself, whose pelvis turns at up to 4 deg per 10 ms.
        const BvhMotion thrice(bvh, model, 3.0, "111_10.bvh", 3);
        double worst = 0;
        double worstRoot = 0;
        for (double t = 2.9; t < thrice.duration() + 0.5; t += 0.01) {
            bool inClip = false;
            for (int r = 0; r < 3; ++r) {
                inClip = inClip || (t > thrice.clipStart(r) + 0.1 &&
                                    t < thrice.clipStart(r) + thrice.clipDuration() - 0.1);
            }
            if (inClip) {
                continue;
            }
            const BodyPose a = thrice.pose(t);
            const BodyPose b = thrice.pose(t + 0.01);
            for (Segment s : kAllSegments) {
                worst = std::max(worst, a[s].angularDistance(b[s]));
            }
            worstRoot = std::max(worstRoot, (a.root - b.root).norm());
        }
        QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
        QVERIFY2(worstRoot < 0.02, qPrintable(QString::number(worstRoot)));
        const auto phases = motion.phases();
        QCOMPARE(phases.size(), std::size_t(7));
        QCOMPARE(phases[1].begin, 3.0);
        QCOMPARE(phases[3].begin, motion.clipStart());
        // Repetitions come back to standing and rest in between.
        const BvhMotion twice(bvh, model, 3.0, "111_10.bvh", 2);
        QCOMPARE(twice.phases().size(), std::size_t(13));
        const double rest = twice.clipStart(1) - BvhMotion::kBlendS - BvhMotion::kSettleS - 2.0;
        const BodyPose resting = twice.pose(rest);
        for (Segment s : kAllSegments) {
            QVERIFY(resting[s].angularDistance(Eigen::Quaterniond::Identity()) < 1e-9);
        }
        const BodyPose again = twice.pose(twice.clipStart(1) + 0.5);
        const BodyPose once = motion.pose(motion.clipStart() + 0.5);
        for (Segment s : kAllSegments) {
            QVERIFY(again[s].angularDistance(once[s]) < 1e-9);
        }
        QVERIFY(std::abs(twice.duration() - motion.duration() -
                         (twice.clipStart(1) - twice.clipStart(0))) < 1e-9);
    }

    void handsFollowTheForearmsWithoutHandJoints()
    {
        // A skeleton without hand joints (the clip's renamed out of reach): the hands take the
        // forearms' joints and turn with them. With them, the wrists move on their own.
        std::ifstream in(clip("115_06.bvh"));
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const BvhFile withHands = BvhFile::parse(text, "115_06.bvh");
        for (const char* name : {"JOINT RightHand", "JOINT LeftHand"}) {
            const std::size_t at = text.find(name);
            QVERIFY(at != std::string::npos);
            text.replace(at, std::strlen(name), std::string(name) + "Palm");
        }
        const BvhFile handless = BvhFile::parse(text, "115_06-handless.bvh");
        const BodyModel model;
        const BvhMotion ours(handless, model, 2.0, "115_06-handless.bvh");
        const BvhMotion theirs(withHands, model, 2.0, "115_06.bvh");
        QCOMPARE(ours.mapping()[index(Segment::RightHand)],
                 ours.mapping()[index(Segment::RightLowerArm)]);
        double moved = 0;
        for (double t = 0.0; t < ours.duration(); t += 0.25) {
            const BodyPose p = ours.pose(t);
            QVERIFY(p[Segment::RightHand].isApprox(p[Segment::RightLowerArm], 1e-9));
            QVERIFY(p[Segment::LeftHand].isApprox(p[Segment::LeftLowerArm], 1e-9));
            const BodyPose q = theirs.pose(t);
            moved =
                std::max(moved, q[Segment::RightHand].angularDistance(q[Segment::RightLowerArm]));
        }
        QVERIFY2(moved > 0.1, qPrintable(QString::number(moved)));
    }

    void missingSegmentIsNamed()
    {
        const std::string text =
            "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n}\n"
            "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
        const BvhFile bvh = BvhFile::parse(text, "tiny.bvh");
        try {
            BvhMotion(bvh, BodyModel{}, 1.0, "tiny.bvh");
            QFAIL("expected a FormatError");
        } catch (const FormatError& e) {
            QVERIFY(QString::fromStdString(e.what()).contains("no joint for the trunk segment"));
        }
    }
};

QTEST_APPLESS_MAIN(TstBvh)
#include "tst_bvh.moc"
