// APDM Opal files (issue 23): what ApdmWriter writes in Mobility Lab's layout, ApdmReader reads
// back sample for sample; every damaged file is a sentence naming the file, the dataset or the
// sample; labels propose body locations.
#include "core/Error.h"
#include "core/io/ApdmReader.h"
#include "core/io/ApdmWriter.h"
#include "core/io/BodyLocationLabel.h"
#include "core/io/Hdf5Table.h"
#include "core/io/ReaderRegistry.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

using namespace inertialab;

namespace {

constexpr std::int64_t kUnixStartNs = 1'700'000'000'123'456'000; // whole microseconds

/// A sensor turning about z at `degS` while lying still, at `rateHz`.
ApdmSensor sensor(const std::string& id, const std::string& label, double rateHz, int samples,
                  double degS)
{
    ApdmSensor s;
    s.id = id;
    s.label = label;
    s.rateHz = rateHz;
    s.clockStartNs = kUnixStartNs;
    for (int i = 0; i < samples; ++i) {
        s.stream.time.push_back(std::llround(i * 1e9 / rateHz / 1000.0) * 1000);
        s.stream.acc.emplace_back(0.1 * std::sin(0.01 * i), -0.2, 9.81);
        s.stream.gyr.emplace_back(0.0, 0.001 * i, degS * 3.14159265358979 / 180.0);
    }
    return s;
}

/// Writes a file with HDF5 by hand, for the damaged cases ApdmWriter never makes.
class RawFile {
public:
    explicit RawFile(const std::filesystem::path& file)
        : file_(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT))
    {
    }
    ~RawFile() { H5Fclose(file_); }
    RawFile(const RawFile&) = delete;
    RawFile& operator=(const RawFile&) = delete;
    void group(const char* name)
    {
        H5Gclose(H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    }
    void table(const char* name, hsize_t rows, hsize_t cols, const std::vector<double>& values,
               hid_t memType = H5T_NATIVE_DOUBLE, hid_t fileType = H5T_IEEE_F64LE)
    {
        const hsize_t dims[2] = {rows, cols};
        const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
        const hid_t set =
            H5Dcreate2(file_, name, fileType, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (memType == H5T_NATIVE_DOUBLE) {
            H5Dwrite(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
        } else {
            std::vector<std::uint64_t> ints(values.begin(), values.end());
            H5Dwrite(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, ints.data());
        }
        H5Dclose(set);
        H5Sclose(space);
    }
    /// One sensor group with `rows` samples; `time` overrides the time stamps (us).
    void sensor(const std::string& id, hsize_t rows, std::vector<double> time = {},
                double nanAt = -1)
    {
        group(("Sensors/" + id).c_str());
        std::vector<double> acc(3 * rows, 1.0);
        if (nanAt >= 0) {
            acc[3 * static_cast<std::size_t>(nanAt)] = std::nan("");
        }
        table(("Sensors/" + id + "/Accelerometer").c_str(), rows, 3, acc);
        table(("Sensors/" + id + "/Gyroscope").c_str(), rows, 3, std::vector<double>(3 * rows));
        if (time.empty()) {
            for (hsize_t i = 0; i < rows; ++i) {
                time.push_back(1.7e15 + static_cast<double>(i) * 7812.5);
            }
        }
        table(("Sensors/" + id + "/Time").c_str(), time.size(), 1, time, H5T_NATIVE_UINT64,
              H5T_STD_U64LE);
    }

private:
    hid_t file_;
};

std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const FormatError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

class TstApdmReader : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::filesystem::path path(const char* name) const { return dir_.filePath(name).toStdString(); }

private slots:
    void whatIsWrittenIsReadBack()
    {
        const std::filesystem::path file = path("opals.h5");
        const std::vector<ApdmSensor> written = {
            sensor("XI-000101", "Left Foot", 128.0, 300, 10.0),
            sensor("XI-000102", "Right Lower Leg", 128.0, 280, -20.0),
            sensor("XI-000103", "Lumbar", 100.0, 250, 5.0)};
        ApdmWriter::write(written, file);

        QCOMPARE(ReaderRegistry::instance().find(file)->name(), std::string("APDM HDF5"));
        const std::vector<NodeRecording> all = ReaderRegistry::instance().readAll(file);
        QCOMPARE(all.size(), written.size());
        for (std::size_t k = 0; k < all.size(); ++k) {
            const NodeRecording& r = all[k];
            const ApdmSensor& w = written[k];
            QCOMPARE(r.sensor, w.id);
            QCOMPARE(r.label, w.label);
            QCOMPARE(r.format, std::string("APDM HDF5"));
            QCOMPARE(r.nominalRateHz, w.rateHz);
            QCOMPARE(r.clockStartNs, kUnixStartNs); // the shared clock: sync aligns by it
            QVERIFY(!r.raw && r.physical);
            QCOMPARE(r.size(), w.stream.size());
            double worst = 0.0;
            for (std::size_t i = 0; i < r.size(); ++i) {
                QCOMPARE(r.physical->time[i], w.stream.time[i]); // whole us survive
                worst = std::max({worst, (r.physical->acc[i] - w.stream.acc[i]).norm(),
                                  (r.physical->gyr[i] - w.stream.gyr[i]).norm()});
            }
            QVERIFY2(worst < 1e-5, qPrintable(QString::number(worst))); // float32, as APDM stores
        }
    }

    void oneSensorIsNamedByIdOrLabel()
    {
        const std::filesystem::path file = path("pick.h5");
        ApdmWriter::write({sensor("XI-1", "Left Foot", 128.0, 50, 1.0),
                           sensor("XI-2", "Right Foot", 128.0, 60, 1.0)},
                          file);
        QCOMPARE(ReaderRegistry::instance().read(file, "XI-2").size(), std::size_t(60));
        QCOMPARE(ReaderRegistry::instance().read(file, "left foot").sensor, std::string("XI-1"));
        const std::string none = errorOf([&] { ReaderRegistry::instance().read(file, "XI-9"); });
        QVERIFY2(none.find("pick.h5") != std::string::npos &&
                     none.find("has no sensor 'XI-9'; its sensors are XI-1 (Left Foot), XI-2 "
                               "(Right Foot)") != std::string::npos,
                 none.c_str());
        const std::string which = errorOf([&] { ReaderRegistry::instance().read(file); });
        QVERIFY2(which.find("holds 2 sensors") != std::string::npos &&
                     which.find("FILE:SENSOR") != std::string::npos,
                 which.c_str());
        // A file of one sensor needs no name.
        const std::filesystem::path one = path("one.h5");
        ApdmWriter::write({sensor("XI-7", "Sternum", 128.0, 40, 1.0)}, one);
        QCOMPARE(ReaderRegistry::instance().read(one).sensor, std::string("XI-7"));
    }

    void withoutASampleRateTheTimeStampsGiveIt()
    {
        const std::filesystem::path file = path("norate.h5");
        {
            RawFile f(file);
            f.group("Sensors");
            f.sensor("1234", 200);
        }
        const NodeRecording r = ReaderRegistry::instance().read(file);
        QVERIFY(std::abs(r.nominalRateHz - 128.0) < 0.01);
        QCOMPARE(r.label, std::string());
    }

    void damagedFilesAreSentences_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not hdf5") << "text"
                                  << "is not an HDF5 file";
        QTest::newRow("no Sensors") << "nosensors"
                                    << "has no group \"Sensors\"";
        QTest::newRow("empty Sensors") << "empty"
                                       << "has no sensors under \"Sensors\"";
        QTest::newRow("no gyroscope") << "nogyro"
                                      << "has no dataset \"Sensors/9/Gyroscope\"";
        QTest::newRow("rows differ") << "short"
                                     << "dataset \"Sensors/9/Time\" has 5 rows but "
                                        "\"Sensors/9/Accelerometer\" has 10";
        QTest::newRow("time backwards") << "backwards"
                                        << "sample 3: sensor '9': the time "
                                           "stamps do not advance";
        QTest::newRow("NaN") << "nan"
                             << "sample 4: sensor '9': the accelerometer or gyroscope "
                                "is not a finite number";
        QTest::newRow("two columns") << "cols"
                                     << "\"Sensors/9/Accelerometer\" has 2 columns, "
                                        "expected 3";
    }

    void damagedFilesAreSentences()
    {
        QFETCH(QString, kind);
        QFETCH(QString, expected);
        const std::filesystem::path file = path(("bad-" + kind.toStdString() + ".h5").c_str());
        if (kind == "text") {
            std::ofstream(file) << "\x89HDF\r\n\x1a\n but nothing more";
        } else {
            RawFile f(file);
            if (kind != "nosensors") {
                f.group("Sensors");
            }
            if (kind == "nogyro") {
                f.group("Sensors/9");
                f.table("Sensors/9/Accelerometer", 10, 3, std::vector<double>(30));
            } else if (kind == "short") {
                f.sensor("9", 10, std::vector<double>{1e15, 2e15, 3e15, 4e15, 5e15});
            } else if (kind == "backwards") {
                f.sensor("9", 5, std::vector<double>{1e15, 1e15 + 8e3, 1e15 + 16e3, 1e15, 1e15});
            } else if (kind == "nan") {
                f.sensor("9", 10, {}, 4);
            } else if (kind == "cols") {
                f.group("Sensors/9");
                f.table("Sensors/9/Accelerometer", 10, 2, std::vector<double>(20));
            } else if (kind == "nosensors") {
                f.group("Other");
            }
        }
        const std::string error = errorOf([&] { ApdmReader().readAll(file); });
        QVERIFY2(error.find(file.filename().string()) != std::string::npos, error.c_str());
        QVERIFY2(error.find(expected.toStdString()) != std::string::npos, error.c_str());
    }

    void aFileThatCrashesLibhdf5IsASentence_data()
    {
        QTest::addColumn<QString>("source");
        // Fuzzing finds (docs/fuzzing.md) that crash libhdf5 whoever opens them.
        QTest::newRow("BROAD's") << "broad_hdf5/libhdf5-segfaults-in-H5Dopen2-shared-message.hdf5";
        QTest::newRow("APDM's") << "apdm_hdf5/libhdf5-segfaults-in-H5G__stab_lookup.h5";
    }

    void aFileThatCrashesLibhdf5IsASentence()
    {
        QFETCH(QString, source);
        const std::filesystem::path from =
            std::filesystem::path(INERTIALAB_TEST_DATA) / "../fuzz/upstream" / source.toStdString();
        const std::filesystem::path file = path("crash.h5");
        std::filesystem::remove(file);
        std::filesystem::copy_file(from, file);
        const std::string error = errorOf([&] { ApdmReader().readAll(file); });
        QVERIFY2(error.find("crash.h5") != std::string::npos, error.c_str());
        // And the process goes on reading good files.
        const std::filesystem::path good = path("good.h5");
        ApdmWriter::write({sensor("XI-3", "Head", 128.0, 30, 1.0)}, good);
        QCOMPARE(ApdmReader().readAll(good).size(), std::size_t(1));
    }

    void labelsProposeLocations_data()
    {
        QTest::addColumn<QString>("label");
        QTest::addColumn<QString>("location"); // empty: none proposed
        // APDM Mobility Lab
        QTest::newRow("apdm foot") << "Left Foot"
                                   << "left_foot";
        QTest::newRow("apdm shank") << "Right Lower Leg"
                                    << "right_calf";
        QTest::newRow("apdm thigh") << "Left Upper Leg"
                                    << "left_thigh";
        QTest::newRow("apdm lumbar") << "Lumbar"
                                     << "pelvis";
        QTest::newRow("apdm sternum") << "Sternum"
                                      << "sternum";
        QTest::newRow("apdm wrist") << "Right Wrist"
                                    << "right_wrist";
        QTest::newRow("apdm head") << "Head"
                                   << "head";
        // Xsens MVN segment names
        QTest::newRow("xsens upper leg") << "RightUpperLeg"
                                         << "right_thigh";
        QTest::newRow("xsens forearm") << "LeftForeArm"
                                       << "left_lower_arm";
        QTest::newRow("xsens upper arm") << "RightUpperArm"
                                         << "right_upper_arm";
        QTest::newRow("xsens t8") << "T8"
                                  << "sternum";
        QTest::newRow("xsens pelvis") << "Pelvis"
                                      << "pelvis";
        QTest::newRow("xsens hand") << "LeftHand"
                                    << "left_hand";
        QTest::newRow("apdm hand") << "Right Hand"
                                   << "right_hand";
        // people's spellings
        QTest::newRow("short") << "l_thigh"
                               << "left_thigh";
        QTest::newRow("shank") << "R shank"
                               << "right_calf";
        QTest::newRow("order") << "wrist left"
                               << "left_wrist";
        QTest::newRow("waist") << "waist belt"
                               << "waist";
        // nothing of ours, or no side
        QTest::newRow("shoulder") << "RightShoulder"
                                  << "";
        QTest::newRow("no side") << "Foot"
                                 << "";
        QTest::newRow("serial") << "XI-001234"
                                << "";
    }

    void labelsProposeLocations()
    {
        QFETCH(QString, label);
        QFETCH(QString, location);
        const auto got = bodyLocationFromLabel(label.toStdString());
        QCOMPARE(got ? QString::fromStdString(std::string(toKey(*got))) : QString(), location);
    }
};

QTEST_GUILESS_MAIN(TstApdmReader)
#include "tst_apdm_reader.moc"
