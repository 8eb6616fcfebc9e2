#include "frame_browser.h"

#include <QColor>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include "review/merge.h"
#include "review/model_scan.h"
#include "review/quality_scan.h"

#include <cmath>
#include <limits>

namespace tofmpi::gui {

QString statusDisplayName(tofmpi::FrameStatus s)
{
    switch (s) {
    case tofmpi::FrameStatus::Pending: return QObject::tr("pending");
    case tofmpi::FrameStatus::Accepted: return QObject::tr("accepted");
    case tofmpi::FrameStatus::Rejected: return QObject::tr("rejected");
    case tofmpi::FrameStatus::Flagged: return QObject::tr("flagged");
    }
    return {};
}

QColor statusColor(tofmpi::FrameStatus s)
{
    switch (s) {
    case tofmpi::FrameStatus::Pending: return QColor(140, 140, 140);
    case tofmpi::FrameStatus::Accepted: return QColor(46, 160, 67);
    case tofmpi::FrameStatus::Rejected: return QColor(207, 34, 46);
    case tofmpi::FrameStatus::Flagged: return QColor(210, 150, 0);
    }
    return {};
}

void FrameTableModel::setProject(const tofmpi::ReviewProject* project)
{
    beginResetModel();
    project_ = project;
    endResetModel();
}

void FrameTableModel::setModelKey(const std::string& key, const QString& name)
{
    modelKey_ = key;
    modelName_ = name;
    refreshAll();
    Q_EMIT headerDataChanged(Qt::Horizontal, Model, Model);
}

double FrameTableModel::modelValue(const tofmpi::FrameReview& f) const
{
    const tofmpi::ModelError* e = project_ ? tofmpi::modelErrorOf(*project_, f.index, modelKey_) : nullptr;
    return e && e->valid ? e->floorRmsMm : std::numeric_limits<double>::quiet_NaN();
}

QVariant FrameTableModel::modelData(const tofmpi::FrameReview& f, int role) const
{
    const tofmpi::ModelError* e = tofmpi::modelErrorOf(*project_, f.index, modelKey_);
    if (role == Qt::TextAlignmentRole)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (!e)
        return {};
    const bool current = e->paramsHash == project_->paramsFingerprintFor(f.index);
    if (role == Qt::DisplayRole)
        return e->valid ? QString::number(e->floorRmsMm, 'f', 2) : tr("failed");
    if (role == Qt::ForegroundRole) {
        if (!current)
            return QColor(150, 150, 150);
        // Worse than the raw depth against the ground truth: the model adds error here.
        return e->valid && e->floorRmsMm > e->rawFloorRmsMm ? QColor(190, 40, 40) : QVariant();
    }
    if (role == Qt::ToolTipRole) {
        QStringList lines;
        if (e->valid)
            lines << tr("%1: the floor %2 mm RMS from the ground truth (raw %3 mm) over %n pixel(s); all pixels %4 mm; "
                        "inference %5 ms", nullptr, int(e->floorPixels))
                         .arg(modelName_)
                         .arg(e->floorRmsMm, 0, 'f', 2)
                         .arg(e->rawFloorRmsMm, 0, 'f', 2)
                         .arg(e->rmsMm, 0, 'f', 2)
                         .arg(e->ms, 0, 'f', 0);
        else
            lines << QString::fromStdString(e->error);
        if (!current)
            lines << tr("Measured against a ground truth of other parameters than the frame's; the model scan "
                        "measures it again.");
        return lines.join(QLatin1Char('\n'));
    }
    return {};
}

void FrameTableModel::refreshRow(int frame)
{
    if (project_ && frame >= 0 && frame < rowCount())
        Q_EMIT dataChanged(index(frame, 0), index(frame, ColumnCount - 1));
}

void FrameTableModel::refreshAll()
{
    if (project_ && rowCount() > 0)
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

int FrameTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() || !project_ ? 0 : project_->frameCount();
}

int FrameTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

double FrameTableModel::qualityValue(const tofmpi::ResultSummary& s, int column)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (!s.valid)
        return nan;
    switch (column) {
    case FrameTableModel::Inliers: return s.validPoints ? 100.0 * double(s.tightInliers) / double(s.validPoints) : nan;
    case FrameTableModel::RmsRaw: return s.floorRmsBeforeMm;
    case FrameTableModel::RmsGt: return s.floorRmsAfterMm;
    case FrameTableModel::Fill: return 100.0 * s.fillRate;
    case FrameTableModel::Normals: return s.normalsAngleDeg;
    case FrameTableModel::Pitch: return s.axisSource.empty() ? nan : s.axisPitchDeg;
    case FrameTableModel::Roll: return s.axisSource.empty() ? nan : s.axisRollDeg;
    case FrameTableModel::Mpi: return s.mpiBiasMm >= 0 ? s.mpiBiasMm : nan;
    case FrameTableModel::Warnings: return double(s.warnings.size());
    default: return nan;
    }
}
int FrameTableModel::qualityDecimals(int column)
{
    switch (column) {
    case FrameTableModel::Fill:
    case FrameTableModel::Inliers:
    case FrameTableModel::Mpi:
    case FrameTableModel::Pitch:
    case FrameTableModel::Roll: return 1;
    case FrameTableModel::Warnings: return 0;
    default: return 2;
    }
}

