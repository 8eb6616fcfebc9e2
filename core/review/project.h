#pragma once
/// @file project.h
/// The review project of a recording: per-frame status (pending, accepted, rejected, flagged),
/// ground-truth parameters, result summary, note, reviewer and time, plus an append-only
/// history of every decision and parameter edit (the audit trail).
///
/// Stored as versioned JSON, by default `<recording>.tofmpi.json` beside the recording. Every
/// mutation is written at once through a temporary file and a rename (writeFileAtomically):
/// a program killed at any moment leaves either the previous or the new file, never a broken
/// one, and a mutation that returned has been written. No GUI types: the studio and the CLI
/// both use this class.
///
/// File layout (version 1):
///   { "format": "tofmpi-review", "version": 1, "toolVersion": "...",
///     "created": ISO time, "modified": ISO time,
///     "recording": { "path": relative to the project's folder, "size": bytes,
///                    "hash": hex, "hashMethod": "sha256" | "sha256-sampled" | "sha256-folder",
///                    "frames": N },
///     "defaults": { ground-truth parameters (paramsToJson) },
///     "currentFrame": K,
///     "frames": [ { "index", "status", "params" (absent: defaults), "seed", "summary",
///                   "model_errors" (optional), "note", "reviewer", "timestamp",
///                   "toolVersion" }, ... ],
///     "history": [ { "seq", "time", "reviewer", "action", "frames": [..], "from", "to",
///                    "note", "params" }, ... ] }

#include "groundtruth/params.h"
#include "groundtruth/recording_axis.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QJsonObject;
class QLockFile;

