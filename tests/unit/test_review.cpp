// The review project: decisions, parameters, summaries and the current frame round-trip through
// the file; the history is append-only; corrupt, newer or foreign files give clear errors and
// are left untouched; a changed recording is reported; a failed save leaves memory as it was.

#include "common/error.h"
#include "groundtruth/floor_axis.h"
#include "review/project.h"
#include "support/test_support.h"
#include "tofmpi/version.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <algorithm>
#include <functional>
#include <sys/stat.h>
#include <unistd.h>

using namespace tofmpi;
using tofmpi::test::errorOf;
using tofmpi::test::readBytes;
using tofmpi::test::writeBytes;

namespace {

QByteArray recordingBytes(int n = 4096, char salt = 0)
{
    QByteArray b(n, '\0');
    for (int i = 0; i < n; ++i)
        b[i] = char((i * 31 + 7) ^ salt);
    return b;
}

QByteArray stateOf(const ReviewProject& p) { return QJsonDocument(p.toJson()).toJson(); }

QJsonObject fileJson(const std::string& path)
{
    return QJsonDocument::fromJson(readBytes(path)).object();
}

ResultSummary someSummary()
{
    ResultSummary s;
    s.valid = true;
    s.validPoints = 70000;
    s.looseInliers = 21000;
    s.tightInliers = 15000;
    s.floorPixels = 20500;
    s.changedPixels = 19000;
    s.floorRmsBeforeMm = 12.25;
    s.floorRmsAfterMm = 0.5;
    s.fillRate = 0.987;
    s.normalsAngleDeg = 0.75;
    s.ms = 42.5;
    return s;
}

} // namespace

class TestReview : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    std::string rec_;

    std::string path(const QString& name) const { return tmp_.filePath(name).toStdString(); }

