#pragma once
/// @file filmstrip.h
/// A strip of thumbnails along the frame slider: the frames around the one shown, each its
/// depth (Turbo over its own 2nd-98th percentile) with a bar in its status colour, the shown
/// frame outlined. Thumbnails are made lazily, only for the frames in view, on a background
/// thread at idle priority, and kept (a few hundred) while stepping. A click goes to a frame,
/// the wheel scrolls the strip.

#include "review/project.h"

#include <QImage>
#include <QWidget>

#include <condition_variable>
#include <cstdint>
#include <list>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace tofmpi {
class Recording;
}

namespace tofmpi::gui {

class Filmstrip : public QWidget {
    Q_OBJECT
public:
    static constexpr int kThumbHeight = 48;

    explicit Filmstrip(QWidget* parent = nullptr);
    ~Filmstrip() override;

    /// The recording to show and its project (for the statuses; may be null). The recording
    /// must stay alive until the next call: this returns once the worker is done with the
    /// previous one (call it with null before destroying a recording).
    void setRecording(const tofmpi::Recording* recording, const tofmpi::ReviewProject* project);
    void setCurrentFrame(int frame);
    /// Thumbnails ready, of frames in view or kept.
    int cachedThumbnails() const { return int(cache_.size()); }
    /// The frames laid out now, left to right.
    const std::vector<int>& framesInView() const { return inView_; }
    /// The frame under widget position `pos`, or -1.
    int frameAt(const QPoint& pos) const;
    /// The centre of frame `frame`'s thumbnail, or (-1, -1) when it is not in view.
    QPoint positionOf(int frame) const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

Q_SIGNALS:
    void frameActivated(int frame);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void layoutFrames();
    void requestMissing();
    void stopWorker();
    void work();
    int thumbWidth() const;

    const tofmpi::Recording* recording_ = nullptr;
    const tofmpi::ReviewProject* project_ = nullptr;
    int current_ = -1, first_ = 0;
    std::vector<int> inView_;
    std::map<int, QImage> cache_;
    std::list<int> age_; ///< cached frames, most recent last

    // The worker: makes the thumbnails of `wanted_` (newest request wins).
    std::thread thread_;
    std::mutex mutex_;
    std::mutex readMutex_; ///< held while the worker reads a frame (before mutex_ when both)
    std::condition_variable wake_;
    std::vector<int> wanted_;
    bool quit_ = false;
    std::uint64_t generation_ = 0; ///< of the recording; guarded by mutex_ in the worker
};

} // namespace tofmpi::gui
