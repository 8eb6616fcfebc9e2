#pragma once
/// @file translations.h
/// The studio's user-interface language: English (the source texts), German or Romanian, from
/// translations/tofmpi_<lang>.ts compiled into the program (":/i18n/tofmpi_<lang>.qm"), plus
/// Qt's own translations of its standard dialogs and buttons when the system has them
/// (Debian's qt6-translations-l10n; Qt 6.4 ships German but no Romanian).

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace tofmpi::gui {

/// The languages the studio has translations for, besides English ("de", "ro").
QStringList availableLanguages();

/// The language for a list of UI languages in order of preference ("de-DE", "ro_RO", "en-GB"...,
/// as QLocale::uiLanguages() gives them): the first that is English or has a translation; else "en".
QString languageFor(const QStringList& uiLanguages);

/// Installs the translators for `language`: "en", "de", "ro", or "" / "system" for the first
/// of the system's UI languages that the studio has (else English). Returns the language
/// used ("en", "de" or "ro"). An unknown name sets *error and returns an empty string.
QString installTranslations(QCoreApplication& app, const QString& language, QString* error);

} // namespace tofmpi::gui
