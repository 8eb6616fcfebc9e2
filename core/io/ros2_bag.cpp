// rosbag2 recordings: a folder with metadata.yaml and its storage files, or one storage file.
// The sqlite3 storage (.db3) is read through libsqlite3: the topics table names the topics, the
// messages table (id, topic_id, timestamp, data) is the index (its timestamp column is read, never
// the data, until a frame is), and the messages are CDR. A bag split into several files is one
// recording; messages compressed one by one (compression_mode MESSAGE, zstd) are decompressed.

#include "common/error.h"
#include "io/readers.h"
#include "io/topic_recording.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <sqlite3.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

namespace tofmpi::detail {

namespace {

/// What metadata.yaml says (only the keys used; the file is YAML written by rosbag2).
struct Ros2Metadata {
    std::string storage;            ///< "sqlite3" or "mcap"
    std::vector<std::string> files; ///< relative_file_paths
    std::string compressionFormat, compressionMode;
};

std::string trimmed(std::string s)
{
    const auto a = s.find_first_not_of(" \t\r\n\"'"), b = s.find_last_not_of(" \t\r\n\"'");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

Ros2Metadata readMetadata(const std::string& yamlPath)
{
    QFile f(QString::fromStdString(yamlPath));
    if (!f.open(QIODevice::ReadOnly))
        throwInputError(yamlPath, "cannot be read: " + f.errorString().toStdString());
    Ros2Metadata m;
    std::string list; // the key whose "- item" lines follow
    int line = 0;
    while (!f.atEnd()) {
        ++line;
        const std::string raw = f.readLine().toStdString();
        const std::string t = trimmed(raw);
        if (t.empty() || t[0] == '#')
            continue;
        if (t.rfind("- ", 0) == 0) {
            if (list == "relative_file_paths")
                m.files.push_back(trimmed(t.substr(2)));
            continue;
        }
        const auto colon = t.find(':');
        if (colon == std::string::npos)
            continue;
        const std::string key = trimmed(t.substr(0, colon)), value = trimmed(t.substr(colon + 1));
        list = value.empty() ? key : std::string();
        if (key == "storage_identifier")
            m.storage = value;
        else if (key == "compression_format")
            m.compressionFormat = value;
        else if (key == "compression_mode")
            m.compressionMode = value;
    }
    if (m.storage.empty())
        throwInputError(yamlPath, "has no storage_identifier: not a rosbag2 metadata.yaml");
    return m;
}

class Db3Source final : public MessageSource {
public:
    Db3Source(const std::vector<std::string>& files, const std::string& name, bool zstdMessages)
        : name_(name), zstd_(zstdMessages)
    {
        std::map<std::string, TopicSummary> topics;
        for (std::size_t fi = 0; fi < files.size(); ++fi) {
            sqlite3* db = nullptr;
            const int rc = sqlite3_open_v2(files[fi].c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_FULLMUTEX, nullptr);
            dbs_.emplace_back(db); // closed by its handle, also when this constructor throws
            paths_.push_back(files[fi]);
            if (rc != SQLITE_OK)
                throwInputError(files[fi], std::string("cannot be opened as a rosbag2 database: ") + sqlite3_errstr(rc));
            std::map<std::int64_t, std::string>& ids = topicIds_.emplace_back();
            query(fi, "SELECT id, name, type, serialization_format FROM topics", [&](sqlite3_stmt* s) {
                const std::string tname = text(s, 1), type = text(s, 2), format = text(s, 3);
                if (format != "cdr")
                    throwInputError(files[fi], "topic " + tname + " is serialized as '" + format + "'; only cdr is read");
                ids[sqlite3_column_int64(s, 0)] = tname;
                TopicSummary& t = topics[tname];
                t.name = tname;
                t.type = type;
            });
            query(fi, "SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id", [&](sqlite3_stmt* s) {
                const auto it = ids.find(sqlite3_column_int64(s, 0));
                if (it != ids.end())
                    topics[it->second].messages += std::uint64_t(sqlite3_column_int64(s, 1));
            });
        }
        std::uint64_t total = 0;
        for (auto& [n, t] : topics) {
            topics_.push_back(t);
            total += t.messages;
        }
        std::ostringstream os;
        os << "rosbag2 (sqlite3), " << files.size() << " file" << (files.size() == 1 ? "" : "s") << ", "
           << topics_.size() << " topics, " << total << " messages" << (zstd_ ? ", zstd per message" : "");
        describe_ = os.str();
    }

    std::vector<TopicSummary> topics() const override { return topics_; }

    std::vector<MessageRef> index(const std::string& topic) const override
    {
        std::vector<MessageRef> refs;
        for (std::size_t fi = 0; fi < dbs_.size(); ++fi)
            for (const auto& [id, name] : topicIds_[fi])
                if (name == topic)
                    query(fi, "SELECT id, timestamp FROM messages WHERE topic_id = " + std::to_string(id),
                          [&](sqlite3_stmt* s) {
                              refs.push_back({sqlite3_column_int64(s, 1), fi, std::uint64_t(sqlite3_column_int64(s, 0))});
                          });
        std::stable_sort(refs.begin(), refs.end(), [](const MessageRef& a, const MessageRef& b) { return a.timeNs < b.timeNs; });
        return refs;
    }

    std::vector<std::uint8_t> read(const std::string& topic, const MessageRef& ref) const override
    {
        std::vector<std::uint8_t> bytes;
        bool found = false;
        query(std::size_t(ref.a), "SELECT data FROM messages WHERE id = " + std::to_string(ref.b), [&](sqlite3_stmt* s) {
            const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(s, 0));
            bytes.assign(p, p + sqlite3_column_bytes(s, 0));
            found = true;
        });
        if (!found)
            throwInputError(paths_[std::size_t(ref.a)], "topic " + topic + ": message row " + std::to_string(ref.b) + " is gone");
        if (!zstd_)
            return bytes;
        const unsigned long long n = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
        if (n == ZSTD_CONTENTSIZE_ERROR || n == ZSTD_CONTENTSIZE_UNKNOWN || n > (1ull << 31))
            throwInputError(paths_[std::size_t(ref.a)], "topic " + topic + ": message row " + std::to_string(ref.b) +
                                                             " is no zstd frame of a known size");
        std::vector<std::uint8_t> out(n);
        const std::size_t got = ZSTD_decompress(out.data(), out.size(), bytes.data(), bytes.size());
        if (ZSTD_isError(got) || got != n)
            throwInputError(paths_[std::size_t(ref.a)], "topic " + topic + ": message row " + std::to_string(ref.b) +
                                                             " does not decompress: " + ZSTD_getErrorName(got));
        return out;
    }

    RosEncoding encoding() const override { return RosEncoding::Cdr; }
    std::string describe() const override { return describe_; }

private:
    static std::string text(sqlite3_stmt* s, int col)
    {
        const unsigned char* t = sqlite3_column_text(s, col);
        return t ? reinterpret_cast<const char*>(t) : "";
    }

    template <typename Row>
    void query(std::size_t fi, const std::string& sql, Row&& row) const
    {
        sqlite3_stmt* s = nullptr;
        int rc = sqlite3_prepare_v2(dbs_[fi].get(), sql.c_str(), -1, &s, nullptr);
        if (rc != SQLITE_OK) {
            const std::string e = sqlite3_errmsg(dbs_[fi].get());
            sqlite3_finalize(s);
            throwInputError(paths_[fi], "not a rosbag2 database (" + e + ")");
        }
        try {
            while ((rc = sqlite3_step(s)) == SQLITE_ROW)
                row(s);
        } catch (...) {
            sqlite3_finalize(s);
            throw;
        }
        sqlite3_finalize(s);
        if (rc != SQLITE_DONE)
            throwInputError(paths_[fi], std::string("cannot be read: ") + sqlite3_errstr(rc));
    }

    std::string name_, describe_;
    bool zstd_ = false;
    struct Close {
        void operator()(sqlite3* db) const { sqlite3_close(db); }
    };
    std::vector<std::unique_ptr<sqlite3, Close>> dbs_;
    std::vector<std::string> paths_;
    std::vector<std::map<std::int64_t, std::string>> topicIds_;
    std::vector<TopicSummary> topics_;
};

} // namespace

bool probeDb3(const std::uint8_t* data, std::uint64_t size)
{
    static const char magic[] = "SQLite format 3";
    return data && size >= 16 && std::memcmp(data, magic, 16) == 0;
}

bool isRos2BagFolder(const std::string& path)
{
    return QFileInfo(QDir(QString::fromStdString(path)).filePath("metadata.yaml")).isFile();
}

std::shared_ptr<const MessageSource> openRos2BagSource(const std::string& given)
{
    QFileInfo fi(QString::fromStdString(given));
    if (fi.isFile() && fi.fileName() == "metadata.yaml") // the bag, picked by its metadata
        fi = QFileInfo(fi.absolutePath());
    const std::string path = fi.filePath().toStdString();
    if (!fi.isDir()) // a single storage file
        return std::make_shared<Db3Source>(std::vector<std::string>{path}, path, false);
    const QDir dir(fi.absoluteFilePath());
    const std::string yaml = dir.filePath("metadata.yaml").toStdString();
    const Ros2Metadata m = readMetadata(yaml);
    if (m.storage != "sqlite3")
        return openMcapFolderSource(path, m.files, yaml, m.storage);
    if (m.compressionMode == "FILE" || (!m.compressionMode.empty() && m.compressionMode != "MESSAGE" &&
                                        m.compressionMode != "NONE"))
        throwInputError(yaml, "compression_mode " + m.compressionMode +
                                  ": whole compressed storage files are not read (decompress them, or record "
                                  "with compression_mode MESSAGE)");
    const bool zstd = m.compressionMode == "MESSAGE";
    if (zstd && m.compressionFormat != "zstd")
        throwInputError(yaml, "compression_format " + m.compressionFormat + " is not read (only zstd)");
    std::vector<std::string> files;
    for (const std::string& f : m.files)
        files.push_back(dir.filePath(QString::fromStdString(f)).toStdString());
    if (files.empty())
        throwInputError(yaml, "lists no storage file (relative_file_paths)");
    for (const std::string& f : files)
        if (!QFileInfo::exists(QString::fromStdString(f)))
            throwInputError(yaml, "names the storage file " + f + ", which is missing");
    return std::make_shared<Db3Source>(files, path, zstd);
}

std::unique_ptr<Recording> openRos2Bag(const std::string& path, const OpenOptions& options)
{
    return openTopicRecording(openRos2BagSource(path), path, Format::Ros2Bag, options);
}

} // namespace tofmpi::detail
