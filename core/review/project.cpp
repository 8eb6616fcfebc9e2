// The review project: statuses, summaries, recording hash, mutations with their audit trail and
// atomic saves. The JSON form is in project_json.cpp.

#include "review/project.h"

#include "common/error.h"
#include "common/files.h"
#include "groundtruth/groundtruth.h"
#include "tofmpi/version.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <pwd.h>
#include <unistd.h>

namespace tofmpi {

namespace {

constexpr std::int64_t kMiB = std::int64_t(1) << 20;
constexpr std::int64_t kWholeHashLimit = 64 * kMiB;
constexpr int kSampleBlocks = 16;

QString qs(const std::string& s) { return QString::fromStdString(s); }

std::string absolutePath(const std::string& path)
{
    return QFileInfo(QDir::cleanPath(qs(path))).absoluteFilePath().toStdString();
}

/// `target` relative to the folder of `projectFile`.
std::string relativeTo(const std::string& projectFile, const std::string& target)
{
    return QFileInfo(qs(projectFile)).absoluteDir().relativeFilePath(qs(target)).toStdString();
}

std::string fileNameOf(const std::string& path)
{
    return QFileInfo(QDir::cleanPath(qs(path))).fileName().toStdString();
}

void addSize(QCryptographicHash& h, std::uint64_t size)
{
    char le[8];
    for (int i = 0; i < 8; ++i)
        le[i] = char((size >> (8 * i)) & 0xff);
    h.addData(QByteArrayView(le, 8));
}

/// Adds `length` bytes of `f` from `offset` to the hash.
void addRange(QCryptographicHash& h, QFile& f, const std::string& path, std::int64_t offset,
              std::int64_t length)
{
    if (!f.seek(offset))
        throwInputError(path, "cannot seek to byte " + std::to_string(offset) + ": " +
                                  f.errorString().toStdString());
    constexpr std::int64_t kChunk = 4 * kMiB;
    while (length > 0) {
        const QByteArray chunk = f.read(std::min(length, kChunk));
        if (chunk.isEmpty())
            throwInputError(path, "read failed at byte " + std::to_string(f.pos()) + ": " +
                                      (f.error() != QFileDevice::NoError ? f.errorString().toStdString()
                                                                         : std::string("file ended early")));
        h.addData(chunk);
        length -= chunk.size();
    }
}

FileHash hashFile(const std::string& path)
{
    QFile f(qs(path));
    if (!f.open(QIODevice::ReadOnly))
        throwInputError(path, "cannot open the recording to hash it: " + f.errorString().toStdString());
    FileHash out;
    const std::int64_t size = f.size();
    out.size = std::uint64_t(size);
    QCryptographicHash h(QCryptographicHash::Sha256);
    if (size <= kWholeHashLimit) {
        addRange(h, f, path, 0, size);
        out.method = "sha256";
    } else {
        addSize(h, out.size);
        const std::int64_t span = size - kMiB;
        for (int i = 0; i < kSampleBlocks; ++i)
            addRange(h, f, path, span * i / kSampleBlocks, kMiB);
        addRange(h, f, path, span, kMiB);
        out.method = "sha256-sampled";
    }
    out.hex = h.result().toHex().toStdString();
    return out;
}

/// A folder recording (PNG images): the names, sizes and hashes of its files, in name order.
FileHash hashFolder(const std::string& path)
{
    const QDir dir(qs(path));
    if (!dir.isReadable())
        throwInputError(path, "cannot read the recording folder to hash it");
    QCryptographicHash h(QCryptographicHash::Sha256);
    FileHash out;
    // Hidden files and review projects kept inside the folder are not part of the recording.
    const QStringList names = dir.entryList(QDir::Files, QDir::Name);
    for (const QString& name : names) {
        if (name.endsWith(QLatin1String(".tofmpi.json")))
            continue;
        const FileHash f = hashFile(dir.filePath(name).toStdString());
        h.addData(name.toUtf8());
        h.addData(QByteArrayView("\0", 1));
        addSize(h, f.size);
        h.addData(QByteArray::fromStdString(f.method + ":" + f.hex + "\n"));
        out.size += f.size;
    }
    out.hex = h.result().toHex().toStdString();
    out.method = "sha256-folder";
    return out;
}

} // namespace

// ---- Free functions ---------------------------------------------------------------------

std::string frameStatusName(FrameStatus s)
{
    switch (s) {
    case FrameStatus::Accepted: return "accepted";
    case FrameStatus::Rejected: return "rejected";
    case FrameStatus::Flagged: return "flagged";
    case FrameStatus::Pending: break;
    }
    return "pending";
}

FrameStatus parseFrameStatus(const std::string& text, const std::string& context)
{
    const QString t = qs(text).trimmed().toLower();
    for (FrameStatus s : {FrameStatus::Pending, FrameStatus::Accepted, FrameStatus::Rejected,
                          FrameStatus::Flagged})
        if (t == qs(frameStatusName(s)))
            return s;
    throwInputError(context, "unknown status '" + text +
                                 "' (expected pending, accepted, rejected or flagged)");
}

ResultSummary summarizeResult(const GroundTruthResult& r)
{
    ResultSummary s;
    s.valid = true;
    s.validPoints = r.validPoints;
    s.looseInliers = r.loose.inliers;
    s.tightInliers = r.tight.inliers;
    s.floorPixels = r.floorPixels;
    s.changedPixels = r.changedPixels;
    s.floorRmsBeforeMm = r.floorRmsBeforeMm;
    s.floorRmsAfterMm = r.floorRmsAfterMm;
    s.fillRate = r.fillRate;
    s.normalsAngleDeg = r.normalsAngleDeg;
    s.axisSource = r.axis.source;
    s.axisPitchDeg = r.axis.pitchDeg;
    s.axisRollDeg = r.axis.rollDeg;
    s.floorHeightM = r.axis.floorHeightM;
    s.warnings = r.warnings;
    if (r.mpi.used && !r.mpiBiasMm.empty() && !r.floorMask.empty()) {
        std::vector<float> bias;
        bias.reserve(r.floorPixels);
        for (int y = 0; y < r.floorMask.rows; ++y) {
            const auto* m = r.floorMask.ptr<std::uint8_t>(y);
            const auto* b = r.mpiBiasMm.ptr<float>(y);
            for (int x = 0; x < r.floorMask.cols; ++x)
                if (m[x] && std::isfinite(b[x]))
                    bias.push_back(b[x]);
        }
        if (!bias.empty()) {
            auto mid = bias.begin() + std::ptrdiff_t(bias.size() / 2);
            std::nth_element(bias.begin(), mid, bias.end());
            s.mpiBiasMm = std::max(0.0, double(*mid));
        }
    }
    s.paramsHash = paramsFingerprint(r.params);
    s.ms = r.ms;
    return s;
}

ResultSummary failedSummary(const std::string& error, const GroundTruthParams* params)
{
    ResultSummary s;
    s.valid = false;
    s.error = error;
    if (params)
        s.paramsHash = paramsFingerprint(*params);
    return s;
}

std::string paramsFingerprint(const GroundTruthParams& params)
{
    const QByteArray json = QJsonDocument(paramsToJson(params)).toJson(QJsonDocument::Compact);
    return QCryptographicHash::hash(json, QCryptographicHash::Sha256).toHex().left(16).toStdString();
}

FileHash hashRecordingFile(const std::string& path)
{
    const QFileInfo fi(qs(path));
    if (!fi.exists())
        throwInputError(path, "no such file");
    return fi.isDir() ? hashFolder(path) : hashFile(path);
}

std::string currentReviewer()
{
    for (const char* var : {"USER", "LOGNAME"}) {
        const char* v = std::getenv(var);
        if (v && *v)
            return v;
    }
    if (const passwd* pw = ::getpwuid(::getuid()); pw && pw->pw_name && *pw->pw_name)
        return pw->pw_name;
    return "unknown";
}

std::string isoTimestampNow()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
}

