// Recordings from any CSV logger (issue 23): CsvLayoutGuess and GenericCsvReader on files
// written here, in several loggers' dialects, from a known motion.
#include "core/Error.h"
#include "core/io/GenericCsvReader.h"
#include "core/io/ReaderRegistry.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

using namespace inertialab;

namespace {

/// The truth: 2 s at 100 Hz, gravity tilted a little, turning about z at up to 4 rad/s
/// (230 deg/s, a brisk arm swing).
struct Truth {
    std::vector<double> timeS;
    std::vector<Eigen::Vector3d> acc; ///< m/s^2
    std::vector<Eigen::Vector3d> gyr; ///< rad/s
};

Truth truth(double rateHz = 100.0, int samples = 200)
{
    Truth t;
    for (int i = 0; i < samples; ++i) {
        const double s = i / rateHz;
        t.timeS.push_back(s);
        t.acc.emplace_back(0.3 * std::sin(3.0 * s), -0.2, 9.78 + 0.1 * std::cos(2.0 * s));
        t.gyr.emplace_back(0.05, -0.02 * s, 4.0 * std::sin(std::numbers::pi * s));
    }
    return t;
}

struct Dialect {
    std::string preamble;           ///< lines before the names
    std::vector<std::string> names; ///< time, acc x y z, gyr x y z (time "" for none)
    char delimiter = ',';
    bool decimalComma = false;
    double timeScale = 1.0; ///< file units per second
    double timeOffset = 0.0;
    double accScale = 1.0;               ///< file units per m/s^2
    double gyrScale = 1.0;               ///< file units per rad/s
    std::vector<std::string> extraNames; ///< columns before ours, written as 0

    Dialect() = default;
    Dialect(std::string p, std::vector<std::string> n, char d = ',', bool comma = false,
            double time = 1.0, double offset = 0.0, double acc = 1.0, double gyr = 1.0,
            std::vector<std::string> extra = {})
        : preamble(std::move(p))
        , names(std::move(n))
        , delimiter(d)
        , decimalComma(comma)
        , timeScale(time)
        , timeOffset(offset)
        , accScale(acc)
        , gyrScale(gyr)
        , extraNames(std::move(extra))
    {
    }
};

std::string number(double v, bool decimalComma)
{
    std::ostringstream out;
    out.precision(15);
    out << v;
    std::string s = out.str();
    if (decimalComma) {
        std::replace(s.begin(), s.end(), '.', ',');
    }
    return s;
}

std::string write(const Truth& t, const Dialect& d)
{
    std::string text = d.preamble;
    std::vector<std::string> names = d.extraNames;
    for (const std::string& n : d.names) {
        if (!n.empty()) {
            names.push_back(n);
        }
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
        text += (i > 0 ? std::string(1, d.delimiter) : "") + names[i];
    }
    text += "\r\n";
    for (std::size_t i = 0; i < t.timeS.size(); ++i) {
        std::vector<std::string> cells(d.extraNames.size(), "0");
        if (!d.names[0].empty()) {
            cells.push_back(number(t.timeS[i] * d.timeScale + d.timeOffset, d.decimalComma));
        }
        for (int a = 0; a < 3; ++a) {
            cells.push_back(number(t.acc[i][a] * d.accScale, d.decimalComma));
        }
        for (int a = 0; a < 3; ++a) {
            cells.push_back(number(t.gyr[i][a] * d.gyrScale, d.decimalComma));
        }
        for (std::size_t c = 0; c < cells.size(); ++c) {
            text += (c > 0 ? std::string(1, d.delimiter) : "") + cells[c];
        }
        text += "\r\n";
    }
    return text;
}

void compare(const NodeRecording& r, const Truth& t)
{
    QVERIFY(r.physical.has_value());
    QCOMPARE(r.physical->size(), t.timeS.size());
    for (std::size_t i = 0; i < t.timeS.size(); ++i) {
        QVERIFY2(std::abs(toSeconds(r.physical->time[i]) - t.timeS[i]) < 1e-6,
                 qPrintable(QString::number(i)));
        QVERIFY((r.physical->acc[i] - t.acc[i]).norm() < 1e-6);
        QVERIFY((r.physical->gyr[i] - t.gyr[i]).norm() < 1e-6);
    }
    QVERIFY(std::abs(r.nominalRateHz - 100.0) < 1e-6);
}

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const FormatError& e) {
        return e.what();
    }
    return "";
}

} // namespace

