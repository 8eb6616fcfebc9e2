#pragma once
/// @file overview_chart.h
/// The recording overview: one quality of every frame (from the summaries in the review
/// project: floor RMS raw or ground truth, inlier %, fill %, loose/tight normal angle, the
/// floor axis's pitch or roll, the physical multipath estimate, warnings) over the frame index,
/// the points coloured by decision, a line at the frame shown. A click goes to the nearest
/// frame; a drag along the frames selects a range, which the frame table then lists alone.

#include "review/project.h"

#include <QWidget>

#include <array>
#include <utility>

class QChart;
class QChartView;
class QComboBox;
class QLabel;
class QLineSeries;
class QRubberBand;
class QScatterSeries;
class QToolButton;
class QValueAxis;

namespace tofmpi::gui {

class OverviewChart : public QWidget {
    Q_OBJECT
public:
    /// The quantities offered (FrameTableModel's quality columns; Model: the loaded model's error).
    enum Quantity { RmsRaw, RmsGt, Inliers, Fill, Normals, Pitch, Roll, Mpi, Warnings, Model, QuantityCount };

    explicit OverviewChart(QWidget* parent = nullptr);

    void setProject(const tofmpi::ReviewProject* project);
    /// Redraws from the project (after its statuses or summaries changed).
    void refresh();
    void setCurrentFrame(int frame);
    void setQuantity(Quantity q);
    Quantity quantity() const;
    /// The model whose error the Model quantity draws (ModelRunner::modelKey; "": none); only errors made with
    /// the frames' current parameters are drawn.
    void setModelKey(const std::string& key);
    /// Frames drawn (with the quantity) per status: pending, accepted, rejected, flagged.
    std::array<int, 4> pointCounts() const;
    /// The frame at widget position `pos` of the chart view (nearest index), -1 outside.
    int frameAt(const QPoint& pos) const;
    /// The chart view's position of frame `frame` at the bottom of the plot (for the tests).
    QPoint positionOf(int frame) const;
    QChartView* chartView() const { return view_; }
    QComboBox* quantityCombo() const { return quantity_; }
    /// The selected range (first, last), or (-1, -1).
    std::pair<int, int> range() const { return range_; }
    void clearRange();

Q_SIGNALS:
    void frameActivated(int frame);
    /// A drag selected frames first..last; (-1, -1) when cleared.
    void rangeSelected(int first, int last);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    std::string modelKey_;
    void updateMarker();

    const tofmpi::ReviewProject* project_ = nullptr;
    QComboBox* quantity_ = nullptr;
    QLabel* rangeLabel_ = nullptr;
    QToolButton* clearRange_ = nullptr;
    QChartView* view_ = nullptr;
    QChart* chart_ = nullptr;
    QScatterSeries* series_[4] = {};
    QLineSeries* marker_ = nullptr;
    QValueAxis* axisX_ = nullptr;
    QValueAxis* axisY_ = nullptr;
    QRubberBand* band_ = nullptr;
    QPoint pressAt_;
    bool pressed_ = false;
    int current_ = -1;
    double yMin_ = 0, yMax_ = 1;
    std::pair<int, int> range_{-1, -1};
};

} // namespace tofmpi::gui
