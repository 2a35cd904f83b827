#pragma once

#include <QApplication>
#include <QSurfaceFormat>
#include <QtTest>

/// main() for a QtTest of the workbench: the OpenGL 3.2 core format the 3D view needs is the
/// default before the application starts.
#define INERTIALAB_GUI_TEST_MAIN(TestClass)                                                        \
    int main(int argc, char** argv)                                                                \
    {                                                                                              \
        QSurfaceFormat format;                                                                     \
        format.setVersion(3, 2);                                                                   \
        format.setProfile(QSurfaceFormat::CoreProfile);                                            \
        format.setDepthBufferSize(24);                                                             \
        QSurfaceFormat::setDefaultFormat(format);                                                  \
        QApplication app(argc, argv);                                                              \
        TestClass test;                                                                            \
        return QTest::qExec(&test, argc, argv);                                                    \
    }
