// A review project survives its writer being killed (SIGKILL) at random moments: the file always
// parses, holds every acknowledged event (and at most the one being written), and its frames
// are exactly the state that its history replays to.

#include "review/project.h"
#include "support/test_support.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>

using namespace tofmpi;

namespace {

struct Ack {
    long long seq = 0;
    bool params = false;
    int frame = 0;
    std::string what; // status name, or "set" / "cleared"
};

struct Run {
    long long opened = -1, lastBegin = 0, lastAck = 0;
    std::vector<Ack> acks;
    bool done = false;
};

Run parse(const QByteArray& out)
{
    Run r;
    for (const QByteArray& line : out.split('\n')) {
        const QList<QByteArray> w = line.trimmed().split(' ');
        if (w.size() >= 2 && w[0] == "open")
            r.opened = w[1].toLongLong();
        else if (w.size() >= 2 && w[0] == "begin")
            r.lastBegin = w[1].toLongLong();
        else if (w.size() >= 2 && w[0] == "done")
            r.done = true;
        else if (w.size() == 5 && w[0] == "ack") {
            Ack a;
            a.seq = w[1].toLongLong();
            a.params = w[2] == "params";
            a.frame = w[3].toInt();
            a.what = w[4].toStdString();
            r.acks.push_back(a);
            r.lastAck = a.seq;
        }
    }
    return r;
}

QByteArray paramsText(const std::optional<GroundTruthParams>& p)
{
    return p ? QJsonDocument(paramsToJson(*p)).toJson(QJsonDocument::Compact) : QByteArray("defaults");
}

} // namespace

class TestReviewKill : public QObject {
    Q_OBJECT

    static constexpr int kFrames = 12;
    static constexpr int kRounds = 50;

    /// Checks the project after a round; returns the last seq in its history.
    long long verify(const std::string& file, const Run& run, long long previous, bool killed)
    {
        // Killed before it created the project (a slow start, e.g. under a sanitizer): nothing
        // may be there, and nothing may have been acknowledged.
        if (killed && previous == 0 && run.opened < 0 && run.acks.empty() &&
            !QFileInfo::exists(QString::fromStdString(file)))
            return 0;
        std::optional<ReviewProject> p;
        const std::string error = test::errorOf([&] { p = ReviewProject::load(file); });
        if (!error.empty())
            qFatal("the project does not load after the writer was killed: %s", error.c_str());
        const auto& h = p->history();
        for (std::size_t i = 0; i < h.size(); ++i)
            if (h[i].seq != (long long)i + 1)
                qFatal("history[%zu] has seq %lld", i, (long long)h[i].seq);
        const long long last = h.empty() ? 0 : h.back().seq;
        if (run.opened >= 0 && run.opened != previous)
            qFatal("the writer opened a project ending at seq %lld, expected %lld", run.opened, previous);
        if (last < previous || last < run.lastAck)
            qFatal("history ends at seq %lld, but seq %lld was acknowledged (before: %lld)", last,
                   std::max(previous, run.lastAck), previous);
        const long long most = killed ? std::max(previous, run.lastBegin) : std::max(previous, run.lastAck);
        if (last > most)
            qFatal("history ends at seq %lld, after the last mutation begun (%lld)", last, most);

        for (const Ack& a : run.acks) {
            const HistoryEvent& e = h[std::size_t(a.seq - 1)];
            const bool ok = e.frames == std::vector<int>{a.frame} &&
                            (a.params ? e.action == (a.what == "set" ? "params" : "params-cleared") &&
                                            e.params.has_value() == (a.what == "set")
                                      : e.to && frameStatusName(*e.to) == a.what);
            if (!ok)
                qFatal("acknowledged seq %lld (%s %d %s) is recorded as '%s'", a.seq,
                       a.params ? "params" : "frame", a.frame, a.what.c_str(), e.action.c_str());
        }

        // Replay the whole history from a fresh project.
        std::vector<FrameStatus> status(kFrames, FrameStatus::Pending);
        std::vector<std::optional<GroundTruthParams>> params(kFrames);
        std::vector<std::string> notes(kFrames);
        for (const HistoryEvent& e : h) {
            for (int f : e.frames) {
                if (e.to) {
                    status[std::size_t(f)] = *e.to;
                    notes[std::size_t(f)] = e.note;
                } else {
                    params[std::size_t(f)] = e.params;
                }
            }
        }
        for (int i = 0; i < kFrames; ++i) {
            const FrameReview& f = p->frame(i);
            if (f.status != status[std::size_t(i)] || f.note != notes[std::size_t(i)] ||
                paramsText(f.params) != paramsText(params[std::size_t(i)]))
                qFatal("frame %d is %s '%s' %s, but the history replays to %s '%s' %s", i,
                       frameStatusName(f.status).c_str(), f.note.c_str(), paramsText(f.params).constData(),
                       frameStatusName(status[std::size_t(i)]).c_str(), notes[std::size_t(i)].c_str(),
                       paramsText(params[std::size_t(i)]).constData());
        }
        return last;
    }

private Q_SLOTS:
    void survivesSigkill()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const std::string recording = tmp.filePath("room.bin").toStdString();
        const std::string file = tmp.filePath("room.review.json").toStdString();
        test::writeBytes(recording, QByteArray(10000, 'r'));

