// Issue 24: `inertialab-cli export` writes a session's results as CSV tables that read back as
// the pose the pipeline computes, to the printed precision, and refuses what it cannot give.
#include "core/pipeline/ProcessedSession.h"
#include "core/pipeline/ProcessingSettings.h"
#include "tests/support/ProcessRun.h"

#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace inertialab;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(qEnvironmentVariable("INERTIALAB_CLI"), args, false, 120000);
}

/// A CSV as the export writes it: comment lines, a header, rows of numbers.
struct Table {
    std::vector<std::string> comments;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;

    static Table read(const QString& file)
    {
        Table t;
        std::ifstream in(file.toStdString());
        for (std::string line; std::getline(in, line);) {
            if (line.starts_with("#")) {
                t.comments.push_back(line);
                continue;
            }
            std::stringstream cells(line);
            std::vector<std::string> names;
            std::vector<double> values;
            for (std::string cell; std::getline(cells, cell, ',');) {
                if (t.columns.empty()) {
                    names.push_back(cell);
                } else {
                    values.push_back(std::stod(cell));
                }
            }
            if (t.columns.empty()) {
                t.columns = names;
            } else {
                t.rows.push_back(values);
            }
        }
        return t;
    }
    int column(const std::string& name) const
    {
        const auto it = std::find(columns.begin(), columns.end(), name);
        return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
    }
};

} // namespace

class TstExport : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString session_;