QVariant FrameTableModel::sortValue(const tofmpi::FrameReview& f, int column) const
{
    switch (column) {
    case Index: return f.index;
    case Status: return int(f.status);
    case Params: return f.params ? 1 : 0;
    case Note: return QString::fromStdString(f.note);
    case Model: return modelValue(f);
    default: {
        return qualityValue(f.summary, column); // NaN without one: sorted last (FrameFilter::lessThan)
    }
    }
}

QVariant FrameTableModel::data(const QModelIndex& index, int role) const
{
    if (!project_ || !index.isValid() || index.row() >= project_->frameCount())
        return {};
    const tofmpi::FrameReview& f = project_->frames()[std::size_t(index.row())];
    const int column = index.column();
    if (role == StatusRole)
        return int(f.status);
    if (role == SortRole)
        return sortValue(f, column);
    switch (column) {
    case Index:
        if (role == Qt::DisplayRole)
            return f.index;
        if (role == Qt::TextAlignmentRole)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        break;
    case Status:
        if (role == Qt::DisplayRole)
            return statusDisplayName(f.status);
        if (role == Qt::ForegroundRole)
            return statusColor(f.status);
        if (role == Qt::DecorationRole)
            return statusColor(f.status);
        if (role == Qt::ToolTipRole && !f.timestamp.empty())
            return tr("%1 by %2 at %3")
                .arg(statusDisplayName(f.status), QString::fromStdString(f.reviewer),
                     QString::fromStdString(f.timestamp));
        break;
    case Params:
        if (role == Qt::DisplayRole)
            return f.params ? tr("own") : QString();
        if (role == Qt::ToolTipRole)
            return f.params ? tr("This frame has its own parameters") : tr("Project defaults");
        break;
    case Note:
        if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
            return QString::fromStdString(f.note);
        break;
    case Model: return modelData(f, role);
    default: { // the quality columns
        if (role == Qt::TextAlignmentRole)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        if (role == Qt::DisplayRole) {
            if (!f.summary.valid)
                return column == RmsGt && !f.summary.error.empty() ? tr("failed") : QString();
            const double v = qualityValue(f.summary, column);
            return std::isnan(v) ? QString() : QString::number(v, 'f', qualityDecimals(column));
        }
        if (role == Qt::ForegroundRole) {
            if (!f.summary.valid && f.summary.error.empty())
                return {};
            if (!tofmpi::summaryIsCurrent(*project_, f.index))
                return QColor(150, 150, 150); // made with other parameters: the scan redoes it
            if (column == Warnings && !f.summary.warnings.empty())
                return QColor(190, 110, 0);
            return {};
        }
        if (role == Qt::ToolTipRole) {
            QStringList lines;
            if (!f.summary.error.empty())
                lines << QString::fromStdString(f.summary.error);
            for (const auto& w : f.summary.warnings)
                lines << QString::fromStdString(w);
            if ((f.summary.valid || !f.summary.error.empty()) && !tofmpi::summaryIsCurrent(*project_, f.index))
                lines << tr("Made with other parameters than the frame's; the quality scan makes it again.");
            return lines.isEmpty() ? QVariant() : QVariant(lines.join(QLatin1Char('\n')));
        }
        break;
    }
    }
    return {};
}

