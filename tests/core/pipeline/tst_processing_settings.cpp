// ProcessingSettings: every choice that changes a result in one file, read back as written;
// a bad file is a sentence naming it and what was expected.
#include "core/Error.h"
#include "core/body/MountingSettings.h"
#include "core/pipeline/ProcessingSettings.h"
#include "core/video/VideoSyncSettings.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace inertialab;

class TstProcessingSettings : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;

    std::filesystem::path file(const char* name) const { return dir_.filePath(name).toStdString(); }

    /// The FormatError's sentence for a settings file holding `json`.
    std::string errorFor(const char* json)
    {
        const std::filesystem::path f = file("bad.json");
        std::ofstream(f) << json;
        try {
            (void)ProcessingSettings::load(f);
        } catch (const FormatError& e) {
            return e.what();
        }
        return "no error";
    }

private slots:
    void roundTrips()
    {
        ProcessingSettings s;
        s.syncReference = BodyLocation::Back;
        s.estimator = "single:Z-Y-X";
        s.root = RootMotion::FootContact;
        s.estimateMounting = false;
        s.hingeHeading = false;
        s.corrections[9] = MountingCorrection{1.5, -12.25, 3.0};
        s.videoOffsets["videos/front.mp4"] = -1'500'000'123;
        s.save(file("all.json"));
        const ProcessingSettings back = ProcessingSettings::load(file("all.json"));
        QVERIFY(back.syncReference == BodyLocation::Back);
        QCOMPARE(back.estimator, s.estimator);
        QVERIFY(back.root == RootMotion::FootContact);
        QVERIFY(!back.estimateMounting && !back.hingeHeading);
        QCOMPARE(back.corrections.at(9).pitchDeg, -12.25);
        QCOMPARE(back.videoOffsets.at("videos/front.mp4"), TimeNs{-1'500'000'123});
        // What the pipeline gets from them.
        QVERIFY(back.syncParams().reference == BodyLocation::Back);
        const SessionPoseOptions o = back.poseOptions();
        QCOMPARE(o.estimator, s.estimator);
        QVERIFY(o.root == RootMotion::FootContact && !o.estimateMounting && !o.hingeHeading);
        QCOMPARE(o.corrections.at(9).rollDeg, 1.5);
    }

    void fieldsLeftOutAreTheDefaults()
    {
        std::ofstream(file("few.json")) << R"({"schema_version": 1, "root": "feet"})";
        const ProcessingSettings s = ProcessingSettings::load(file("few.json"));
        QCOMPARE(s.estimator, std::string("smoother"));
        QVERIFY(s.root == RootMotion::FootContact);
        QVERIFY(s.syncReference == BodyLocation::Waist);
        QVERIFY(s.corrections.empty() && s.videoOffsets.empty());
    }

    void aBadFileSaysWhatWasExpected()
    {
        std::string e = errorFor(R"({"schema_version": 1, "estimator": "magic"})");
        QVERIFY2(e.find("bad.json") != std::string::npos && e.find("magic") != std::string::npos,
                 e.c_str());
        e = errorFor(R"({"schema_version": 1, "root": "floating"})");
        QVERIFY2(e.find("\"fixed\" or \"feet\"") != std::string::npos, e.c_str());
        e = errorFor(R"({"schema_version": 1, "sync_reference": "tail"})");
        QVERIFY2(e.find("body location") != std::string::npos, e.c_str());
        e = errorFor(R"({"schema_version": 1, "mounting": [{"id": 9, "pitch_deg": 400}]})");
        QVERIFY2(e.find("+-180") != std::string::npos, e.c_str());
        e = errorFor(R"({"schema_version": 9})");
        QVERIFY2(e.find("bad.json") != std::string::npos, e.c_str());
        e = errorFor("not json");
        QVERIFY2(e.find("bad.json") != std::string::npos, e.c_str());
        QVERIFY_THROWS_EXCEPTION(SessionError, ProcessingSettings::load(file("none.json")));
    }

    void aSessionsSavedChoices()
    {
        const std::filesystem::path session = file("session");
        MountingSettings{{{3, MountingCorrection{0.0, 5.0, 0.0}}}}.save(
            MountingSettings::pathIn(session));
        VideoSyncSettings v;
        v.offsets["videos/side.mp4"] = 42;
        v.save(VideoSyncSettings::pathIn(session));
        const ProcessingSettings s = ProcessingSettings::ofSession(session);
        QCOMPARE(s.corrections.at(3).pitchDeg, 5.0);
        QCOMPARE(s.videoOffsets.at("videos/side.mp4"), TimeNs{42});
        QCOMPARE(s.estimator, std::string("smoother"));
        QVERIFY(ProcessingSettings::ofSession(file("empty")).corrections.empty());
    }
};

QTEST_GUILESS_MAIN(TstProcessingSettings)
#include "tst_processing_settings.moc"
