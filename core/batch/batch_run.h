#pragma once
/// @file batch_run.h
/// What every batch command (batch-gt, export-dataset) shares: shards of the item list, a
/// journal that makes runs resumable, and a runner that works items on several threads, where
/// an item that throws is recorded as failed and the run goes on.
///
/// The journal (`DIR/.tofmpi-<command>.<shard>.journal`) is JSON lines: the run's identity
/// first, then one line per finished item, appended after the item's output files were renamed
/// into place. A run killed at any moment leaves every output complete (written atomically) and
/// the journal readable up to its last whole line; `resume` re-reads it, checks that the run is
/// the same (the identity) and redoes only the items without an "ok" line.

#include <QJsonObject>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace tofmpi {

/// The K-th (1-based) of N slices of the item list.
struct Shard {
    int index = 1, count = 1;
    bool whole() const { return count == 1; }
    /// "all" or "K-of-N" (file names).
    std::string tag() const;
    /// The items [begin, end) of `total` in this slice: contiguous, sizes differ by one at most.
    void slice(int total, int& begin, int& end) const;
};
/// "K/N" with 1 <= K <= N <= 100000; throws Error(Usage) naming the option.
Shard parseShard(const std::string& text);

/// Exit code of a run that finished but had failed items (documented with the CLI's codes).
constexpr int kExitSomeItemsFailed = 5;

class RunJournal {
public:
    /// Starts (resume false: no journal may exist, or Error(Usage) says to resume or use
    /// another folder) or continues (resume true; an existing journal must carry the same
    /// identity, else Error(Usage) names what differs; none: a fresh start) the journal at
    /// `path`. A torn last line (a killed run) is dropped. Throws Error(Output) when it cannot
    /// be written.
    RunJournal(const std::string& path, const QJsonObject& identity, bool resume);
    ~RunJournal();
    RunJournal(const RunJournal&) = delete;
    RunJournal& operator=(const RunJournal&) = delete;

    const std::string& path() const { return path_; }
    /// The items finished by an earlier run (the last line of each id), by id.
    const std::map<int, QJsonObject>& earlier() const { return earlier_; }
    /// Appends one item's line (an object with "id"); thread-safe. Throws Error(Output).
    void append(const QJsonObject& entry);
    /// Removes the journal (the run's manifest, written before, is now the record).
    void finish();

private:
    std::string path_;
    std::map<int, QJsonObject> earlier_;
    std::mutex mutex_;
    int fd_ = -1;
};

struct BatchProgress {
    int done = 0, total = 0, failed = 0; ///< items of this run (resumed ones count as done)
    double elapsedS = 0;
    int resumed = 0;                     ///< of `done`, taken from the journal
};

struct BatchFailure {
    int id = 0;
    std::string message; ///< names the file and frame
};

/// Runs `work(id)` for every id of `ids` not finished ("status": "ok") in the journal, on
/// `jobs` threads. `work` returns the item's entry (it adds "status": "ok" and "id"); an
/// exception becomes an entry {"id", "status": "failed", "error": message} and `failed(...)`
/// is called. Every entry goes to the journal. Returns all entries by id: the earlier ones and
/// the new ones. `progress` and `failed` are called from the workers, one at a time. When
/// `cancel` returns true (polled before each item) no further item starts; the items running
/// finish and are journaled, and Cancelled is thrown (a resumed run goes on from the journal).
std::map<int, QJsonObject> runBatchItems(const std::vector<int>& ids, int jobs, RunJournal& journal,
                                         const std::function<QJsonObject(int id)>& work,
                                         const std::function<void(const BatchProgress&)>& progress = {},
                                         const std::function<void(const BatchFailure&)>& failed = {},
                                         const std::function<bool()>& cancel = {});

/// What a batch command reports at its end (CLI --json).
struct BatchSummary {
    std::string command;
    int total = 0, ok = 0, failed = 0, resumed = 0;
    double seconds = 0;
    std::string manifest;              ///< the manifest written (JSON)
    std::vector<BatchFailure> failures;
    QJsonObject extra;                 ///< command-specific counts
    QJsonObject toJson() const;
    int exitCode() const { return failed > 0 ? kExitSomeItemsFailed : 0; }
};

} // namespace tofmpi
