// The quality scan of a recording (review/quality_scan.h): each frame's summary is the one the
// engine gives for it alone, with any number of threads; stale summaries (other parameters)
// are found and only they are scanned again; a frame without a floor gets a failed summary
// naming it; cancelling stops the scan. Also ReviewProject::setStatuses (Apply to pending)
// and the summary's new fields through JSON.

#include "batch/accept_rule.h"
#include "common/error.h"
#include "groundtruth/groundtruth.h"
#include "io/recording.h"
#include "review/project.h"
#include "review/quality_scan.h"
#include "support/test_support.h"
#include "synth/synth.h"

#include <QJsonObject>
#include <QTemporaryDir>

#include <atomic>
#include <map>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace {
QJsonObject withoutTime(const ResultSummary& s)
{
    QJsonObject o = summaryToJson(s);
    o.remove("ms");
    return o;
}
} // namespace

class TestQualityScan : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    std::string rec_;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        SynthParams sp;
        sp.frames = 6;
        sp.width = 320;
        sp.height = 240;
        sp.seed = 7321;
        rec_ = tmp_.filePath("room.bin").toStdString();
        synthesizeRecording(rec_, sp);
    }

    void summariesAreTheEnginesForEachFrame()
    {
        const auto rec = openRecording(rec_);
        ReviewProject project = ReviewProject::openOrCreate(rec_, rec->frameCount());
        QualityScanParams p;
        p.items = qualityScanItems(project);
        QCOMPARE(int(p.items.size()), rec->frameCount()); // nothing computed yet
        // A frame with parameters that cannot find a floor: a failed summary naming the frame.
        p.items[4].params.minInliers = 10000000;
        std::map<int, QJsonObject> one, two;
        p.jobs = 1;
        QualityScanReport r = scanQuality(*rec, p, [&](int f, const ResultSummary& s) { one[f] = withoutTime(s); });
        QCOMPARE(r.computed, 5);
        QCOMPARE(r.failed, 1);
        QVERIFY(!r.cancelled);
        p.jobs = 2;
        p.background = true;
        std::map<int, ResultSummary> kept;
        r = scanQuality(*rec, p, [&](int f, const ResultSummary& s) {
            two[f] = withoutTime(s);
            kept[f] = s;
        });
        QCOMPARE(r.computed + r.failed, 6);
        QCOMPARE(one, two); // the same with two background threads
        for (int f : {0, 3}) {
            const ResultSummary alone = summarizeResult(computeGroundTruth(rec->readFrame(f), p.items[std::size_t(f)].params));
            QCOMPARE(two[f], withoutTime(alone));
            QVERIFY(kept[f].valid && kept[f].floorRmsAfterMm < kept[f].floorRmsBeforeMm);
            QCOMPARE(kept[f].paramsHash, paramsFingerprint(p.items[std::size_t(f)].params));
            QVERIFY(kept[f].mpiBiasMm < 0); // robust mode: no multipath estimate
        }
        QVERIFY(!kept[4].valid);
        QVERIFY2(kept[4].error.find(rec_ + ": frame 4") != std::string::npos, kept[4].error.c_str());
        QCOMPARE(kept[4].paramsHash, paramsFingerprint(p.items[4].params));

        // Kept in the project: current, except frame 4 (made with other parameters than its own).
        for (const auto& [f, s] : kept)
            project.setSummary(f, s);
        for (int f = 0; f < 6; ++f)
            QCOMPARE(summaryIsCurrent(project, f), f != 4);
        std::vector<QualityScanItem> stale = qualityScanItems(project);
        QCOMPARE(int(stale.size()), 1);
        QCOMPARE(stale[0].frame, 4);
        QCOMPARE(int(qualityScanItems(project, true).size()), 6);

        // New defaults: the pending frames using them are stale; a decided frame keeps the old
        // defaults as its own (setDefaults) and one with its own parameters is untouched.
        project.setDecision(0, FrameStatus::Accepted);
        GroundTruthParams own = project.defaults();
        own.seed = 5;
        project.setParams({1}, own);
        project.setSummary(1, kept[1]); // made with the old defaults: stale for its own now
        GroundTruthParams other = project.defaults();
        other.tightThresholdM = 0.009;
        project.setDefaults(other);
        std::vector<int> frames;
        for (const QualityScanItem& item : qualityScanItems(project))
            frames.push_back(item.frame);
        QCOMPARE(frames, (std::vector<int>{1, 2, 3, 4, 5}));
        QVERIFY(summaryIsCurrent(project, 0));
        for (int f = 0; f < 6; ++f)
            QCOMPARE(project.paramsFingerprintFor(f), paramsFingerprint(project.paramsFor(f)));
        // A rule never decides on a stale summary, though its numbers would match.
        const AcceptRule anything = parseAcceptRule("warnings <= 99");
        QVERIFY(anything.accepts(project.frame(2).summary));
        std::string why;
        QVERIFY(!anything.acceptsFrame(project, 2, &why));
        QVERIFY2(why.find("other parameters") != std::string::npos, why.c_str());
        QVERIFY(anything.acceptsFrame(project, 0));
        // Through the project file: the fingerprints survive.
        project.save();
        const ReviewProject again = ReviewProject::load(project.path());
        QVERIFY(summaryIsCurrent(again, 0));
        QVERIFY(!summaryIsCurrent(again, 2));
    }

    void cancelStopsAndBadParametersAreRefused()
    {
        const auto rec = openRecording(rec_);
        QualityScanParams p;
        for (int k = 0; k < 6; ++k)
            p.items.push_back({k, GroundTruthParams{}});
        p.jobs = 2;
        std::atomic<int> calls{0};
        std::atomic<bool> stop{false};
        const QualityScanReport r = scanQuality(
            *rec, p,
            [&](int, const ResultSummary&) {
                ++calls;
                stop = true;
            },
            [&] { return stop.load(); });
        QVERIFY(r.cancelled);
        QVERIFY2(calls < 6, qPrintable(QString::number(calls)));

        ErrorCode code{};
        p.jobs = 0;
        QVERIFY(errorOf([&] { scanQuality(*rec, p, {}); }, &code).find("jobs") != std::string::npos);
        QCOMPARE(code, ErrorCode::Usage);
        p.jobs = 1;
        p.items.push_back({6, GroundTruthParams{}});
        QVERIFY(errorOf([&] { scanQuality(*rec, p, {}); }, &code).find("frame 6") != std::string::npos);
        QCOMPARE(code, ErrorCode::Usage);
    }

    void physicalModeKeepsItsMultipath()
    {
        SynthParams sp;
        sp.frames = 1;
        sp.width = 320;
        sp.height = 240;
        sp.seed = 7322;
        sp.mpiModel = MpiModel::Physical;
        const std::string path = tmp_.filePath("physical.bin").toStdString();
        synthesizeRecording(path, sp);
        const auto rec = openRecording(path);
        GroundTruthParams gp;
        gp.mode = GtMode::Physical;
        ResultSummary s;
        scanQuality(*rec, QualityScanParams{{{0, gp}}, 1, false}, [&](int, const ResultSummary& r) { s = r; });
        QVERIFY2(s.valid, s.error.c_str());
        qInfo("physical frame: estimated multipath on the floor %.1f mm", s.mpiBiasMm);
        QVERIFY(s.mpiBiasMm > 1 && s.mpiBiasMm < 500);
        const ResultSummary back = summaryFromJson(summaryToJson(s), "test");
        QCOMPARE(back.mpiBiasMm, s.mpiBiasMm);
        QCOMPARE(back.paramsHash, s.paramsHash);
        QJsonObject bad = summaryToJson(s);
        bad["mpi_bias_mm"] = -3;
        QVERIFY(errorOf([&] { summaryFromJson(bad, "FILE: frame 0 summary"); }).find("mpi_bias_mm") != std::string::npos);
    }

    void setStatusesIsOneDecision()
    {
        const std::string path = tmp_.filePath("statuses.tofmpi.json").toStdString();
        ReviewProject p = ReviewProject::openOrCreate(rec_, 6, {}, path);
        p.setDecision(2, FrameStatus::Flagged, "look at the wall");
        const std::size_t events = p.history().size();
        p.setStatuses({5, 1, 3, 1}, FrameStatus::Accepted, "rule:accept", "rule: floor_rms_after_mm < 2");
        QCOMPARE(p.history().size(), events + 1);
        const HistoryEvent& e = p.history().back();
        QCOMPARE(e.action, std::string("rule:accept"));
        QCOMPARE(e.frames, (std::vector<int>{1, 3, 5}));
        QVERIFY(e.from && *e.from == FrameStatus::Pending);
        QCOMPARE(e.note, std::string("rule: floor_rms_after_mm < 2"));
        for (int f : {1, 3, 5})
            QVERIFY(p.frame(f).status == FrameStatus::Accepted);
        // Mixed statuses before: no single `from`; notes are kept.
        p.setStatuses({1, 2}, FrameStatus::Rejected, "rule:reject");
        QVERIFY(!p.history().back().from);
        QCOMPARE(p.frame(2).note, std::string("look at the wall"));
        // Refused without a change.
        ErrorCode code{};
        QVERIFY(!errorOf([&] { p.setStatuses({}, FrameStatus::Accepted, "x"); }, &code).empty());
        QCOMPARE(code, ErrorCode::Usage);
        QVERIFY(!errorOf([&] { p.setStatuses({0, 9}, FrameStatus::Accepted, "x"); }, &code).empty());
        QVERIFY(p.frame(0).status == FrameStatus::Pending);
        const ReviewProject again = ReviewProject::load(path);
        QVERIFY(again.frame(3).status == FrameStatus::Accepted && again.frame(1).status == FrameStatus::Rejected);
    }
};

QTEST_GUILESS_MAIN(TestQualityScan)
#include "test_quality_scan.moc"