QVariant FrameTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Inliers: return tr("Tight inliers, % of the valid points (inlier_fraction)");
        case RmsRaw: return tr("Floor RMS of the raw depth against the ground-truth plane, mm");
        case RmsGt: return tr("Floor RMS of the ground truth, mm");
        case Fill: return tr("Floor pixels that got a ground truth, %");
        case Normals: return tr("Angle between the loose and the tight plane's normal, degrees");
        case Pitch: return tr("The floor axis's pitch, degrees");
        case Roll: return tr("The floor axis's roll, degrees");
        case Mpi: return tr("Physical mode: the estimated multipath on the floor (median), mm");
        case Model: return tr("Model %1: RMS of its correction against the ground truth on the floor, mm (red: "
                              "farther from it than the raw depth)").arg(modelName_);
        case Warnings: return tr("Warnings of the ground truth (what the engine cannot stand behind)");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Index: return tr("Frame");
    case Status: return tr("Status");
    case Params: return tr("Params");
    case Inliers: return tr("Inliers %");
    case RmsRaw: return tr("Raw mm");
    case RmsGt: return tr("GT mm");
    case Fill: return tr("Fill %");
    case Normals: return tr("Normals \u00b0");
    case Pitch: return tr("Pitch \u00b0");
    case Roll: return tr("Roll \u00b0");
    case Mpi: return tr("MPI mm");
    case Model: return tr("Model mm");
    case Warnings: return tr("Warn.");
    case Note: return tr("Note");
    default: return {};
    }
}

// ------------------------------------------------------------------------------------------

namespace {
/// Status, conflicts and rule filters over the project's frames; sorts by FrameTableModel::SortRole.
class FrameFilter : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void set(std::optional<tofmpi::FrameStatus> status, bool conflictsOnly,
             const std::map<int, std::string>* conflicts, const std::optional<tofmpi::AcceptRule>* rule,
             std::pair<int, int> range)
    {
        status_ = status, conflictsOnly_ = conflictsOnly, conflicts_ = conflicts, rule_ = rule;
        range_ = range;
        invalidateRowsFilter();
    }

protected:
    /// Frames without the number (NaN) go last in either order.
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override
    {
        const QVariant a = left.data(FrameTableModel::SortRole), b = right.data(FrameTableModel::SortRole);
        if (a.typeId() == QMetaType::Double && b.typeId() == QMetaType::Double) {
            const bool na = std::isnan(a.toDouble()), nb = std::isnan(b.toDouble());
            if (na || nb) // descending sorts by lessThan(right, left)
                return na && nb ? left.row() < right.row() : na ? sortOrder() == Qt::DescendingOrder
                                                                  : sortOrder() == Qt::AscendingOrder;
        }
        return QSortFilterProxyModel::lessThan(left, right);
    }

