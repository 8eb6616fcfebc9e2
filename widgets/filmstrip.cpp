#include "filmstrip.h"

#include "color_maps.h"
#include "depth_view.h"
#include "frame_browser.h"

#include "io/recording.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#ifdef __linux__
#include <sched.h>
#endif

namespace tofmpi::gui {

namespace {
constexpr int kGap = 3, kBar = 5, kMargin = 2;
constexpr std::size_t kKeep = 400;

/// The depth of `frame` as a Turbo thumbnail `height` pixels high.
QImage thumbnail(const tofmpi::Frame& frame, int height)
{
    const cv::Mat& depth = frame.depth;
    if (depth.empty())
        return {};
    const int width = std::max(1, int(std::lround(double(depth.cols) * height / std::max(1, depth.rows))));
    // Nearest neighbour by hand: OpenCV's parallel resize would start its thread pool from this
    // idle-priority thread, and the pool's threads would inherit that priority.
    cv::Mat small(height, width, CV_32FC1);
    for (int y = 0; y < height; ++y) {
        const float* src = depth.ptr<float>(std::min(depth.rows - 1, int((y + 0.5) * depth.rows / height)));
        float* dst = small.ptr<float>(y);
        for (int x = 0; x < width; ++x)
            dst[x] = src[std::min(depth.cols - 1, int((x + 0.5) * depth.cols / width))];
    }
    return colorizeDepth(small, robustDepthRange(small, 2.0, 98.0), ColorMap::Turbo);
}
} // namespace

struct Filmstrip::Shared {
    std::mutex mutex;
    std::condition_variable wake;
    std::vector<int> wanted;                          ///< frames to make, nearest first
    std::shared_ptr<const tofmpi::Recording> recording;
    std::uint64_t generation = 0;
    Filmstrip* target = nullptr;                      ///< null once the widget is gone
    bool quit = false;
    std::atomic<bool> running{true};
};

namespace {
/// The worker: makes the thumbnails wanted, at idle priority, and posts them to the widget.
void makeThumbnails(const std::shared_ptr<Filmstrip::Shared>& shared)
{
#ifdef __linux__
    sched_param none{};
    (void)sched_setscheduler(0, SCHED_IDLE, &none); // only when a core would idle
#endif
    for (;;) {
        int frame = -1;
        std::shared_ptr<const tofmpi::Recording> recording;
        std::uint64_t generation = 0;
        {
            std::unique_lock<std::mutex> lock(shared->mutex);
            shared->wake.wait(lock, [&] { return shared->quit || !shared->wanted.empty(); });
            if (shared->quit)
                break;
            frame = shared->wanted.front();
            shared->wanted.erase(shared->wanted.begin());
            recording = shared->recording;
            generation = shared->generation;
        }
        if (!recording)
            continue;
        QImage image; // null for a frame that cannot be read: drawn crossed out
        try {
            image = thumbnail(recording->readFrame(frame), Filmstrip::kThumbHeight);
        } catch (const std::exception&) {
        }
        const std::lock_guard<std::mutex> lock(shared->mutex);
        if (shared->quit)
            break;
        if (generation != shared->generation || !shared->target)
            continue;
        Filmstrip* target = shared->target; // alive while the mutex is held; Qt drops posts to a deleted widget
        QMetaObject::invokeMethod(
            target, [target, frame, generation, image] { target->addThumbnail(frame, generation, image); },
            Qt::QueuedConnection);
    }
    shared->running = false;
}
} // namespace

Filmstrip::Filmstrip(QWidget* parent) : QWidget(parent), shared_(std::make_shared<Shared>())
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(tr("The frames around the one shown (a bar in each status's colour); click to go to one, "
                  "the wheel scrolls"));
    shared_->target = this;
    std::thread([shared = shared_] { makeThumbnails(shared); }).detach();
}

