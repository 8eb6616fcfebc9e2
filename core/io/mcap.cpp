// MCAP reader: magic, header, data section, summary section, footer, magic. Records are
// `u8 opcode | u64 length | content`; strings are u32 length + bytes, maps and arrays u32 byte
// length + entries. The summary gives the channels (and their schemas: the message types) and a
// chunk index per chunk, which points at the message index records written after the chunk:
// (log time, offset in the uncompressed chunk) per message. A file without a summary (recording
// not finished) is scanned once, with a warning in the source's description.

#include "io/mcap.h"

#include "common/error.h"
#include "common/files.h"
#include "io/readers.h"
#include "io/topic_recording.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>

namespace tofmpi {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum : std::uint8_t { kHeader = 1, kFooter = 2, kSchema = 3, kChannel = 4, kMessage = 5, kChunk = 6,
                      kMessageIndex = 7, kChunkIndex = 8, kStatistics = 11, kDataEnd = 15 };

/// Bounds-checked reading of a record's content.
class Cursor {
public:
    Cursor(const std::uint8_t* p, std::uint64_t n, const std::string& file, std::uint64_t base)
        : p_(p), n_(n), file_(file), base_(base) {}
    [[noreturn]] void fail(const std::string& what) const
    {
        throwInputError(file_, "at byte offset " + std::to_string(base_ + at_) + ": " + what);
    }
    void need(std::uint64_t k, const char* what) const
    {
        if (k > n_ - at_)
            fail(std::string("a record ends inside ") + what);
    }
    template <typename T>
    T get(const char* what)
    {
        need(sizeof(T), what);
        T v;
        std::memcpy(&v, p_ + at_, sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    std::string str(const char* what)
    {
        const std::uint32_t len = get<std::uint32_t>(what);
        need(len, what);
        std::string s(reinterpret_cast<const char*>(p_ + at_), len);
        at_ += len;
        return s;
    }
    const std::uint8_t* bytes(std::uint64_t k, const char* what)
    {
        need(k, what);
        const std::uint8_t* q = p_ + at_;
        at_ += k;
        return q;
    }
    std::uint64_t left() const { return n_ - at_; }
    std::uint64_t at() const { return at_; }

private:
    const std::uint8_t* p_;
    std::uint64_t n_, at_ = 0;
    const std::string& file_;
    std::uint64_t base_;
};

struct Chunk {
    std::uint64_t offset = 0, length = 0;       ///< of the chunk record in the file
    std::uint64_t indexOffset = 0, indexLength = 0;
    std::map<std::uint16_t, std::uint64_t> messageIndexes; ///< channel -> message index record
};

struct McapChannel {
    std::uint16_t id = 0;
    std::string topic, type, encoding;
};

class McapSource final : public MessageSource {
public:
    explicit McapSource(const std::string& path) : path_(path), file_(path)
    {
        const std::uint8_t* b = file_.data();
        const std::uint64_t size = file_.size();
        if (size < 8 || std::memcmp(b, kMagic, 8) != 0)
            throwInputError(path, "not an MCAP file: it does not start with the MCAP magic");
        // The footer record: opcode, length 20, summary start u64, summary offset start u64, crc u32.
        constexpr std::uint64_t kFooterBytes = 1 + 8 + 20;
        const std::uint64_t footer = size >= 8 + kFooterBytes + 8 ? size - 8 - kFooterBytes : 0;
        const bool closed = footer && std::memcmp(b + size - 8, kMagic, 8) == 0 && b[footer] == kFooter;
        std::uint64_t summaryStart = 0;
        if (closed) {
            Cursor f(b + footer + 9, 20, path, footer + 9);
            summaryStart = f.get<std::uint64_t>("the footer");
        }
        if (summaryStart >= 8 && summaryStart < footer)
            readSummary(summaryStart, footer);
        else
            scan(closed ? "the file has no summary" : "the file does not end with a footer (a recording not finished)");
        bool ros1 = false, cdr = false;
        for (const auto& [id, c] : channels_) {
            ros1 = ros1 || c.encoding == "ros1";
            cdr = cdr || c.encoding == "cdr";
        }
        if (ros1 && cdr)
            throwInputError(path, "its channels mix ros1 and cdr messages; split the file by encoding");
        encoding_ = ros1 ? RosEncoding::Ros1 : RosEncoding::Cdr;
        std::map<std::string, TopicSummary> topics;
        for (const auto& [id, c] : channels_) {
            TopicSummary& t = topics[c.topic];
            t.name = c.topic;
            t.type = c.type;
            t.messages += counts_.count(id) ? counts_[id] : 0;
        }
        std::uint64_t total = 0;
        for (auto& [n, t] : topics) {
            topics_.push_back(t);
            total += t.messages;
        }
        std::ostringstream os;
        os << "MCAP, " << topics_.size() << " topics, " << total << " messages in " << chunks_.size() << " chunks";
        if (!note_.empty())
            os << " (" << note_ << ")";
        describe_ = os.str();
    }

    std::vector<TopicSummary> topics() const override { return topics_; }

    std::vector<MessageRef> index(const std::string& topic) const override
    {
        std::vector<MessageRef> refs;
        for (std::size_t k = 0; k < chunks_.size(); ++k)
            for (const auto& [channel, at] : chunks_[k].messageIndexes) {
                if (!channels_.count(channel) || channels_.at(channel).topic != topic)
                    continue;
                Cursor r = record(at, kMessageIndex, "a message index");
                if (r.get<std::uint16_t>("a message index") != channel)
                    r.fail("the message index names another channel");
                const std::uint32_t bytes = r.get<std::uint32_t>("a message index");
                if (bytes % 16 || bytes > r.left())
                    r.fail("a message index of " + std::to_string(bytes) + " bytes");
                for (std::uint32_t i = 0; i < bytes / 16; ++i) {
                    const std::uint64_t t = r.get<std::uint64_t>("a message index");
                    refs.push_back({std::int64_t(t), k, r.get<std::uint64_t>("a message index")});
                }
            }
        for (const auto& [t, at] : loose_) // messages outside chunks (scanned files)
            if (channels_.count(at.first) && channels_.at(at.first).topic == topic)
                refs.push_back({t, ~0ull, at.second});
        for (const Scanned& m : scanned_) // messages in chunks of a scanned file
            if (channels_.count(m.channel) && channels_.at(m.channel).topic == topic)
                refs.push_back({m.t, m.chunk, m.offset});
        std::stable_sort(refs.begin(), refs.end(), [](const MessageRef& a, const MessageRef& b) { return a.timeNs < b.timeNs; });
        return refs;
    }

    std::vector<std::uint8_t> read(const std::string& topic, const MessageRef& ref) const override
    {
        if (ref.a == ~0ull) { // a message record of the data section
            Cursor r = record(ref.b, kMessage, "a message");
            return message(r, topic);
        }
        if (ref.a >= chunks_.size())
            throwInputError(path_, "topic " + topic + ": no chunk " + std::to_string(ref.a));
        std::lock_guard<std::mutex> lock(mutex_);
        if (cachedChunk_ != ref.a) {
            decompress(chunks_[ref.a], cache_);
            cachedChunk_ = ref.a;
        }
        if (ref.b + 9 > cache_.size())
            throwInputError(path_, "topic " + topic + ": a message index points past its chunk at byte offset " +
                                       std::to_string(chunks_[ref.a].offset));
        std::uint64_t len;
        std::memcpy(&len, cache_.data() + ref.b + 1, 8);
        if (cache_[ref.b] != kMessage || len > cache_.size() - ref.b - 9)
            throwInputError(path_, "topic " + topic + ": the message index of the chunk at byte offset " +
                                       std::to_string(chunks_[ref.a].offset) + " points at no message");
        Cursor r(cache_.data() + ref.b + 9, len, path_, chunks_[ref.a].offset);
        return message(r, topic);
    }

    RosEncoding encoding() const override { return encoding_; }
    std::string describe() const override { return describe_; }

private:
    /// The content of the record at `at`, which must be of `opcode`.
    Cursor record(std::uint64_t at, std::uint8_t opcode, const char* what) const
    {
        const std::uint64_t size = file_.size();
        if (at > size || size - at < 9)
            throwInputError(path_, std::string(what) + " at byte offset " + std::to_string(at) + " is past the end");
        std::uint64_t len;
        std::memcpy(&len, file_.data() + at + 1, 8);
        if (file_.data()[at] != opcode || len > size - at - 9)
            throwInputError(path_, std::string("byte offset ") + std::to_string(at) + " holds no " + what);
        return Cursor(file_.data() + at + 9, len, path_, at + 9);
    }

    std::vector<std::uint8_t> message(Cursor& r, const std::string& topic) const
    {
        const std::uint16_t channel = r.get<std::uint16_t>("a message");
        if (!channels_.count(channel) || channels_.at(channel).topic != topic)
            r.fail("a message of channel " + std::to_string(channel) + ", not of topic " + topic);
        r.get<std::uint32_t>("a message");
        r.get<std::uint64_t>("a message");
        r.get<std::uint64_t>("a message");
        const std::uint64_t n = r.left();
        const std::uint8_t* p = r.bytes(n, "a message");
        return std::vector<std::uint8_t>(p, p + n);
    }

    void parseChannel(Cursor& r)
    {
        McapChannel c;
        c.id = r.get<std::uint16_t>("a channel");
        const std::uint16_t schema = r.get<std::uint16_t>("a channel");
        c.topic = r.str("a channel's topic");
        c.encoding = r.str("a channel's message encoding");
        c.type = schemas_.count(schema) ? schemas_[schema] : std::string();
        channels_[c.id] = c;
    }

    void parseSchema(Cursor& r)
    {
        const std::uint16_t id = r.get<std::uint16_t>("a schema");
        schemas_[id] = r.str("a schema's name");
        for (auto& [cid, c] : channels_) // channels before their schema (in a summary, rarely)
            if (c.type.empty())
                c.type = schemas_[id];
    }

    void readSummary(std::uint64_t at, std::uint64_t end)
    {
        std::vector<std::pair<std::uint16_t, std::uint16_t>> pending;
        while (at + 9 <= end) {
            const std::uint8_t op = file_.data()[at];
            std::uint64_t len;
            std::memcpy(&len, file_.data() + at + 1, 8);
            if (len > end - at - 9)
                throwInputError(path_, "the summary record at byte offset " + std::to_string(at) + " runs past the footer");
            Cursor r(file_.data() + at + 9, len, path_, at + 9);
            if (op == kSchema) {
                parseSchema(r);
            } else if (op == kChannel) {
                parseChannel(r);
            } else if (op == kChunkIndex) {
                Chunk c;
                r.get<std::uint64_t>("a chunk index");
                r.get<std::uint64_t>("a chunk index");
                c.offset = r.get<std::uint64_t>("a chunk index");
                c.length = r.get<std::uint64_t>("a chunk index");
                const std::uint32_t bytes = r.get<std::uint32_t>("a chunk index");
                if (bytes % 10 || bytes > r.left())
                    r.fail("a chunk index's message index offsets of " + std::to_string(bytes) + " bytes");
                for (std::uint32_t i = 0; i < bytes / 10; ++i) {
                    const std::uint16_t ch = r.get<std::uint16_t>("a chunk index");
                    c.messageIndexes[ch] = r.get<std::uint64_t>("a chunk index");
                }
                chunks_.push_back(c);
            } else if (op == kStatistics) {
                r.get<std::uint64_t>("the statistics");
                r.get<std::uint16_t>("the statistics");
                for (int i = 0; i < 4; ++i)
                    r.get<std::uint32_t>("the statistics");
                r.get<std::uint64_t>("the statistics");
                r.get<std::uint64_t>("the statistics");
                const std::uint32_t bytes = r.get<std::uint32_t>("the statistics");
                if (bytes % 10 || bytes > r.left())
                    r.fail("channel message counts of " + std::to_string(bytes) + " bytes");
                for (std::uint32_t i = 0; i < bytes / 10; ++i) {
                    const std::uint16_t ch = r.get<std::uint16_t>("the statistics");
                    counts_[ch] = r.get<std::uint64_t>("the statistics");
                }
                haveCounts_ = true;
            }
            at += 9 + len;
        }
        for (const Chunk& c : chunks_)
            for (const auto& [ch, off] : c.messageIndexes)
                if (!channels_.count(ch))
                    throwInputError(path_, "a chunk index names channel " + std::to_string(ch) + ", which the summary lacks");
        if (!haveCounts_) // counted from the message indexes (small records after each chunk)
            for (const Chunk& c : chunks_)
                for (const auto& [ch, off] : c.messageIndexes) {
                    Cursor r = record(off, kMessageIndex, "a message index");
                    r.get<std::uint16_t>("a message index");
                    counts_[ch] += r.get<std::uint32_t>("a message index") / 16;
                }
    }

    /// No summary: every record of the data section once, chunks decompressed to index them.
    void scan(const std::string& why)
    {
        note_ = why + "; its records were read once to index them";
        const std::uint64_t size = file_.size();
        std::uint64_t at = 8;
        std::vector<std::uint8_t> buf;
        while (at + 9 <= size) {
            const std::uint8_t op = file_.data()[at];
            std::uint64_t len;
            std::memcpy(&len, file_.data() + at + 1, 8);
            if (len > size - at - 9)
                break; // a record cut short: what came before is read
            Cursor r(file_.data() + at + 9, len, path_, at + 9);
            if (op == kSchema) {
                parseSchema(r);
            } else if (op == kChannel) {
                parseChannel(r);
            } else if (op == kMessage) {
                const std::uint16_t ch = r.get<std::uint16_t>("a message");
                r.get<std::uint32_t>("a message");
                loose_.push_back({std::int64_t(r.get<std::uint64_t>("a message")), {ch, at}});
                ++counts_[ch];
            } else if (op == kChunk) {
                Chunk c;
                c.offset = at;
                c.length = 9 + len;
                decompress(c, buf);
                // Index the chunk's own records: channels, schemas and messages.
                std::uint64_t k = 0;
                std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> idx;
                while (k + 9 <= buf.size()) {
                    std::uint64_t l;
                    std::memcpy(&l, buf.data() + k + 1, 8);
                    if (l > buf.size() - k - 9)
                        break;
                    Cursor cr(buf.data() + k + 9, l, path_, at);
                    if (buf[k] == kSchema)
                        parseSchema(cr);
                    else if (buf[k] == kChannel)
                        parseChannel(cr);
                    else if (buf[k] == kMessage) {
                        const std::uint16_t ch = cr.get<std::uint16_t>("a message");
                        cr.get<std::uint32_t>("a message");
                        scanned_.push_back({std::int64_t(cr.get<std::uint64_t>("a message")), chunks_.size(), k, ch});
                        ++counts_[ch];
                    }
                    k += 9 + l;
                }
                chunks_.push_back(c);
            } else if (op == kDataEnd || op == kFooter) {
                break;
            }
            at += 9 + len;
        }
    }

    void decompress(const Chunk& c, std::vector<std::uint8_t>& out) const
    {
        Cursor r = record(c.offset, kChunk, "a chunk");
        r.get<std::uint64_t>("a chunk");
        r.get<std::uint64_t>("a chunk");
        const std::uint64_t uncompressed = r.get<std::uint64_t>("a chunk");
        r.get<std::uint32_t>("a chunk");
        const std::string compression = r.str("a chunk's compression");
        const std::uint64_t n = r.get<std::uint64_t>("a chunk");
        const std::uint8_t* p = r.bytes(n, "a chunk's records");
        const std::string where = "the chunk at byte offset " + std::to_string(c.offset);
        // Checked before it is allocated: at most 1 GB, and no more than a compression could give
        // (zstd frames say their size; beyond 1024:1 nothing real compresses).
        if (uncompressed > (1ull << 30) || (!compression.empty() && uncompressed > n * 1024 + 65536) ||
            (compression == "zstd" && ZSTD_getFrameContentSize(p, n) != uncompressed))
            throwInputError(path_, where + " claims " + std::to_string(uncompressed) + " bytes uncompressed from " +
                                       std::to_string(n) + " " + (compression.empty() ? "plain" : compression) +
                                       " bytes");
        out.resize(uncompressed);
        if (compression.empty()) {
            if (n != uncompressed)
                throwInputError(path_, where + ": " + std::to_string(n) + " bytes, " + std::to_string(uncompressed) + " said");
            if (n)
                std::memcpy(out.data(), p, n);
        } else if (compression == "zstd") {
            const std::size_t got = ZSTD_decompress(out.data(), out.size(), p, n);
            if (ZSTD_isError(got) || got != uncompressed)
                throwInputError(path_, where + " does not decompress (zstd): " +
                                           (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "wrong size"));
        } else if (compression == "lz4") {
            LZ4F_dctx* ctx = nullptr;
            LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION);
            std::size_t dst = out.size(), src = n;
            const std::size_t rc = LZ4F_decompress(ctx, out.data(), &dst, p, &src, nullptr);
            LZ4F_freeDecompressionContext(ctx);
            if (LZ4F_isError(rc) || dst != uncompressed)
                throwInputError(path_, where + " does not decompress (lz4): " +
                                           (LZ4F_isError(rc) ? LZ4F_getErrorName(rc) : "wrong size"));
        } else {
            throwInputError(path_, where + " is compressed with '" + compression + "' (zstd and lz4 are read)");
        }
    }

    struct Scanned {
        std::int64_t t;
        std::uint64_t chunk, offset;
        std::uint16_t channel;
    };

    std::string path_, describe_, note_;
    MappedFile file_;
    std::map<std::uint16_t, std::string> schemas_;
    std::map<std::uint16_t, McapChannel> channels_;
    std::map<std::uint16_t, std::uint64_t> counts_;
    bool haveCounts_ = false;
    std::vector<Chunk> chunks_;
    std::vector<std::pair<std::int64_t, std::pair<std::uint16_t, std::uint64_t>>> loose_;
    std::vector<Scanned> scanned_;
    std::vector<TopicSummary> topics_;
    RosEncoding encoding_ = RosEncoding::Cdr;
    mutable std::mutex mutex_;
    mutable std::vector<std::uint8_t> cache_;
    mutable std::uint64_t cachedChunk_ = ~0ull;
};

/// The files of a rosbag2 folder split into several MCAP files, as one source.
class SplitSource final : public MessageSource {
public:
    explicit SplitSource(std::vector<std::shared_ptr<const MessageSource>> parts) : parts_(std::move(parts)) {}
    std::vector<TopicSummary> topics() const override
    {
        std::map<std::string, TopicSummary> m;
        for (const auto& p : parts_)
            for (const TopicSummary& t : p->topics()) {
                TopicSummary& x = m[t.name];
                x.name = t.name;
                x.type = t.type;
                x.messages += t.messages;
            }
        std::vector<TopicSummary> out;
        for (auto& [n, t] : m)
            out.push_back(t);
        return out;
    }
    std::vector<MessageRef> index(const std::string& topic) const override
    {
        std::vector<MessageRef> refs;
        for (std::size_t i = 0; i < parts_.size(); ++i)
            for (MessageRef r : parts_[i]->index(topic)) {
                r.part = std::uint32_t(i);
                refs.push_back(r);
            }
        std::stable_sort(refs.begin(), refs.end(), [](const MessageRef& a, const MessageRef& b) { return a.timeNs < b.timeNs; });
        return refs;
    }
    std::vector<std::uint8_t> read(const std::string& topic, const MessageRef& ref) const override
    {
        MessageRef r = ref;
        r.part = 0;
        if (ref.part >= parts_.size())
            throwInputError("rosbag2 folder", "topic " + topic + ": no file " + std::to_string(ref.part));
        return parts_[ref.part]->read(topic, r);
    }
    RosEncoding encoding() const override { return parts_.front()->encoding(); }
    std::string describe() const override
    {
        return "rosbag2 (mcap), " + std::to_string(parts_.size()) + " files: " + parts_.front()->describe() + ", ...";
    }

private:
    std::vector<std::shared_ptr<const MessageSource>> parts_;
};

} // namespace

namespace detail {

bool probeMcap(const std::uint8_t* data, std::uint64_t size)
{
    return data && size >= 8 && std::memcmp(data, kMagic, 8) == 0;
}

std::shared_ptr<const MessageSource> openMcapSource(const std::string& path)
{
    return std::make_shared<McapSource>(path);
}

std::shared_ptr<const MessageSource> openMcapFolderSource(const std::string& folder, const std::vector<std::string>& files,
                                                          const std::string& yaml, const std::string& storage)
{
    if (storage != "mcap")
        throwInputError(yaml, "storage_identifier " + storage + " (sqlite3 and mcap are read)");
    if (files.empty())
        throwInputError(yaml, "lists no storage file (relative_file_paths)");
    std::vector<std::shared_ptr<const MessageSource>> parts;
    for (const std::string& f : files) {
        const std::string p = folder + "/" + f;
        parts.push_back(std::make_shared<McapSource>(p));
        if (parts.back()->encoding() != parts.front()->encoding())
            throwInputError(p, "holds messages of another encoding than " + folder + "/" + files.front());
    }
    if (parts.size() == 1)
        return parts.front();
    return std::make_shared<SplitSource>(std::move(parts));
}

std::unique_ptr<Recording> openMcap(const std::string& path, const OpenOptions& options)
{
    return openTopicRecording(openMcapSource(path), path, Format::Mcap, options);
}

} // namespace detail

} // namespace tofmpi