    bool filterAcceptsRow(int row, const QModelIndex& parent) const override
    {
        // The project through the model: it has the new one as soon as it is reset.
        const tofmpi::ReviewProject* project = static_cast<const FrameTableModel*>(sourceModel())->project();
        if (!project || row >= project->frameCount())
            return true;
        const tofmpi::FrameReview& f = project->frames()[std::size_t(row)];
        if (status_ && f.status != *status_)
            return false;
        if (range_.first >= 0 && (row < range_.first || row > range_.second))
            return false;
        if (conflictsOnly_ && (!conflicts_ || !conflicts_->count(row)))
            return false;
        const std::string& modelKey = static_cast<const FrameTableModel*>(sourceModel())->modelKey();
        if (rule_ && *rule_ && !(*rule_)->acceptsFrame(*project, row, nullptr, modelKey))
            return false;
        (void)parent;
        return true;
    }

private:
    std::optional<tofmpi::FrameStatus> status_;
    bool conflictsOnly_ = false;
    const std::map<int, std::string>* conflicts_ = nullptr;
    const std::optional<tofmpi::AcceptRule>* rule_ = nullptr;
    std::pair<int, int> range_{-1, -1};
};
} // namespace

FrameBrowser::FrameBrowser(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* top = new QHBoxLayout;
    filter_ = new QComboBox(this);
    filter_->addItem(tr("All frames"), AllFrames);
    for (const auto s : {tofmpi::FrameStatus::Pending, tofmpi::FrameStatus::Accepted,
                         tofmpi::FrameStatus::Rejected, tofmpi::FrameStatus::Flagged})
        filter_->addItem(statusDisplayName(s), int(s));
    filter_->addItem(tr("Conflicts"), Conflicts);
    filter_->setToolTip(tr("Show the frames of a status, or the conflicts of a merged project"));
    auto* next = new QPushButton(tr("Next pending"), this);
    next->setToolTip(tr("Jump to the next pending frame (Shift+Right)"));
    top->addWidget(filter_, 1);
    top->addWidget(next);
    layout->addLayout(top);

    auto* ruleRow = new QHBoxLayout;
    ruleEdit_ = new QLineEdit(this);
    ruleEdit_->setObjectName(QStringLiteral("ruleEdit"));
    ruleEdit_->setClearButtonEnabled(true);
    ruleEdit_->setPlaceholderText(tr("Rule, e.g. floor_rms_after_mm < 2 && warnings == 0"));
    QStringList names;
    for (const auto& n : tofmpi::acceptRuleNames())
        names << QString::fromStdString(n);
    ruleEdit_->setToolTip(tr("Show only the frames whose quality matches a rule, in the --accept-if grammar of "
                             "batch-gt: NAME OP NUMBER joined by &&; names: %1 (model_*: the loaded model's error). A "
                             "frame with a warning matches only a rule with a clause on warnings.")
                              .arg(names.join(QStringLiteral(", "))));
    apply_ = new QToolButton(this);
    apply_->setText(tr("Apply to pending"));
    apply_->setToolTip(tr("Accept, reject or flag the pending frames that match the rule, as one undoable step"));
    apply_->setPopupMode(QToolButton::InstantPopup);
    auto* menu = new QMenu(apply_);
    const std::pair<tofmpi::FrameStatus, QString> choices[] = {
        {tofmpi::FrameStatus::Accepted, tr("Accept matching pending frames\u2026")},
        {tofmpi::FrameStatus::Rejected, tr("Reject matching pending frames\u2026")},
        {tofmpi::FrameStatus::Flagged, tr("Flag matching pending frames\u2026")}};
    for (const auto& [status, text] : choices) {
        const tofmpi::FrameStatus st = status;
        connect(menu->addAction(text), &QAction::triggered, this,
                [this, st] { Q_EMIT applyRuleRequested(ruleEdit_->text(), st); });
    }
    apply_->setMenu(menu);
    apply_->setEnabled(false);
    layout->addWidget(ruleEdit_);
    ruleCount_ = new QLabel(this);
    ruleCount_->setWordWrap(true);
    ruleCount_->hide();
    ruleRow->addWidget(ruleCount_, 1);
    ruleRow->addWidget(apply_, 0, Qt::AlignTop);
    layout->addLayout(ruleRow);

    model_ = new FrameTableModel(this);
    proxy_ = new FrameFilter(this);
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(FrameTableModel::SortRole);
    table_ = new QTableView(this);
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(FrameTableModel::Index, Qt::AscendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(20);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    table_->horizontalHeader()->setSectionsMovable(true);
    table_->horizontalHeader()->setDefaultSectionSize(56);
    table_->setColumnWidth(FrameTableModel::Index, 48);
    table_->setColumnWidth(FrameTableModel::Status, 96);
    table_->setColumnWidth(FrameTableModel::Params, 48);
    table_->setMinimumWidth(240);
    table_->setFocusPolicy(Qt::NoFocus); // the window's keys (A, R, F, arrows) stay in charge
    layout->addWidget(table_, 1);

    auto* scanRow = new QHBoxLayout;
    scanBar_ = new QProgressBar(this);
    scanBar_->setFormat(tr("quality %v / %m"));
    scanBar_->setTextVisible(true);
    scanBar_->setMaximumHeight(18);
    scan_ = new QPushButton(tr("Scan quality"), this);
    scan_->setToolTip(tr("Compute the ground-truth quality of every frame that has none, or one made with "
                         "other parameters (in the background, kept in the review project)"));
    scanRow->addWidget(scanBar_, 1);
    scanRow->addWidget(scan_);
    layout->addLayout(scanRow);
    auto* modelRow = new QHBoxLayout;
    modelBar_ = new QProgressBar(this);
    modelBar_->setObjectName(QStringLiteral("modelScanBar"));
    modelBar_->setFormat(tr("model %v / %m"));
    modelBar_->setTextVisible(true);
    modelBar_->setMaximumHeight(18);
    modelBar_->setToolTip(tr("The loaded model's error against the ground truth of every frame, measured in the "
                             "background while the studio is idle and kept in the review project"));
    modelCancel_ = new QPushButton(tr("Cancel"), this);
    modelCancel_->setToolTip(tr("Stop measuring the model (what was measured is kept)"));
    modelRow->addWidget(modelBar_, 1);
    modelRow->addWidget(modelCancel_);
    layout->addLayout(modelRow);
    conflict_ = new QLabel(this);
    conflict_->setWordWrap(true);
    conflict_->setStyleSheet(QStringLiteral("QLabel { background: #fff4d6; border: 1px solid #d29600; padding: 3px; }"));
    conflict_->hide();
    layout->addWidget(conflict_);
    counts_ = new QLabel(this);
    counts_->setWordWrap(true);
    layout->addWidget(counts_);
    setScanProgress(0, 0, false);
    setModelScanProgress(0, 0, false);
    table_->setColumnHidden(FrameTableModel::Model, true);

    connect(modelCancel_, &QPushButton::clicked, this, &FrameBrowser::modelScanCancelRequested);
    connect(next, &QPushButton::clicked, this, &FrameBrowser::nextPendingRequested);
    connect(filter_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refilter(); });
    connect(ruleEdit_, &QLineEdit::textChanged, this, [this](const QString& text) { setRule(text); });
    connect(scan_, &QPushButton::clicked, this, [this] {
        if (scanning_)
            Q_EMIT scanCancelRequested();
        else
            Q_EMIT scanRequested();
    });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (selecting_ || !current.isValid())
                    return;
                Q_EMIT frameActivated(proxy_->mapToSource(current).row());
            });
}