// ---- ReviewProject: opening -------------------------------------------------------------

std::string decisionVerb(FrameStatus s)
{
    switch (s) {
    case FrameStatus::Accepted: return "accept";
    case FrameStatus::Rejected: return "reject";
    case FrameStatus::Flagged: return "flag";
    case FrameStatus::Pending: break;
    }
    return "reset";
}

std::string ReviewProject::defaultPath(const std::string& recordingPath)
{
    if (recordingPath.empty())
        throwUsageError("no recording given for the review project");
    return (QDir::cleanPath(qs(recordingPath)) + QStringLiteral(".tofmpi.json")).toStdString();
}

ReviewProject ReviewProject::openOrCreate(const std::string& recordingPath, int frameCount,
                                          const GroundTruthParams& defaults,
                                          const std::string& projectPath)
{
    if (frameCount < 1)
        throwUsageError("a review project needs at least one frame (the recording has " +
                        std::to_string(frameCount) + ")");
    const std::string file = absolutePath(projectPath.empty() ? defaultPath(recordingPath) : projectPath);
    const std::string recording = absolutePath(recordingPath);

    if (QFileInfo(qs(file)).isDir())
        throwInputError(file, "is a folder, not a review project file");
    if (QFileInfo::exists(qs(file))) {
        ReviewProject p = load(file);
        const std::string stored = fileNameOf(p.recordingRelative_);
        if (stored != fileNameOf(recording))
            throwInputError(file, "is the review project of recording '" + stored + "' (" +
                                      p.recordingPath() + "), not of " + recording);
        if (p.recordingPath() != recording) {
            // Same file name somewhere else (moved or copied): follow the recording opened.
            p.recordingRelative_ = relativeTo(file, recording);
            p.dirty_ = true;
        }
        p.verifyRecording(frameCount);
        return p;
    }

    defaults.validate();
    const FileHash hash = hashRecordingFile(recording);
    ReviewProject p;
    p.path_ = file;
    p.recordingRelative_ = relativeTo(file, recording);
    p.recordingSize_ = hash.size;
    p.recordingHash_ = hash.hex;
    p.hashMethod_ = hash.method;
    p.recordingFrames_ = frameCount;
    p.created_ = p.modified_ = isoTimestampNow();
    p.defaults_ = defaults;
    p.frames_.resize(std::size_t(frameCount));
    for (int i = 0; i < frameCount; ++i)
        p.frames_[std::size_t(i)].index = i;
    p.check_ = {true, true, {}};
    p.dirty_ = true;
    p.save();
    return p;
}