class TstGenericCsvReader : public QObject {
    Q_OBJECT
private slots:
    void dialectsOfCommonLoggersAreReadUnaided_data()
    {
        QTest::addColumn<int>("which");
        QTest::newRow("units in brackets") << 0;
        QTest::newRow("semicolons, decimal comma, ms, g, dps") << 1;
        QTest::newRow("tabs, short names, units from the numbers") << 2;
        QTest::newRow("a preamble, Xsens-like names and microseconds") << 3;
        QTest::newRow("Unix time in ms, camel case, free acceleration first") << 4;
    }
    void dialectsOfCommonLoggersAreReadUnaided()
    {
        QFETCH(int, which);
        const Truth t = truth();
        std::vector<Dialect> dialects(5);
        dialects[0].names = {"time (s)",
                             "Accelerometer X [m/s^2]",
                             "Accelerometer Y [m/s^2]",
                             "Accelerometer Z [m/s^2]",
                             "Gyroscope X [rad/s]",
                             "Gyroscope Y [rad/s]",
                             "Gyroscope Z [rad/s]"};
        dialects[1] = {"",
                       {"Timestamp (ms)", "AccX (g)", "AccY (g)", "AccZ (g)", "GyrX (dps)",
                        "GyrY (dps)", "GyrZ (dps)"},
                       ';',
                       true,
                       1000.0,
                       0.0,
                       1.0 / kStandardGravity,
                       kDeg};
        dialects[2] = {"",
                       {"t", "ax", "ay", "az", "gx", "gy", "gz"},
                       '\t',
                       false,
                       1.0,
                       0.0,
                       1.0 / kStandardGravity,
                       kDeg};
        dialects[3] = {"// DOT Export\n// Firmware 2.6.0\n",
                       {"SampleTimeFine", "Acc_X", "Acc_Y", "Acc_Z", "Gyr_X", "Gyr_Y", "Gyr_Z"},
                       ',',
                       false,
                       1e6,
                       4.1e9,
                       1.0,
                       kDeg,
                       {"PacketCounter"}};
        dialects[4] = {
            "",
            {"timestampMs", "accX_m_s2", "accY_m_s2", "accZ_m_s2", "gyroX", "gyroY", "gyroZ"},
            ',',
            false,
            1000.0,
            1.7e12,
            1.0,
            1.0 / 1.0,
            {"freeAccX", "freeAccY", "freeAccZ"}};
        // Dialect 4's gyroscope is rad/s and says so nowhere: its names need the unit.
        dialects[4].names[4] = "gyroX_rad_s";
        dialects[4].names[5] = "gyroY_rad_s";
        dialects[4].names[6] = "gyroZ_rad_s";

        const std::string text = write(t, dialects[static_cast<std::size_t>(which)]);
        const CsvLayoutGuess guess = CsvLayoutGuess::of(text);
        QVERIFY2(guess.layout.has_value(), guess.problem.c_str());
        const NodeRecording r = GenericCsvReader::parse(text, "logger.csv");
        compare(r, t);
        QCOMPARE(r.format, std::string("CSV"));
        if (which == 4) {
            QCOMPARE(r.clockStartNs, std::int64_t(1'700'000'000'000'000'000));
        } else {
            QCOMPARE(r.clockStartNs, std::int64_t(0));
        }
        // What came from the numbers is said, and only that.
        QCOMPARE(guess.notes.empty(), which == 0 || which == 1 || which == 4);
        // The guessed layout survives session.json.
        QCOMPARE(CsvLayout::fromJson(guess.layout->toJson(), "session.json", "nodes[0].csv"),
                 *guess.layout);
    }

    void aLayoutReadsWhatCannotBeGuessed()
    {
        const Truth t = truth();
        Dialect d{"", {"", "c1", "c2", "c3", "c4", "c5", "c6"}};
        const std::string text = write(t, d);
        // No time column and no units anywhere: the guess says what is missing.
        const CsvLayoutGuess guess = CsvLayoutGuess::of(text);
        QVERIFY(!guess.layout);
        QVERIFY2(guess.problem.find("no accelerometer x, y and z") != std::string::npos,
                 guess.problem.c_str());
        const nlohmann::json layout = {
            {"rate_hz", 100},
            {"accelerometer", {{"columns", {"c1", "c2", "c3"}}, {"unit", "m/s^2"}}},
            {"gyroscope", {{"columns", {4, 5, 6}}, {"unit", "rad/s"}}}};
        compare(GenericCsvReader::parse(text, "x.csv",
                                        CsvLayout::fromJson(layout, "session.json", "csv")),
                t);
    }

    void anAmbiguousGyroscopeUnitIsAskedFor()
    {
        Truth t = truth();
        for (auto& w : t.gyr) {
            w *= 0.01; // nearly still: rad/s and deg/s both plausible
        }
        const std::string text = write(
            t, Dialect("", {"time", "acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z"}));
        const std::string error = errorOf([&] { GenericCsvReader::parse(text, "still.csv"); });
        QVERIFY2(error.find("still.csv") == 0, error.c_str());
        QVERIFY2(error.find("could be rad/s or deg/s; say which") != std::string::npos,
                 error.c_str());
    }

