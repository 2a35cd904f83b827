// inertialab: the workbench GUI.
#include "app/MainWindow.h"
#include "app/ScreenshotTaker.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>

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
    parser.addPositionalArgument("SESSION", "Session folder to open.", "[SESSION]");
    parser.process(app);

    inertialab::MainWindow window;
    const QStringList positional = parser.positionalArguments();
    QString session = positional.isEmpty() ? QString() : positional.first();
    // Started without a session: open the bundled demo (made at build time), if it is there.
    const QString demo = QStringLiteral(INERTIALAB_DEMO_SESSION);
    if (session.isEmpty() && !parser.isSet(empty) && QFileInfo::exists(demo + "/session.json")) {
        session = demo;
    }
    if (parser.isSet(screenshot)) {
        new inertialab::ScreenshotTaker(&window, parser.value(screenshot), !session.isEmpty());
    }
    window.show();
    if (!session.isEmpty()) {
        window.openSession(session);
    }
    return QApplication::exec();
}
