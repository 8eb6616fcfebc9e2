#include "translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace tofmpi::gui {

QStringList availableLanguages() { return {QStringLiteral("de"), QStringLiteral("ro")}; }

QString languageFor(const QStringList& uiLanguages)
{
    for (const QString& ui : uiLanguages) {
        const QString code = ui.section(QLatin1Char('-'), 0, 0).section(QLatin1Char('_'), 0, 0).toLower();
        if (code == QLatin1String("en") || availableLanguages().contains(code))
            return code;
    }
    return QStringLiteral("en");
}

QString installTranslations(QCoreApplication& app, const QString& language, QString* error)
{
    QString lang = language.trimmed().toLower();
    if (lang.isEmpty() || lang == QLatin1String("system"))
        lang = languageFor(QLocale::system().uiLanguages());
    if (lang != QLatin1String("en") && !availableLanguages().contains(lang)) {
        if (error)
            *error = QCoreApplication::translate("Translations", "unknown language '%1' (en, de, ro or system)")
                         .arg(language);
        return {};
    }
    // A second call replaces the translators of the first.
    for (QTranslator* old : app.findChildren<QTranslator*>(QStringLiteral("tofmpi-translator"),
                                                           Qt::FindDirectChildrenOnly)) {
        QCoreApplication::removeTranslator(old);
        delete old;
    }
    if (lang == QLatin1String("en"))
        return lang; // the system's number and date formats stay
    QLocale::setDefault(QLocale(lang));
    auto install = [&app](const QString& file, const QString& dir) {
        auto* t = new QTranslator(&app);
        t->setObjectName(QStringLiteral("tofmpi-translator"));
        if (t->load(file, dir))
            QCoreApplication::installTranslator(t);
        else
            delete t;
    };
    install(QStringLiteral(":/i18n/tofmpi_%1.qm").arg(lang), {});
    install(QStringLiteral("qtbase_%1").arg(lang), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    return lang;
}

} // namespace tofmpi::gui
