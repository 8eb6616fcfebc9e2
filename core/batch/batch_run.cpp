#include "batch/batch_run.h"

#include "common/cancel.h"
#include "common/error.h"
#include "common/files.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <thread>
#include <unistd.h>

namespace tofmpi {

std::string Shard::tag() const
{
    return whole() ? "all" : std::to_string(index) + "-of-" + std::to_string(count);
}

void Shard::slice(int total, int& begin, int& end) const
{
    begin = int(std::int64_t(total) * (index - 1) / count);
    end = int(std::int64_t(total) * index / count);
}

Shard parseShard(const std::string& text)
{
    const auto slash = text.find('/');
    Shard s;
    try {
        if (slash == std::string::npos)
            throw std::invalid_argument("no slash");
        std::size_t used = 0;
        s.index = std::stoi(text.substr(0, slash), &used);
        if (used != slash)
            throw std::invalid_argument("K");
        const std::string n = text.substr(slash + 1);
        s.count = std::stoi(n, &used);
        if (used != n.size())
            throw std::invalid_argument("N");
    } catch (const std::exception&) {
        throwUsageError("--shard must be K/N (e.g. 3/8), not '" + text + "'");
    }
    if (s.count < 1 || s.count > 100000 || s.index < 1 || s.index > s.count)
        throwUsageError("--shard " + text + ": K must be in 1..N and N in 1..100000");
    return s;
}

namespace {
std::string compact(const QJsonObject& o)
{
    return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

/// The keys whose values differ between two identities, for the error message.
std::string differences(const QJsonObject& a, const QJsonObject& b)
{
    std::string out;
    QStringList keys = a.keys();
    for (const QString& k : b.keys())
        if (!keys.contains(k))
            keys << k;
    for (const QString& k : keys)
        if (a.value(k) != b.value(k))
            out += (out.empty() ? "" : ", ") + k.toStdString();
    return out;
}

void writeAll(int fd, const std::string& text, const std::string& path)
{
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            throwOutputError(path, std::string("cannot append to the journal: ") + std::strerror(errno));
        done += std::size_t(n);
    }
}
} // namespace

RunJournal::RunJournal(const std::string& path, const QJsonObject& identity, bool resume) : path_(path)
{
    QFile existing(QString::fromStdString(path));
    std::int64_t keep = 0; // bytes of whole lines to keep
    bool fresh = true;
    if (existing.exists()) {
        if (!resume)
            throwUsageError(path + ": an interrupted run of this command is in the output folder; add --resume "
                                   "to finish it, or write to another folder");
        if (!existing.open(QIODevice::ReadOnly))
            throwInputError(path, "cannot read the journal: " + existing.errorString().toStdString());
        const QByteArray all = existing.readAll();
        existing.close();
        const qsizetype lastNewline = all.lastIndexOf('\n');
        keep = lastNewline < 0 ? 0 : lastNewline + 1;
        const QList<QByteArray> lines = all.left(keep).split('\n');
        bool first = true;
        for (const QByteArray& line : lines) {
            if (line.trimmed().isEmpty())
                continue;
            QJsonParseError err{};
            const QJsonObject o = QJsonDocument::fromJson(line, &err).object();
            if (err.error != QJsonParseError::NoError)
                throwInputError(path, "a journal line is not JSON (" + err.errorString().toStdString() +
                                          "); remove the output folder and start again");
            if (first) {
                const QJsonObject earlierIdentity = o.value("identity").toObject();
                if (earlierIdentity != identity)
                    throwUsageError(path + ": the interrupted run was made with other inputs or options (" +
                                    differences(earlierIdentity, identity) +
                                    "); run it with the same ones, or write to another folder");
                first = false;
                fresh = false;
                continue;
            }
            earlier_[o.value("id").toInt(-1)] = o;
        }
        earlier_.erase(-1);
    }
    if (fresh) {
        // The head goes in atomically: a run killed now leaves no journal or one with its
        // identity, never an empty one that a resume with other options would take as new.
        QJsonObject head;
        head["identity"] = identity;
        writeFileAtomically(path, QByteArray::fromStdString(compact(head) + "\n"));
    }
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0)
        throwOutputError(path, std::string("cannot write the journal: ") + std::strerror(errno));
    try {
        if (!fresh && ::ftruncate(fd_, keep) != 0)
            throwOutputError(path, std::string("cannot truncate the journal: ") + std::strerror(errno));
    } catch (...) {
        ::close(fd_); // the destructor does not run for a constructor that throws
        fd_ = -1;
        throw;
    }
}

