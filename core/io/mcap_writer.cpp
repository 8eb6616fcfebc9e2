// Writes MCAP files (the layout of mcap.cpp's reader): magic, header, chunks each followed by the
// message indexes of its channels, data end, summary (schemas, channels, chunk indexes,
// statistics), footer, magic. Under a temporary name, renamed by close().

#include "io/mcap.h"

#include "common/error.h"
#include "common/files.h"

#include <lz4frame.h>
#include <zstd.h>

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace tofmpi {

namespace {

struct Bytes {
    std::vector<std::uint8_t> b;
    template <typename T>
    Bytes& put(T v)
    {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        b.insert(b.end(), p, p + sizeof v);
        return *this;
    }
    Bytes& str(const std::string& s)
    {
        put(std::uint32_t(s.size()));
        b.insert(b.end(), s.begin(), s.end());
        return *this;
    }
    Bytes& raw(const std::uint8_t* p, std::size_t n)
    {
        b.insert(b.end(), p, p + n);
        return *this;
    }
};

std::vector<std::uint8_t> record(std::uint8_t op, const std::vector<std::uint8_t>& content)
{
    Bytes r;
    r.put(op).put(std::uint64_t(content.size())).raw(content.data(), content.size());
    return r.b;
}

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

} // namespace

McapWriter::McapWriter(const std::string& path, McapCompression compression, std::size_t chunkBytes, bool summary)
    : path_(path), tmp_(path + ".part" + std::to_string(::getpid())), compression_(compression),
      chunkBytes_(chunkBytes), summary_(summary)
{
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_)
        throwOutputError(path, std::string("cannot create: ") + std::strerror(errno));
    put(std::vector<std::uint8_t>(kMagic, kMagic + 8));
    Bytes h;
    h.str("ros2").str("tofmpi test writer");
    put(record(1, h.b));
}

McapWriter::~McapWriter()
{
    if (file_) {
        std::fclose(file_);
        std::remove(tmp_.c_str());
    }
}

void McapWriter::put(const std::vector<std::uint8_t>& bytes)
{
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
        throwOutputError(path_, std::string("write failed: ") + std::strerror(errno));
    offset_ += bytes.size();
}

std::uint16_t McapWriter::addChannel(const std::string& topic, const std::string& type, const std::string& encoding)
{
    const std::uint16_t id = std::uint16_t(channels_.size() + 1);
    channels_.push_back({id, id, topic, type, encoding, 0});
    chunkIndex_.resize(channels_.size());
    // Schema and channel records go in the data section too (readers without a summary need them).
    Bytes s;
    s.put(id).str(type).str("ros2msg").str("");
    Bytes c;
    c.put(id).put(id).str(topic).str(encoding).put(std::uint32_t(0));
    const auto rs = record(3, s.b), rc = record(4, c.b);
    chunk_.insert(chunk_.end(), rs.begin(), rs.end());
    chunk_.insert(chunk_.end(), rc.begin(), rc.end());
    return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t logTimeNs, const std::vector<std::uint8_t>& data)
{
    if (channel == 0 || channel > channels_.size())
        throwUsageError("McapWriter: no channel " + std::to_string(channel));
    chunkIndex_[channel - 1].push_back({logTimeNs, chunk_.size()});
    Bytes m;
    m.put(channel).put(std::uint32_t(messages_)).put(logTimeNs).put(logTimeNs).raw(data.data(), data.size());
    const auto r = record(5, m.b);
    chunk_.insert(chunk_.end(), r.begin(), r.end());
    chunkStart_ = std::min(chunkStart_, logTimeNs);
    chunkEnd_ = std::max(chunkEnd_, logTimeNs);
    first_ = std::min(first_, logTimeNs);
    last_ = std::max(last_, logTimeNs);
    ++messages_;
    ++channels_[channel - 1].messages;
    if (chunk_.size() >= chunkBytes_)
        flushChunk();
}