private Q_SLOTS:
    void init()
    {
        QVERIFY(tmp_.isValid());
        QDir(tmp_.path()).removeRecursively();
        QVERIFY(QDir().mkpath(tmp_.path()));
        rec_ = path("room.bin");
        writeBytes(rec_, recordingBytes());
    }

    void defaultPathIsBesideTheRecording()
    {
        QCOMPARE(ReviewProject::defaultPath("/data/a/room.bin"), std::string("/data/a/room.bin.tofmpi.json"));
        QCOMPARE(ReviewProject::defaultPath("/data/pngs/"), std::string("/data/pngs.tofmpi.json"));
        QCOMPARE(ReviewProject::defaultPath("room.bin"), std::string("room.bin.tofmpi.json"));
    }

    void readOnlyFoldersKeepProjectsInTheDataFolder()
    {
        QStandardPaths::setTestModeEnabled(true);
        std::string note;
        QCOMPARE(reviewProjectPathFor(rec_, &note), ReviewProject::defaultPath(rec_));
        QVERIFY(note.empty());
        // No write bit on the folder (root ignores it, the rule does not).
        const QString ro = tmp_.filePath("ro");
        QVERIFY(QDir().mkpath(ro));
        const std::string rec = (ro + "/cam.bin").toStdString();
        writeBytes(rec, recordingBytes());
        QVERIFY(::chmod(ro.toLocal8Bit().constData(), 0555) == 0);
        const std::string p = reviewProjectPathFor(rec, &note);
        const std::string p2 = reviewProjectPathFor(rec);
        ::chmod(ro.toLocal8Bit().constData(), 0755);
        QVERIFY2(p.find("/tofmpi/reviews/cam.bin-") != std::string::npos, p.c_str());
        QCOMPARE(p2, p); // stable
        QVERIFY(note.find("read-only") != std::string::npos);
        QVERIFY(p.find(ro.toStdString()) == std::string::npos);
        // An existing project beside the recording wins.
        writeBytes(ReviewProject::defaultPath(rec), "{}");
        QVERIFY(::chmod(ro.toLocal8Bit().constData(), 0555) == 0);
        const std::string p3 = reviewProjectPathFor(rec);
        ::chmod(ro.toLocal8Bit().constData(), 0755);
        QCOMPARE(p3, ReviewProject::defaultPath(rec));
    }

    void defaultsKeepTheParametersOfDecidedFrames()
    {
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        p.setDecision(0, FrameStatus::Accepted);
        GroundTruthParams own;
        own.tightAngleDeg = 12;
        p.setParams({1}, own);
        p.setDecision(1, FrameStatus::Rejected);
        const GroundTruthParams old = p.defaults();
        GroundTruthParams next;
        next.tightThresholdM = 0.005;
        p.setDefaults(next);
        QCOMPARE(p.history().back().frames, std::vector<int>({0})); // frame 1 had its own
        QVERIFY(p.frame(0).params && p.frame(0).params->tightThresholdM == old.tightThresholdM);
        QCOMPARE(p.frame(1).params->tightAngleDeg, 12.0);
        QVERIFY(!p.frame(2).params); // pending: follows the new defaults
        QCOMPARE(p.paramsFor(2).tightThresholdM, 0.005);
        QCOMPARE(ReviewProject::load(p.path()).frame(0).params->tightThresholdM, old.tightThresholdM);
    }

    void anotherWriterIsNotOverwritten()
    {
        ReviewProject a = ReviewProject::openOrCreate(rec_, 3);
        ReviewProject b = ReviewProject::openOrCreate(rec_, 3);
        QTest::qWait(20); // a later modification time
        b.setDecision(1, FrameStatus::Rejected, "from b");
        ErrorCode code{};
        const std::string err = test::errorOf([&] { a.setDecision(0, FrameStatus::Accepted); }, &code);
        QCOMPARE(code, ErrorCode::Output);
        QVERIFY2(err.find("changed on disk by another program") != std::string::npos, err.c_str());
        QCOMPARE(a.frame(0).status, FrameStatus::Pending); // rolled back
        const ReviewProject disk = ReviewProject::load(a.path());
        QCOMPARE(disk.frame(1).status, FrameStatus::Rejected); // b's decision survives
        QCOMPARE(disk.frame(0).status, FrameStatus::Pending);
        QCOMPARE(int(disk.history().size()), 1);
    }

    void theLockKeepsASecondWriterOut()
    {
        ReviewProject a = ReviewProject::openOrCreate(rec_, 3);
        a.lockForWriting();
        ReviewProject b = ReviewProject::openOrCreate(rec_, 3);
        ErrorCode code{};
        const std::string err = test::errorOf([&] { b.lockForWriting(); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(err.find("is open in") != std::string::npos && err.find(std::to_string(QCoreApplication::applicationPid())) != std::string::npos,
                 err.c_str());
        {
            const ReviewProject moved = std::move(a); // the lock goes with the object
            QVERIFY(!test::errorOf([&] { b.lockForWriting(); }).empty());
        }
        QVERIFY(test::errorOf([&] { b.lockForWriting(); }).empty()); // released with its owner
    }

    void createWritesAPendingProject()
    {
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        QCOMPARE(p.path(), ReviewProject::defaultPath(rec_));
        QVERIFY(QFileInfo::exists(QString::fromStdString(p.path())));
        QCOMPARE(p.frameCount(), 3);
        QCOMPARE(p.counts().pending, 3);
        QCOMPARE(p.counts().total(), 3);
        QVERIFY(p.history().empty());
        QVERIFY(p.recordingCheck().found);
        QVERIFY(p.recordingCheck().matches);
        QVERIFY(p.recordingCheck().message.empty());
        QVERIFY(!p.dirty());
        QCOMPARE(p.recordingPath(), rec_);

        const QJsonObject o = fileJson(p.path());
        QCOMPARE(o["format"].toString(), QString("tofmpi-review"));
        QCOMPARE(o["version"].toInt(), 1);
        QCOMPARE(o["toolVersion"].toString(), QString(TOFMPI_VERSION));
        const QJsonObject r = o["recording"].toObject();
        QCOMPARE(r["path"].toString(), QString("room.bin"));
        QCOMPARE(r["size"].toInteger(), 4096);
        QCOMPARE(r["hashMethod"].toString(), QString("sha256"));
        QCOMPARE(r["hash"].toString(),
                 QString(QCryptographicHash::hash(recordingBytes(), QCryptographicHash::Sha256).toHex()));
        QCOMPARE(r["frames"].toInt(), 3);
        QCOMPARE(o["frames"].toArray().size(), 3);
        QCOMPARE(o["frames"].toArray()[0].toObject()["status"].toString(), QString("pending"));
        QVERIFY(!o["frames"].toArray()[0].toObject().contains("params"));
        QCOMPARE(o["frames"].toArray()[0].toObject()["seed"].toString(), QString("1"));

        ErrorCode code{};
        QVERIFY(!errorOf([&] { ReviewProject::openOrCreate(rec_, 0, {}, path("x.json")); }, &code).empty());
        QCOMPARE(code, ErrorCode::Usage);
        QVERIFY(!QFileInfo::exists(tmp_.filePath("x.json")));
        const std::string missing = errorOf([&] { ReviewProject::openOrCreate(path("none.bin"), 2); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(missing.find("none.bin") != std::string::npos, missing.c_str());
    }

    void everythingRoundTrips()
    {
        GroundTruthParams defaults;
        defaults.seed = 77;
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3, defaults);
        GroundTruthParams own;
        own.looseThresholdM = 0.05;
        own.seed = 12345678901234567ull;
        const ResultSummary s = someSummary();
        p.setDecision(0, FrameStatus::Accepted, "clean floor", &s);
        p.setParams({1}, own);
        p.setDecision(1, FrameStatus::Flagged, "check the corner");
        p.setSummary(2, failedSummary("no plane within 20 deg"));
        p.setCurrentFrame(2);
        QVERIFY(p.dirty());
        p.save();
        QVERIFY(!p.dirty());

        const ReviewProject q = ReviewProject::load(p.path());
        QCOMPARE(stateOf(q), stateOf(p));
        QCOMPARE(q.frame(0).status, FrameStatus::Accepted);
        QCOMPARE(q.frame(0).note, std::string("clean floor"));
        QCOMPARE(q.frame(0).summary.tightInliers, std::size_t(15000));
        QCOMPARE(q.frame(0).summary.fillRate, 0.987);
        QVERIFY(q.frame(0).summary.valid);
        QVERIFY(!q.frame(0).params);
        QCOMPARE(q.frame(1).status, FrameStatus::Flagged);
        QVERIFY(q.frame(1).params);
        QCOMPARE(q.frame(1).params->looseThresholdM, 0.05);
        QCOMPARE(q.paramsFor(1).seed, own.seed);
        QCOMPARE(q.paramsFor(0).seed, std::uint64_t(77));
        QCOMPARE(q.frame(2).status, FrameStatus::Pending);
        QVERIFY(!q.frame(2).summary.valid);
        QCOMPARE(q.frame(2).summary.error, std::string("no plane within 20 deg"));
        QCOMPARE(q.currentFrame(), 2);
        QCOMPARE(q.defaults().seed, std::uint64_t(77));
        QCOMPARE(q.frame(0).reviewer, currentReviewer());
        QCOMPARE(q.frame(0).toolVersion, std::string(TOFMPI_VERSION));
        QVERIFY(QDateTime::fromString(QString::fromStdString(q.frame(0).timestamp), Qt::ISODateWithMs).isValid());
        QVERIFY(q.frame(2).timestamp.empty());

        const QJsonArray frames = fileJson(p.path())["frames"].toArray();
        QCOMPARE(frames[0].toObject()["seed"].toString(), QString("77"));
        QCOMPARE(frames[1].toObject()["seed"].toString(), QString("12345678901234567"));
        QVERIFY(frames[1].toObject().contains("params"));
        QVERIFY(!frames[0].toObject().contains("params"));

        // The recording path is relative: the pair moves together.
        QVERIFY(QDir().mkpath(tmp_.filePath("moved")));
        QVERIFY(QFile::rename(tmp_.filePath("room.bin"), tmp_.filePath("moved/room.bin")));
        QVERIFY(QFile::rename(QString::fromStdString(p.path()), tmp_.filePath("moved/room.bin.tofmpi.json")));
        ReviewProject m = ReviewProject::openOrCreate(path("moved/room.bin"), 3);
        QCOMPARE(m.recordingPath(), path("moved/room.bin"));
        QVERIFY2(m.recordingCheck().matches, m.recordingCheck().message.c_str());
        QCOMPARE(m.frame(1).status, FrameStatus::Flagged);
    }

    /// The recording's floor axis is cached in the project (and recorded in its history).
    void recordingAxisIsCached()
    {
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        QVERIFY(!p.recordingAxis());
        RecordingAxis a;
        a.axis = axisFromPitchRoll(31.5, -7.25);
        pitchRollOfAxis(a.axis, a.pitchDeg, a.rollDeg);
        a.framesSampled = 3;
        a.framesWithFloor = {0, 2};
        a.spreadDeg = 0.4;
        a.disagreeing = {2};
        p.setRecordingAxis(a);
        const ReviewProject q = ReviewProject::load(p.path());
        QVERIFY(q.recordingAxis());
        QVERIFY(q.recordingAxis()->axis.isApprox(a.axis, 1e-12));
        QCOMPARE(q.recordingAxis()->pitchDeg, a.pitchDeg);
        QCOMPARE(q.recordingAxis()->framesWithFloor, a.framesWithFloor);
        QCOMPARE(q.recordingAxis()->disagreeing, a.disagreeing);
        QCOMPARE(q.recordingAxis()->framesSampled, 3);
        QCOMPARE(q.history().back().action, std::string("recording-axis"));
        QVERIFY2(q.history().back().note.find("pitch 31.50 deg, roll -7.25 deg from 2 of 3") != std::string::npos,
                 q.history().back().note.c_str());
        RecordingAxis bad = a;
        bad.axis = Eigen::Vector3d(0, 2, 0);
        ErrorCode code{};
        errorOf([&] { p.setRecordingAxis(bad); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        QVERIFY(ReviewProject::load(p.path()).recordingAxis()->axis.isApprox(a.axis, 1e-12));
    }

    void historyIsAppendOnly()
    {
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        GroundTruthParams own;
        own.tightAngleDeg = 10;
        std::vector<QJsonValue> seen;
        auto step = [&](const std::function<void()>& f) {
            f();
            const QJsonArray h = fileJson(p.path())["history"].toArray();
            QCOMPARE(h.size(), int(seen.size()) + 1);
            for (std::size_t i = 0; i < seen.size(); ++i)
                QCOMPARE(h[int(i)], seen[i]);
            seen.push_back(h.last());
        };
        step([&] { p.setDecision(0, FrameStatus::Accepted); });
        step([&] { p.setDecision(0, FrameStatus::Rejected, "too noisy"); });
        step([&] { p.setDecision(0, FrameStatus::Pending); });
        step([&] { p.setDecision(0, FrameStatus::Rejected, {}, nullptr, "undo:reset"); });
        step([&] { p.setDecision(2, FrameStatus::Flagged); });
        step([&] { p.setParams({2, 1, 2}, own); });
        step([&] { p.setParams({1}, std::nullopt); });
        step([&] { p.setDefaults(own); });

        const auto& h = p.history();
        QCOMPARE(h.size(), std::size_t(8));
        for (std::size_t i = 0; i < h.size(); ++i) {
            QCOMPARE(h[i].seq, std::int64_t(i + 1));
            QCOMPARE(h[i].reviewer, currentReviewer());
            QVERIFY(!h[i].time.empty());
        }
        QCOMPARE(h[0].action, std::string("accept"));
        QCOMPARE(*h[0].from, FrameStatus::Pending);
        QCOMPARE(*h[0].to, FrameStatus::Accepted);
        QCOMPARE(h[1].action, std::string("reject"));
        QCOMPARE(*h[1].from, FrameStatus::Accepted);
        QCOMPARE(h[1].note, std::string("too noisy"));
        QCOMPARE(h[2].action, std::string("reset"));
        QCOMPARE(*h[2].to, FrameStatus::Pending);
        QCOMPARE(h[3].action, std::string("undo:reset"));
        QCOMPARE(*h[3].from, FrameStatus::Pending);
        QCOMPARE(*h[3].to, FrameStatus::Rejected);
        QCOMPARE(h[4].action, std::string("flag"));
        QCOMPARE(h[4].frames, std::vector<int>({2}));
        QCOMPARE(h[5].action, std::string("params"));
        QCOMPARE(h[5].frames, std::vector<int>({1, 2}));
        QVERIFY(h[5].params && h[5].params->tightAngleDeg == 10);
        QVERIFY(!h[5].from && !h[5].to);
        QCOMPARE(h[6].action, std::string("params-cleared"));
        QVERIFY(!h[6].params);
        QCOMPARE(h[7].action, std::string("defaults"));
        // Decided frames that used the defaults keep the old ones (listed in the event).
        for (const FrameReview& f : p.frames()) {
            const bool pinned = std::find(h[7].frames.begin(), h[7].frames.end(), f.index) != h[7].frames.end();
            if (pinned) {
                QVERIFY(f.status != FrameStatus::Pending);
                QVERIFY(f.params && f.params->tightAngleDeg != 10.0);
            } else if (f.status != FrameStatus::Pending) {
                QVERIFY(f.params.has_value()); // had its own already
            }
        }
        QCOMPARE(p.defaults().tightAngleDeg, 10.0);

        const ReviewProject q = ReviewProject::load(p.path());
        QCOMPARE(stateOf(q), stateOf(p));
        QCOMPARE(*q.history()[3].from, FrameStatus::Pending);
        QCOMPARE(q.frame(0).status, FrameStatus::Rejected);
        QVERIFY(q.frame(0).note.empty());
        QVERIFY(!q.frame(1).params);
        QVERIFY(q.frame(2).params);
        // Reopening and continuing keeps counting.
        ReviewProject r = ReviewProject::openOrCreate(rec_, 3);
        r.setDecision(1, FrameStatus::Accepted);
        QCOMPARE(r.history().back().seq, std::int64_t(9));
    }

    void countsAndNextPending()
    {
        ReviewProject p = ReviewProject::openOrCreate(rec_, 5);
        QCOMPARE(p.nextPending(-1), 0);
        QCOMPARE(p.nextPending(4), 0);
        QCOMPARE(p.nextPending(2), 3);
        p.setDecision(0, FrameStatus::Accepted);
        p.setDecision(3, FrameStatus::Rejected);
        p.setDecision(4, FrameStatus::Flagged);
        QCOMPARE(p.nextPending(-1), 1);
        QCOMPARE(p.nextPending(2), 1); // wraps past 3 and 4
        QCOMPARE(p.nextPending(1), 2);
        p.setDecision(1, FrameStatus::Accepted);
        QCOMPARE(p.nextPending(2), 2); // the only pending frame comes last
        p.setDecision(2, FrameStatus::Accepted);
        QCOMPARE(p.nextPending(-1), -1);
        const StatusCounts c = p.counts();
        QCOMPARE(c.pending, 0);
        QCOMPARE(c.accepted, 3);
        QCOMPARE(c.rejected, 1);
        QCOMPARE(c.flagged, 1);
        QCOMPARE(c.total(), 5);
        QCOMPARE(frameStatusName(FrameStatus::Flagged), std::string("flagged"));
        QCOMPARE(parseFrameStatus(" Accepted", "x"), FrameStatus::Accepted);
    }

    void corruptFilesAreReportedAndKept_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("expected");
        QTest::newRow("truncated") << "truncated" << "not valid JSON";
        QTest::newRow("empty") << "empty" << "not valid JSON";
        QTest::newRow("array") << "array" << "not a tofmpi review project";
        QTest::newRow("format") << "format" << "not a tofmpi review project";
        QTest::newRow("version") << "version"
                                 << "written by a newer tofmpi (version 99); this tofmpi reads version 1";
        QTest::newRow("status") << "status" << "frame 1: field 'status': unknown status 'maybe'";
        QTest::newRow("duplicate") << "duplicate" << "frames[2]: field 'index' repeats frame 1";
        QTest::newRow("out of range") << "range" << "field 'index' is 7, outside the project's 3 frames";
        QTest::newRow("missing status") << "nostatus" << "frame 2: field 'status' is missing";
        QTest::newRow("note type") << "note" << "frame 0: field 'note' is not a string";
        QTest::newRow("missing recording") << "norecording" << "field 'recording' is missing";
        QTest::newRow("hash type") << "hash" << "recording: field 'hash' is not a string";
        QTest::newRow("history frame") << "history" << "history[0]: field 'frames' holds 9";
        QTest::newRow("history seq") << "seq" << "history[1]: field 'seq' is 1, not after";
        QTest::newRow("params") << "params" << "frame 0: field 'params'";
        QTest::newRow("current") << "current" << "field 'currentFrame' is 3";
        QTest::newRow("axis vector") << "axis" << "recordingAxis: field 'vector' is not a unit vector";
        QTest::newRow("axis frames") << "axisframes" << "recordingAxis: field 'framesWithFloor' holds 5";
    }

    void corruptFilesAreReportedAndKept()
    {
        QFETCH(QString, kind);
        QFETCH(QString, expected);
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        p.setDecision(0, FrameStatus::Accepted);
        p.setDecision(1, FrameStatus::Rejected);
        const std::string file = p.path();
        QByteArray bytes = readBytes(file);
        QJsonObject o = fileJson(file);
        QJsonArray frames = o["frames"].toArray();
        QJsonArray history = o["history"].toArray();
        auto setFrame = [&](int i, const char* key, const QJsonValue& v) {
            QJsonObject f = frames[i].toObject();
            f[key] = v;
            frames[i] = f;
            o["frames"] = frames;
        };
        if (kind == "truncated")
            bytes = bytes.left(bytes.size() / 2);
        else if (kind == "empty")
            bytes.clear();
        else if (kind == "array")
            bytes = "[1, 2]";
        else {
            if (kind == "format")
                o["format"] = "tofmpi-something";
            else if (kind == "version")
                o["version"] = 99;
            else if (kind == "status")
                setFrame(1, "status", "maybe");
            else if (kind == "duplicate")
                setFrame(2, "index", 1);
            else if (kind == "range")
                setFrame(1, "index", 7);
            else if (kind == "nostatus") {
                QJsonObject f = frames[2].toObject();
                f.remove("status");
                frames[2] = f;
                o["frames"] = frames;
            } else if (kind == "note")
                setFrame(0, "note", 5);
            else if (kind == "norecording")
                o.remove("recording");
            else if (kind == "hash") {
                QJsonObject r = o["recording"].toObject();
                r["hash"] = 17;
                o["recording"] = r;
            } else if (kind == "history") {
                QJsonObject h = history[0].toObject();
                h["frames"] = QJsonArray{9};
                history[0] = h;
                o["history"] = history;
            } else if (kind == "seq") {
                QJsonObject h = history[1].toObject();
                h["seq"] = 1;
                history[1] = h;
                o["history"] = history;
            } else if (kind == "params") {
                QJsonObject params = paramsToJson(GroundTruthParams{});
                params["loose_threshold_m"] = -2;
                setFrame(0, "params", params);
            } else if (kind == "current")
                o["currentFrame"] = 3;
            else if (kind == "axis" || kind == "axisframes")
                o["recordingAxis"] = QJsonObject{
                    {"vector", kind == "axis" ? QJsonArray{0, -2, 0} : QJsonArray{0, -1, 0}},
                    {"pitchDeg", 0},
                    {"rollDeg", 0},
                    {"framesWithFloor", QJsonArray{0, 5}}};
            bytes = QJsonDocument(o).toJson();
        }
        writeBytes(file, bytes);

        ErrorCode code{};
        const std::string loadError = errorOf([&] { ReviewProject::load(file); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(loadError.rfind(file + ": ", 0) == 0, loadError.c_str());
        QVERIFY2(loadError.find(expected.toStdString()) != std::string::npos, loadError.c_str());
        code = {};
        const std::string openError = errorOf([&] { ReviewProject::openOrCreate(rec_, 3); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QCOMPARE(openError, loadError);
        QCOMPARE(readBytes(file), bytes);
        qInfo("%s", loadError.c_str());
    }

    void changedRecordingIsReported()
    {
        const std::string file = ReviewProject::openOrCreate(rec_, 3).path();
        const QByteArray before = readBytes(file);

        writeBytes(rec_, recordingBytes() + "x");
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        QVERIFY(p.recordingCheck().found);
        QVERIFY(!p.recordingCheck().matches);
        const std::string grown = p.recordingCheck().message;
        QVERIFY2(grown.find(rec_) != std::string::npos && grown.find(file) != std::string::npos, grown.c_str());
        QVERIFY2(grown.find("4096 bytes, now it is 4097") != std::string::npos, grown.c_str());
        QCOMPARE(readBytes(file), before);

        writeBytes(rec_, recordingBytes(4096, 1));
        const std::string same = ReviewProject::openOrCreate(rec_, 3).recordingCheck().message;
        QVERIFY2(same.find("same size but different content") != std::string::npos, same.c_str());

        writeBytes(rec_, recordingBytes());
        QVERIFY(ReviewProject::openOrCreate(rec_, 3).recordingCheck().matches);

        ReviewProject more = ReviewProject::openOrCreate(rec_, 5);
        QVERIFY(!more.recordingCheck().matches);
        QCOMPARE(more.frameCount(), 3); // never adds or drops reviews by itself
        QVERIFY2(more.recordingCheck().message.find("frames 3-4 have no review") != std::string::npos,
                 more.recordingCheck().message.c_str());
        const std::string fewer = ReviewProject::openOrCreate(rec_, 2).recordingCheck().message;
        QVERIFY2(fewer.find("the reviews of frames 2-2 are kept") != std::string::npos, fewer.c_str());
        ReviewProject unknown = ReviewProject::load(file);
        QVERIFY(unknown.verifyRecording(-1).matches);

        QVERIFY(QFile::remove(QString::fromStdString(rec_)));
        ReviewProject gone = ReviewProject::load(file);
        gone.verifyRecording(3);
        QVERIFY(!gone.recordingCheck().found);
        QVERIFY(!gone.recordingCheck().matches);
        QVERIFY2(gone.recordingCheck().message.find(rec_ + " of the review project " + file + " is missing") !=
                     std::string::npos,
                 gone.recordingCheck().message.c_str());
        QCOMPARE(readBytes(file), before);
    }

    void foreignRecordingIsRefused()
    {
        const std::string file = ReviewProject::openOrCreate(rec_, 3).path();
        const QByteArray before = readBytes(file);
        const std::string other = path("other.bin");
        writeBytes(other, recordingBytes());
        ErrorCode code{};
        const std::string e = errorOf([&] { ReviewProject::openOrCreate(other, 3, {}, file); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find(file) != std::string::npos && e.find("room.bin") != std::string::npos &&
                     e.find(other) != std::string::npos,
                 e.c_str());
        QCOMPARE(readBytes(file), before);
    }

    void failedSaveRollsBack()
    {
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        p.setDecision(0, FrameStatus::Accepted, "fine");
        p.setCurrentFrame(1);
        const QByteArray state = stateOf(p);
        const std::string file = p.path();
        const QByteArray onDisk = readBytes(file);

        auto expectRollback = [&](const char* what) {
            GroundTruthParams own;
            own.seed = 5;
            const std::vector<std::function<void()>> mutations = {
                [&] { p.setDecision(1, FrameStatus::Rejected, "bad"); },
                [&] { p.setDecision(0, FrameStatus::Flagged, {}, nullptr, "undo:accept"); },
                [&] { p.setParams({0, 2}, own); },
                [&] { p.setDefaults(own); },
            };
            for (const auto& m : mutations) {
                ErrorCode code{};
                const std::string e = errorOf(m, &code);
                QVERIFY2(code == ErrorCode::Output, (what + (": " + e)).c_str());
                QVERIFY2(e.find(file) != std::string::npos, e.c_str());
                QCOMPARE(stateOf(p), state);
                QCOMPARE(p.history().size(), std::size_t(1));
                QVERIFY(p.dirty()); // the current frame is still unsaved
            }
            ErrorCode code{};
            errorOf([&] { p.save(); }, &code);
            QCOMPARE(code, ErrorCode::Output);
            QCOMPARE(stateOf(p), state);
            QVERIFY(p.dirty());
        };

        // A folder where the project file was: fails for every user, root included.
        QVERIFY(QFile::rename(QString::fromStdString(file), tmp_.filePath("saved.json")));
        QVERIFY(QDir().mkpath(QString::fromStdString(file)));
        expectRollback("folder in the way");
        QVERIFY(QDir().rmdir(QString::fromStdString(file)));
        QVERIFY(QFile::rename(tmp_.filePath("saved.json"), QString::fromStdString(file)));

        if (::geteuid() != 0) {
            const QByteArray folder = QFile::encodeName(tmp_.path());
            QCOMPARE(::chmod(folder.constData(), 0555), 0);
            expectRollback("read-only folder");
            QCOMPARE(::chmod(folder.constData(), 0755), 0);
            QCOMPARE(readBytes(file), onDisk);
        } else {
            qInfo("running as root: the read-only folder case is skipped (root ignores permissions)");
        }

        p.setDecision(1, FrameStatus::Rejected, "bad");
        QCOMPARE(ReviewProject::load(file).frame(1).status, FrameStatus::Rejected);
        QCOMPARE(ReviewProject::load(file).currentFrame(), 1);
        QCOMPARE(p.history().back().seq, std::int64_t(2));
    }

    void badArgumentsWriteNothing()
    {
        ReviewProject p = ReviewProject::openOrCreate(rec_, 3);
        const std::string file = p.path();
        const QByteArray onDisk = readBytes(file);
        const QByteArray state = stateOf(p);
        GroundTruthParams bad;
        bad.looseThresholdM = -0.5;
        ErrorCode code{};
        std::string e = errorOf([&] { p.setParams({0}, bad); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        QVERIFY2(!e.empty(), e.c_str());
        code = {};
        errorOf([&] { p.setDefaults(bad); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        code = {};
        e = errorOf([&] { p.setDecision(7, FrameStatus::Accepted); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        QCOMPARE(e, std::string("frame 7 is outside the project's 3 frames"));
        code = {};
        errorOf([&] { p.setParams({1, -1}, std::nullopt); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        code = {};
        errorOf([&] { p.setParams({}, std::nullopt); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        code = {};
        errorOf([&] { p.setCurrentFrame(3); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        code = {};
        errorOf([&] { p.setSummary(-1, someSummary()); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        code = {};
        errorOf([&] { p.frame(3); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        QCOMPARE(stateOf(p), state);
        QVERIFY(!p.dirty());
        QCOMPARE(readBytes(file), onDisk);

        code = {};
        errorOf([&] { ReviewProject::openOrCreate(rec_, 3, bad, path("new.json")); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        QVERIFY(!QFileInfo::exists(tmp_.filePath("new.json")));
    }

    void recordingHashes()
    {
        const FileHash small = hashRecordingFile(rec_);
        QCOMPARE(small.size, std::uint64_t(4096));
        QCOMPARE(small.method, std::string("sha256"));
        QCOMPARE(QByteArray::fromStdString(small.hex),
                 QCryptographicHash::hash(recordingBytes(), QCryptographicHash::Sha256).toHex());

        // 65 MiB (sparse): sampled; a change inside a sampled block changes the hash.
        const std::string big = path("big.bin");
        {
            QFile f(QString::fromStdString(big));
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.resize(65 << 20));
        }
        const FileHash h1 = hashRecordingFile(big);
        QCOMPARE(h1.method, std::string("sha256-sampled"));
        QCOMPARE(h1.size, std::uint64_t(65) << 20);
        {
            QFile f(QString::fromStdString(big));
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.seek((std::int64_t(65) << 20) - 10));
            QCOMPARE(f.write("z", 1), qint64(1));
        }
        QVERIFY(hashRecordingFile(big).hex != h1.hex);
        QFile::remove(QString::fromStdString(big));

        // A folder of images.
        QVERIFY(QDir().mkpath(tmp_.filePath("pngs")));
        writeBytes(path("pngs/0.png"), "abc");
        writeBytes(path("pngs/1.png"), "defg");
        const FileHash d1 = hashRecordingFile(path("pngs"));
        QCOMPARE(d1.method, std::string("sha256-folder"));
        QCOMPARE(d1.size, std::uint64_t(7));
        writeBytes(path("pngs/1.png"), "defh");
        QVERIFY(hashRecordingFile(path("pngs")).hex != d1.hex);
        ReviewProject p = ReviewProject::openOrCreate(path("pngs/"), 2);
        QCOMPARE(p.path(), path("pngs.tofmpi.json"));
        QCOMPARE(fileJson(p.path())["recording"].toObject()["path"].toString(), QString("pngs"));
        QVERIFY(ReviewProject::openOrCreate(path("pngs"), 2).recordingCheck().matches);

        ErrorCode code{};
        const std::string e = errorOf([&] { hashRecordingFile(path("absent.bin")); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("absent.bin") != std::string::npos, e.c_str());
    }

    void reviewerAndTime()
    {
        QVERIFY(!currentReviewer().empty());
        const QDateTime t = QDateTime::fromString(QString::fromStdString(isoTimestampNow()), Qt::ISODateWithMs);
        QVERIFY(t.isValid());
        QCOMPARE(t.timeSpec(), Qt::UTC);
        QVERIFY(std::abs(t.msecsTo(QDateTime::currentDateTimeUtc())) < 60000);
    }
};

QTEST_GUILESS_MAIN(TestReview)
#include "test_review.moc"
