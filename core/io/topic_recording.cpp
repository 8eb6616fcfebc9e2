// The topic recording: depth topic choice, CameraInfo and AB pairing, frame decoding. The topic
// names and conventions are those of the paper's code and ADI's drivers
// (../shared/reference/adi-formats-current.md, section 5).

#include "io/topic_recording.h"

#include "common/error.h"
#include "io/readers.h"

#include <QFileInfo>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace tofmpi {

namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool endsWith(const std::string& s, const std::string& suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string parentOf(const std::string& topic)
{
    const auto p = topic.find_last_of('/');
    return p == std::string::npos ? std::string() : topic.substr(0, p);
}

/// ROS 1 "sensor_msgs/Image", ROS 2 "sensor_msgs/msg/Image".
bool isType(const std::string& type, const char* name)
{
    return type == std::string("sensor_msgs/") + name || type == std::string("sensor_msgs/msg/") + name;
}

bool isMetric(const std::string& encoding)
{
    const std::string e = lower(encoding);
    return e == "mono16" || e == "16uc1" || e == "32fc1";
}

/// How much a topic's name says depth: the names of the paper's code and ADI's drivers first.
int nameRank(const std::string& topic)
{
    const std::string t = lower(topic);
    if (endsWith(t, "aditof_depth") || endsWith(t, "/depth_image"))
        return 30;
    if (endsWith(t, "/depth/image_raw") || endsWith(t, "/depth/image_rect_raw") || endsWith(t, "/depth/image"))
        return 25;
    return t.find("depth") != std::string::npos ? 10 : 0;
}

std::string topicContext(const std::string& path, const std::string& topic, int message)
{
    return path + ": topic " + topic + ", message " + std::to_string(message);
}

std::vector<DepthTopicCandidate> rankCandidates(const MessageSource& source, const std::string& path)
{
    std::vector<DepthTopicCandidate> out;
    for (const TopicSummary& t : source.topics()) {
        const bool image = isType(t.type, "Image"), cloud = isType(t.type, "PointCloud2");
        if ((!image && !cloud) || t.messages == 0 || (image && nameRank(t.name) == 0))
            continue;
        DepthTopicCandidate c;
        c.name = t.name;
        c.type = t.type;
        c.messages = t.messages;
        const std::vector<MessageRef> idx = source.index(t.name);
        if (idx.empty())
            continue;
        const std::vector<std::uint8_t> bytes = source.read(t.name, idx.front());
        const std::string ctx = topicContext(path, t.name, 0);
        if (image) {
            const RosImage m = decodeRosImage(bytes.data(), bytes.size(), source.encoding(), ctx);
            c.encoding = m.encoding;
            c.width = int(m.width);
            c.height = int(m.height);
            c.metric = isMetric(m.encoding);
            c.rank = nameRank(t.name) + (c.metric ? 100 : 0);
        } else {
            const RosPointCloud2 m = decodeRosPointCloud2(bytes.data(), bytes.size(), source.encoding(), ctx);
            c.width = int(m.width);
            c.height = int(m.height);
            c.metric = m.height > 1; // an organized cloud in metres
            c.rank = (c.metric ? 50 : 0) + nameRank(t.name) / 2;
        }
        out.push_back(c);
    }
    std::stable_sort(out.begin(), out.end(), [](const DepthTopicCandidate& a, const DepthTopicCandidate& b) {
        return a.rank != b.rank ? a.rank > b.rank : a.messages > b.messages;
    });
    return out;
}

std::string listTopics(const std::vector<TopicSummary>& topics)
{
    std::ostringstream os;
    for (std::size_t i = 0; i < topics.size(); ++i)
        os << (i ? ", " : "") << topics[i].name << " (" << topics[i].type << ", " << topics[i].messages << ")";
    return os.str();
}

/// A float32 field of a cloud by name, or -1.
int floatField(const RosPointCloud2& c, const char* name)
{
    for (const RosPointField& f : c.fields)
        if (f.name == name && f.datatype == 7)
            return int(f.offset);
    return -1;
}

class TopicRecording final : public Recording {
public:
    TopicRecording(std::shared_ptr<const MessageSource> source, const std::string& path, Format format,
                   const OpenOptions& options)
        : source_(std::move(source))
    {
        info_.path = path;
        info_.format = format;
        info_.bytes = std::uint64_t(std::max<qint64>(0, QFileInfo(QString::fromStdString(path)).size()));
        const std::vector<TopicSummary> topics = source_->topics();
        chooseDepthTopic(topics, options);
        info_.topic = depth_;
        index_ = source_->index(depth_);
        if (index_.empty())
            throwInputError(path, "topic " + depth_ + " holds no message");
        info_.frames = int(std::min<std::size_t>(index_.size(), 1u << 30));
        // The first frame gives the size; the CameraInfo, the AB topic and the depth kind follow.
        const Frame first = decode(0, false, &encoding_);
        info_.width = first.depth.cols;
        info_.height = first.depth.rows;
        pairTopics(topics);
        info_.formatDetail = source_->describe();
        info_.header["topics"] = listTopics(topics);
        info_.header["depth_topic"] = depth_ + (cloud_ ? " (PointCloud2)" : " (" + encoding_ + ")");
        info_.header["camera_info_topic"] = cameraInfo_.empty() ? "none" : cameraInfo_;
        info_.header["ab_topic"] = ab_.empty() ? "none" : ab_;
        info_.planes = {"depth"};
        if (!ab_.empty())
            info_.planes.push_back("ab");
        if (cloud_)
            info_.planes.push_back("points");
        resolveCamera(options, headerCamera_, depthKind_);
        if (cloud_)
            refineCameraFromFrame(first, options);
    }

protected:
    Frame readFrameImpl(int index) const override { return decode(index, true); }

private:
    void chooseDepthTopic(const std::vector<TopicSummary>& topics, const OpenOptions& options)
    {
        if (!options.topic.empty()) {
            for (const TopicSummary& t : topics)
                if (t.name == options.topic) {
                    if (!isType(t.type, "Image") && !isType(t.type, "PointCloud2"))
                        throwUsageError("--topic " + t.name + " is a " + t.type +
                                        "; a depth topic is a sensor_msgs/Image or PointCloud2");
                    depth_ = t.name;
                    cloud_ = isType(t.type, "PointCloud2");
                    info_.header["depth_topic_from"] = "--topic";
                    return;
                }
            throwInputError(info_.path, "has no topic " + options.topic + "; its topics: " + listTopics(topics));
        }
        const std::vector<DepthTopicCandidate> c = rankCandidates(*source_, info_.path);
        std::vector<DepthTopicCandidate> metric;
        for (const auto& x : c)
            if (x.metric)
                metric.push_back(x);
        if (metric.empty()) {
            for (const auto& x : c)
                if (!x.metric && !x.encoding.empty())
                    throwInputError(info_.path,
                                    "the depth topic " + x.name + " is in " + x.encoding +
                                        " (false colour), not metric depth: record it as mono16 (aditof_roscpp: "
                                        "rqt_reconfigure depth_data_format = MONO16) or give --topic");
            throwInputError(info_.path, "holds no depth topic (a sensor_msgs/Image in mono16, 16UC1 or 32FC1, or "
                                        "an organized PointCloud2); its topics: " +
                                            listTopics(topics));
        }
        if (metric.size() > 1 && metric[0].rank == metric[1].rank) {
            std::ostringstream os;
            os << "holds several depth topics:";
            for (const auto& x : metric)
                if (x.rank == metric[0].rank)
                    os << " " << x.name << " (" << (x.encoding.empty() ? "PointCloud2" : x.encoding) << ", " << x.width
                       << "x" << x.height << ", " << x.messages << " messages)";
            os << "; choose one with --topic";
            throwInputError(info_.path, os.str());
        }
        depth_ = metric[0].name;
        cloud_ = metric[0].encoding.empty();
        info_.header["depth_topic_from"] =
            c.size() == 1 ? "chosen: the only candidate" : "chosen: the likeliest of " + std::to_string(c.size()) + " candidates";
        if (c.size() > 1)
            info_.warnings.push_back(info_.path + ": chose the depth topic " + depth_ + " among " +
                                     std::to_string(c.size()) + " candidates; --topic picks another");
    }

    void pairTopics(const std::vector<TopicSummary>& topics)
    {
        const std::string parent = parentOf(depth_);
        const std::string d = lower(depth_);
        const bool aditofRoscpp = d.find("aditof") != std::string::npos && endsWith(d, "aditof_depth");
        bool adiAb = false;
        // The CameraInfo of the same namespace (the depth one when there are several).
        int bestInfo = -1;
        for (const TopicSummary& t : topics) {
            if (!isType(t.type, "CameraInfo") || t.messages == 0)
                continue;
            const std::string p = parentOf(t.name), tl = lower(t.name);
            const int score = (p == parent ? 2 : (p == parentOf(parent) ? 1 : -100)) +
                              (tl.find("depth") != std::string::npos ? 1 : 0);
            if (score > bestInfo)
                bestInfo = score, cameraInfo_ = t.name;
        }
        if (bestInfo < 0)
            cameraInfo_.clear();
        // AB / IR beside it (or beside its namespace: /camera/depth/image_raw, /camera/ir/image_raw).
        static const char* const kAbNames[] = {"aditof_ir", "ab_image", "ir/image_raw", "ir", "ab", "amplitude"};
        for (const char* n : kAbNames) {
            for (const TopicSummary& t : topics)
                if (isType(t.type, "Image") && t.messages > 0 &&
                    (t.name == parent + "/" + n || t.name == parentOf(parent) + "/" + n)) {
                    ab_ = t.name;
                    adiAb = std::string(n) == "ab_image";
                    break;
                }
            if (!ab_.empty())
                break;
        }
        if (!ab_.empty())
            abIndex_ = source_->index(ab_);
        // What the depth is: the ADTF31xx driver (depth_image beside ab_image) publishes the SDK's
        // radial depth; aditof_roscpp and everything else (REP 118) Z depth.
        depthKind_ = DepthKind::Z;
        std::string kindFrom = "Z: the ROS convention for depth images (REP 118)";
        if (!cloud_ && endsWith(d, "/depth_image") && adiAb) {
            depthKind_ = DepthKind::Radial;
            kindFrom = "radial: the ADTF31xx driver's depth_image (beside ab_image)";
        } else if (aditofRoscpp) {
            kindFrom = "Z, already undistorted: aditof_roscpp corrects the depth before publishing it";
        } else if (cloud_) {
            kindFrom = "Z: the point cloud's z";
        }
        info_.header["depth_kind_from"] = kindFrom;
        if (cameraInfo_.empty())
            return;
        const std::vector<MessageRef> idx = source_->index(cameraInfo_);
        if (idx.empty()) {
            // The summary (a bag's metadata) counted messages the storage does not hold.
            info_.warnings.push_back(info_.path + ": " + cameraInfo_ +
                                     " is listed with messages but none can be read; the camera is not taken from it");
            cameraInfo_.clear();
            return;
        }
        const std::vector<std::uint8_t> bytes = source_->read(cameraInfo_, idx.front());
        const RosCameraInfo ci =
            decodeRosCameraInfo(bytes.data(), bytes.size(), source_->encoding(), topicContext(info_.path, cameraInfo_, 0));
        CameraModel cam;
        cam.width = int(ci.width ? ci.width : std::uint32_t(info_.width));
        cam.height = int(ci.height ? ci.height : std::uint32_t(info_.height));
        cam.K = {ci.K[0], ci.K[4], ci.K[2], ci.K[5]};
        const std::string model = lower(ci.distortionModel);
        const std::size_t n = model == "rational_polynomial" ? 8 : model == "plumb_bob" ? 5 : 0;
        if (n == 0 && !ci.D.empty() && !ci.distortionModel.empty())
            info_.warnings.push_back(info_.path + ": " + cameraInfo_ + " has the distortion model '" +
                                     ci.distortionModel + "', which is not read; no distortion is applied");
        for (std::size_t i = 0; i < std::min(n, ci.D.size()); ++i)
            cam.distortion.coeffs[i] = ci.D[i];
        cam.distortion.model = n == 8 ? DistortionModel::Rational : n == 5 ? DistortionModel::BrownConrady
                                                                           : DistortionModel::None;
        if (cam.distortion.isZero())
            cam.distortion.model = DistortionModel::None;
        cam.undistort = !aditofRoscpp; // do not apply D twice
        cam.sourceDetail = "the CameraInfo of " + cameraInfo_ + (aditofRoscpp ? " (D not applied: the depth is "
                                                                               "already undistorted)"
                                                                             : "");
        if (cam.K.valid())
            headerCamera_ = cam;
        else
            info_.warnings.push_back(info_.path + ": " + cameraInfo_ + " holds no usable K");
    }

    /// Frame k of the depth topic (with its AB when `withAb`); `encoding` receives the image's.
    Frame decode(int k, bool withAb, std::string* encoding = nullptr) const
    {
        const std::vector<std::uint8_t> bytes = source_->read(depth_, index_[std::size_t(k)]);
        const std::string ctx = topicContext(info_.path, depth_, k);
        Frame f;
        if (cloud_) {
            decodeCloud(bytes, ctx, f);
        } else {
            const RosImage m = decodeRosImage(bytes.data(), bytes.size(), source_->encoding(), ctx);
            f.depth = imageToMat(m, ctx, true);
            f.meta.timestampS = double(m.header.stampNs) * 1e-9;
            if (encoding)
                *encoding = m.encoding;
        }
        if (withAb && !abIndex_.empty()) {
            // The AB message nearest in time (the drivers stamp both alike).
            const std::int64_t t = index_[std::size_t(k)].timeNs;
            auto it = std::lower_bound(abIndex_.begin(), abIndex_.end(), t,
                                       [](const MessageRef& r, std::int64_t v) { return r.timeNs < v; });
            if (it == abIndex_.end() || (it != abIndex_.begin() && t - (it - 1)->timeNs < it->timeNs - t))
                --it;
            const std::int64_t gap = std::llabs(it->timeNs - t);
            if (gap <= 50000000) { // 50 ms
                const int j = int(it - abIndex_.begin());
                const std::vector<std::uint8_t> ab = source_->read(ab_, *it);
                const std::string actx = topicContext(info_.path, ab_, j);
                const RosImage m = decodeRosImage(ab.data(), ab.size(), source_->encoding(), actx);
                cv::Mat a = imageToMat(m, actx, false);
                if (a.size() == f.depth.size())
                    a.convertTo(f.ab, CV_16U);
            }
        }
        f.meta.frameNumber = std::uint32_t(k);
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

    /// Image pixels as CV_32FC1 (depth: mm) or their own values (AB).
    static cv::Mat imageToMat(const RosImage& m, const std::string& ctx, bool depth)
    {
        const std::string e = lower(m.encoding);
        const int bpp = e == "mono16" || e == "16uc1" ? 2 : e == "32fc1" ? 4 : e == "mono8" || e == "8uc1" ? 1 : 0;
        if (bpp == 0 || (depth && bpp == 1))
            throwInputError(ctx, "image encoding '" + m.encoding + "' is not " +
                                     (depth ? "metric depth (mono16, 16UC1 in mm or 32FC1 in m)" : "mono8 or mono16"));
        if (m.width == 0 || m.height == 0 || m.width > 16384 || m.height > 16384)
            throwInputError(ctx, "implausible image size " + std::to_string(m.width) + "x" + std::to_string(m.height));
        const std::size_t row = std::size_t(m.width) * std::size_t(bpp);
        if (m.step < row || m.dataBytes < std::size_t(m.step) * (m.height - 1) + row)
            throwInputError(ctx, "image data of " + std::to_string(m.dataBytes) + " bytes (step " +
                                     std::to_string(m.step) + ") is too small for " + std::to_string(m.width) + "x" +
                                     std::to_string(m.height) + " " + m.encoding);
        cv::Mat out(int(m.height), int(m.width), CV_32FC1);
        for (int v = 0; v < int(m.height); ++v) {
            const std::uint8_t* src = m.data + std::size_t(v) * m.step;
            float* dst = out.ptr<float>(v);
            for (int u = 0; u < int(m.width); ++u) {
                const std::uint8_t* p = src + std::size_t(u) * std::size_t(bpp);
                if (bpp == 1) {
                    dst[u] = float(p[0]);
                } else if (bpp == 2) {
                    dst[u] = float(m.bigEndian ? (p[0] << 8 | p[1]) : (p[0] | p[1] << 8));
                } else {
                    std::uint8_t b[4] = {p[0], p[1], p[2], p[3]};
                    if (m.bigEndian)
                        std::swap(b[0], b[3]), std::swap(b[1], b[2]);
                    float metres;
                    std::memcpy(&metres, b, 4);
                    dst[u] = std::isfinite(metres) && metres > 0 ? metres * 1000.0f : 0.0f;
                }
            }
        }
        return out;
    }

    void decodeCloud(const std::vector<std::uint8_t>& bytes, const std::string& ctx, Frame& f) const
    {
        const RosPointCloud2 c = decodeRosPointCloud2(bytes.data(), bytes.size(), source_->encoding(), ctx);
        const int ox = floatField(c, "x"), oy = floatField(c, "y"), oz = floatField(c, "z");
        if (ox < 0 || oy < 0 || oz < 0)
            throwInputError(ctx, "the point cloud has no float32 x, y and z fields");
        if (c.height <= 1)
            throwInputError(ctx, "the point cloud is not organized (height " + std::to_string(c.height) +
                                     "): a depth image needs rows and columns");
        if (c.bigEndian)
            throwInputError(ctx, "big-endian point clouds are not read");
        if (c.width > 16384 || c.height > 16384 || c.pointStep < 12 ||
            std::uint32_t(std::max({ox, oy, oz})) + 4 > c.pointStep ||
            std::uint64_t(c.rowStep) < std::uint64_t(c.width) * c.pointStep ||
            c.dataBytes < std::uint64_t(c.rowStep) * c.height)
            throwInputError(ctx, "point cloud data of " + std::to_string(c.dataBytes) + " bytes does not hold " +
                                     std::to_string(c.width) + "x" + std::to_string(c.height) + " points of " +
                                     std::to_string(c.pointStep) + " bytes");
        f.points.create(int(c.height), int(c.width), CV_32FC3);
        f.depth.create(int(c.height), int(c.width), CV_32FC1);
        for (int v = 0; v < int(c.height); ++v)
            for (int u = 0; u < int(c.width); ++u) {
                const std::uint8_t* p = c.data + std::size_t(v) * c.rowStep + std::size_t(u) * c.pointStep;
                float x, y, z;
                std::memcpy(&x, p + ox, 4);
                std::memcpy(&y, p + oy, 4);
                std::memcpy(&z, p + oz, 4);
                const bool ok = std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && z > 0;
                const float nan = std::numeric_limits<float>::quiet_NaN();
                f.points.at<cv::Vec3f>(v, u) = ok ? cv::Vec3f(x, y, z) : cv::Vec3f(nan, nan, nan);
                f.depth.at<float>(v, u) = ok ? z * 1000.0f : 0.0f;
            }
        f.meta.timestampS = double(c.header.stampNs) * 1e-9;
    }

    std::shared_ptr<const MessageSource> source_;
    std::string depth_, cameraInfo_, ab_;
    std::string encoding_; ///< of the first depth message
    bool cloud_ = false;
    std::vector<MessageRef> index_, abIndex_;
    std::optional<CameraModel> headerCamera_;
    DepthKind depthKind_ = DepthKind::Z;
};

} // namespace

namespace detail {
std::shared_ptr<const MessageSource> openMessageSource(const std::string& path, Format format)
{
    switch (format) {
    case Format::Ros1Bag: return openRos1BagSource(path);
    case Format::Ros2Bag: return openRos2BagSource(path);
    case Format::Mcap: return openMcapSource(path);
    default: return nullptr;
    }
}
} // namespace detail

std::unique_ptr<Recording> openTopicRecording(std::shared_ptr<const MessageSource> source, const std::string& path,
                                              Format format, const OpenOptions& options)
{
    return std::make_unique<TopicRecording>(std::move(source), path, format, options);
}

std::vector<DepthTopicCandidate> depthTopicCandidates(const std::string& path, const OpenOptions& options)
{
    const Format f = options.format == Format::Auto ? detectFormat(path) : options.format;
    const std::shared_ptr<const MessageSource> source = detail::openMessageSource(path, f);
    return source ? rankCandidates(*source, path) : std::vector<DepthTopicCandidate>{};
}

} // namespace tofmpi