void McapWriter::flushChunk()
{
    if (chunk_.empty())
        return;
    std::vector<std::uint8_t> packed;
    const char* name = "";
    if (compression_ == McapCompression::Zstd) {
        packed.resize(ZSTD_compressBound(chunk_.size()));
        packed.resize(ZSTD_compress(packed.data(), packed.size(), chunk_.data(), chunk_.size(), 1));
        name = "zstd";
    } else if (compression_ == McapCompression::Lz4) {
        packed.resize(LZ4F_compressFrameBound(chunk_.size(), nullptr));
        packed.resize(LZ4F_compressFrame(packed.data(), packed.size(), chunk_.data(), chunk_.size(), nullptr));
        name = "lz4";
    } else {
        packed = chunk_;
    }
    Bytes c;
    c.put(chunkStart_ == ~0ull ? 0ull : chunkStart_).put(chunkEnd_).put(std::uint64_t(chunk_.size()))
        .put(std::uint32_t(0)).str(name).put(std::uint64_t(packed.size())).raw(packed.data(), packed.size());
    ChunkIndex ci{chunkStart_ == ~0ull ? 0 : chunkStart_, chunkEnd_, offset_, 0, 0, packed.size(), chunk_.size(), {}};
    const auto rec = record(6, c.b);
    ci.length = rec.size();
    put(rec);
    const std::uint64_t indexStart = offset_;
    for (std::size_t k = 0; k < chunkIndex_.size(); ++k) {
        if (chunkIndex_[k].empty())
            continue;
        Bytes mi;
        mi.put(std::uint16_t(k + 1)).put(std::uint32_t(chunkIndex_[k].size() * 16));
        for (const auto& [t, off] : chunkIndex_[k])
            mi.put(t).put(off);
        ci.indexOffsets.push_back({std::uint16_t(k + 1), offset_});
        put(record(7, mi.b));
        chunkIndex_[k].clear();
    }
    ci.indexLength = offset_ - indexStart;
    chunks_.push_back(ci);
    chunk_.clear();
    chunkStart_ = ~0ull;
    chunkEnd_ = 0;
}

void McapWriter::close()
{
    if (!file_)
        return;
    flushChunk();
    put(record(15, Bytes().put(std::uint32_t(0)).b));
    std::uint64_t summaryStart = 0;
    if (summary_) {
        summaryStart = offset_;
        for (const Channel& ch : channels_) {
            put(record(3, Bytes().put(ch.id).str(ch.type).str("ros2msg").str("").b));
            put(record(4, Bytes().put(ch.id).put(ch.schema).str(ch.topic).str(ch.encoding).put(std::uint32_t(0)).b));
        }
        for (const ChunkIndex& ci : chunks_) {
            Bytes b;
            b.put(ci.start).put(ci.end).put(ci.offset).put(ci.length).put(std::uint32_t(ci.indexOffsets.size() * 10));
            for (const auto& [ch, off] : ci.indexOffsets)
                b.put(ch).put(off);
            b.put(ci.indexLength).str(compression_ == McapCompression::Zstd ? "zstd"
                                      : compression_ == McapCompression::Lz4 ? "lz4"
                                                                              : "")
                .put(ci.compressed).put(ci.uncompressed);
            put(record(8, b.b));
        }
        Bytes st;
        st.put(messages_).put(std::uint16_t(channels_.size())).put(std::uint32_t(channels_.size()))
            .put(std::uint32_t(0)).put(std::uint32_t(0)).put(std::uint32_t(chunks_.size()))
            .put(first_ == ~0ull ? 0ull : first_).put(last_).put(std::uint32_t(channels_.size() * 10));
        for (const Channel& ch : channels_)
            st.put(ch.id).put(ch.messages);
        put(record(11, st.b));
    }
    put(record(2, Bytes().put(summaryStart).put(std::uint64_t(0)).put(std::uint32_t(0)).b));
    put(std::vector<std::uint8_t>(kMagic, kMagic + 8));
    finishTemporaryFile(file_, tmp_, path_);
}

} // namespace tofmpi