    void badRowsAreNamedByLineAndColumn()
    {
        const Truth t = truth();
        const Dialect d{
            "",
            {"time_s", "acc_x_g", "acc_y_g", "acc_z_g", "gyr_x_dps", "gyr_y_dps", "gyr_z_dps"},
            ',',
            false,
            1.0,
            0.0,
            1.0 / kStandardGravity,
            kDeg};
        std::string text = write(t, d);
        const CsvLayout layout = *CsvLayoutGuess::of(text).layout;
        auto lineStart = [&](int line) {
            std::size_t at = 0;
            for (int i = 1; i < line; ++i) {
                at = text.find('\n', at) + 1;
            }
            return at;
        };
        std::string broken = text;
        broken.replace(lineStart(12), broken.find(',', lineStart(12)) - lineStart(12), "0.05");
        QVERIFY(errorOf([&] {
                    GenericCsvReader::parse(broken, "n.csv", layout);
                }).starts_with("n.csv, line 12: the time does not increase"));
        broken = text;
        const std::size_t cell = broken.find(',', lineStart(40)) + 1;
        broken.replace(cell, broken.find(',', cell) - cell, "1.2.3");
        QVERIFY(errorOf([&] {
                    GenericCsvReader::parse(broken, "n.csv", layout);
                }).starts_with("n.csv, line 40: the 'acc_x_g' value '1.2.3' is not a number."));
        broken = text;
        broken.insert(lineStart(7), "1,2\r\n");
        QVERIFY(errorOf([&] {
                    GenericCsvReader::parse(broken, "n.csv", layout);
                }).starts_with("n.csv, line 7: expected at least 7 values but found 2."));
        CsvLayout renamed = layout;
        renamed.gyr[1].name = "gyr_y";
        QVERIFY(errorOf([&] {
                    GenericCsvReader::parse(text, "n.csv", renamed);
                }).starts_with("n.csv, line 1: has no column named 'gyr_y'"));
        // A battery that died mid-row: the rows before it are the recording.
        std::string cut = text.substr(0, lineStart(150) + 9);
        const NodeRecording r = GenericCsvReader::parse(cut, "n.csv", layout);
        QCOMPARE(r.cutOffLine, std::int64_t(150));
        QCOMPARE(r.physical->size(), std::size_t(148));
        // A time unit that gives an impossible rate.
        CsvLayout wrongUnit = layout;
        wrongUnit.timeUnit = CsvTimeUnit::Milliseconds;
        QVERIFY(errorOf([&] {
                    GenericCsvReader::parse(text, "n.csv", wrongUnit);
                }).find("the time's unit is likely not ms") != std::string::npos);
    }

    void badLayoutsAreNamedByKey()
    {
        const nlohmann::json good = {
            {"time", {{"column", "t"}, {"unit", "ms"}}},
            {"accelerometer", {{"columns", {"ax", "ay", "az"}}, {"unit", "g"}}},
            {"gyroscope", {{"columns", {"gx", "gy", "gz"}}, {"unit", "deg/s"}}}};
        QCOMPARE(CsvLayout::fromJson(good, "s.json", "k").timeUnit, CsvTimeUnit::Milliseconds);
        auto error = [&](const std::function<void(nlohmann::json&)>& change) {
            nlohmann::json j = good;
            change(j);
            return errorOf([&] { CsvLayout::fromJson(j, "s.json", "nodes[1].csv"); });
        };
        QCOMPARE(error([](nlohmann::json& j) { j["gyroscope"]["unit"] = "rpm"; }),
                 std::string("s.json: 'nodes[1].csv.gyroscope.unit' is 'rpm'; expected one of "
                             "'rad/s', 'deg/s'."));
        QVERIFY(error([](nlohmann::json& j) {
                    j["accelerometer"]["columns"] = {"ax", "ay"};
                }).find("'nodes[1].csv.accelerometer.columns' must list three") !=
                std::string::npos);
        QVERIFY(error([](nlohmann::json& j) { j.erase("time"); }).find("or a 'rate_hz'") !=
                std::string::npos);
        QVERIFY(error([](nlohmann::json& j) {
                    j["accelerometer"]["columns"][0] = 0;
                }).find("columns[0]' must be a column's name or its number") != std::string::npos);
        QVERIFY(error([](nlohmann::json& j) {
                    j["delimiter"] = ",";
                    j["decimal_comma"] = true;
                }).find("a decimal comma and a comma") != std::string::npos);
    }

    void theRegistryKnowsEachFormatByItsHeader()
    {
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();
        const Truth t = truth();
        std::ofstream(folder / "logger.csv")
            << write(t, Dialect("", {"time (s)", "acc_x (m/s^2)", "acc_y (m/s^2)", "acc_z (m/s^2)",
                                     "gyr_x (rad/s)", "gyr_y (rad/s)", "gyr_z (rad/s)"}));
        std::ofstream(folder / "shimmer.csv")
            << "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z\n1,2048,2048,2311,1843,"
               "1843,1843\n656,2048,2048,2311,1843,1843,1843\n";
        const ReaderRegistry& registry = ReaderRegistry::instance();
        QCOMPARE(registry.find(folder / "logger.csv")->name(), std::string("CSV"));
        QCOMPARE(registry.find(folder / "shimmer.csv")->name(), std::string("SHIMMER CSV"));
        compare(registry.read(folder / "logger.csv"), t);
    }
};

QTEST_GUILESS_MAIN(TstGenericCsvReader)
#include "tst_generic_csv_reader.moc"