namespace tofmpi {

struct GroundTruthResult;
struct ReviewMergeReport;

enum class FrameStatus { Pending, Accepted, Rejected, Flagged };

/// "pending", "accepted", "rejected", "flagged".
std::string frameStatusName(FrameStatus s);
/// The audit trail's verb of a decision: "accept", "reject", "flag", "reset" (back to pending).
std::string decisionVerb(FrameStatus s);
/// Inverse of frameStatusName (case-insensitive); throws Error(InvalidInput) naming `context`.
FrameStatus parseFrameStatus(const std::string& text, const std::string& context);

/// Numbers of a ground-truth run kept with a frame's review (no images).
struct ResultSummary {
    bool valid = false;          ///< false: never computed, or the run failed (see error)
    std::string error;           ///< message of a failed run
    std::size_t validPoints = 0;
    std::size_t looseInliers = 0, tightInliers = 0;
    std::size_t floorPixels = 0, changedPixels = 0;
    double floorRmsBeforeMm = 0, floorRmsAfterMm = 0;
    double fillRate = 0;
    double normalsAngleDeg = 0;
    std::string axisSource;      ///< user | auto-frame | auto-recording | camera ("" before 0.2)
    double axisPitchDeg = 0, axisRollDeg = 0; ///< the floor axis the result used
    double floorHeightM = 0;     ///< camera above the floor plane
    std::vector<std::string> warnings; ///< what the engine could not stand behind
    /// Physical mode: the estimated multipath on the floor (median over its pixels, mm of
    /// depth); negative when the run had no physical estimate.
    double mpiBiasMm = -1;
    /// paramsFingerprint() of the parameters the run used; empty when unknown (summaries
    /// written before 0.3). A summary whose fingerprint differs from its frame's parameters
    /// is stale (quality_scan.h recomputes it).
    std::string paramsHash;
    double ms = 0;
};
/// The summary of a run, with the fingerprint of result.params.
ResultSummary summarizeResult(const GroundTruthResult& result);
/// A failed run: valid = false with the message; `params` (optional) are the parameters tried.
ResultSummary failedSummary(const std::string& error, const GroundTruthParams* params = nullptr);
/// A short stable text (16 hex digits) that differs between parameter sets: a hash of their
/// compact JSON (paramsToJson).
std::string paramsFingerprint(const GroundTruthParams& params);
QJsonObject summaryToJson(const ResultSummary& s);
ResultSummary summaryFromJson(const QJsonObject& o, const std::string& context);

/// How far a correction model's output is from a frame's ground truth (review/model_scan.h
/// measures it): the studio's "Model" column. One per model and frame, kept with the frame.
struct ModelError {
    std::string model;        ///< modelFingerprint() of the model file
    std::string paramsHash;   ///< paramsFingerprint() of the ground truth compared against
    bool valid = false;       ///< false: the frame had no ground truth or the model failed (error)
    std::string error;
    std::size_t floorPixels = 0; ///< the ground truth's floor pixels valid in the correction
    std::size_t pixels = 0;      ///< all pixels valid in both
    double floorRmsMm = 0;    ///< corrected - ground truth over floorPixels
    double rawFloorRmsMm = 0; ///< raw - ground truth over the same pixels
    double rmsMm = 0;         ///< corrected - ground truth over all pixels valid in both
    double ms = 0;            ///< inference time
};
QJsonObject modelErrorToJson(const ModelError& e);
ModelError modelErrorFromJson(const QJsonObject& o, const std::string& context);

struct FrameReview {
    int index = 0;
    FrameStatus status = FrameStatus::Pending;
    std::optional<GroundTruthParams> params; ///< empty: the project's defaults
    ResultSummary summary;
    /// Per model (at most kMaxModelErrors, the most recently measured last).
    std::vector<ModelError> modelErrors;
    static constexpr std::size_t kMaxModelErrors = 4;
    std::string note;
    std::string reviewer;    ///< OS user who made the last decision or edit
    std::string timestamp;   ///< ISO 8601 UTC of the last decision or edit; empty if untouched
    std::string toolVersion; ///< tofmpi version of the last decision or edit
};

/// One entry of the audit trail. Actions: "accept", "reject", "flag", "reset" (back to
/// pending), "params" (parameters set), "params-cleared" (back to the defaults), "undo:X" and
/// "redo:X" for the undo / redo of X, "defaults".
struct HistoryEvent {
    std::int64_t seq = 0;
    std::string time;
    std::string reviewer;
    std::string action;
    std::vector<int> frames;
    std::optional<FrameStatus> from, to; ///< decisions only
    std::string note;
    std::optional<GroundTruthParams> params; ///< parameter edits only (empty: cleared)
};

/// What a project says about its recording, and whether the file on disk still matches.
struct RecordingCheck {
    bool found = false;   ///< the recording exists where the project points
    bool matches = false; ///< found, same size, same hash and same frame count
    std::string message;  ///< empty when matches; otherwise what differs, naming the files
};

/// Counts per status.
struct StatusCounts {
    int pending = 0, accepted = 0, rejected = 0, flagged = 0;
    int total() const { return pending + accepted + rejected + flagged; }
};

class ReviewProject {
public:
    static constexpr int kFormatVersion = 1;

    /// `<recording>.tofmpi.json`.
    static std::string defaultPath(const std::string& recordingPath);

    /// Opens the project at `projectPath` (default: defaultPath(recordingPath)) when it exists,
    /// otherwise creates one for the recording with `frameCount` pending frames and `defaults`
    /// and writes it. An existing project must belong to the recording (same file name) or
    /// Error(InvalidInput) is thrown; a changed recording (size, hash, frame count) is not an
    /// error but reported by recordingCheck(). Throws Error(InvalidInput) naming the project
    /// file for unreadable, corrupt or newer-version files (which are never overwritten), and
    /// Error(Output) when a new project cannot be written.
    static ReviewProject openOrCreate(const std::string& recordingPath, int frameCount,
                                      const GroundTruthParams& defaults = {},
                                      const std::string& projectPath = {});
    /// Loads a project file; throws Error(InvalidInput) naming the file and the problem.
    static ReviewProject load(const std::string& projectPath);

    const std::string& path() const { return path_; }
    /// Absolute path of the recording (resolved from the stored relative path).
    std::string recordingPath() const;
    const RecordingCheck& recordingCheck() const { return check_; }
    /// The recording's hash as stored (hashRecordingFile) and its method.
    const std::string& recordingHash() const { return recordingHash_; }
    const std::string& recordingHashMethod() const { return hashMethod_; }
    /// The recording's size in bytes and frame count as stored.
    std::uint64_t recordingSize() const { return recordingSize_; }
    int recordingFrames() const { return recordingFrames_; }
    /// Re-hashes the recording and updates recordingCheck(); `frameCount` < 0 skips the frame
    /// count comparison.
    const RecordingCheck& verifyRecording(int frameCount = -1);

