// inertialab: the workbench GUI.
#include "app/MainWindow.h"
#include "app/OpenBenchmark.h"
#include "app/PlaybackBenchmark.h"
#include "app/PoseWorkspace.h"
#include "app/ScreenshotTaker.h"
#include "app/ScrubBenchmark.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>

#include <cstdio>
#include <optional>

int main(int argc, char** argv)
{
    // VTK needs a 3.2 core profile; set it before any GL widget exists.
    QSurfaceFormat format;
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setApplicationName("InertiaLab");
    QApplication::setOrganizationName("InertiaLab");
    QApplication::setApplicationVersion(INERTIALAB_VERSION);

    QCommandLineParser parser;
    parser.setApplicationDescription("InertiaLab: inertial motion capture analysis workbench");
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption screenshot("screenshot", "Render the window to a PNG file and exit.",
                                  "FILE");
    parser.addOption(screenshot);
    QCommandLineOption empty("empty", "Start without opening the demo session.");
    parser.addOption(empty);
    QCommandLineOption time("time",
                            "With --screenshot: the time to show, seconds from the "
                            "session's start.",
                            "SECONDS");
    parser.addOption(time);
    QCommandLineOption plotChoice("plot",
                                  "What the plot shows: joints, inclination or difference "
                                  "(default: the first node's signals).",
                                  "WHAT");
    parser.addOption(plotChoice);
    QCommandLineOption benchScrub("bench-scrub",
                                  "Open the session, scrub it and print the redraw times as "
                                  "JSON (p95_ms), then exit.");
    parser.addOption(benchScrub);
    QCommandLineOption benchSteps("bench-steps", "With --bench-scrub: how many steps (300).", "N",
                                  "300");
    parser.addOption(benchSteps);
    QCommandLineOption benchPlay("bench-play",
                                 "Open the session, play it at 1x with its videos and print the "
                                 "frames painted and dropped per camera as JSON, then exit.");
    parser.addOption(benchPlay);
    QCommandLineOption benchSeconds("bench-seconds", "With --bench-play: how long to play (20).",
                                    "S", "20");
    parser.addOption(benchSeconds);
    QCommandLineOption benchOpen("bench-open",
                                 "Open the session cold, then from its disk cache, switch the "
                                 "estimator and back, and print the times as JSON (open_ms, "
                                 "open_warm_ms, first_frame_ms, switch_cached_ms, peak_rss_mb), "
                                 "then exit. Writes the session's processing/cache/.");
    parser.addOption(benchOpen);
    QCommandLineOption size("size", "The window's size, e.g. 1366x768 (default 1600x1000).", "WxH");
    parser.addOption(size);
    parser.addPositionalArgument("SESSION", "Session folder to open.", "[SESSION]");
    parser.process(app);

    inertialab::MainWindow window;
    if (parser.isSet(size)) {
        const QStringList wh = parser.value(size).split('x');
        bool okW = false;
        bool okH = false;
        const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
        const int h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
        if (!okW || !okH || w < 320 || h < 240) {
            std::fprintf(stderr,
                         "inertialab: --size wants the width and height in pixels, as "
                         "1366x768, not \"%s\"\n",
                         parser.value(size).toLocal8Bit().constData());
            return 2;
        }
        window.resize(w, h);
    }
    if (parser.isSet(plotChoice)) {
        window.poseWorkspace()->setPlotChoice(parser.value(plotChoice));
    }
    const QStringList positional = parser.positionalArguments();
    QString session = positional.isEmpty() ? QString() : positional.first();
    // Started without a session: open the bundled demo (made at build time), if it is there.
    const QString demo = QStringLiteral(INERTIALAB_DEMO_SESSION);
    if (session.isEmpty() && !parser.isSet(empty) && QFileInfo::exists(demo + "/session.json")) {
        session = demo;
    }
    if (parser.isSet(screenshot)) {
        std::optional<double> at;
        if (parser.isSet(time)) {
            bool ok = false;
            at = parser.value(time).toDouble(&ok);
            if (!ok || *at < 0.0) {
                std::fprintf(stderr,
                             "inertialab: --time wants seconds from the session's "
                             "start (a number at or above 0), not \"%s\"\n",
                             parser.value(time).toLocal8Bit().constData());
                return 2;
            }
        }
        new inertialab::ScreenshotTaker(&window, parser.value(screenshot), !session.isEmpty(), at);
    }
    inertialab::ScrubBenchmark* bench = nullptr;
    if (parser.isSet(benchScrub)) {
        if (session.isEmpty()) {
            std::fprintf(stderr, "inertialab: --bench-scrub needs a session to open\n");
            return 2;
        }
        bench = new inertialab::ScrubBenchmark(&window, parser.value(benchSteps).toInt());
    }
    bool benchmarking = bench != nullptr;
    if (parser.isSet(benchPlay)) {
        if (session.isEmpty()) {
            std::fprintf(stderr, "inertialab: --bench-play needs a session to open\n");
            return 2;
        }
        new inertialab::PlaybackBenchmark(&window, parser.value(benchSeconds).toDouble());
        benchmarking = true;
    }
    inertialab::OpenBenchmark* opening = nullptr;
    if (parser.isSet(benchOpen)) {
        if (session.isEmpty()) {
            std::fprintf(stderr, "inertialab: --bench-open needs a session to open\n");
            return 2;
        }
        opening = new inertialab::OpenBenchmark(&window, session);
        benchmarking = true;
    }
    if (!parser.isSet(screenshot) && !benchmarking) {
        window.restoreLayout(); // screenshots and benchmarks keep the default layout
    }
    window.show();
    if (opening != nullptr) {
        opening->start(); // it opens the session itself, three times
    } else if (!session.isEmpty()) {
        if (bench != nullptr) {
            bench->start();
        }
        window.openSession(session);
    }
    return QApplication::exec();
}
