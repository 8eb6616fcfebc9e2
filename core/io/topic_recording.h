#pragma once
/// @file topic_recording.h
/// Recordings of ROS topics (ROS 1 bags, rosbag2 .db3 and MCAP): a container backend lists the
/// topics and gives any message of a topic by its index entry; the topic recording picks the
/// depth topic, pairs it with its CameraInfo and AB/IR topics, and decodes sensor_msgs/Image
/// (mono16 / 16UC1 in mm, 32FC1 in m) or an organized PointCloud2 into frames.

#include "io/recording.h"
#include "io/ros_messages.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tofmpi {

struct TopicSummary {
    std::string name, type;
    std::uint64_t messages = 0;
};

/// Where a message is, as the backend knows it (a chunk and offset, a row id...), and its time.
struct MessageRef {
    std::int64_t timeNs = 0;
    std::uint64_t a = 0, b = 0;
    std::uint32_t part = 0; ///< the file of a recording split into several
};

/// A container of topics. read() is safe to call from several threads at once.
class MessageSource {
public:
    virtual ~MessageSource() = default;
    virtual std::vector<TopicSummary> topics() const = 0;
    /// The messages of a topic in time order, from the container's index (no message is read).
    virtual std::vector<MessageRef> index(const std::string& topic) const = 0;
    /// The serialized bytes of one message.
    virtual std::vector<std::uint8_t> read(const std::string& topic, const MessageRef& ref) const = 0;
    virtual RosEncoding encoding() const = 0;
    /// For `tofmpi info`: the container's own facts ("ROS 1 bag v2.0, 12 chunks, lz4").
    virtual std::string describe() const = 0;
};

/// Opens the recording of a source: the depth topic is OpenOptions::topic or the one chosen as
/// topicCandidates() ranks them (the choice is said in the info's warnings); several equally
/// likely ones are an error that lists them.
std::unique_ptr<Recording> openTopicRecording(std::shared_ptr<const MessageSource> source, const std::string& path,
                                              Format format, const OpenOptions& options);

/// A topic that could be the depth of a recording, with what was found on its first message.
struct DepthTopicCandidate {
    std::string name, type, encoding; ///< encoding of an Image ("mono16"...), "" for a cloud
    std::uint64_t messages = 0;
    int width = 0, height = 0;
    bool metric = false; ///< depth in mm or m (false: false colour and other encodings)
    int rank = 0;        ///< higher is likelier the depth (a name the drivers use, metric)
};

/// The depth-topic candidates of a recording of topics (ROS bags, rosbag2, MCAP), best first;
/// empty for a recording of another format. For the studio's topic choice.
std::vector<DepthTopicCandidate> depthTopicCandidates(const std::string& path, const OpenOptions& options = {});

} // namespace tofmpi
