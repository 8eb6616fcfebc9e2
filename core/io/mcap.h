#pragma once
/// @file mcap.h
/// MCAP files (https://mcap.dev/spec), as rosbag2's mcap storage and Foxglove write them: the
/// reader (mcap.cpp) uses the summary section (channels, schemas, chunk indexes) and the message
/// indexes after each chunk, so that no chunk is read until a message of it is; chunks are
/// uncompressed, zstd or lz4. The writer is for test fixtures, fuzz seeds and benchmarks.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace tofmpi {

enum class McapCompression { None, Zstd, Lz4 };

class McapWriter {
public:
    /// `summary` false leaves the summary out (as a recorder that was killed: readers then scan).
    McapWriter(const std::string& path, McapCompression compression = McapCompression::Zstd,
               std::size_t chunkBytes = 1 << 20, bool summary = true);
    ~McapWriter();
    McapWriter(const McapWriter&) = delete;
    McapWriter& operator=(const McapWriter&) = delete;

    /// A channel on `topic` whose schema is `type` ("sensor_msgs/msg/Image"), messages in
    /// `encoding` ("cdr", or "ros1"); returns its id.
    std::uint16_t addChannel(const std::string& topic, const std::string& type, const std::string& encoding = "cdr");
    void write(std::uint16_t channel, std::uint64_t logTimeNs, const std::vector<std::uint8_t>& data);
    /// Writes the last chunk, the summary and the footer; renames into place.
    void close();

private:
    struct Channel {
        std::uint16_t id, schema;
        std::string topic, type, encoding;
        std::uint64_t messages = 0;
    };
    struct ChunkIndex {
        std::uint64_t start, end, offset, length, indexLength, compressed, uncompressed;
        std::vector<std::pair<std::uint16_t, std::uint64_t>> indexOffsets;
    };
    void flushChunk();
    void put(const std::vector<std::uint8_t>& bytes);

    std::string path_, tmp_;
    std::FILE* file_ = nullptr;
    McapCompression compression_;
    std::size_t chunkBytes_;
    bool summary_;
    std::uint64_t offset_ = 0;
    std::vector<Channel> channels_;
    std::vector<ChunkIndex> chunks_;
    // The open chunk: its records, and per channel (log time, offset) of its messages.
    std::vector<std::uint8_t> chunk_;
    std::vector<std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunkIndex_;
    std::uint64_t chunkStart_ = ~0ull, chunkEnd_ = 0, messages_ = 0, first_ = ~0ull, last_ = 0;
};

} // namespace tofmpi