    int frameCount() const { return int(frames_.size()); }
    const std::vector<FrameReview>& frames() const { return frames_; }
    /// Throws Error(Usage) for an index outside the project.
    const FrameReview& frame(int index) const;
    const std::vector<HistoryEvent>& history() const { return history_; }
    StatusCounts counts() const;
    /// The first pending frame after `from` (wrapping around, so `from` itself comes last; `from`
    /// may be -1), or -1 when none is pending.
    int nextPending(int from) const;

    const GroundTruthParams& defaults() const { return defaults_; }
    /// The frame's own parameters or the defaults.
    GroundTruthParams paramsFor(int index) const;
    /// paramsFingerprint(paramsFor(index)), kept until the next mutation (the triage table asks
    /// for it on every repaint and filter).
    const std::string& paramsFingerprintFor(int index) const;

    int currentFrame() const { return currentFrame_; }

    /// The recording's floor axis once estimated (estimateRecordingAxis), cached so that the
    /// studio, `gt --axis recording` and batch-gt do not estimate it again; none until then.
    /// Not to be used when the recording changed (recordingCheck()).
    const std::optional<RecordingAxis>& recordingAxis() const { return recordingAxis_; }
    /// The depth topic of a ROS recording (bags, rosbag2, MCAP) the project reviews; empty for
    /// other formats or until chosen. The studio and the commands open the recording with it.
    const std::string& recordingTopic() const { return recordingTopic_; }

    // ---- Mutations. Each validates, appends to the history and saves before returning; on a
    // failed save (Error(Output)) the project in memory is left as it was before the call.

    /// Sets the status (and note) of one frame; `action` defaults to the status's verb
    /// ("accept", "reject", "flag", "reset"); undo / redo pass "undo:accept" etc. The note
    /// replaces the frame's note (empty clears it). The summary, when given, is stored with the
    /// decision. Throws Error(Usage) for an index outside the project.
    void setDecision(int index, FrameStatus status, const std::string& note = {},
                     const ResultSummary* summary = nullptr, const std::string& action = {});
    /// Several decisions in one save (batch jobs: one write instead of one per frame). Each
    /// frame gets its own history event; `actionPrefix` + the status's verb names it (e.g.
    /// "batch-gt:accept"). Throws Error(Usage) for an index outside the project (nothing set).
    struct Decision {
        int index = 0;
        FrameStatus status = FrameStatus::Pending;
        std::string note;
        ResultSummary summary;
        std::string action; ///< empty: actionPrefix + the status's verb
    };
    void setDecisions(const std::vector<Decision>& decisions, const std::string& actionPrefix);
    /// Sets the status of several frames as one decision: one history event listing them all,
    /// with `action` (e.g. "rule:accept", "undo:rule:accept") and `note` (e.g. the rule that
    /// chose them); the frames' own notes and summaries are kept. The event's `from` is set when
    /// all frames had the same status. Throws Error(Usage) for no frames or an index outside the
    /// project (nothing set).
    void setStatuses(const std::vector<int>& indices, FrameStatus status, const std::string& action,
                     const std::string& note = {});
    /// Sets (or, with an empty optional, clears back to the defaults) the parameters of the
    /// given frames. Validates the parameters (Error(Usage)). Clearing with the default action
    /// is recorded as "params-cleared".
    void setParams(const std::vector<int>& indices, const std::optional<GroundTruthParams>& params,
                   const std::string& action = "params");
    /// New defaults (validated, Error(Usage)); recorded as "defaults" with no frames.
    /// New default parameters. Decided (not pending) frames that used the defaults keep the
    /// old ones as their own (listed in the history event's frames).
    void setDefaults(const GroundTruthParams& params);
    /// Caches the recording's axis (recorded as "recording-axis", its pitch and roll in the
    /// note). Throws Error(Usage) for an axis that is not a finite unit vector.
    void setRecordingAxis(const RecordingAxis& axis);
    /// Remembers the depth topic the recording is reviewed on (recorded as "recording-topic").
    void setRecordingTopic(const std::string& topic);