RunJournal::~RunJournal()
{
    if (fd_ >= 0)
        ::close(fd_);
}

void RunJournal::append(const QJsonObject& entry)
{
    const std::string line = compact(entry) + "\n";
    std::lock_guard<std::mutex> lock(mutex_);
    writeAll(fd_, line, path_);
}

void RunJournal::finish()
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (fd_ >= 0)
        ::close(fd_);
    fd_ = -1;
    QFile::remove(QString::fromStdString(path_));
}

std::map<int, QJsonObject> runBatchItems(const std::vector<int>& ids, int jobs, RunJournal& journal,
                                         const std::function<QJsonObject(int)>& work,
                                         const std::function<void(const BatchProgress&)>& progress,
                                         const std::function<void(const BatchFailure&)>& failed,
                                         const std::function<bool()>& cancel)
{
    std::map<int, QJsonObject> results;
    std::vector<int> todo;
    for (int id : ids) {
        const auto it = journal.earlier().find(id);
        if (it != journal.earlier().end() && it->second.value("status").toString() == QLatin1String("ok"))
            results[id] = it->second;
        else
            todo.push_back(id);
    }
    const int resumed = int(results.size());
    std::mutex mutex; // results, the counters and the callbacks
    BatchProgress state;
    state.total = int(ids.size());
    state.done = resumed;
    state.resumed = resumed;
    const auto t0 = std::chrono::steady_clock::now();
    if (progress)
        progress(state);
    std::atomic<std::size_t> next{0};
    std::exception_ptr fatal; // journal write failures stop the run
    std::atomic<bool> cancelled{false};
    auto worker = [&] {
        for (;;) {
            {
                std::lock_guard<std::mutex> lock(mutex);
                if (fatal)
                    return;
                if (cancel && !cancelled && cancel())
                    cancelled = true;
                if (cancelled)
                    return;
            }
            const std::size_t k = next.fetch_add(1);
            if (k >= todo.size())
                return;
            const int id = todo[k];
            QJsonObject entry;
            std::string error;
            try {
                entry = work(id);
                entry["status"] = "ok";
            } catch (const Error& e) {
                error = e.what();
            } catch (const std::bad_alloc&) {
                error = "out of memory";
            } catch (const std::exception& e) {
                error = std::string("internal error: ") + e.what();
            }
            if (!error.empty()) {
                entry = QJsonObject{};
                entry["status"] = "failed";
                entry["error"] = QString::fromStdString(error);
            }
            entry["id"] = id;
            try {
                journal.append(entry);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!fatal)
                    fatal = std::current_exception();
                return;
            }
            std::lock_guard<std::mutex> lock(mutex);
            results[id] = entry;
            ++state.done;
            if (!error.empty()) {
                ++state.failed;
                if (failed)
                    failed({id, error});
            }
            state.elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (progress)
                progress(state);
        }
    };
    const int n = std::max(1, std::min(jobs, int(todo.size())));
    std::vector<std::thread> threads;
    for (int i = 1; i < n; ++i)
        threads.emplace_back(worker);
    worker();
    for (auto& t : threads)
        t.join();
    if (fatal)
        std::rethrow_exception(fatal);
    if (cancelled)
        throw Cancelled();
    return results;
}

QJsonObject BatchSummary::toJson() const
{
    QJsonObject o;
    o["command"] = QString::fromStdString(command);
    o["total"] = total;
    o["ok"] = ok;
    o["failed"] = failed;
    o["resumed"] = resumed;
    o["seconds"] = seconds;
    o["frames_per_second"] = seconds > 0 ? double(total - resumed) / seconds : 0.0;
    o["manifest"] = QString::fromStdString(manifest);
    QJsonArray f;
    for (const auto& x : failures)
        f.append(QJsonObject{{"id", x.id}, {"error", QString::fromStdString(x.message)}});
    o["failures"] = f;
    for (auto it = extra.begin(); it != extra.end(); ++it)
        o[it.key()] = it.value();
    return o;
}

} // namespace tofmpi
