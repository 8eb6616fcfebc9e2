// MainWindow: the menus and their actions, the keyboard (shortcuts, the help dialog, keys
// that reach the window without a shortcut firing), and what is kept in QSettings (recent
// files, window layout, view choices).

#include "main_window.h"

#include "frame_browser.h"

#include "about_dialog.h"
#include "cloud_view.h"
#include "depth_view.h"
#include "histogram_dialog.h"
#include "model_runner.h"
#include "view_panels.h"

#include "tofmpi/version.h"

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QKeyEvent>
#include <QMenuBar>
#include <QMessageBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QSettings>
#include <QTableView>
#include <QStatusBar>
#include <QSplitter>
#include <QTextBrowser>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace tofmpi::gui {

namespace {
constexpr int kMaxRecent = 10;
const char* const kRecentKey = "recentFiles";
} // namespace

void MainWindow::createActions()
{
    auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, auto slot,
                      QList<QAction*>* group = nullptr) {
        QAction* a = menu->addAction(text);
        if (!key.isEmpty())
            a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        addAction(a); // the window's shortcuts work wherever the focus is
        if (group)
            group->append(a);
        return a;
    };
    QMenu* file = menuBar()->addMenu(tr("&File"));
    add(file, tr("&Open recording..."), QKeySequence::Open, &MainWindow::chooseRecording);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    add(file, tr("Recording &info"), QKeySequence(Qt::CTRL | Qt::Key_I), &MainWindow::showRecordingInfo,
        &recordingActions_);
    add(file, tr("&Camera intrinsics..."), QKeySequence(Qt::CTRL | Qt::Key_K), &MainWindow::editCamera,
        &recordingActions_);
    file->addSeparator();
    QAction* quit = add(file, tr("&Quit"), QKeySequence::Quit, &QWidget::close);
    quit->setMenuRole(QAction::QuitRole);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    addAction(undo);
    addAction(redo);

    QMenu* review = menuBar()->addMenu(tr("&Review"));
    add(review, tr("&Accept frame"), QKeySequence(Qt::Key_A), &MainWindow::accept, &reviewActions_);
    add(review, tr("&Reject frame"), QKeySequence(Qt::Key_R), &MainWindow::reject, &reviewActions_);
    add(review, tr("&Flag frame..."), QKeySequence(Qt::Key_F), &MainWindow::flag, &reviewActions_);
    add(review, tr("Edit &note..."), QKeySequence(Qt::Key_N), &MainWindow::editNote, &reviewActions_);
    review->addSeparator();
    add(review, tr("&Copy parameters from previous frame"), QKeySequence(Qt::Key_P),
        &MainWindow::copyFromPrevious, &reviewActions_);
    add(review, tr("Apply parameters to &following pending frames"), QKeySequence(),
        &MainWindow::applyToFollowing, &reviewActions_);
    add(review, tr("Use the &default parameters"), QKeySequence(), &MainWindow::resetToDefaults,
        &reviewActions_);
    add(review, tr("&Make these parameters the project's defaults"), QKeySequence(),
        &MainWindow::makeDefaults, &reviewActions_);
    review->addSeparator();
    advanceAction_ = review->addAction(tr("Ad&vance after decision"));
    advanceAction_->setCheckable(true);
    advanceAction_->setChecked(true);

    QMenu* frame = menuBar()->addMenu(tr("F&rame"));
    add(frame, tr("&Previous"), QKeySequence(Qt::Key_Left), &MainWindow::previousFrame, &recordingActions_);
    add(frame, tr("&Next"), QKeySequence(Qt::Key_Right), &MainWindow::nextFrame, &recordingActions_);
    add(frame, tr("Next p&ending"), QKeySequence(Qt::SHIFT | Qt::Key_Right), &MainWindow::nextPending,
        &reviewActions_);
    add(frame, tr("&First"), QKeySequence(Qt::Key_Home), &MainWindow::firstFrame, &recordingActions_);
    add(frame, tr("&Last"), QKeySequence(Qt::Key_End), &MainWindow::lastFrame, &recordingActions_);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    add(view, tr("&Toggle raw / ground truth (single view)"), QKeySequence(Qt::Key_T),
        [this] { depthPanel_->toggleRawAndRight(); });
    add(view, tr("Side by &side"), QKeySequence(Qt::Key_S), [this] { depthPanel_->setSideBySide(!depthPanel_->sideBySide()); });
    add(view, tr("&Difference image"), QKeySequence(Qt::Key_D), [this] {
        depthPanel_->setRight(depthPanel_->right() == DepthPanel::Right::Difference
                                  ? DepthPanel::Right::GroundTruth
                                  : DepthPanel::Right::Difference);
    });
    add(view, tr("Overlay &loose inliers"), QKeySequence(Qt::Key_1), [this] {
        depthPanel_->setOverlayVisible(DepthPanel::LooseOverlay, !depthPanel_->overlayVisible(DepthPanel::LooseOverlay));
    });
    add(view, tr("Overlay t&ight inliers"), QKeySequence(Qt::Key_2), [this] {
        depthPanel_->setOverlayVisible(DepthPanel::TightOverlay, !depthPanel_->overlayVisible(DepthPanel::TightOverlay));
    });
    add(view, tr("Overlay &changed pixels"), QKeySequence(Qt::Key_3), [this] {
        depthPanel_->setOverlayVisible(DepthPanel::ChangedOverlay, !depthPanel_->overlayVisible(DepthPanel::ChangedOverlay));
    });
    view->addSeparator();
    add(view, tr("3D: cycle raw / &ground truth / both"), QKeySequence(Qt::Key_G), [this] { cloudPanel_->cycleShow(); });
    add(view, tr("3D: colour by inlier c&lass"), QKeySequence(Qt::Key_C), [this] {
        cloudPanel_->colorCombo()->setCurrentIndex(cloudPanel_->colorCombo()->currentIndex() == 1 ? 0 : 1);
    });
    add(view, tr("&Reset 3D view"), QKeySequence(Qt::CTRL | Qt::Key_R), [this] { cloudView()->resetCamera(); });
    add(view, tr("Reset 2D &zoom"), QKeySequence(Qt::Key_0), [this] {
        depthPanel_->rawView()->resetView();
        depthPanel_->rightView()->resetView();
    });
    fitAction_ = add(view, tr("&Fit the 2D and 3D views to the image"), QKeySequence(Qt::CTRL | Qt::Key_F), [this](bool on) {
        setFitViews(on);
    });
    fitAction_->setCheckable(true);
    fitAction_->setToolTip(tr("Share the width between the 2D images and the 3D view by the image's aspect; "
                              "moving the divider by hand turns it off"));

    QMenu* modelMenu = menuBar()->addMenu(tr("&Model"));
    add(modelMenu, tr("&Load model..."), QKeySequence(Qt::CTRL | Qt::Key_M), &MainWindow::chooseModel);
    add(modelMenu, tr("&Run on this frame"), QKeySequence(Qt::Key_M), &MainWindow::runModel, &recordingActions_);
    add(modelMenu, tr("&Train on accepted frames..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T),
        &MainWindow::showTrainDialog, &recordingActions_);
    autoModelAction_ = modelMenu->addAction(tr("Run on every frame &shown"));
    autoModelAction_->setCheckable(true);
    autoModelAction_->setChecked(true);
    fastModelAction_ = modelMenu->addAction(tr("&Fast inference (bf16)"));
    fastModelAction_->setObjectName(QStringLiteral("fastInference"));
    fastModelAction_->setCheckable(true);
    if (ModelRunner::fastInferenceAvailable()) {
        fastModelAction_->setToolTip(tr("Runs the network in bfloat16: about twice as fast, the correction within about "
                                        "0.1 mm of float's (residual-head models)"));
        fastModelAction_->setChecked(QSettings().value(QStringLiteral("model/fastInference"), false).toBool());
        if (fastModelAction_->isChecked())
            model_->setFastInference(true);
    } else {
        fastModelAction_->setEnabled(false);
        fastModelAction_->setToolTip(tr("This CPU has no native bfloat16 (avx512_bf16): the models run in float"));
    }
    connect(fastModelAction_, &QAction::toggled, this, &MainWindow::setFastInference);
    add(modelMenu, tr("Curvature-gradient &histograms..."), QKeySequence(Qt::CTRL | Qt::Key_H), [this] {
        if (!recording_)
            return;
        HistogramDialog dialog(*recording_, project_.get(), model_, this);
        dialog.exec();
    }, &recordingActions_);
    add(modelMenu, tr("&Cancel the run"), QKeySequence(Qt::Key_Escape), [this] {
        if (model_->busy()) {
            model_->cancelAll();
            statusBar()->showMessage(tr("Model run cancelled"), 4000);
        }
    });
    add(modelMenu, tr("C&ompare with another model..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M),
        &MainWindow::chooseCompareModel, &recordingActions_);
    add(modelMenu, tr("2D: corrected depth as a &third view"), QKeySequence(Qt::Key_J),
        [this] { depthPanel_->setThirdVisible(!depthPanel_->thirdVisible()); });
    add(modelMenu, tr("3D: corrected cloud &beside (linked cameras)"), QKeySequence(Qt::Key_B),
        [this] { cloudPanel_->setCorrectedBeside(!cloudPanel_->correctedBeside()); });
    add(modelMenu, tr("Show the &corrected depth"), QKeySequence(Qt::Key_K), [this] {
        depthPanel_->setRight(depthPanel_->right() == DepthPanel::Right::Corrected ? DepthPanel::Right::CorrectedMinusRaw
                                                                                  : DepthPanel::Right::Corrected);
    });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    add(help, tr("&Keyboard shortcuts"), QKeySequence(Qt::Key_F1), &MainWindow::showShortcuts);
    add(help, tr("&Getting started"), QKeySequence(), &MainWindow::showHints);
    help->addSeparator();
    QAction* about = help->addAction(tr("&About tofmpi studio"));
    about->setMenuRole(QAction::AboutRole);
    connect(about, &QAction::triggered, this, [this] {
        AboutDialog dialog(this);
        dialog.exec();
    });
    updateRecentMenu();
}

QString MainWindow::shortcutsText() const
{
    QString html = tr("<h3>Keyboard</h3><table cellspacing='4'>");
    for (QAction* a : actions()) {
        if (a->shortcuts().isEmpty())
            continue;
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        QString text = a->text();
        text.remove(QLatin1Char('&'));
        html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                    .arg(keys.join(QStringLiteral(", ")).toHtmlEscaped(), text.toHtmlEscaped());
    }
    html += tr("</table><h3>Mouse</h3><table cellspacing='4'>"
               "<tr><td><b>2D wheel</b></td><td>zoom around the cursor (both views)</td></tr>"
               "<tr><td><b>2D drag</b></td><td>pan when zoomed; double click resets</td></tr>"
               "<tr><td><b>2D hover</b></td><td>value readout; the pixel is marked in 3D</td></tr>"
               "<tr><td><b>3D left drag</b></td><td>rotate; Shift or middle drag pans; wheel zooms</td></tr>"
               "<tr><td><b>3D click</b></td><td>pick a point; it is marked in 2D</td></tr></table>");
    return html;
}

void MainWindow::showHints()
{
    if (!hints_) {
        hints_ = new HintsDialog(this); // QPointer: null again once it closed (deleted)
        hints_->setAttribute(Qt::WA_DeleteOnClose);
    }
    hints_->show(); // not modal: the window stays usable beside it
    hints_->raise();
}

void MainWindow::showHintsIfFirstStart()
{
    if (HintsDialog::showAtStart())
        showHints();
}

void MainWindow::showShortcuts()
{
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Keyboard shortcuts \u2014 tofmpi studio"));
    auto* layout = new QVBoxLayout(&dialog);
    auto* text = new QTextBrowser(&dialog);
    text->setHtml(shortcutsText());
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog.resize(520, 640);
    dialog.exec();
}

bool MainWindow::advanceAfterDecision() const { return advanceAction_->isChecked(); }
void MainWindow::setAdvanceAfterDecision(bool on) { advanceAction_->setChecked(on); }

void MainWindow::keyPressEvent(QKeyEvent* event)
{
    const QKeySequence pressed(event->keyCombination());
    for (QAction* a : actions()) {
        if (!a->isEnabled())
            continue;
        for (const QKeySequence& k : a->shortcuts())
            if (k == pressed) {
                a->trigger();
                return event->accept();
            }
    }
    QMainWindow::keyPressEvent(event);
}

// ---- settings ------------------------------------------------------------------------------

void MainWindow::addRecentFile(const QString& path)
{
    QSettings settings;
    QStringList files = settings.value(kRecentKey).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent)
        files.removeLast();
    settings.setValue(kRecentKey, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    recentMenu_->clear();
    const QStringList files = QSettings().value(kRecentKey).toStringList();
    for (const QString& f : files) {
        QAction* a = recentMenu_->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        a->setData(f);
        connect(a, &QAction::triggered, this, [this, f] { openRecording(f); });
    }
    if (files.isEmpty())
        recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    recentMenu_->addSeparator();
    connect(recentMenu_->addAction(tr("Clear the list")), &QAction::triggered, this, [this] {
        QSettings().remove(kRecentKey);
        updateRecentMenu();
    });
}

void MainWindow::restoreLayout()
{
    QSettings settings;
    if (settings.contains("window/geometry"))
        restoreGeometry(settings.value("window/geometry").toByteArray());
    if (settings.contains("window/state")) {
        restoreState(settings.value("window/state").toByteArray());
    } else {
        // First start: the frame table about a quarter of the width (its quality columns scroll),
        // the overview about a fifth of the height (once laid out).
        QTimer::singleShot(0, this, [this] {
            if (auto* frames = findChild<QDockWidget*>(QStringLiteral("framesDock")))
                resizeDocks({frames}, {std::clamp(width() / 4, 260, 460)}, Qt::Horizontal);
            if (auto* overview = findChild<QDockWidget*>(QStringLiteral("overviewDock")))
                resizeDocks({overview}, {std::clamp(height() / 5, 150, 240)}, Qt::Vertical);
            fitViewsToImage();
        });
    }
    // Column widths, order and sorting; only of the same columns (a state saved with other
    // columns would put them in wrong places).
    if (settings.contains("browser/header") && settings.value("browser/columns").toInt() == FrameTableModel::ColumnCount)
        browser_->table()->horizontalHeader()->restoreState(settings.value("browser/header").toByteArray());
    browser_->table()->setColumnHidden(FrameTableModel::Model, modelKey_.empty());
    if (settings.contains("window/splitter"))
        splitter_->restoreState(settings.value("window/splitter").toByteArray());
    // View choices.
    depthPanel_->setColorMap(ColorMap(std::clamp(settings.value("view/colorMap", 0).toInt(), 0, 2)));
    depthPanel_->setRight(DepthPanel::Right(std::clamp(settings.value("view/right", 0).toInt(), 0, 4)));
    depthPanel_->setSideBySide(settings.value("view/sideBySide", true).toBool());
    for (int i = 0; i < 3; ++i)
        depthPanel_->setOverlayVisible(DepthPanel::Overlay(i),
                                       settings.value(QStringLiteral("view/overlay%1").arg(i), false).toBool());
    cloudPanel_->showCombo()->setCurrentIndex(std::clamp(settings.value("view/cloudShow", 0).toInt(), 0, 2));
    cloudPanel_->colorCombo()->setCurrentIndex(std::clamp(settings.value("view/cloudColor", 0).toInt(), 0, 1));
    cloudPanel_->setCorrectedBeside(settings.value("view/correctedBeside", false).toBool());
    depthPanel_->setThirdVisible(settings.value("view/correctedThird", false).toBool());
    advanceAction_->setChecked(settings.value("review/advance", true).toBool());
    setFitViews(settings.value("view/fitViews", true).toBool());
    connect(splitter_, &QSplitter::splitterMoved, this, [this] { setFitViews(false); });
}

void MainWindow::setFitViews(bool on)
{
    fitViews_ = on;
    if (fitAction_->isChecked() != on)
        fitAction_->setChecked(on);
    if (on)
        fitViewsToImage();
}

void MainWindow::fitViewsToImage()
{
    if (!fitViews_ || !frame_ || frame_->depth.empty() || splitter_->width() < 100)
        return;
    // The narrowest width of the 2D panel that shows its images largest, the 3D view keeping
    // 40-70 % (depthPanel_->bestArrangement: side by side or stacked).
    const int total = splitter_->width() - splitter_->handleWidth();
    const double h = depthPanel_->viewsArea().height();
    const QSize image(frame_->depth.cols, frame_->depth.rows);
    const int n = std::max(1, depthPanel_->shownViews());
    auto scaleAt = [&](int w) { return DepthPanel::bestArrangement(QSizeF(w, h), image, n).scale; };
    const int lo = int(0.3 * total), hi = int(0.6 * total);
    int best = lo;
    for (int w = lo; w <= hi; w += std::max(1, total / 100))
        if (scaleAt(w) > scaleAt(best) * 1.01)
            best = w;
    splitter_->setSizes({best, total - best});
}

void MainWindow::resizeEvent(QResizeEvent* event)
{
    QMainWindow::resizeEvent(event);
    if (fitViews_)
        QTimer::singleShot(0, this, [this] { fitViewsToImage(); }); // once the docks have their sizes
}

void MainWindow::saveLayout()
{
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    settings.setValue("window/splitter", splitter_->saveState());
    settings.setValue("browser/header", browser_->table()->horizontalHeader()->saveState());
    settings.setValue("browser/columns", int(FrameTableModel::ColumnCount));
    settings.setValue("view/fitViews", fitViews_);
    settings.setValue("view/colorMap", int(depthPanel_->colorMap()));
    settings.setValue("view/right", int(depthPanel_->right()));
    settings.setValue("view/sideBySide", depthPanel_->sideBySide());
    for (int i = 0; i < 3; ++i)
        settings.setValue(QStringLiteral("view/overlay%1").arg(i), depthPanel_->overlayVisible(DepthPanel::Overlay(i)));
    settings.setValue("view/cloudShow", cloudPanel_->showCombo()->currentIndex());
    settings.setValue("view/cloudColor", cloudPanel_->colorCombo()->currentIndex());
    settings.setValue("view/correctedBeside", cloudPanel_->correctedBeside());
    settings.setValue("view/correctedThird", depthPanel_->thirdVisible());
    settings.setValue("review/advance", advanceAction_->isChecked());
}

} // namespace tofmpi::gui
