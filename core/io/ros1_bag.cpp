// ROS 1 bags through Debian's librosbag-storage: the bag's own index (connection and chunk
// records, read when the bag opens) lists the messages of each topic; a message is read by
// decompressing its chunk (bz2, lz4) as the library does. The library is not thread-safe, so
// reads take a lock.

#include "common/error.h"
#include "io/readers.h"
#include "io/topic_recording.h"

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>

#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace tofmpi::detail {

namespace {

/// The stream librosbag writes a message into.
struct ByteStream {
    std::vector<std::uint8_t>* out;
    std::uint8_t* advance(std::uint32_t n)
    {
        const std::size_t at = out->size();
        out->resize(at + n);
        return out->data() + at;
    }
};

class Ros1BagSource final : public MessageSource {
public:
    explicit Ros1BagSource(const std::string& path) : path_(path)
    {
        try {
            bag_.open(path, rosbag::bagmode::Read);
            rosbag::View all(bag_);
            std::map<std::string, TopicSummary> topics;
            for (const rosbag::ConnectionInfo* c : all.getConnections()) {
                TopicSummary& t = topics[c->topic];
                t.name = c->topic;
                if (!t.type.empty() && t.type != c->datatype)
                    throwInputError(path, "topic " + c->topic + " is recorded with two types (" + t.type + ", " +
                                              c->datatype + ")");
                t.type = c->datatype;
            }
            for (auto& [name, t] : topics) {
                rosbag::View v(bag_, rosbag::TopicQuery(name));
                t.messages = v.size();
                topics_.push_back(t);
            }
            std::ostringstream os;
            os << "ROS 1 bag v" << bag_.getMajorVersion() << "." << bag_.getMinorVersion() << ", " << topics_.size()
               << " topics, " << all.size() << " messages";
            describe_ = os.str();
        } catch (const rosbag::BagUnindexedException&) {
            throwInputError(path, "the bag has no index (its recording did not finish); rebuild it with "
                                  "'rosbag reindex'");
        } catch (const rosbag::BagException& e) {
            throwInputError(path, std::string("not a readable ROS 1 bag: ") + e.what());
        }
    }

    std::vector<TopicSummary> topics() const override { return topics_; }

    std::vector<MessageRef> index(const std::string& topic) const override
    {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = messages_.find(topic);
        if (it == messages_.end()) {
            std::vector<rosbag::MessageInstance> list;
            try {
                rosbag::View v(bag_, rosbag::TopicQuery(topic));
                for (const rosbag::MessageInstance& m : v) // index entries only: nothing is read
                    list.push_back(m);
            } catch (const rosbag::BagException& e) {
                throwInputError(path_, "topic " + topic + ": the bag's index cannot be read: " + e.what());
            }
            it = messages_.emplace(topic, std::move(list)).first;
        }
        std::vector<MessageRef> refs;
        refs.reserve(it->second.size());
        for (std::size_t k = 0; k < it->second.size(); ++k)
            refs.push_back({std::int64_t(it->second[k].getTime().toNSec()), k, 0});
        return refs;
    }

    std::vector<std::uint8_t> read(const std::string& topic, const MessageRef& ref) const override
    {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = messages_.find(topic);
        if (it == messages_.end() || ref.a >= it->second.size())
            throwInputError(path_, "topic " + topic + ": message " + std::to_string(ref.a) + " does not exist");
        std::vector<std::uint8_t> bytes;
        try {
            bytes.reserve(it->second[ref.a].size());
            ByteStream s{&bytes};
            it->second[ref.a].write(s);
        } catch (const rosbag::BagException& e) {
            throwInputError(path_, "topic " + topic + ", message " + std::to_string(ref.a) +
                                       ": cannot be read: " + e.what());
        }
        return bytes;
    }

    RosEncoding encoding() const override { return RosEncoding::Ros1; }
    std::string describe() const override { return describe_; }

private:
    std::string path_, describe_;
    mutable rosbag::Bag bag_;
    std::vector<TopicSummary> topics_;
    mutable std::mutex mutex_;
    mutable std::map<std::string, std::vector<rosbag::MessageInstance>> messages_;
};

} // namespace

bool probeRos1Bag(const std::uint8_t* data, std::uint64_t size)
{
    static const char magic[] = "#ROSBAG V2.0\n";
    return data && size >= sizeof magic - 1 && std::memcmp(data, magic, sizeof magic - 1) == 0;
}

std::shared_ptr<const MessageSource> openRos1BagSource(const std::string& path)
{
    return std::make_shared<Ros1BagSource>(path);
}

std::unique_ptr<Recording> openRos1Bag(const std::string& path, const OpenOptions& options)
{
    return openTopicRecording(openRos1BagSource(path), path, Format::Ros1Bag, options);
}

} // namespace tofmpi::detail