std::string ReviewProject::recordingPath() const
{
    const QDir folder = QFileInfo(qs(path_)).absoluteDir();
    return QDir::cleanPath(folder.absoluteFilePath(qs(recordingRelative_))).toStdString();
}

const RecordingCheck& ReviewProject::verifyRecording(int frameCount)
{
    RecordingCheck c;
    const std::string rec = recordingPath();
    if (!QFileInfo::exists(qs(rec))) {
        c.message = "the recording " + rec + " of the review project " + path_ +
                    " is missing (the project refers to '" + recordingRelative_ + "')";
        check_ = c;
        return check_;
    }
    c.found = true;
    std::vector<std::string> diffs;
    try {
        const FileHash h = hashRecordingFile(rec);
        if (h.size != recordingSize_)
            diffs.push_back("it was " + std::to_string(recordingSize_) + " bytes, now it is " +
                            std::to_string(h.size));
        if (h.method != hashMethod_ || h.hex != recordingHash_)
            diffs.push_back(h.size == recordingSize_ ? "same size but different content (" + h.method +
                                                           " hash differs)"
                                                     : "the content hash differs");
    } catch (const Error& e) {
        diffs.push_back(std::string("it cannot be read (") + e.what() + ")");
    }
    const int reviewed = this->frameCount();
    if (frameCount >= 0 && (frameCount != recordingFrames_ || frameCount != reviewed)) {
        std::string d = "the recording has " + std::to_string(frameCount) + " frames, the project " +
                        std::to_string(reviewed);
        if (recordingFrames_ != reviewed)
            d += " (made for " + std::to_string(recordingFrames_) + ")";
        if (reviewed > frameCount)
            d += "; the reviews of frames " + std::to_string(frameCount) + "-" +
                 std::to_string(reviewed - 1) + " are kept";
        else if (reviewed < frameCount)
            d += "; frames " + std::to_string(reviewed) + "-" + std::to_string(frameCount - 1) +
                 " have no review";
        diffs.push_back(d);
    }
    c.matches = diffs.empty();
    if (!c.matches) {
        c.message = "the recording " + rec + " has changed since the review project " + path_ +
                    " was made: ";
        for (std::size_t i = 0; i < diffs.size(); ++i)
            c.message += (i ? "; " : "") + diffs[i];
    }
    check_ = c;
    return check_;
}

