#include "review/merge.h"

#include "common/error.h"
#include "tofmpi/version.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

#include <map>

namespace tofmpi {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// "accepted by alice ('floor ok')".
std::string decisionText(const FrameReview& f)
{
    std::string t = frameStatusName(f.status) + " by " + (f.reviewer.empty() ? std::string("?") : f.reviewer);
    if (!f.note.empty())
        t += " ('" + f.note + "')";
    return t;
}

/// The reviewer who made most of a project's decisions ("" when none was made).
std::string mainReviewer(const ReviewProject& p)
{
    std::map<std::string, int> count;
    for (const FrameReview& f : p.frames())
        if (f.status != FrameStatus::Pending && !f.reviewer.empty())
            ++count[f.reviewer];
    std::string best;
    int most = 0;
    for (const auto& [name, n] : count)
        if (n > most)
            best = name, most = n;
    return best;
}

bool sameParams(const GroundTruthParams& a, const GroundTruthParams& b) { return paramsToJson(a) == paramsToJson(b); }

} // namespace

std::optional<double> cohensKappa(const std::vector<int>& a, const std::vector<int>& b, int categories)
{
    if (a.size() != b.size() || categories < 1)
        throwUsageError("Cohen's kappa needs two label lists of the same length");
    if (a.empty())
        return std::nullopt;
    std::vector<double> pa(std::size_t(categories), 0), pb(std::size_t(categories), 0);
    double agree = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] < 0 || a[i] >= categories || b[i] < 0 || b[i] >= categories)
            throwUsageError("Cohen's kappa: a label outside 0.." + std::to_string(categories - 1));
        pa[std::size_t(a[i])] += 1, pb[std::size_t(b[i])] += 1;
        agree += a[i] == b[i];
    }
    const double n = double(a.size());
    double chance = 0;
    for (int k = 0; k < categories; ++k)
        chance += (pa[std::size_t(k)] / n) * (pb[std::size_t(k)] / n);
    if (chance >= 1 - 1e-12)
        return std::nullopt;
    return (agree / n - chance) / (1 - chance);
}

QJsonObject ReviewMergeReport::toJson() const
{
    QJsonObject o;
    o["first"] = qs(first);
    o["second"] = qs(second);
    o["out"] = qs(out);
    o["first_reviewer"] = qs(firstReviewer);
    o["second_reviewer"] = qs(secondReviewer);
    o["frames"] = frames;
    o["both_decided"] = bothDecided;
    o["agreements"] = agreements;
    o["conflicts"] = conflicts;
    o["only_first"] = onlyFirst;
    o["only_second"] = onlySecond;
    o["pending_in_both"] = neither;
    o["agreement_fraction"] = bothDecided > 0 ? QJsonValue(double(agreements) / bothDecided) : QJsonValue();
    o["cohens_kappa"] = kappa ? QJsonValue(*kappa) : QJsonValue();
    QJsonArray c;
    for (int f : conflictFrames)
        c.append(f);
    o["conflict_frames"] = c;
    return o;
}

