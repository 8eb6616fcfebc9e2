#include "about_dialog.h"

#include "groundtruth/groundtruth.h"
#include "tofmpi/version.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <torch/version.h>
#include <vtkVersion.h>

namespace tofmpi::gui {

QStringList libraryVersions()
{
    QStringList list;
    list << AboutDialog::tr("Qt %1 (built with %2)").arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR));
    list << QStringLiteral("VTK %1").arg(QString::fromLatin1(vtkVersion::GetVTKVersion()));
    // "Eigen a.b.c, OpenCV x.y.z, PCL p.q.r" from the ground-truth engine.
    for (const QString& part : QString::fromStdString(engineLibraryVersions()).split(QStringLiteral(", ")))
        list << part;
    list << QStringLiteral("libtorch %1").arg(QStringLiteral(TORCH_VERSION));
    return list;
}

namespace {
QTextBrowser* browser(const QString& html, QWidget* parent)
{
    auto* b = new QTextBrowser(parent);
    b->setOpenExternalLinks(true);
    b->setHtml(html);
    return b;
}
} // namespace

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("About tofmpi studio"));
    auto* layout = new QVBoxLayout(this);
    auto* head = new QLabel(this);
    head->setTextFormat(Qt::RichText);
    head->setText(QStringLiteral("<table><tr><td><img src=':/tofmpi/tofmpi.svg' width='64' height='64'></td>"
                                 "<td style='padding-left:12px'><h2>tofmpi studio %1</h2>%2</td></tr></table>")
                      .arg(QStringLiteral(TOFMPI_VERSION), tr("Ground truth for ToF multipath planar correction")));
    layout->addWidget(head);

    about_ = tr("<p>tofmpi turns raw Time-of-Flight recordings into vetted ground truth for multipath (MPI) "
                "planar correction, and shows what a correction network does to them.</p>"
                "<p>It implements the method of <i>MPI Planar Correction of Pulse Based ToF Cameras</i> "
                "(Pop and Tamas, 2022): the floor is fitted with two-stage RANSAC, its loose inliers are "
                "projected onto the tight plane and re-projected into a ground-truth depth image; a Feature "
                "Pyramid Network trained with the paper's 3D point-cloud loss corrects depth.</p>"
                "<p>Curators review each frame here; batch jobs use the <tt>tofmpi</tt> command "
                "(see <tt>man tofmpi</tt>).</p>");
    auto* tabs = new QTabWidget(this);
    tabs->addTab(browser(about_, tabs), tr("About"));
    QString libs = QStringLiteral("<ul>");
    for (const QString& l : libraryVersions())
        libs += QStringLiteral("<li>%1</li>").arg(l.toHtmlEscaped());
    libs += QStringLiteral("</ul>");
    tabs->addTab(browser(tr("<p>tofmpi studio %1 runs on:</p>").arg(QStringLiteral(TOFMPI_VERSION)) + libs, tabs),
                 tr("Libraries"));
    QFile licence(QStringLiteral(":/tofmpi/LICENSE"));
    const QString licenceText = licence.open(QIODevice::ReadOnly) ? QString::fromUtf8(licence.readAll()) : QString();
    tabs->addTab(browser(tr("<p>tofmpi is free software under the MIT licence:</p>") + QStringLiteral("<pre>") +
                             licenceText.toHtmlEscaped() + QStringLiteral("</pre>"),
                         tabs),
                 tr("Licence"));
    layout->addWidget(tabs);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(560, 460);
}

HintsDialog::HintsDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Getting started \u2014 tofmpi studio"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(browser(
        tr("<h3>Reviewing a recording</h3><ol>"
           "<li><b>Open</b> a recording with Ctrl+O, or drop it on the window. Its review project "
           "(<tt>.tofmpi.json</tt>) is created beside it, or in <tt>~/.local/share/tofmpi/reviews/</tt> "
           "when its folder is read-only, and every decision is saved at once.</li>"
           "<li>The <b>2D panel</b> shows the raw depth beside the ground truth; the <b>3D panel</b> the "
           "point cloud with the fitted floor planes. Hover a pixel to see it in 3D; click a point in 3D "
           "to see it in 2D.</li>"
           "<li>Tune the <b>loose and tight thresholds and angles</b> in the ground-truth panel on the "
           "right; the fit updates live. Set the camera pitch first when the floor is not found.</li>"
           "<li>Press <b>A</b> to accept, <b>R</b> to reject or <b>F</b> to flag the frame; the studio "
           "steps to the next one. Ctrl+Z undoes.</li>"
           "<li><b>Shift+Right</b> jumps to the next pending frame; the frame list on the left shows "
           "each frame's status.</li></ol>"
           "<p>F1 lists every shortcut. Model &gt; Load model runs a correction model on the frames.</p>"),
        this));
    box_ = new QCheckBox(tr("Show these hints at start"), this);
    box_->setChecked(showAtStart());
    connect(box_, &QCheckBox::toggled, this, [](bool on) { setShowAtStart(on); });
    layout->addWidget(box_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(560, 440);
}

bool HintsDialog::showAtStart() { return QSettings().value(QStringLiteral("hints/showAtStart"), true).toBool(); }
void HintsDialog::setShowAtStart(bool on) { QSettings().setValue(QStringLiteral("hints/showAtStart"), on); }

} // namespace tofmpi::gui