// ---- Queries ----------------------------------------------------------------------------

void ReviewProject::checkIndex(int index) const
{
    if (index < 0 || index >= frameCount())
        throwUsageError("frame " + std::to_string(index) + " is outside the project's " +
                        std::to_string(frameCount()) + " frames");
}

const FrameReview& ReviewProject::frame(int index) const
{
    checkIndex(index);
    return frames_[std::size_t(index)];
}

StatusCounts ReviewProject::counts() const
{
    StatusCounts c;
    for (const FrameReview& f : frames_) {
        switch (f.status) {
        case FrameStatus::Pending: ++c.pending; break;
        case FrameStatus::Accepted: ++c.accepted; break;
        case FrameStatus::Rejected: ++c.rejected; break;
        case FrameStatus::Flagged: ++c.flagged; break;
        }
    }
    return c;
}

int ReviewProject::nextPending(int from) const
{
    const int n = frameCount();
    if (n == 0)
        return -1;
    from = std::clamp(from, -1, n - 1);
    for (int k = 1; k <= n; ++k) {
        const int i = (from + k) % n;
        if (frames_[std::size_t(i)].status == FrameStatus::Pending)
            return i;
    }
    return -1;
}

GroundTruthParams ReviewProject::paramsFor(int index) const
{
    const FrameReview& f = frame(index);
    return f.params ? *f.params : defaults_;
}

// ---- Mutations --------------------------------------------------------------------------

void ReviewProject::append(HistoryEvent event)
{
    event.seq = history_.empty() ? 1 : history_.back().seq + 1;
    if (event.time.empty())
        event.time = isoTimestampNow();
    if (event.reviewer.empty())
        event.reviewer = currentReviewer();
    history_.push_back(std::move(event));
}

void ReviewProject::commit(const std::function<void()>& change)
{
    const ReviewProject before = *this;
    fingerprints_.clear(); // the parameters may change
    defaultsFingerprint_.clear();
    try {
        change();
        dirty_ = true;
        save();
    } catch (...) {
        *this = before; // the project in memory stays as it was saved
        throw;
    }
}

namespace {
void touch(FrameReview& f, const HistoryEvent& e)
{
    f.reviewer = e.reviewer;
    f.timestamp = e.time;
    f.toolVersion = TOFMPI_VERSION;
}
} // namespace

void ReviewProject::setDecision(int index, FrameStatus status, const std::string& note,
                                const ResultSummary* summary, const std::string& action)
{
    checkIndex(index);
    commit([&] {
        FrameReview& f = frames_[std::size_t(index)];
        HistoryEvent e;
        e.time = isoTimestampNow();
        e.reviewer = currentReviewer();
        e.action = action.empty() ? decisionVerb(status) : action;
        e.frames = {index};
        e.from = f.status;
        e.to = status;
        e.note = note;
        f.status = status;
        f.note = note;
        if (summary)
            f.summary = *summary;
        touch(f, e);
        append(std::move(e));
    });
}