QSize FrameBrowser::sizeHint() const { return {380, QWidget::sizeHint().height()}; }

void FrameBrowser::refilter()
{
    // Re-filtering may hide the current row, and Qt then moves the current index: that is not
    // the user choosing a frame.
    const bool wasSelecting = selecting_;
    selecting_ = true;
    const int f = filter_->currentData().toInt();
    std::optional<tofmpi::FrameStatus> status;
    if (f >= 0)
        status = tofmpi::FrameStatus(f);
    static_cast<FrameFilter*>(proxy_)->set(status, f == Conflicts, &conflicts_, &rule_, range_);
    selecting_ = wasSelecting;
}

void FrameBrowser::setProject(const tofmpi::ReviewProject* project)
{
    project_ = project;
    range_ = {-1, -1};
    model_->setProject(project);
    refilter(); // the filter reads the project too
    Q_EMIT projectChanged(project);
    refresh();
}

void FrameBrowser::refresh(int frame)
{
    const bool wasSelecting = selecting_;
    selecting_ = true;
    if (frame >= 0)
        model_->refreshRow(frame);
    else
        model_->refreshAll();
    conflicts_.clear();
    if (project_)
        for (const tofmpi::MergeConflict& c : tofmpi::mergeConflicts(*project_))
            conflicts_[c.frame] = c.note;
    filter_->setItemText(filter_->findData(Conflicts),
                         conflicts_.empty() ? tr("Conflicts") : tr("Conflicts (%1)").arg(conflicts_.size()));
    // A status or summary change can move a row in or out of a filter (the proxy does not watch
    // what it filters on); without a filter there is nothing to redo.
    if (filter_->currentData().toInt() != AllFrames || rule_ || range_.first >= 0)
        refilter();
    selecting_ = wasSelecting;
    updateRuleCount();
    updateConflict(shownFrame_);
    if (!project_) {
        counts_->setText(tr("No review project"));
        Q_EMIT refreshed();
        return;
    }
    const tofmpi::StatusCounts c = project_->counts();
    counts_->setText(tr("<b>%1</b> frames: <span style='color:%6'>%2 pending</span>, "
                        "<span style='color:%7'>%3 accepted</span>, "
                        "<span style='color:%8'>%4 rejected</span>, "
                        "<span style='color:%9'>%5 flagged</span>")
                         .arg(c.total())
                         .arg(c.pending)
                         .arg(c.accepted)
                         .arg(c.rejected)
                         .arg(c.flagged)
                         .arg(statusColor(tofmpi::FrameStatus::Pending).name(),
                              statusColor(tofmpi::FrameStatus::Accepted).name(),
                              statusColor(tofmpi::FrameStatus::Rejected).name(),
                              statusColor(tofmpi::FrameStatus::Flagged).name()));
    Q_EMIT refreshed();
}

