// The studio in German and Romanian: the translators of installTranslations(), the menu titles
// and dialogs of a real main window in each language, --lang on the studio's command line, and
// the translation catalogues: every text that lupdate finds in the sources is translated and
// finished in translations/tofmpi_{de,ro}.ts.

#include "about_dialog.h"
#include "main_window.h"
#include "translations.h"
#include "vtk_view_widget.h"

#include "support/gui_test_support.h"

#include "synth/synth.h"

#include <QApplication>
#include <QMenuBar>
#include <QCheckBox>
#include <QProcess>
#include <QTextBrowser>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <map>

using tofmpi::gui::MainWindow;

namespace {

QStringList menuTitles(const MainWindow& w)
{
    QStringList titles;
    for (QAction* a : w.menuBar()->actions())
        titles << a->text();
    return titles;
}

/// context + 0x1f + source text -> (translation, finished) of every message of a .ts file.
std::map<QString, std::pair<QString, bool>> readTs(const QString& path)
{
    std::map<QString, std::pair<QString, bool>> out;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return out;
    QXmlStreamReader xml(&f);
    QString context, source, translation;
    bool finished = true;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            if (xml.name() == QLatin1String("name"))
                context = xml.readElementText();
            else if (xml.name() == QLatin1String("source"))
                source = xml.readElementText();
            else if (xml.name() == QLatin1String("translation")) {
                finished = xml.attributes().value(QLatin1String("type")).isEmpty();
                translation = xml.readElementText(QXmlStreamReader::IncludeChildElements); // plural forms too
            }
        } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
            out[context + QChar(0x1f) + source] = {translation, finished};
        }
    }
    if (xml.hasError())
        out.clear();
    return out;
}

} // namespace

class TestI18n : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString recording_;

