// Where the review project of a recording lives (see project.h).

#include "review/project.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#if defined(__unix__)
#include <unistd.h>
#endif

namespace tofmpi {

std::string reviewProjectPathFor(const std::string& recordingPath, std::string* note)
{
    const QString recording = QString::fromStdString(recordingPath);
    const QString standard = QString::fromStdString(ReviewProject::defaultPath(recordingPath));
    const QFileInfo folder(QFileInfo(standard).absolutePath());
    // A folder without any write permission bit (read-only media, shared data) keeps its
    // recordings untouched even for root: the project then lives in the user's data folder.
    // (WriteUser is left out: Qt asks access(2) for it, which always allows root.)
    // A read-only mount, or a folder this user cannot write to, counts too.
    bool readOnly =
        !(folder.permissions() & (QFileDevice::WriteOwner | QFileDevice::WriteGroup | QFileDevice::WriteOther));
#if defined(__unix__)
    if (!readOnly && folder.exists())
        readOnly = ::access(QFile::encodeName(folder.absoluteFilePath()).constData(), W_OK) != 0;
#endif
    if (QFileInfo::exists(standard) || !readOnly)
        return standard.toStdString();
    const QString abs = QFileInfo(recording).absoluteFilePath();
    const QString tag = QString::fromLatin1(
        QCryptographicHash::hash(abs.toUtf8(), QCryptographicHash::Sha1).toHex().left(10));
    QString base = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    if (base.isEmpty())
        base = QDir::homePath() + QStringLiteral("/.local/share");
    const QString dir = QDir(base).filePath(QStringLiteral("tofmpi/reviews"));
    const QString path =
        QDir(dir).filePath(QStringLiteral("%1-%2.tofmpi.json").arg(QFileInfo(recording).fileName(), tag));
    if (note)
        *note = "the recording's folder is read-only: the review project is kept in " + path.toStdString();
    QDir().mkpath(dir);
    return path.toStdString();
}

} // namespace tofmpi
