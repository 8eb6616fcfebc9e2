// The layering rule: tofmpi_core and the tofmpi CLI never link Qt Gui / Widgets, Qt5 or VTK
// (directly or through dependencies), and core/ never includes their headers.

#include "support/test_support.h"

#include <QDirIterator>
#include <QProcess>
#include <QRegularExpression>

namespace {
// (Plain string literals: moc does not parse raw strings.)
const QRegularExpression kForbiddenLib("(libQt6(Gui|Widgets|OpenGL)|libQt5|libvtk)[^ ]*");
const QRegularExpression kForbiddenTarget("(Qt6::(Gui|Widgets|OpenGL\\w*)|Qt5::|VTK::|vtk\\w+)");
}

class TestLayering : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void coreLinkInterfaceIsClean()
    {
        for (const char* name : {"tofmpi_core.links", "tofmpi.links"}) {
            const QString text = QString::fromUtf8(
                tofmpi::test::readBytes(QString(TOFMPI_LINKS_DIR "/%1").arg(name).toStdString()));
            QVERIFY2(!text.isEmpty(), name);
            const auto m = kForbiddenTarget.match(text);
            QVERIFY2(!m.hasMatch(), qPrintable(QString("%1 links %2").arg(name, m.captured(0))));
        }
    }

    void cliBinaryLoadsNoGuiOrVtk()
    {
        QProcess ldd;
        ldd.start("ldd", {TOFMPI_CLI});
        QVERIFY(ldd.waitForFinished(30000));
        const QString out = QString::fromLocal8Bit(ldd.readAllStandardOutput());
        QVERIFY2(out.contains("libQt6Core"), qPrintable(out));
        const auto m = kForbiddenLib.match(out);
        QVERIFY2(!m.hasMatch(), qPrintable("tofmpi loads " + m.captured(0)));
    }

    void coreSourcesIncludeNoGuiHeaders()
    {
        const QRegularExpression inc(
            "#\\s*include\\s*[<\"](QtWidgets|QtGui|QWidget|QMainWindow|QOpenGL\\w*|QApplication|"
            "QGuiApplication|QImage|QPainter|vtk\\w*)[>\".]");
        QDirIterator it(TOFMPI_SOURCE_DIR "/core", {"*.h", "*.cpp", "*.in"}, QDir::Files,
                        QDirIterator::Subdirectories);
        int files = 0;
        while (it.hasNext()) {
            const QString f = it.next();
            ++files;
            const QString text = QString::fromUtf8(tofmpi::test::readBytes(f.toStdString()));
            const auto m = inc.match(text);
            QVERIFY2(!m.hasMatch(), qPrintable(f + " includes " + m.captured(1)));
        }
        QVERIFY(files > 10);
    }
};

QTEST_GUILESS_MAIN(TestLayering)
#include "test_layering.moc"