private slots:
    void initTestCase()
    {
        session_ = dir_.filePath("reach");
        QCOMPARE(
            cli({"simulate", "--adl", "6", "--repetitions", "1", "--seed", "2", "-o", session_})
                .exitCode,
            0);
    }

    void jointAnglesAndOrientationsReadBackAsThePose()
    {
        const QString angles = dir_.filePath("angles.csv");
        const QString orientations = dir_.filePath("orientations.csv");
        const QString positions = dir_.filePath("positions.csv");
        for (const auto& [what, file] :
             {std::pair{"joint-angles", angles}, std::pair{"orientations", orientations},
              std::pair{"positions", positions}}) {
            const test::ProcessRun r = cli({"export", session_, "--what", what, "-o", file});
            QVERIFY2(r.exitCode == 0, r.err.constData());
        }
        const ProcessedSession processed = ProcessedSession::open(session_.toStdString());
        const auto settings = ProcessingSettings::ofSession(session_.toStdString());
        const PoseTrack& track = processed.pose(settings.poseOptions())->pose;
        const std::vector<TimeNs>& time = processed.requireSynced().nodes.front().stream.time;

        // The thesis's ten: every angle but the ankles' and the wrists', to 4 decimals.
        const Table a = Table::read(angles);
        QVERIFY(a.comments.size() >= 4);
        QVERIFY(a.comments.front().find("joint-angles") != std::string::npos);
        QCOMPARE(a.columns.size(), std::size_t(13));
        QCOMPARE(a.columns.front(), std::string("time_s"));
        QVERIFY(a.column("right_elbow_flexion_deg") > 0);
        QCOMPARE(a.column("right_ankle_dorsiflexion_deg"), -1);
        QCOMPARE(a.rows.size(), track.size());
        double worst = 0;
        for (std::size_t i = 0; i < a.rows.size(); ++i) {
            QVERIFY(std::abs(a.rows[i][0] - toSeconds(time[i])) < 0.6e-6);
            for (std::size_t c = 1; c < a.columns.size(); ++c) {
                const std::string key = a.columns[c].substr(0, a.columns[c].size() - 4);
                for (JointAngle j : kAllJointAngles) {
                    if (toKey(j) == key) {
                        worst = std::max(worst, std::abs(a.rows[i][c] - track.angles[i][j]));
                    }
                }
            }
        }
        QVERIFY2(worst <= 0.5e-4 + 1e-9, qPrintable(QString::number(worst)));

        // Every segment's quaternion, w >= 0, to 7 decimals.
        const Table q = Table::read(orientations);
        QCOMPARE(q.columns.size(), std::size_t(1 + 4 * kSegmentCount));
        QCOMPARE(q.rows.size(), track.size());
        for (std::size_t i = 0; i < q.rows.size(); i += 7) {
            for (Segment s : kAllSegments) {
                const int c = q.column(std::string(toKey(s)) + "_qw");
                QVERIFY(c > 0);
                const Eigen::Quaterniond read(q.rows[i][c], q.rows[i][c + 1], q.rows[i][c + 2],
                                              q.rows[i][c + 3]);
                QVERIFY(read.w() >= 0.0);
                QVERIFY2(std::abs(std::abs(read.dot(track.poses[i][s])) - 1.0) < 1e-6,
                         toKey(s).data());
            }
        }
        // Joint centres in metres, to 5 decimals.
        const Table p = Table::read(positions);
        QCOMPARE(p.rows.size(), track.size());
        const int knee = p.column("right_calf_joint_z_m");
        QVERIFY(knee > 0);
        for (std::size_t i = 0; i < p.rows.size(); i += 11) {
            QVERIFY(std::abs(p.rows[i][knee] - track.joints[i][index(Segment::RightCalf)].z()) <=
                    0.5e-5 + 1e-9);
        }
    }

    void imuOrientationsForOpenSense()
    {
        // The node orientations as OpenSense's IMU orientation table: its header keys, IMUs
        // named for the full-body model's bodies, one "w,x,y,z" cell each, tab separated.
        const QString file = dir_.filePath("imu.sto");
        const test::ProcessRun r =
            cli({"export", session_, "--what", "orientations", "--format", "opensim", "-o", file});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        std::ifstream in(file.toStdString());
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) {
            lines.push_back(line);
        }
        QVERIFY(lines.size() > 7);
        QCOMPARE(lines[0], std::string("DataRate=50.000000"));
        QCOMPARE(lines[1], std::string("DataType=Quaternion"));
        QCOMPARE(lines[2], std::string("version=3"));
        QVERIFY(lines[3].starts_with("OpenSimVersion=4."));
        QCOMPARE(lines[4], std::string("endheader"));
        QCOMPARE(lines[5], std::string("time\tpelvis_imu\ttorso_imu\thumerus_r_imu\tradius_r_imu"
                                       "\thumerus_l_imu\tradius_l_imu\tfemur_r_imu\ttibia_r_imu"
                                       "\tfemur_l_imu\ttibia_l_imu"));
        const ProcessedSession processed = ProcessedSession::open(session_.toStdString());
        const auto settings = ProcessingSettings::ofSession(session_.toStdString());
        const SessionPose& pose = *processed.pose(settings.poseOptions());
        QCOMPARE(lines.size() - 6, pose.pose.size());
        const std::vector<TimeNs>& time = processed.requireSynced().nodes.front().stream.time;
        // Column c is the node on that segment: its sensor frame to the earth frame.
        const std::array<Segment, 10> order = {Segment::Pelvis,        Segment::Trunk,
                                               Segment::RightUpperArm, Segment::RightLowerArm,
                                               Segment::LeftUpperArm,  Segment::LeftLowerArm,
                                               Segment::RightThigh,    Segment::RightCalf,
                                               Segment::LeftThigh,     Segment::LeftCalf};
        for (std::size_t i = 0; i < pose.pose.size(); i += 13) {
            std::stringstream row(lines[6 + i]);
            std::string cell;
            std::getline(row, cell, '\t');
            QVERIFY(std::abs(std::stod(cell) - toSeconds(time[i])) < 0.6e-6);
            for (Segment s : order) {
                QVERIFY(std::getline(row, cell, '\t'));
                double q[4];
                QCOMPARE(std::sscanf(cell.c_str(), "%lf,%lf,%lf,%lf", &q[0], &q[1], &q[2], &q[3]),
                         4);
                std::size_t k = 0;
                while (pose.pose.driver[index(s)] != pose.nodeIds[k]) {
                    ++k;
                }
                const Eigen::Quaterniond expected = pose.pose.poses[i][s] * pose.mounts[k];
                QVERIFY(q[0] >= 0.0);
                QVERIFY2(std::abs(std::abs(Eigen::Quaterniond(q[0], q[1], q[2], q[3])
                                               .dot(expected.normalized())) -
                                  1.0) < 1e-6,
                         toKey(s).data());
            }
        }
        // Joint angles are not an OpenSim export yet: a sentence, not a file.
        const QString mot = dir_.filePath("angles.mot");
        const test::ProcessRun angles =
            cli({"export", session_, "--what", "joint-angles", "--format", "opensim", "-o", mot});
        QCOMPARE(angles.exitCode, 1);
        QVERIFY(angles.err.contains("--format opensim writes the orientations"));
        QVERIFY(!QFileInfo::exists(mot));
    }

    void signalsAndARangeOfThem()
    {
        const QString file = dir_.filePath("signals.csv");
        const test::ProcessRun r =
            cli({"export", session_, "--what", "signals", "--range", "2:4", "-o", file});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const Table t = Table::read(file);
        QCOMPARE(t.columns.size(), std::size_t(1 + 6 * 10));
        QVERIFY(t.column("waist_acc_z_m_per_s2") > 0);
        QVERIFY(t.column("right_thigh_gyr_x_rad_per_s") > 0);
        QCOMPARE(t.rows.size(), std::size_t(101)); // 2 to 4 s at 50 Hz, both ends
        QVERIFY(std::abs(t.rows.front()[0] - 2.0) < 1e-6);
        QVERIFY(std::abs(t.rows.back()[0] - 4.0) < 1e-6);
        // Standing still there: the waist's accelerometer reads gravity.
        const int z = t.column("waist_acc_z_m_per_s2");
        const int x = t.column("waist_acc_x_m_per_s2");
        const int y = t.column("waist_acc_y_m_per_s2");
        const double g = std::hypot(t.rows[50][x], t.rows[50][y], t.rows[50][z]);
        QVERIFY2(std::abs(g - 9.81) < 0.3, qPrintable(QString::number(g)));
    }

    void refusalsAreSentencesAndWriteNothing()
    {
        const QString file = dir_.filePath("refused.csv");
        const test::ProcessRun outside =
            cli({"export", session_, "--what", "joint-angles", "--range", "5:99999", "-o", file});
        QCOMPARE(outside.exitCode, 1);
        QVERIFY2(outside.err.contains("not inside the session's synchronized"),
                 outside.err.constData());
        const test::ProcessRun what = cli({"export", session_, "--what", "angles", "-o", file});
        QCOMPARE(what.exitCode, 1);
        QVERIFY(what.err.contains("--what takes signals, orientations, joint-angles or positions"));
        const test::ProcessRun range =
            cli({"export", session_, "--what", "signals", "--range", "two", "-o", file});
        QCOMPARE(range.exitCode, 1);
        QVERIFY(range.err.contains("--range takes two times"));
        // One node gives no joint angle.
        const QString single = dir_.filePath("single");
        QCOMPARE(cli({"simulate", "--adl", "6", "--repetitions", "1", "--locations", "waist", "-o",
                      single})
                     .exitCode,
                 0);
        const test::ProcessRun none = cli({"export", single, "--what", "joint-angles", "-o", file});
        QCOMPARE(none.exitCode, 1);
        QVERIFY2(none.err.contains("no joint angle can be exported"), none.err.constData());
        QVERIFY(!QFileInfo::exists(file));
    }
};

QTEST_GUILESS_MAIN(TstExport)
#include "tst_export.moc"