ReviewProject ReviewProject::merge(const ReviewProject& a, const ReviewProject& b, const std::string& outPath,
                                   ReviewMergeReport* report)
{
    if (a.recordingHash_ != b.recordingHash_ || a.hashMethod_ != b.hashMethod_ ||
        a.recordingSize_ != b.recordingSize_ || a.frameCount() != b.frameCount() ||
        (!a.recordingTopic_.empty() && !b.recordingTopic_.empty() && a.recordingTopic_ != b.recordingTopic_))
        throwInputError(a.path_, "reviews another recording than " + b.path_ + " (" + a.recordingRelative_ + ", " +
                                     std::to_string(a.frameCount()) + " frames, " + a.recordingHash_.substr(0, 12) +
                                     " vs " + b.recordingRelative_ + ", " + std::to_string(b.frameCount()) +
                                     " frames, " + b.recordingHash_.substr(0, 12) +
                                     (a.recordingTopic_ != b.recordingTopic_
                                          ? "; topics " + a.recordingTopic_ + " vs " + b.recordingTopic_
                                          : std::string()) +
                                     "); nothing merged");
    const QString file = QFileInfo(QDir::cleanPath(qs(outPath))).absoluteFilePath();
    if (QFileInfo::exists(file))
        throwOutputError(file.toStdString(), "exists already; a merge never overwrites a review project");
    if (file.toStdString() == a.path_ || file.toStdString() == b.path_)
        throwOutputError(file.toStdString(), "is one of the projects merged");

    ReviewProject m = a;
    m.path_ = file.toStdString();
    m.recordingRelative_ = QFileInfo(file).absoluteDir().relativeFilePath(qs(a.recordingPath())).toStdString();
    m.lock_.reset();
    m.diskSize_ = m.diskMtimeMs_ = -1;
    m.created_ = isoTimestampNow();

    ReviewMergeReport r;
    r.first = a.path_, r.second = b.path_, r.out = m.path_;
    r.firstReviewer = mainReviewer(a), r.secondReviewer = mainReviewer(b);
    r.frames = a.frameCount();
    const std::string time = isoTimestampNow(), reviewer = currentReviewer();
    std::vector<HistoryEvent> events;
    std::vector<int> labelsA, labelsB;
    auto event = [&](int index, FrameStatus from, FrameStatus to, const std::string& note,
                     const std::string& action = {}) {
        HistoryEvent e;
        e.time = time;
        e.reviewer = reviewer;
        e.action = action.empty() ? "merge:" + decisionVerb(to) : action;
        e.frames = {index};
        e.from = from;
        e.to = to;
        e.note = note;
        events.push_back(std::move(e));
    };
    for (int i = 0; i < r.frames; ++i) {
        const FrameReview& fa = a.frames_[std::size_t(i)];
        const FrameReview& fb = b.frames_[std::size_t(i)];
        FrameReview& out = m.frames_[std::size_t(i)];
        const bool da = fa.status != FrameStatus::Pending, db = fb.status != FrameStatus::Pending;
        if (!da && !db) {
            ++r.neither;
        } else if (da && !db) {
            ++r.onlyFirst;
        } else if (!da && db) {
            ++r.onlySecond;
            out = fb; // B's decision, note, reviewer, time, summary and parameters
            if (!fb.params && !sameParams(b.defaults_, a.defaults_))
                out.params = b.defaults_; // the parameters B's decision was made with
            event(i, fa.status, fb.status, "from " + b.path_ + ": " + decisionText(fb));
        } else {
            ++r.bothDecided;
            labelsA.push_back(int(fa.status) - 1), labelsB.push_back(int(fb.status) - 1);
            const bool paramsDiffer = !sameParams(a.paramsFor(i), b.paramsFor(i));
            if (fa.status == fb.status) {
                ++r.agreements;
                std::string note = fa.note;
                if (!fb.note.empty() && fb.note != fa.note)
                    note = fa.note.empty() ? fb.note : fa.note + " | " + fb.note;
                if (paramsDiffer)
                    note += std::string(note.empty() ? "" : "; ") + "both " + frameStatusName(fa.status) +
                            ", the second reviewer with other parameters (the first's are kept)";
                if (note != fa.note) {
                    out.note = note;
                    out.timestamp = time;
                    out.toolVersion = TOFMPI_VERSION;
                    event(i, fa.status, fa.status, note, "merge:note");
                }
            } else {
                ++r.conflicts;
                r.conflictFrames.push_back(i);
                std::string note = "conflict: " + decisionText(fa) + " vs " + decisionText(fb);
                if (paramsDiffer)
                    note += "; the second reviewer's parameters differ (the first's are kept)";
                out.status = FrameStatus::Flagged;
                out.note = note;
                out.reviewer = reviewer;
                out.timestamp = time;
                out.toolVersion = TOFMPI_VERSION;
                event(i, fa.status, FrameStatus::Flagged, note);
            }
        }
    }
    r.kappa = cohensKappa(labelsA, labelsB, 3);

    HistoryEvent head;
    head.time = time;
    head.reviewer = reviewer;
    head.action = "merge";
    head.note = "merged " + a.path_ + " (" + r.firstReviewer + ") and " + b.path_ + " (" + r.secondReviewer +
                "): " + std::to_string(r.agreements) + " agreements, " + std::to_string(r.conflicts) +
                " conflicts (flagged), " + std::to_string(r.onlySecond) + " decisions taken from the second";
    m.append(std::move(head));
    // The second reviewer's audit trail follows, each event marked "second:" with its own time
    // and reviewer, then the merge's own events.
    for (HistoryEvent e : b.history_) {
        e.action = "second:" + e.action;
        m.append(std::move(e));
    }
    for (HistoryEvent& e : events)
        m.append(std::move(e));
    m.dirty_ = true;
    m.save(); // atomically; m.path_ did not exist
    if (report)
        *report = r;
    return m;
}

std::vector<MergeConflict> mergeConflicts(const ReviewProject& project)
{
    std::map<int, std::string> found;
    for (const HistoryEvent& e : project.history())
        if (e.action == "merge:flag" && e.note.rfind("conflict: ", 0) == 0)
            for (int f : e.frames)
                if (f >= 0 && f < project.frameCount())
                    found[f] = e.note;
    std::vector<MergeConflict> out;
    for (const auto& [frame, note] : found)
        out.push_back({frame, note});
    return out;
}

} // namespace tofmpi
