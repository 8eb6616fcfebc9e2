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

#include "common/files.h"

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

#include <unistd.h>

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

/// The fields of a record header ("name=value" entries with a u32 length each), or what is wrong.
bool headerFields(const std::uint8_t* p, std::uint32_t n, std::map<std::string, std::string>& out)
{
    std::uint32_t at = 0;
    while (at < n) {
        if (n - at < 4)
            return false;
        std::uint32_t len;
        std::memcpy(&len, p + at, 4);
        at += 4;
        if (len > n - at)
            return false;
        const std::string f(reinterpret_cast<const char*>(p + at), len);
        const auto eq = f.find('=');
        if (eq == std::string::npos)
            return false;
        out[f.substr(0, eq)] = f.substr(eq + 1);
        at += len;
    }
    return true;
}

std::uint32_t fieldU32(const std::map<std::string, std::string>& f, const char* name)
{
    const auto it = f.find(name);
    std::uint32_t v = 0;
    if (it != f.end() && it->second.size() == 4)
        std::memcpy(&v, it->second.data(), 4);
    return v;
}

/// Reads a bag's record headers at their offsets (pread, not a memory map: the check touches a
/// few bytes of every record, and faulting in a page of a 2 GB map for each cost 40 ms an open).
class RecordReader {
public:
    explicit RecordReader(const std::string& path) : path_(path), fd_(openForReading(path, size_)) {}
    ~RecordReader() { ::close(fd_); }
    RecordReader(const RecordReader&) = delete;
    RecordReader& operator=(const RecordReader&) = delete;

    std::uint64_t size() const { return size_; }

    /// The n bytes at byte offset `at` (the caller has checked them against the size), valid
    /// until the next call. Reads a block of at least 8 KiB and serves what follows from it: a
    /// record's header, the chunk's first record and the next record mostly lie in one block.
    const std::uint8_t* bytes(std::uint64_t at, std::uint32_t n) const
    {
        if (at < blockAt_ || at + n > blockAt_ + block_.size()) {
            const std::uint64_t want = std::min<std::uint64_t>(std::max<std::uint32_t>(n, kBlock), size_ - std::min(at, size_));
            block_.resize(std::size_t(want));
            blockAt_ = at;
            std::size_t got = 0;
            while (got < want) {
                const ssize_t r = ::pread(fd_, block_.data() + got, want - got, off_t(at + got));
                if (r < 0 && errno == EINTR)
                    continue;
                if (r <= 0) {
                    block_.clear();
                    throwInputError(path_, "cannot read " + std::to_string(n) + " bytes at byte offset " +
                                               std::to_string(at) +
                                               (r < 0 ? std::string(": ") + std::strerror(errno) : std::string()));
                }
                got += std::size_t(r);
            }
            if (n > want) {
                block_.clear();
                throwInputError(path_, "cannot read " + std::to_string(n) + " bytes at byte offset " + std::to_string(at) +
                                           ": the file ends first");
            }
        }
        return block_.data() + (at - blockAt_);
    }

private:
    std::string path_;
    std::uint64_t size_ = 0;
    int fd_ = -1;
    static constexpr std::uint32_t kBlock = 8192;
    mutable std::vector<std::uint8_t> block_;
    mutable std::uint64_t blockAt_ = 0;
};

/// Longest record header and connection record accepted: a recorder writes a few hundred bytes
/// and message definitions of some kilobytes.
constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;
constexpr std::uint32_t kMaxConnectionBytes = 64u << 20;

/// Checks every record of the bag against the file's size before librosbag reads it (the library
/// trusts the lengths it reads and allocates what they say): each top-level record, the records
/// of uncompressed chunks, the index and chunk-info counts, the chunks' uncompressed sizes.
void validateBag(const std::string& path)
{
    const RecordReader file(path);
    const std::uint64_t size = file.size();
    std::function<void(std::uint64_t, std::uint64_t, bool)> walk = [&](std::uint64_t at, std::uint64_t end, bool inChunk) {
        while (at < end) {
            const auto where = [&] { return "the record at byte offset " + std::to_string(at); };
            if (end - at < 8)
                throwInputError(path, where() + " is cut short (" + std::to_string(end - at) + " bytes)");
            const std::uint32_t hl = loadU32(file.bytes(at, 4));
            if (hl > end - at - 8)
                throwInputError(path, where() + " announces a header of " + std::to_string(hl) + " bytes, more than the file holds");
            if (hl > kMaxHeaderBytes)
                throwInputError(path, where() + " announces a header of " + std::to_string(hl) + " bytes (at most " +
                                          std::to_string(kMaxHeaderBytes) + ")");
            const std::uint8_t* header = file.bytes(at + 4, hl + 4); // the header and the data length
            const std::uint32_t dl = loadU32(header + hl);
            if (dl > end - at - 8 - hl)
                throwInputError(path, where() + " announces " + std::to_string(dl) + " bytes of data, more than the " +
                                          (inChunk ? "chunk" : "file") + " holds");
            std::map<std::string, std::string> f;
            if (!headerFields(header, hl, f) || !f.count("op") || f["op"].size() != 1)
                throwInputError(path, where() + " has a malformed header");
            const std::uint8_t op = std::uint8_t(f["op"][0]);
            const std::uint64_t data = at + 8 + hl;
            if (op == 0x05) {
                const std::string c = f.count("compression") ? f["compression"] : "";
                const std::uint32_t usize = fieldU32(f, "size");
                if (c != "none" && c != "bz2" && c != "lz4")
                    throwInputError(path, where() + ": a chunk compressed with '" + c + "'");
                if (usize > (1u << 30) || (c == "none" && usize != dl))
                    throwInputError(path, where() + ": a chunk of " + std::to_string(usize) + " bytes uncompressed (" +
                                              std::to_string(dl) + " stored)");
                if (c == "none")
                    walk(data, data + dl, true);
            } else if (op == 0x04 && fieldU32(f, "ver") == 1 && std::uint64_t(fieldU32(f, "count")) * 12 != dl) {
                throwInputError(path, where() + ": an index of " + std::to_string(fieldU32(f, "count")) + " entries in " +
                                          std::to_string(dl) + " bytes");
            } else if (op == 0x06 && std::uint64_t(fieldU32(f, "count")) * 8 != dl) {
                throwInputError(path, where() + ": chunk information of " + std::to_string(fieldU32(f, "count")) +
                                          " connections in " + std::to_string(dl) + " bytes");
            } else if (op == 0x07) {
                if (dl > kMaxConnectionBytes)
                    throwInputError(path, where() + ": a connection header of " + std::to_string(dl) + " bytes (at most " +
                                              std::to_string(kMaxConnectionBytes) + ")");
                std::map<std::string, std::string> conn;
                if (!headerFields(file.bytes(data, dl), dl, conn))
                    throwInputError(path, where() + ": a malformed connection header");
            } else if (op == 0x03 && f.count("index_pos") && f["index_pos"].size() == 8) {
                std::uint64_t index;
                std::memcpy(&index, f["index_pos"].data(), 8);
                if (index > size)
                    throwInputError(path, where() + ": the index position " + std::to_string(index) + " is past the end");
            }
            at = data + dl;
        }
    };
    walk(13, size, false);
}

class Ros1BagSource final : public MessageSource {
public:
    explicit Ros1BagSource(const std::string& path) : path_(path)
    {
        validateBag(path);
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