private Q_SLOTS:
    /// Called by QTEST_MAIN before the QApplication exists.
    void initMain() { tofmpi::test::initGuiTestProcess(); }

    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        tofmpi::SynthParams p;
        p.width = 160, p.height = 120, p.frames = 2, p.pitchDeg = 10;
        recording_ = dir_.filePath("room.bin");
        tofmpi::synthesizeRecording(recording_.toStdString(), p);
    }

    void cleanup()
    {
        QString error;
        QCOMPARE(tofmpi::gui::installTranslations(*qApp, QStringLiteral("en"), &error), QStringLiteral("en"));
    }

    void menusInEachLanguage_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QStringList>("menus");
        QTest::addColumn<QString>("aboutTitle");
        QTest::newRow("en") << "en"
                            << QStringList{"&File", "&Edit", "&Review", "F&rame", "&View", "&Model", "&Help"}
                            << "About tofmpi studio";
        QTest::newRow("de") << "de"
                            << QStringList{"&Datei", "&Bearbeiten", "&Prüfung", "B&ild", "&Ansicht", "&Modell",
                                           "&Hilfe"}
                            << "";
        QTest::newRow("ro") << "ro"
                            << QStringList{"&Fișier", "&Editare", "&Verificare", "&Cadru", "&Vizualizare", "&Model",
                                           "&Ajutor"}
                            << "";
    }

    void menusInEachLanguage()
    {
        QFETCH(QString, lang);
        QFETCH(QStringList, menus);
        QFETCH(QString, aboutTitle);
        QString error;
        QCOMPARE(tofmpi::gui::installTranslations(*qApp, lang, &error), lang);
        MainWindow w;
        w.resize(1280, 800);
        QString openError;
        QVERIFY2(w.openRecording(recording_, &openError), qPrintable(openError));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(menuTitles(w), menus);
        tofmpi::gui::AboutDialog about(&w);
        if (aboutTitle.isEmpty())
            QVERIFY2(about.windowTitle() != QLatin1String("About tofmpi studio"), qPrintable(about.windowTitle()));
        else
            QCOMPARE(about.windowTitle(), aboutTitle);
        // The keyboard help is in the language too (its action texts come from the menus).
        if (lang != QLatin1String("en"))
            QVERIFY(!w.shortcutsText().contains(QLatin1String("Accept frame")));
        QTRY_VERIFY_WITH_TIMEOUT(w.result() != nullptr, 20000);
        QTest::qWait(200);
        tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w),
                                     QStringLiteral("studio-%1.png").arg(lang));
    }

    void aboutAndHints()
    {
        const QStringList libs = tofmpi::gui::libraryVersions();
        for (const char* prefix : {"Qt 6.", "VTK 9.", "Eigen 3.", "OpenCV 4.", "PCL 1.", "libtorch 1."}) {
            bool found = false;
            for (const QString& l : libs)
                found = found || l.startsWith(QLatin1String(prefix));
            QVERIFY2(found, qPrintable(QStringLiteral("no %1 in %2").arg(QLatin1String(prefix), libs.join(", "))));
        }
        tofmpi::gui::AboutDialog about;
        QVERIFY(about.aboutText().contains(QLatin1String("Pop and Tamas")));
        QString all;
        for (QTextBrowser* b : about.findChildren<QTextBrowser*>())
            all += b->toPlainText();
        QVERIFY2(all.contains(QLatin1String("Permission is hereby granted")), "the licence text is missing");
        QVERIFY(all.contains(QLatin1String("VTK 9.")));
        about.show();
        QVERIFY(QTest::qWaitForWindowExposed(&about));
        tofmpi::test::saveScreenshot(about.grab().toImage(), QStringLiteral("about.png"));

        // First start: the hints come up (not modal); unticked, they stay away on the next start.
        tofmpi::gui::HintsDialog::setShowAtStart(true);
        {
            MainWindow w;
            w.show();
            w.showHintsIfFirstStart();
            auto* hints = w.findChild<tofmpi::gui::HintsDialog*>();
            QVERIFY(hints && hints->isVisible() && !hints->isModal());
            QVERIFY(QTest::qWaitForWindowExposed(hints));
            tofmpi::test::saveScreenshot(hints->grab().toImage(), QStringLiteral("hints.png"));
            hints->showAtStartBox()->setChecked(false);
            QVERIFY(!tofmpi::gui::HintsDialog::showAtStart());
        }
        MainWindow again;
        again.show();
        again.showHintsIfFirstStart();
        QVERIFY(!again.findChild<tofmpi::gui::HintsDialog*>());
        // Help > Getting started shows them whenever asked.
        again.showHints();
        QVERIFY(again.findChild<tofmpi::gui::HintsDialog*>());
    }

    void systemLocale()
    {
        using tofmpi::gui::languageFor;
        QCOMPARE(languageFor({"de-DE", "en-US"}), QStringLiteral("de"));
        QCOMPARE(languageFor({"ro_RO"}), QStringLiteral("ro"));
        QCOMPARE(languageFor({"fr-FR", "ro-RO", "de"}), QStringLiteral("ro"));
        QCOMPARE(languageFor({"en-GB", "de-DE"}), QStringLiteral("en"));
        QCOMPARE(languageFor({"fr-FR"}), QStringLiteral("en"));
        QCOMPARE(languageFor({}), QStringLiteral("en"));
        // "system" and "" follow the system's languages.
        QString error;
        const QString expected = languageFor(QLocale::system().uiLanguages());
        QCOMPARE(tofmpi::gui::installTranslations(*qApp, QStringLiteral("system"), &error), expected);
        QCOMPARE(tofmpi::gui::installTranslations(*qApp, QString(), &error), expected);
    }

    void unknownLanguage()
    {
        QString error;
        QVERIFY(tofmpi::gui::installTranslations(*qApp, QStringLiteral("xx"), &error).isEmpty());
        QVERIFY2(error.contains(QLatin1String("'xx'")) && error.contains(QLatin1String("de")), qPrintable(error));
    }

    void studioLangOption()
    {
        QProcess p;
        p.start(QStringLiteral(TOFMPI_STUDIO), {"--lang", "xx", recording_});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(p.readAllStandardError().contains("unknown language 'xx'"), "no message about the language");

        p.start(QStringLiteral(TOFMPI_STUDIO),
                {"--lang", "de", "--screenshot", dir_.filePath("de.png"), recording_});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QVERIFY(QImage(dir_.filePath("de.png")).width() > 100);
    }

    /// Every text that lupdate finds in the studio's sources has a finished translation, and
    /// the catalogues hold nothing else.
    void cataloguesComplete()
    {
        for (const char* lang : {"de", "ro"}) {
            const QString fresh = dir_.filePath(QStringLiteral("fresh_%1.ts").arg(QLatin1String(lang)));
            QStringList args = QString::fromUtf8(tofmpi::test::readBytes(TOFMPI_TS_SOURCES_FILE))
                                   .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
            args << "-no-obsolete" << "-locations" << "none" << "-silent" << "-ts" << fresh;
            QProcess lupdate;
            lupdate.start(QStringLiteral(TOFMPI_LUPDATE), args);
            QVERIFY(lupdate.waitForFinished(120000));
            QVERIFY2(lupdate.exitCode() == 0, lupdate.readAllStandardError().constData());
            const auto sources = readTs(fresh);
            const QString committedPath =
                QStringLiteral(TOFMPI_SOURCE_DIR "/translations/tofmpi_%1.ts").arg(QLatin1String(lang));
            const auto committed = readTs(committedPath);
            QVERIFY2(sources.size() > 250, qPrintable(fresh));
            QStringList missing, unfinished, stale;
            for (const auto& [key, value] : sources) {
                const auto it = committed.find(key);
                if (it == committed.end())
                    missing << QString(key).replace(QChar(0x1f), QLatin1String(": "));
                else if (!it->second.second || it->second.first.isEmpty())
                    unfinished << QString(key).replace(QChar(0x1f), QLatin1String(": "));
            }
            for (const auto& [key, value] : committed)
                if (!sources.count(key))
                    stale << QString(key).replace(QChar(0x1f), QLatin1String(": "));
            QVERIFY2(missing.isEmpty(), qPrintable(committedPath + " lacks (run the update_translations target): " +
                                                   missing.join(QLatin1String(" | "))));
            QVERIFY2(unfinished.isEmpty(), qPrintable(committedPath + " has unfinished: " +
                                                      unfinished.join(QLatin1String(" | "))));
            QVERIFY2(stale.isEmpty(), qPrintable(committedPath + " has texts no longer in the sources: " +
                                                 stale.join(QLatin1String(" | "))));
        }
    }
};

QTEST_MAIN(TestI18n)
#include "test_i18n.moc"