    // ---- Cheap updates kept in memory until the next save() or mutation.
    void setSummary(int index, const ResultSummary& summary);
    /// Keeps `error` as the frame's model error of error.model (replacing the one kept for
    /// that model; the oldest other model's is dropped beyond FrameReview::kMaxModelErrors).
    void setModelError(int index, const ModelError& error);
    void setCurrentFrame(int index);
    bool dirty() const { return dirty_; }
    /// Writes the project now (atomically); throws Error(Output), also when the file was
    /// changed on disk by another program since this object read or wrote it.
    void save();
    /// Takes `<project>.lock` for as long as this object (or a copy) lives, so that a second
    /// studio or `tofmpi review --set` cannot write the same project; throws Error(InvalidInput)
    /// naming the program and process that hold it. A lock left by a dead process is taken over.
    void lockForWriting();

    QJsonObject toJson() const;

    /// Two reviewers' projects of the same recording merged into a new project at `outPath`,
    /// written before returning (review/merge.h: the rules and the report). Throws
    /// Error(InvalidInput) naming both files when their recordings differ, Error(Output) when
    /// `outPath` exists (a project is never overwritten) or cannot be written.
    static ReviewProject merge(const ReviewProject& a, const ReviewProject& b, const std::string& outPath,
                               ReviewMergeReport* report = nullptr);

private:
    ReviewProject() = default;
    void checkIndex(int index) const;
    /// `indices` sorted without repeats; Error(Usage) for none or one outside the project.
    std::vector<int> checkedFrames(const std::vector<int>& indices, const char* change) const;
    void rememberDiskState();
    void append(HistoryEvent event);
    /// Applies `change`, then saves; on any failure restores the state before and rethrows.
    void commit(const std::function<void()>& change);

    std::string path_;
    std::string recordingRelative_;
    std::uint64_t recordingSize_ = 0;
    std::string recordingHash_, hashMethod_;
    int recordingFrames_ = 0;
    std::string created_, modified_;
    GroundTruthParams defaults_;
    std::optional<RecordingAxis> recordingAxis_;
    std::string recordingTopic_;
    int currentFrame_ = 0;
    std::vector<FrameReview> frames_;
    std::vector<HistoryEvent> history_;
    RecordingCheck check_;
    bool dirty_ = false;
    std::int64_t diskSize_ = -1, diskMtimeMs_ = -1; ///< the file as last read or written
    std::shared_ptr<QLockFile> lock_;
    mutable std::vector<std::string> fingerprints_; ///< of frames with their own parameters ("": not yet)
    mutable std::string defaultsFingerprint_;
};

/// Hash of a recording as stored in projects: SHA-256 of the whole file up to 64 MiB;
/// larger files hash their size and 16 evenly spaced 1 MiB blocks plus the last MiB
/// ("sha256-sampled"). A folder recording (PNG images) hashes the name, size and hash of each
/// of its files in name order, hidden files and *.tofmpi.json left out ("sha256-folder",
/// size = their sum). Throws Error(InvalidInput)
/// naming the file.
struct FileHash {
    std::uint64_t size = 0;
    std::string hex;
    std::string method;
};
FileHash hashRecordingFile(const std::string& path);

/// The review project of a recording: `<recording>.tofmpi.json`, or, when that file does not
/// exist and the recording's folder has no write permission at all (shared data), is on a
/// read-only mount or cannot be written by this user, `<data folder>/tofmpi/reviews/<name>-<hash of the absolute path>.tofmpi.json`
/// (*note then says so). The studio and `tofmpi review` both use it.
std::string reviewProjectPathFor(const std::string& recordingPath, std::string* note = nullptr);

/// The OS user name (USER, LOGNAME, or the password database), "unknown" if none.
std::string currentReviewer();
/// Now as ISO 8601 UTC with milliseconds.
std::string isoTimestampNow();

} // namespace tofmpi
