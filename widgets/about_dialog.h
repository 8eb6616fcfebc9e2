#pragma once
/// @file about_dialog.h
/// Help > About: the version, what the tool is for, the libraries it runs on (with their
/// versions, as built and as loaded) and the licence; and Help > Getting started: the hints a
/// new curator sees on the first start (until "Show at start" is unticked).

#include <QDialog>
#include <QString>
#include <QStringList>

class QCheckBox;

namespace tofmpi::gui {

/// "Name version" of every library the studio uses (Qt, VTK, PCL, Eigen, OpenCV, libtorch).
QStringList libraryVersions();

class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);
    /// The text of the first tab (version and purpose), for the tests.
    QString aboutText() const { return about_; }

private:
    QString about_;
};

class HintsDialog : public QDialog {
    Q_OBJECT
public:
    explicit HintsDialog(QWidget* parent = nullptr);
    /// Whether the hints are shown at start (QSettings "hints/showAtStart", default true).
    static bool showAtStart();
    static void setShowAtStart(bool on);
    QCheckBox* showAtStartBox() const { return box_; }

private:
    QCheckBox* box_ = nullptr;
};

} // namespace tofmpi::gui