        QRandomGenerator rng(0x7e51u);
        int killedBeforeAck = 0, killedMidRun = 0, interrupted = 0, completedUnacked = 0,
            killedBetween = 0, finishedNormally = 0, acksVerified = 0;
        long long seq = 0;
        for (int round = 0; round <= kRounds; ++round) {
            const bool clean = round == kRounds; // a last round that runs to its end
            const int delayMs = clean ? 0 : 5 + int(rng.bounded(146));
            QProcess proc;
            proc.setProcessChannelMode(QProcess::SeparateChannels);
            QElapsedTimer clock;
            clock.start();
            proc.start(REVIEW_KILL_WRITER, {QString::fromStdString(recording), QString::fromStdString(file),
                                            QString::number(kFrames), clean ? "6" : "1000000",
                                            QString::number(round)});
            QVERIFY2(proc.waitForStarted(10000), qPrintable(proc.errorString()));
            bool finished = false;
            QByteArray early; // stdout read while waiting for the writer to open the project
            if (!clean && round % 2 == 1) {
                // Every other round counts its delay from the moment the project is open, so that
                // a slow start (a sanitizer build on a loaded machine) still gets kills mid-run.
                while (!early.contains("open ") && proc.state() != QProcess::NotRunning && clock.elapsed() < 30000) {
                    proc.waitForReadyRead(20);
                    early += proc.readAllStandardOutput();
                }
                clock.restart();
            }
            if (clean)
                finished = proc.waitForFinished(30000);
            else
                finished = proc.state() == QProcess::NotRunning ||
                           proc.waitForFinished(std::max(1, delayMs - int(clock.elapsed())));
            if (!finished) {
                QVERIFY(!clean);
                proc.kill();
                QVERIFY(proc.waitForFinished(10000));
            }
            const Run run = parse(early + proc.readAllStandardOutput());
            const QByteArray err = proc.readAllStandardError();
            const bool killed = proc.exitStatus() == QProcess::CrashExit;
            if (!killed) {
                QVERIFY2(proc.exitCode() == 0 && run.done, err.constData());
                ++finishedNormally;
            } else if (run.acks.empty()) {
                ++killedBeforeAck;
            } else {
                ++killedMidRun;
            }
            const long long previous = seq;
            seq = verify(file, run, previous, killed);
            if (QTest::currentTestFailed())
                return;
            if (killed && run.lastBegin > std::max(previous, run.lastAck))
                ++(seq == run.lastBegin ? completedUnacked : interrupted);
            else if (killed && !run.acks.empty())
                ++killedBetween;
            acksVerified += int(run.acks.size());
            qInfo("round %2d: %s after %3d ms, %3zu acks, history now %lld events", round,
                  killed ? "killed" : "finished", int(clock.elapsed()), run.acks.size(), seq);
        }
        QStringList leftovers = QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden);
        leftovers.removeAll("room.bin");
        leftovers.removeAll("room.review.json");
        qInfo("%d rounds killed (%d before the first ack, %d mid-run) + %d finished normally; "
              "kills inside a save: %d interrupted (previous file kept), %d completed but not "
              "acknowledged; %d between saves; %d acks verified; %lld events; leftover files: %lld",
              kRounds, killedBeforeAck, killedMidRun, finishedNormally, interrupted, completedUnacked,
              killedBetween, acksVerified, seq, (long long)leftovers.size());
        QVERIFY2(killedMidRun >= 3, "too few rounds were killed after acknowledging a save");
        QCOMPARE(finishedNormally, 1);
        QVERIFY(acksVerified > 0);
    }
};

QTEST_GUILESS_MAIN(TestReviewKill)
#include "test_review_kill.moc"