void ReviewProject::setDecisions(const std::vector<Decision>& decisions, const std::string& actionPrefix)
{
    for (const Decision& d : decisions)
        checkIndex(d.index);
    if (decisions.empty())
        return;
    commit([&] {
        const std::string time = isoTimestampNow(), reviewer = currentReviewer();
        for (const Decision& d : decisions) {
            FrameReview& f = frames_[std::size_t(d.index)];
            HistoryEvent e;
            e.time = time;
            e.reviewer = reviewer;
            e.action = d.action.empty() ? actionPrefix + decisionVerb(d.status) : d.action;
            e.frames = {d.index};
            e.from = f.status;
            e.to = d.status;
            e.note = d.note;
            f.status = d.status;
            f.note = d.note;
            f.summary = d.summary;
            touch(f, e);
            append(std::move(e));
        }
    });
}

const std::string& ReviewProject::paramsFingerprintFor(int index) const
{
    checkIndex(index);
    const FrameReview& f = frames_[std::size_t(index)];
    if (!f.params) {
        if (defaultsFingerprint_.empty())
            defaultsFingerprint_ = paramsFingerprint(defaults_);
        return defaultsFingerprint_;
    }
    if (fingerprints_.size() != frames_.size())
        fingerprints_.assign(frames_.size(), std::string());
    std::string& cached = fingerprints_[std::size_t(index)];
    if (cached.empty())
        cached = paramsFingerprint(*f.params);
    return cached;
}

std::vector<int> ReviewProject::checkedFrames(const std::vector<int>& indices, const char* change) const
{
    if (indices.empty())
        throwUsageError(std::string("no frames given for the ") + change);
    for (int i : indices)
        checkIndex(i);
    std::vector<int> frames = indices;
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
}

void ReviewProject::setStatuses(const std::vector<int>& indices, FrameStatus status, const std::string& action,
                                const std::string& note)
{
    const std::vector<int> frames = checkedFrames(indices, "decision");
    commit([&] {
        HistoryEvent e;
        e.time = isoTimestampNow();
        e.reviewer = currentReviewer();
        e.action = action.empty() ? decisionVerb(status) : action;
        e.frames = frames;
        e.to = status;
        e.note = note;
        const FrameStatus first = frames_[std::size_t(frames.front())].status;
        bool same = true;
        for (int i : frames) {
            FrameReview& f = frames_[std::size_t(i)];
            same = same && f.status == first;
            f.status = status;
            touch(f, e);
        }
        if (same)
            e.from = first;
        append(std::move(e));
    });
}

void ReviewProject::setParams(const std::vector<int>& indices,
                              const std::optional<GroundTruthParams>& params, const std::string& action)
{
    const std::vector<int> frames = checkedFrames(indices, "parameter change");
    if (params)
        params->validate();

    commit([&] {
        HistoryEvent e;
        e.time = isoTimestampNow();
        e.reviewer = currentReviewer();
        e.action = action;
        if (e.action.empty() || (e.action == "params" && !params))
            e.action = params ? "params" : "params-cleared";
        e.frames = frames;
        e.params = params;
        for (int i : frames) {
            FrameReview& f = frames_[std::size_t(i)];
            f.params = params;
            touch(f, e);
        }
        append(std::move(e));
    });
}

void ReviewProject::setDefaults(const GroundTruthParams& params)
{
    params.validate();
    commit([&] {
        HistoryEvent e;
        e.action = "defaults";
        e.params = params;
        // Decided frames keep the parameters they were decided with.
        for (FrameReview& f : frames_)
            if (f.status != FrameStatus::Pending && !f.params) {
                f.params = defaults_;
                e.frames.push_back(f.index);
            }
        defaults_ = params;
        append(std::move(e));
    });
}

