// The Debian package: built with CPack from this build, checked with dpkg-deb and lintian, its
// desktop entry and AppStream metainfo validated, installed with dpkg into a scratch root, and
// the installed programs run from there.

#include "support/test_support.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Run {
    int code = -1;
    QString out, err;
};

Run run(const QString& program, const QStringList& args, int timeoutMs = 300000, const QString& cwd = {})
{
    QProcess p;
    if (!cwd.isEmpty())
        p.setWorkingDirectory(cwd);
    p.start(program, args);
    Run r;
    if (!p.waitForStarted(30000)) {
        r.err = program + ": cannot start";
        return r;
    }
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.err = program + ": timed out";
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

QString tool(const char* name)
{
    return QStandardPaths::findExecutable(QString::fromLatin1(name));
}

} // namespace

class TestPackage : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString deb_, root_, extracted_;

    /// A missing tool fails the check: packaging/setup.sh installs them all (debian-packages.txt).
    void requireTool(const char* name)
    {
        if (tool(name).isEmpty())
            QFAIL(qPrintable(QStringLiteral("%1 is not installed (apt-get install the packages of "
                                            "packaging/debian-packages.txt, or run packaging/setup.sh test)")
                                 .arg(QLatin1String(name))));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        requireTool("dpkg-deb");
        // CPack installs the build into its own staging folder under -B and packs it.
        const Run r = run(QStringLiteral(TOFMPI_CPACK),
                          {"-G", "DEB", "--config", QStringLiteral(TOFMPI_BUILD_DIR "/CPackConfig.cmake"), "-B",
                           dir_.filePath("cpack")},
                          300000, QStringLiteral(TOFMPI_BUILD_DIR));
        QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
        const QStringList debs = QDir(dir_.filePath("cpack")).entryList({"*.deb"}, QDir::Files);
        QCOMPARE(debs.size(), 1);
        deb_ = QDir(dir_.filePath("cpack")).filePath(debs.first());
        QVERIFY2(QFileInfo(deb_).fileName().startsWith("tofmpi_" TOFMPI_VERSION_STRING "-1_"), qPrintable(deb_));
        extracted_ = dir_.filePath("x");
        const Run x = run(tool("dpkg-deb"), {"-x", deb_, extracted_});
        QVERIFY2(x.code == 0, qPrintable(x.err));
    }

    void controlFields()
    {
        const Run r = run(tool("dpkg-deb"), {"--info", deb_});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        auto field = [&](const QString& name) {
            const QRegularExpression re(QStringLiteral("^ %1: (.*)$").arg(name), QRegularExpression::MultilineOption);
            return re.match(r.out).captured(1).trimmed();
        };
        QCOMPARE(field("Package"), QStringLiteral("tofmpi"));
        QCOMPARE(field("Version"), QStringLiteral(TOFMPI_VERSION_STRING "-1"));
        QCOMPARE(field("Section"), QStringLiteral("science"));
        QVERIFY2(field("Maintainer").contains(QRegularExpression("<[^@>]+@[^>]+>")), qPrintable(field("Maintainer")));
        // dpkg-shlibdeps found the runtime libraries of every program (Debian's package names,
        // without their soname versions).
        const QString depends = field("Depends");
        for (const char* package : {"libc6", "libqt6core6", "libqt6widgets6", "libqt6charts6", "libqt6opengl6",
                                    "libopencv-core", "libpcl-common", "libvtk9", "libtorch", "libpng16-16",
                                    "python3"})
            QVERIFY2(depends.contains(QLatin1String(package)),
                     qPrintable(QStringLiteral("Depends lacks %1: %2").arg(QLatin1String(package), depends)));
        QVERIFY2(field("Description").startsWith("ground truth for Time-of-Flight"), qPrintable(r.out));
    }

    void contents()
    {
        const char* files[] = {
            "usr/bin/tofmpi",
            "usr/bin/tofmpi-model",
            "usr/bin/tofmpi-studio",
            "usr/bin/tofmpi-fpn",
            "usr/share/applications/io.github.tofmpi.Studio.desktop",
            "usr/share/metainfo/io.github.tofmpi.Studio.metainfo.xml",
            "usr/share/icons/hicolor/scalable/apps/io.github.tofmpi.Studio.svg",
            "usr/share/man/man1/tofmpi.1.gz",
            "usr/share/man/man1/tofmpi-model.1.gz",
            "usr/share/man/man1/tofmpi-studio.1.gz",
            "usr/share/man/man1/tofmpi-fpn.1.gz",
            "usr/share/tofmpi/sample/room.bin",
            "usr/share/tofmpi/sample/room.bin.camera.json",
            "usr/share/tofmpi/sample/room.bin.truth.json",
            "usr/share/tofmpi/sample/room.bin.truth.bin",
            "usr/share/doc/tofmpi/copyright",
            "usr/share/doc/tofmpi/changelog.Debian.gz",
        };
        const Run r = run(tool("dpkg-deb"), {"--contents", deb_});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        for (const char* f : files) {
            QVERIFY2(r.out.contains(QStringLiteral(" ./%1").arg(QLatin1String(f))),
                     qPrintable(QStringLiteral("the package lacks /%1").arg(QLatin1String(f))));
            QVERIFY2(QFileInfo(QDir(extracted_).filePath(f)).size() > 0, f);
        }
        // Everything belongs to root and nothing is group- or world-writable.
        for (const QString& line : r.out.split('\n', Qt::SkipEmptyParts)) {
            QVERIFY2(line.contains(" root/root "), qPrintable(line));
            QVERIFY2(line.at(5) != 'w' && line.at(8) != 'w', qPrintable(line));
        }
        // The programs carry no run path into the build folder.
        if (!tool("readelf").isEmpty())
            for (const char* b : {"usr/bin/tofmpi", "usr/bin/tofmpi-model", "usr/bin/tofmpi-studio"}) {
                const Run e = run(tool("readelf"), {"-d", QDir(extracted_).filePath(b)});
                QVERIFY2(!e.out.contains("RPATH") && !e.out.contains("RUNPATH"), qPrintable(b + e.out));
            }
    }

    void lintian()
    {
        requireTool("lintian");
        const Run r = run(tool("lintian"), {"--tag-display-limit", "0", "--fail-on", "error", deb_}, 300000);
        const QStringList lines = (r.out + r.err).split('\n', Qt::SkipEmptyParts);
        QStringList errors;
        for (const QString& l : lines)
            if (l.startsWith("E: "))
                errors << l;
        if (!lines.isEmpty())
            qInfo().noquote() << "lintian:\n" + lines.join('\n');
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join('\n')));
        QVERIFY2(r.code == 0, qPrintable(QStringLiteral("lintian exited with %1: %2").arg(r.code).arg(r.err)));
    }

    void desktopEntryAndMetainfo()
    {
        requireTool("desktop-file-validate");
        requireTool("appstreamcli");
        const QString desktop = QDir(extracted_).filePath("usr/share/applications/io.github.tofmpi.Studio.desktop");
        Run r = run(tool("desktop-file-validate"), {desktop});
        QVERIFY2(r.code == 0 && !(r.out + r.err).contains("error"), qPrintable(r.out + r.err));
        r = run(tool("appstreamcli"),
                {"validate", "--no-net", QDir(extracted_).filePath("usr/share/metainfo/io.github.tofmpi.Studio.metainfo.xml")});
        QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
        // The entry starts the installed program with the installed icon.
        const QString text = QString::fromUtf8(tofmpi::test::readBytes(desktop.toStdString()));
        QVERIFY(text.contains("\nExec=tofmpi-studio %f\n"));
        QVERIFY(text.contains("\nIcon=io.github.tofmpi.Studio\n"));
    }

    void installAndRun()
    {
        requireTool("dpkg");
        // dpkg into a scratch root: its own database, the machine's libraries for the dependencies.
        root_ = dir_.filePath("root");
        QVERIFY(QDir().mkpath(root_ + "/var/lib/dpkg/info") && QDir().mkpath(root_ + "/var/lib/dpkg/updates"));
        tofmpi::test::writeBytes((root_ + "/var/lib/dpkg/status").toStdString(), {});
        const Run inst = run(tool("dpkg"), {"--root=" + root_, "--force-depends", "--force-not-root",
                                            "--force-script-chrootless", "--log=/dev/null", "-i", deb_});
        QVERIFY2(inst.code == 0, qPrintable(inst.out + inst.err));
        const Run listed = run(tool("dpkg"), {"--root=" + root_, "-s", "tofmpi"});
        QVERIFY2(listed.out.contains("Status: install ok installed"), qPrintable(listed.out + listed.err));

        const QString bin = root_ + "/usr/bin/";
        Run r = run(bin + "tofmpi", {"--version"});
        QVERIFY2(r.code == 0 && r.out.startsWith("tofmpi " TOFMPI_VERSION_STRING), qPrintable(r.out + r.err));
        // The installed sample opens, and tofmpi finds tofmpi-model beside it.
        r = run(bin + "tofmpi", {"info", root_ + "/usr/share/tofmpi/sample/room.bin", "--json"});
        QVERIFY2(r.code == 0 && r.out.contains("\"frames\": 12"), qPrintable(r.out + r.err));
        r = run(bin + "tofmpi", {"train", "--help"});
        QVERIFY2(r.code == 0 && r.out.contains("--backbone"), qPrintable(r.out + r.err));
        r = run(bin + "tofmpi-studio", {"--version"});
        QVERIFY2(r.code == 0 && r.out.contains(TOFMPI_VERSION_STRING), qPrintable(r.out + r.err));

        // Every command of `tofmpi --help` has its section in the installed man page.
        if (!tool("man").isEmpty()) {
            const Run help = run(bin + "tofmpi", {"--help"});
            QProcess man;
            man.setProcessEnvironment([] {
                auto e = QProcessEnvironment::systemEnvironment();
                e.insert("MANWIDTH", "100");
                return e;
            }());
            man.start(tool("man"), {"-l", root_ + "/usr/share/man/man1/tofmpi.1.gz"});
            QVERIFY(man.waitForFinished(60000));
            const QString page = QString::fromUtf8(man.readAllStandardOutput());
            const QRegularExpression command(QStringLiteral("^  ([a-z][a-z-]+)  "), QRegularExpression::MultilineOption);
            int n = 0;
            for (auto it = command.globalMatch(help.out); it.hasNext(); ++n) {
                const QString name = it.next().captured(1);
                if (name == "train" || name == "predict" || name == "eval")
                    continue; // tofmpi-model(1)
                QVERIFY2(page.contains("tofmpi " + name + "\n"), qPrintable("tofmpi(1) lacks " + name));
            }
            QVERIFY(n >= 12);
        }

        // Removal leaves nothing of the package behind.
        const Run rm = run(tool("dpkg"), {"--root=" + root_, "--force-depends", "--force-not-root",
                                          "--force-script-chrootless", "--log=/dev/null", "--purge", "tofmpi"});
        QVERIFY2(rm.code == 0, qPrintable(rm.out + rm.err));
        QVERIFY(!QFileInfo::exists(bin + "tofmpi"));
        QVERIFY(!QFileInfo::exists(root_ + "/usr/share/tofmpi/sample/room.bin"));
    }
};

QTEST_GUILESS_MAIN(TestPackage)
#include "test_package.moc"