void FrameBrowser::setRange(int first, int last)
{
    range_ = first >= 0 && last >= first ? std::make_pair(first, last) : std::make_pair(-1, -1);
    refilter();
}

bool FrameBrowser::setRule(const QString& text)
{
    if (ruleEdit_->text() != text) {
        const QSignalBlocker block(ruleEdit_);
        ruleEdit_->setText(text);
    }
    bool ok = true;
    rule_.reset();
    QString problem;
    if (!text.trimmed().isEmpty()) {
        try {
            rule_ = tofmpi::parseAcceptRule(text.trimmed().toStdString());
        } catch (const std::exception& e) {
            ok = false;
            problem = QString::fromStdString(e.what());
        }
    }
    refilter();
    if (!ok) {
        ruleCount_->setText(QStringLiteral("<span style='color:#cf222e'>%1</span>").arg(problem.toHtmlEscaped()));
        ruleCount_->show();
        apply_->setEnabled(false);
        return false;
    }
    updateRuleCount();
    return true;
}

std::vector<int> FrameBrowser::ruleMatches(bool pendingOnly) const
{
    std::vector<int> out;
    if (!project_ || !rule_)
        return out;
    for (const tofmpi::FrameReview& f : project_->frames())
        if ((!pendingOnly || f.status == tofmpi::FrameStatus::Pending) && rule_->acceptsFrame(*project_, f.index, nullptr, model_->modelKey()))
            out.push_back(f.index);
    return out;
}

