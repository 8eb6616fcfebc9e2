#pragma once
/// @file frame_browser.h
/// The frame list of the review, a triage table: every frame with its status (colour-coded),
/// whether it has its own parameters, and its quality from the ground-truth summary kept in the
/// project (tight-inlier fraction, floor RMS raw and after, fill rate, loose/tight normal
/// angle, the floor axis's pitch and roll, the physical mode's multipath estimate, warnings),
/// the loaded model's error against the ground truth (review/model_scan.h) when a model is
/// loaded, then its note. Every column sorts (numerically). A summary made with other parameters than
/// the frame's is shown grey until the quality scan has made it again.
///
/// Filters: by status, by the conflicts of a merged project, and by a rule in the --accept-if
/// grammar of batch-gt, with the count of matching frames shown as it is typed; "Apply to
/// pending" asks the window to decide the matching pending frames. Below the table: the
/// scan's progress (with Scan / Cancel), the counts per status and, on a conflicting frame,
/// both reviewers' decisions. Reads a tofmpi::ReviewProject; the window calls refresh() after
/// it changed.

#include "batch/accept_rule.h"
#include "review/project.h"

#include <QAbstractTableModel>
#include <QWidget>

#include <map>
#include <optional>
#include <string>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;
class QToolButton;

namespace tofmpi::gui {

class FrameTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        Index, Status, Params, Inliers, RmsRaw, RmsGt, Model, Fill, Normals, Pitch, Roll, Mpi, Warnings, Note,
        ColumnCount
    };
    static constexpr int StatusRole = Qt::UserRole + 1;
    static constexpr int SortRole = Qt::UserRole + 2; ///< a number (frames without one sort last)

    using QAbstractTableModel::QAbstractTableModel;
    void setProject(const tofmpi::ReviewProject* project);
    const tofmpi::ReviewProject* project() const { return project_; }
    /// The model whose error the Model column shows (ModelRunner::modelKey; "" none) and its name.
    void setModelKey(const std::string& key, const QString& name);
    const std::string& modelKey() const { return modelKey_; }
    /// The Model column's number of a frame: its floor RMS against the ground truth (NaN when
    /// none is kept for the model).
    double modelValue(const tofmpi::FrameReview& f) const;
    void refreshRow(int frame);
    void refreshAll();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    /// The number a quality column shows for a summary (NaN when it has none).
    static double qualityValue(const tofmpi::ResultSummary& s, int column);
    /// Decimals the column shows.
    static int qualityDecimals(int column);

private:
    QVariant sortValue(const tofmpi::FrameReview& f, int column) const;
    QVariant modelData(const tofmpi::FrameReview& f, int role) const;
    const tofmpi::ReviewProject* project_ = nullptr;
    std::string modelKey_;
    QString modelName_;
};

/// Display name and colour of a status.
QString statusDisplayName(tofmpi::FrameStatus s);
QColor statusColor(tofmpi::FrameStatus s);

class FrameBrowser : public QWidget {
    Q_OBJECT
public:
    /// The filter combo's entries besides the statuses.
    static constexpr int AllFrames = -1, Conflicts = -2;

    explicit FrameBrowser(QWidget* parent = nullptr);
    /// Wide enough for the quality columns (the dock's first width).
    QSize sizeHint() const override;

    void setProject(const tofmpi::ReviewProject* project);
    /// Updates one frame's row (or all with -1), the filters and the counts.
    void refresh(int frame = -1);
    /// Selects the row of `frame` without emitting frameActivated.
    void setCurrentFrame(int frame);
    /// Shows only frames of a status (empty = all).
    void setFilter(std::optional<tofmpi::FrameStatus> status);
    /// Shows only the conflicts of a merged project.
    void setConflictsFilter();
    /// Lists only frames first..last (the overview's selection); (-1, -1): all.
    void setRange(int first, int last);
    /// Shows only frames matching `rule` (the --accept-if grammar; empty: no rule). False, with
    /// the problem shown under the field, when it does not parse (the rule filter is then off).
    bool setRule(const QString& rule);
    /// The rule in force (none when empty or invalid).
    const std::optional<tofmpi::AcceptRule>& rule() const { return rule_; }
    /// Frames matching the rule in force (all pending or not) and the pending ones among them.
    std::vector<int> ruleMatches(bool pendingOnly) const;
    /// The scan's progress (total 0: hidden).
    void setScanProgress(int done, int total, bool running);
    /// The model whose error the Model column shows ("" hides the column).
    void setModelColumn(const std::string& key, const QString& name);
    /// The model scan's progress (total 0: hidden).
    void setModelScanProgress(int done, int total, bool running);
    FrameTableModel* tableModel() const { return model_; }
    /// Frames listed under the current filters.
    int visibleRows() const;
    /// The frame shown in row `row` of the table as sorted and filtered.
    int frameAtRow(int row) const;
    QString countsText() const;
    QString ruleCountText() const;
    QString conflictText() const;
    QTableView* table() const { return table_; }
    QComboBox* filterCombo() const { return filter_; }
    QLineEdit* ruleEdit() const { return ruleEdit_; }
    QToolButton* applyButton() const { return apply_; }
    QPushButton* scanButton() const { return scan_; }

Q_SIGNALS:
    void frameActivated(int frame);
    void nextPendingRequested();
    /// "Apply to pending": decide the pending frames matching the rule.
    void applyRuleRequested(const QString& rule, tofmpi::FrameStatus status);
    void scanRequested();
    void scanCancelRequested();
    void modelScanCancelRequested();
    /// setProject() was called (before the first refresh of the new project).
    void projectChanged(const tofmpi::ReviewProject* project);
    /// After refresh() (the project's statuses or summaries changed).
    void refreshed();
    /// setCurrentFrame() was called.
    void currentFrameChanged(int frame);

private:
    void updateRuleCount();
    void updateConflict(int frame);
    void refilter();

    FrameTableModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    QTableView* table_ = nullptr;
    QComboBox* filter_ = nullptr;
    QLineEdit* ruleEdit_ = nullptr;
    QLabel* ruleCount_ = nullptr;
    QToolButton* apply_ = nullptr;
    QPushButton* scan_ = nullptr;
    QProgressBar* scanBar_ = nullptr;
    QProgressBar* modelBar_ = nullptr;
    QPushButton* modelCancel_ = nullptr;
    QLabel* counts_ = nullptr;
    QLabel* conflict_ = nullptr;
    const tofmpi::ReviewProject* project_ = nullptr;
    std::optional<tofmpi::AcceptRule> rule_;
    std::pair<int, int> range_{-1, -1};
    std::map<int, std::string> conflicts_; ///< frame -> the merge's note
    bool scanning_ = false;
    int shownFrame_ = -1;
    bool selecting_ = false;
};

} // namespace tofmpi::gui
