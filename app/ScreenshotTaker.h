#pragma once

#include <QObject>
#include <QString>

namespace inertialab {

class MainWindow;

/// `--screenshot FILE`: waits until the window has painted (and the session, if one was given,
/// has loaded or failed), renders the whole window to a PNG and quits the application with
/// exit code 0, or 1 when the session failed or the file could not be written.
class ScreenshotTaker : public QObject {
    Q_OBJECT
public:
    ScreenshotTaker(MainWindow* window, QString file, bool waitForSession);

private:
    void capture();

    MainWindow* window_;
    QString file_;
    bool sessionFailed_ = false;
};

} // namespace inertialab