void FrameBrowser::updateRuleCount()
{
    if (!rule_) {
        if (ruleEdit_->text().trimmed().isEmpty())
            ruleCount_->hide();
        apply_->setEnabled(false);
        return;
    }
    // One pass: the matches, the pending ones among them, the frames a rule can decide at all.
    std::size_t all = 0, pending = 0;
    int withSummary = 0;
    if (project_)
        for (const tofmpi::FrameReview& f : project_->frames()) {
            const bool current = tofmpi::summaryIsCurrent(*project_, f.index);
            withSummary += current ? 1 : 0;
            if (current && rule_->accepts(f.summary)) {
                ++all;
                pending += f.status == tofmpi::FrameStatus::Pending ? 1 : 0;
            }
        }
    QString text = tr("%n frame(s) match", nullptr, int(all)) + QStringLiteral(", ") +
                   tr("%n of them pending", nullptr, int(pending));
    if (project_ && withSummary < project_->frameCount())
        text += QStringLiteral(" ") + tr("(%1 of %2 frames have a quality yet)").arg(withSummary).arg(project_->frameCount());
    ruleCount_->setText(text);
    ruleCount_->show();
    apply_->setEnabled(pending > 0);
}

void FrameBrowser::updateConflict(int frame)
{
    const auto it = conflicts_.find(frame);
    if (it == conflicts_.end()) {
        conflict_->hide();
        conflict_->clear();
        return;
    }
    QString text = tr("<b>Frame %1 was a conflict of the merge:</b> %2")
                       .arg(frame)
                       .arg(QString::fromStdString(it->second).toHtmlEscaped());
    if (project_ && frame < project_->frameCount() &&
        project_->frame(frame).status != tofmpi::FrameStatus::Flagged)
        text += QStringLiteral("<br>") + tr("Decided since: %1").arg(statusDisplayName(project_->frame(frame).status));
    conflict_->setText(text);
    conflict_->show();
}

void FrameBrowser::setScanProgress(int done, int total, bool running)
{
    scanning_ = running;
    scan_->setText(running ? tr("Cancel scan") : tr("Scan quality"));
    scanBar_->setVisible(total > 0 && (running || done < total));
    scanBar_->setRange(0, std::max(1, total));
    scanBar_->setValue(done);
}

void FrameBrowser::setModelScanProgress(int done, int total, bool running)
{
    const bool shown = total > 0 && running;
    modelBar_->setVisible(shown);
    modelCancel_->setVisible(shown);
    modelBar_->setRange(0, std::max(1, total));
    modelBar_->setValue(done);
}

void FrameBrowser::setModelColumn(const std::string& key, const QString& name)
{
    model_->setModelKey(key, name);
    table_->setColumnHidden(FrameTableModel::Model, key.empty());
    if (rule_ && rule_->usesModel()) { // the rule now reads another model's errors
        refilter();
        updateRuleCount();
    }
}

void FrameBrowser::setFilter(std::optional<tofmpi::FrameStatus> status)
{
    filter_->setCurrentIndex(filter_->findData(status ? int(*status) : AllFrames));
}

void FrameBrowser::setConflictsFilter() { filter_->setCurrentIndex(filter_->findData(Conflicts)); }

int FrameBrowser::visibleRows() const { return proxy_->rowCount(); }

int FrameBrowser::frameAtRow(int row) const
{
    const QModelIndex i = proxy_->index(row, 0);
    return i.isValid() ? proxy_->mapToSource(i).row() : -1;
}

QString FrameBrowser::countsText() const { return counts_->text(); }
QString FrameBrowser::ruleCountText() const { return ruleCount_->text(); }
QString FrameBrowser::conflictText() const { return conflict_->isHidden() ? QString() : conflict_->text(); }

void FrameBrowser::setCurrentFrame(int frame)
{
    shownFrame_ = frame;
    Q_EMIT currentFrameChanged(frame);
    updateConflict(frame);
    selecting_ = true;
    const QModelIndex i = proxy_->mapFromSource(model_->index(frame, 0));
    if (i.isValid()) {
        table_->selectionModel()->setCurrentIndex(
            i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        table_->scrollTo(i);
    } else {
        table_->selectionModel()->setCurrentIndex(QModelIndex(), QItemSelectionModel::Clear);
    }
    selecting_ = false;
}

} // namespace tofmpi::gui
