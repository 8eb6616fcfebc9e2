// tofmpi review: the review project of a recording from the command line - list the frames'
// statuses, the counts and the audit trail; set statuses and notes (the same project file and
// the same tofmpi::ReviewProject calls as the studio).

#include "cli/commands.h"

#include "batch/accept_rule.h"
#include "common/error.h"
#include "common/frame_range.h"
#include "review/merge.h"
#include "review/project.h"
#include "review/model_scan.h"
#include "review/quality_scan.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <optional>
#include <iostream>

namespace tofmpi::cli {

namespace {
QJsonObject frameJson(const FrameReview& f, const ReviewProject& project)
{
    QJsonObject o;
    o["index"] = f.index;
    o["status"] = QString::fromStdString(frameStatusName(f.status));
    o["own_params"] = f.params.has_value();
    o["params"] = paramsToJson(project.paramsFor(f.index));
    o["summary"] = summaryToJson(f.summary);
    o["note"] = QString::fromStdString(f.note);
    o["reviewer"] = QString::fromStdString(f.reviewer);
    o["timestamp"] = QString::fromStdString(f.timestamp);
    return o;
}
int runReviewMerge(const std::vector<std::string>& argv)
{
    Args a("tofmpi review --merge",
           "Merges two reviewers' projects of the same recording into a new one: agreements are kept, a\n"
           "decision only one reviewer made is taken, and conflicts become flagged, with both decisions,\n"
           "reviewers and notes in the note and the audit trail. Reports the agreement (Cohen's kappa).");
    a.flag("merge", "merge projects A and B")
        .positional("A", "the first reviewer's project (FILE.tofmpi.json)")
        .positional("B", "the second reviewer's project of the same recording")
        .option("out", "PROJECT", "the merged project to write (must not exist)")
        .flag("json", "print the report as JSON");
    a.epilog("Refused, naming the files, when the two projects review different recordings. A's frames\n"
             "start the merge; its defaults and parameters are kept on conflicts.\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    if (!a.has("out"))
        throwUsageError("tofmpi review --merge: --out PROJECT is required");
    const ReviewProject first = ReviewProject::load(a.positionalValue("A"));
    const ReviewProject second = ReviewProject::load(a.positionalValue("B"));
    ReviewMergeReport r;
    const ReviewProject merged = ReviewProject::merge(first, second, a.str("out"), &r);
    if (a.has("json")) {
        std::cout << QJsonDocument(r.toJson()).toJson(QJsonDocument::Indented).constData();
        return 0;
    }
    std::printf("merged %s (%s) and %s (%s) into %s\n", r.first.c_str(), r.firstReviewer.c_str(), r.second.c_str(),
                r.secondReviewer.c_str(), merged.path().c_str());
    std::printf("%d frames: %d decided by both (%d agree, %d conflict -> flagged), %d by the first only, %d by the "
                "second only (taken), %d pending in both\n",
                r.frames, r.bothDecided, r.agreements, r.conflicts, r.onlyFirst, r.onlySecond, r.neither);
    if (r.kappa)
        std::printf("agreement %.1f %%, Cohen's kappa %.3f\n", 100.0 * r.agreements / r.bothDecided, *r.kappa);
    else
        std::printf("Cohen's kappa undefined (%s)\n",
                    r.bothDecided == 0 ? "no frame decided by both" : "both used one status only");
    if (!r.conflictFrames.empty()) {
        std::printf("conflicts:");
        for (int f : r.conflictFrames)
            std::printf(" %d", f);
        std::printf("\n");
    }
    return 0;
}
} // namespace

int runReview(const std::vector<std::string>& argv)
{
    for (const std::string& arg : argv)
        if (arg == "--merge")
            return runReviewMerge(argv);
    Args a("tofmpi review",
           "The review project of a recording (FILE.tofmpi.json, as the studio keeps it): lists the\n"
           "frames' statuses, or sets them. A missing project is created with every frame pending.");
    a.positional("FILE", "recording file, PNG folder or PCD file")
        .option("project", "PROJECT", "the project file (default FILE.tofmpi.json)")
        .option("frames", "A-B", "frames to list or set: N, A-B, A-, -B or all", "all")
        .option("set", "STATUS", "set the frames' status: accepted, rejected, flagged or pending")
        .option("note", "TEXT", "with --set: the note stored with the decision")
        .option("where", "RULE", "only frames whose quality matches RULE (the --accept-if grammar of batch-gt); "
                                 "with --set, the pending ones, as one decision naming the rule")
        .option("model", "MODEL", "the model whose error (kept by tofmpi eval --review) the rule's model_ clauses "
                                  "read (its fp32 run)")
        .flag("scan", "compute the quality (ground-truth summary) of frames that have none or one made "
                      "with other parameters, and keep it in the project")
        .flag("rescan", "like --scan, for every frame")
        .option("jobs", "N", "worker threads of --scan", "2")
        .flag("history", "print the audit trail instead of the frames")
        .flag("json", "print JSON");
    addOpenOptions(a);
    a.epilog("Each decision is written at once, atomically, and appended to the project's history.\n"
             "tofmpi review --merge A B --out C merges two reviewers' projects (see --merge --help).\n"
             "--set needs an explicit --frames or --where. --where uses the summaries kept in the project\n"
             "(run --scan first); a frame without one matches no rule.\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    const std::string file = a.positionalValue("FILE");
    if (a.has("note") && !a.has("set"))
        throwUsageError("tofmpi review: --note goes with --set");
    if (a.has("set") && !a.has("frames") && !a.has("where"))
        throwUsageError("tofmpi review: --set needs --frames (N, A-B, A-, -B or all) or --where RULE");
    if (a.has("note") && a.has("where"))
        throwUsageError("tofmpi review: --note does not go with --where (the decision's note names the rule)");
    std::optional<AcceptRule> rule;
    if (a.has("where"))
        rule = parseAcceptRule(a.str("where"));
    if (rule && rule->usesModel() && !a.has("model"))
        throwUsageError("tofmpi review: --where '" + rule->text + "' judges a model's error: give --model MODEL");
    if (a.has("model") && !(rule && rule->usesModel()))
        throwUsageError("tofmpi review: --model goes with a --where rule on model_ quantities");
    // The model file is only hashed: its errors were measured by tofmpi eval --review.
    const std::string modelKey = a.has("model") ? modelErrorKey(modelFingerprint(a.str("model")), false) : std::string();
    const int jobs = int(a.integer("jobs", 1, 256));
    const auto rec = openForCli(file, a);
    std::string where;
    const std::string projectPath = a.has("project") ? a.str("project") : reviewProjectPathFor(file, &where);
    if (!where.empty())
        std::cerr << "note: " << where << "\n";
    ReviewProject project = ReviewProject::openOrCreate(file, rec->frameCount(), GroundTruthParams{}, projectPath);
    if (!rec->info().topic.empty())
        project.setRecordingTopic(rec->info().topic);
    if (!project.recordingCheck().matches && !project.recordingCheck().message.empty())
        std::cerr << "warning: " << project.recordingCheck().message << "\n";
    const FrameRange range = parseFrameRange(a.str("frames"), project.frameCount());

    if (a.has("scan") || a.has("rescan")) {
        if (!project.recordingCheck().matches)
            throwInputError(project.path(), project.recordingCheck().message +
                                                "; --scan would keep another recording's quality in it (the "
                                                "studio does not scan it either)");
        project.lockForWriting();
        QualityScanParams qp;
        for (const QualityScanItem& item : qualityScanItems(project, a.has("rescan")))
            if (item.frame >= range.first && item.frame <= range.last)
                qp.items.push_back(item);
        qp.jobs = jobs;
        const QualityScanReport r = scanQuality(
            *rec, qp, [&](int frame, const ResultSummary& s) { project.setSummary(frame, s); });
        project.save();
        std::cerr << "scanned " << qp.items.size() << " frames (" << r.computed << " with a ground truth, " << r.failed
                  << " without) in " << r.seconds << " s; " << (range.last - range.first + 1) - int(qp.items.size())
                  << " were up to date\n";
    }
    auto matches = [&](int i) { return !rule || rule->acceptsFrame(project, i, nullptr, modelKey); };
    if (rule) {
        int stale = 0, unmeasured = 0;
        for (int i = range.first; i <= range.last; ++i) {
            stale += summaryIsCurrent(project, i) ? 0 : 1;
            unmeasured += rule->usesModel() && !currentModelError(project, i, modelKey) ? 1 : 0;
        }
        if (stale > 0)
            std::cerr << "note: " << stale << " frames have no quality made with their parameters and match no rule "
                      << "(tofmpi review --scan makes it)\n";
        if (unmeasured > 0)
            std::cerr << "note: " << unmeasured << " frames have no error of " << a.str("model")
                      << " made with their parameters and match no rule (tofmpi eval --model MODEL --review FILE "
                         "measures it)\n";
    }

    if (a.has("set") && rule) {
        FrameStatus status = FrameStatus::Pending;
        try {
            status = parseFrameStatus(a.str("set"), "tofmpi review --set");
        } catch (const Error& e) {
            throwUsageError(e.what());
        }
        std::vector<int> chosen;
        for (int i = range.first; i <= range.last; ++i)
            if (project.frame(i).status == FrameStatus::Pending && matches(i))
                chosen.push_back(i);
        if (chosen.empty()) {
            std::cerr << "no pending frame matches " << rule->text << "; nothing set\n";
        } else {
            project.lockForWriting();
            project.setStatuses(chosen, status, "rule:" + decisionVerb(status), "rule: " + rule->text);
            std::cerr << "set " << chosen.size() << " pending frames matching " << rule->text << " to "
                      << frameStatusName(status) << " in " << project.path() << "\n";
        }
    } else if (a.has("set")) {
        FrameStatus status = FrameStatus::Pending;
        try {
            status = parseFrameStatus(a.str("set"), "tofmpi review --set");
        } catch (const Error& e) {
            throwUsageError(e.what());
        }
        project.lockForWriting();
        for (int i = range.first; i <= range.last; ++i)
            project.setDecision(i, status, a.has("note") ? a.str("note") : project.frame(i).note);
        std::cerr << "set frames " << range.first << "-" << range.last << " to "
                  << frameStatusName(status) << " in " << project.path() << "\n";
    }

    if (a.has("history")) {
        QJsonArray events;
        for (const HistoryEvent& e : project.history()) {
            QJsonObject o;
            o["seq"] = double(e.seq);
            o["time"] = QString::fromStdString(e.time);
            o["reviewer"] = QString::fromStdString(e.reviewer);
            o["action"] = QString::fromStdString(e.action);
            QJsonArray frames;
            for (int f : e.frames)
                frames.append(f);
            o["frames"] = frames;
            if (e.to)
                o["to"] = QString::fromStdString(frameStatusName(*e.to));
            if (!e.note.empty())
                o["note"] = QString::fromStdString(e.note);
            events.append(o);
        }
        if (a.has("json")) {
            std::cout << QJsonDocument(events).toJson(QJsonDocument::Indented).constData();
        } else {
            for (const auto& v : events) {
                const QJsonObject o = v.toObject();
                QStringList frames;
                for (const auto& f : o["frames"].toArray())
                    frames << QString::number(f.toInt());
                std::printf("%5lld  %s  %-10s %-16s frames %s%s%s\n", qint64(o["seq"].toDouble()),
                            qPrintable(o["time"].toString()), qPrintable(o["reviewer"].toString()),
                            qPrintable(o["action"].toString()), qPrintable(frames.join(',')),
                            o.contains("to") ? qPrintable(" -> " + o["to"].toString()) : "",
                            o.contains("note") ? qPrintable("  \"" + o["note"].toString() + "\"") : "");
            }
        }
        return 0;
    }

    const StatusCounts c = project.counts();
    if (a.has("json")) {
        QJsonObject out;
        out["project"] = QString::fromStdString(project.path());
        out["recording"] = QString::fromStdString(project.recordingPath());
        out["recording_matches"] = project.recordingCheck().matches;
        QJsonObject counts;
        counts["pending"] = c.pending;
        counts["accepted"] = c.accepted;
        counts["rejected"] = c.rejected;
        counts["flagged"] = c.flagged;
        out["counts"] = counts;
        QJsonArray frames;
        for (int i = range.first; i <= range.last; ++i)
            if (matches(i))
                frames.append(frameJson(project.frame(i), project));
        out["frames"] = frames;
        std::cout << QJsonDocument(out).toJson(QJsonDocument::Indented).constData();
        return 0;
    }
    std::printf("%s: %d frames, %d pending, %d accepted, %d rejected, %d flagged\n",
                project.path().c_str(), c.total(), c.pending, c.accepted, c.rejected, c.flagged);
    std::printf("frame  status    params    floor RMS mm (raw -> gt)  reviewer  note\n");
    for (int i = range.first; i <= range.last; ++i) {
        if (!matches(i))
            continue;
        const FrameReview& f = project.frame(i);
        char rms[64] = "-";
        if (f.summary.valid)
            std::snprintf(rms, sizeof rms, "%.2f -> %.2f", f.summary.floorRmsBeforeMm, f.summary.floorRmsAfterMm);
        std::printf("%5d  %-9s %-9s %-25s %-9s %s\n", i, frameStatusName(f.status).c_str(),
                    f.params ? "own" : "defaults", rms, f.reviewer.empty() ? "-" : f.reviewer.c_str(),
                    f.note.c_str());
    }
    return 0;
}

} // namespace tofmpi::cli