void ReviewProject::setRecordingAxis(const RecordingAxis& axis)
{
    const Eigen::Vector3d& v = axis.axis;
    if (!v.allFinite() || std::abs(v.norm() - 1.0) > 1e-6)
        throwUsageError("the recording's floor axis must be a finite unit vector");
    commit([&] {
        HistoryEvent e;
        e.action = "recording-axis";
        std::ostringstream os;
        os.setf(std::ios::fixed);
        os.precision(2);
        os << "pitch " << axis.pitchDeg << " deg, roll " << axis.rollDeg << " deg from "
           << axis.framesWithFloor.size() << " of " << axis.framesSampled << " sampled frames";
        e.note = os.str();
        recordingAxis_ = axis;
        append(std::move(e));
    });
}

void ReviewProject::setRecordingTopic(const std::string& topic)
{
    if (topic == recordingTopic_)
        return;
    commit([&] {
        HistoryEvent e;
        e.action = "recording-topic";
        e.note = topic;
        recordingTopic_ = topic;
        append(std::move(e));
    });
}

void ReviewProject::setSummary(int index, const ResultSummary& summary)
{
    checkIndex(index);
    frames_[std::size_t(index)].summary = summary;
    dirty_ = true;
}

void ReviewProject::setModelError(int index, const ModelError& error)
{
    checkIndex(index);
    std::vector<ModelError>& kept = frames_[std::size_t(index)].modelErrors;
    kept.erase(std::remove_if(kept.begin(), kept.end(), [&](const ModelError& e) { return e.model == error.model; }),
               kept.end());
    kept.push_back(error);
    if (kept.size() > FrameReview::kMaxModelErrors)
        kept.erase(kept.begin(), kept.end() - std::ptrdiff_t(FrameReview::kMaxModelErrors));
    dirty_ = true;
}

void ReviewProject::setCurrentFrame(int index)
{
    checkIndex(index);
    if (index != currentFrame_) {
        currentFrame_ = index;
        dirty_ = true;
    }
}

void ReviewProject::rememberDiskState()
{
    const QFileInfo fi(QString::fromStdString(path_));
    diskSize_ = fi.exists() ? fi.size() : -1;
    diskMtimeMs_ = fi.exists() ? fi.lastModified().toMSecsSinceEpoch() : -1;
}

void ReviewProject::save()
{
    // Another program (a second studio, `tofmpi review --set`) may have written the file since
    // it was read: overwriting it would lose that program's decisions.
    if (diskSize_ >= 0) {
        const QFileInfo fi(QString::fromStdString(path_));
        if (fi.exists() && (fi.size() != diskSize_ || fi.lastModified().toMSecsSinceEpoch() != diskMtimeMs_))
            throwOutputError(path_, "was changed on disk by another program since it was read (a second "
                                    "tofmpi-studio or 'tofmpi review --set'?); this change was not saved "
                                    "so as not to overwrite those decisions: reopen the recording");
    }
    const std::string previous = modified_;
    modified_ = isoTimestampNow();
    try {
        writeFileAtomically(path_, QJsonDocument(toJson()).toJson(QJsonDocument::Indented));
    } catch (...) {
        modified_ = previous;
        throw;
    }
    rememberDiskState();
    dirty_ = false;
}

void ReviewProject::lockForWriting()
{
    if (lock_)
        return;
    auto lock = std::make_shared<QLockFile>(QString::fromStdString(path_ + ".lock"));
    lock->setStaleLockTime(0); // stale only when its process is gone
    if (!lock->tryLock(0)) {
        qint64 pid = 0;
        QString host, app;
        if (lock->error() == QLockFile::LockFailedError && lock->getLockInfo(&pid, &host, &app))
            throwInputError(path_, "is open in " + (app.isEmpty() ? std::string("another program") : app.toStdString()) +
                                       " (process " + std::to_string(pid) + " on " + host.toStdString() +
                                       "); close it there first");
        throwInputError(path_, "cannot be locked for writing (" + path_ + ".lock)");
    }
    lock_ = std::move(lock);
}

} // namespace tofmpi