Filmstrip::~Filmstrip()
{
    {
        const std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->quit = true;
        shared_->target = nullptr;
        shared_->recording.reset();
    }
    shared_->wake.notify_all();
    // A bounded wait (the program may be ending): the worker leaves after the frame it reads.
    for (int i = 0; i < 600 && shared_->running.load(); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

QSize Filmstrip::sizeHint() const { return {600, kThumbHeight + kBar + 2 * kMargin + 2}; }
QSize Filmstrip::minimumSizeHint() const { return {100, sizeHint().height()}; }

int Filmstrip::thumbWidth() const
{
    if (!recording_ || recording_->info().height <= 0)
        return kThumbHeight * 4 / 3;
    return std::max(8, int(std::lround(double(recording_->info().width) * kThumbHeight / recording_->info().height)));
}

void Filmstrip::setRecording(std::shared_ptr<const tofmpi::Recording> recording,
                             const tofmpi::ReviewProject* project)
{
    {
        const std::lock_guard<std::mutex> lock(shared_->mutex);
        ++shared_->generation; // what the worker makes of the previous recording is dropped
        shared_->wanted.clear();
        shared_->recording = recording;
        generation_ = shared_->generation;
    }
    recording_ = std::move(recording);
    project_ = project;
    cache_.clear();
    age_.clear();
    current_ = -1;
    first_ = 0;
    layoutFrames();
    update();
}

void Filmstrip::addThumbnail(int frame, std::uint64_t generation, const QImage& image)
{
    if (generation != generation_)
        return;
    if (!cache_.count(frame))
        age_.push_back(frame);
    cache_[frame] = image;
    // Beyond kKeep, the oldest thumbnails not in view go (one in view goes back in the queue).
    for (std::size_t guard = age_.size(); cache_.size() > kKeep && guard > 0; --guard) {
        const int old = age_.front();
        age_.pop_front();
        if (std::find(inView_.begin(), inView_.end(), old) == inView_.end())
            cache_.erase(old);
        else
            age_.push_back(old);
    }
    update();
}

void Filmstrip::setCurrentFrame(int frame)
{
    current_ = frame;
    const int slots = std::max(1, (width() - 2 * kMargin + kGap) / (thumbWidth() + kGap));
    first_ = std::max(0, frame - slots / 2);
    layoutFrames();
    update();
}

void Filmstrip::layoutFrames()
{
    inView_.clear();
    if (!recording_)
        return;
    const int n = recording_->frameCount();
    const int slots = std::max(1, (width() - 2 * kMargin + kGap) / (thumbWidth() + kGap));
    first_ = std::clamp(first_, 0, std::max(0, n - slots));
    for (int k = 0; k < slots && first_ + k < n; ++k)
        inView_.push_back(first_ + k);
    requestMissing();
}

void Filmstrip::requestMissing()
{
    std::vector<int> missing;
    for (int f : inView_)
        if (!cache_.count(f))
            missing.push_back(f);
    // The shown frame's neighbours first.
    std::sort(missing.begin(), missing.end(),
              [this](int a, int b) { return std::abs(a - current_) < std::abs(b - current_); });
    {
        const std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->wanted = std::move(missing);
    }
    shared_->wake.notify_all();
}

int Filmstrip::frameAt(const QPoint& pos) const
{
    const int w = thumbWidth() + kGap;
    if (pos.x() < kMargin)
        return -1;
    const int k = (pos.x() - kMargin) / w;
    return k >= 0 && k < int(inView_.size()) ? inView_[std::size_t(k)] : -1;
}

QPoint Filmstrip::positionOf(int frame) const
{
    const auto it = std::find(inView_.begin(), inView_.end(), frame);
    if (it == inView_.end())
        return {-1, -1};
    const int tw = thumbWidth();
    return {kMargin + int(it - inView_.begin()) * (tw + kGap) + tw / 2, kMargin + kThumbHeight / 2};
}

void Filmstrip::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const int tw = thumbWidth();
    for (std::size_t k = 0; k < inView_.size(); ++k) {
        const int f = inView_[k];
        const QRect box(kMargin + int(k) * (tw + kGap), kMargin, tw, kThumbHeight);
        const auto it = cache_.find(f);
        if (it != cache_.end() && !it->second.isNull())
            p.drawImage(box, it->second);
        else
            p.fillRect(box, QColor(70, 70, 70)); // not made yet
        if (it != cache_.end() && it->second.isNull()) { // unreadable
            p.setPen(QPen(QColor(207, 34, 46), 2));
            p.drawLine(box.topLeft(), box.bottomRight());
            p.drawLine(box.topRight(), box.bottomLeft());
        }
        tofmpi::FrameStatus status = tofmpi::FrameStatus::Pending;
        if (project_ && f < project_->frameCount())
            status = project_->frame(f).status;
        p.fillRect(QRect(box.left(), box.bottom() + 2, tw, kBar), statusColor(status));
        p.setPen(Qt::white);
        p.drawText(box.adjusted(3, 1, -2, -1), Qt::AlignLeft | Qt::AlignTop, QString::number(f));
        if (f == current_) {
            p.setPen(QPen(QColor(30, 110, 220), 2));
            p.drawRect(box.adjusted(0, 0, -1, kBar + 1));
        }
    }
}

void Filmstrip::mousePressEvent(QMouseEvent* event)
{
    const int f = frameAt(event->position().toPoint());
    if (f >= 0 && event->button() == Qt::LeftButton)
        Q_EMIT frameActivated(f);
}

void Filmstrip::wheelEvent(QWheelEvent* event)
{
    const int steps = event->angleDelta().y() / 120 + event->angleDelta().x() / 120;
    first_ -= steps * std::max(1, int(inView_.size()) / 4);
    layoutFrames();
    update();
}

void Filmstrip::resizeEvent(QResizeEvent*)
{
    if (current_ >= 0)
        setCurrentFrame(current_);
    else
        layoutFrames();
}

} // namespace tofmpi::gui
