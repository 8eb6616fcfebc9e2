#include "support/ros2_db3_writer.h"

#include "common/error.h"

#include <sqlite3.h>
#include <zstd.h>

#include <cstdio>
#include <map>

namespace tofmpi::test {

std::string imageOrCameraInfoType(const std::string& topic)
{
    return topic.find("camera_info") != std::string::npos ? "sensor_msgs/msg/CameraInfo" : "sensor_msgs/msg/Image";
}

void writeRos2Db3(const std::string& path, const std::vector<Ros2Message>& messages, bool zstd,
                  const std::string& serialization, const std::function<std::string(const std::string&)>& typeOf)
{
    std::remove(path.c_str());
    sqlite3* db = nullptr;
    auto check = [&](int rc, const char* what) {
        if (rc != SQLITE_OK && rc != SQLITE_DONE) {
            const std::string e = path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "cannot open");
            sqlite3_close(db);
            throw Error(ErrorCode::Output, e);
        }
    };
    check(sqlite3_open(path.c_str(), &db), "open");
    check(sqlite3_exec(db,
                       "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
                       "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
                       "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER "
                       "NOT NULL, data BLOB NOT NULL);"
                       "BEGIN;",
                       nullptr, nullptr, nullptr),
          "create tables");
    std::map<std::string, int> ids;
    sqlite3_stmt* topic = nullptr;
    check(sqlite3_prepare_v2(db, "INSERT INTO topics VALUES(?, ?, ?, ?, '')", -1, &topic, nullptr), "prepare");
    for (const Ros2Message& m : messages)
        if (!ids.count(m.topic)) {
            const int id = int(ids.size()) + 1;
            ids[m.topic] = id;
            const std::string type = typeOf(m.topic);
            sqlite3_bind_int(topic, 1, id);
            sqlite3_bind_text(topic, 2, m.topic.c_str(), -1, SQLITE_TRANSIENT);
            sqlite3_bind_text(topic, 3, type.c_str(), -1, SQLITE_TRANSIENT);
            sqlite3_bind_text(topic, 4, serialization.c_str(), -1, SQLITE_TRANSIENT);
            check(sqlite3_step(topic), "insert topic");
            sqlite3_reset(topic);
        }
    sqlite3_finalize(topic);
    sqlite3_stmt* s = nullptr;
    check(sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1, &s, nullptr),
          "prepare");
    std::vector<std::uint8_t> packed;
    for (const Ros2Message& m : messages) {
        const std::vector<std::uint8_t>* data = &m.data;
        if (zstd) {
            packed.resize(ZSTD_compressBound(m.data.size()));
            packed.resize(ZSTD_compress(packed.data(), packed.size(), m.data.data(), m.data.size(), 1));
            data = &packed;
        }
        sqlite3_bind_int(s, 1, ids[m.topic]);
        sqlite3_bind_int64(s, 2, m.timeNs);
        sqlite3_bind_blob64(s, 3, data->data(), data->size(), SQLITE_TRANSIENT);
        check(sqlite3_step(s), "insert message");
        sqlite3_reset(s);
    }
    sqlite3_finalize(s);
    check(sqlite3_exec(db, "COMMIT;", nullptr, nullptr, nullptr), "commit");
    sqlite3_close(db);
}

} // namespace tofmpi::test
