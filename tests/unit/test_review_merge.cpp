// Two reviewers' projects of one recording merged (review/merge.h): agreements kept, one-sided
// decisions taken, conflicts flagged with both decisions in the note and the audit trail,
// Cohen's kappa against a hand count, and refusals that write nothing.

#include "common/error.h"
#include "review/merge.h"
#include "review/project.h"
#include "support/test_support.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>
#include <cstdlib>

using namespace tofmpi;
using tofmpi::test::errorOf;
using tofmpi::test::readBytes;
using tofmpi::test::writeBytes;

namespace {

QByteArray recordingBytes(int n, char salt)
{
    QByteArray b(n, '\0');
    for (int i = 0; i < n; ++i)
        b[i] = char((i * 31 + 7) ^ salt);
    return b;
}

/// Makes decisions as `reviewer` (the OS user name the project records).
void decide(ReviewProject& p, const char* reviewer, int index, FrameStatus s, const std::string& note = {})
{
    qputenv("USER", reviewer);
    p.setDecision(index, s, note);
}

} // namespace

class TestReviewMerge : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    std::string rec_;
    QByteArray user_;

    std::string path(const QString& name) const { return tmp_.filePath(name).toStdString(); }

private Q_SLOTS:
    void initTestCase() { user_ = qgetenv("USER"); }
    void cleanupTestCase() { qputenv("USER", user_); }

    void init()
    {
        QVERIFY(tmp_.isValid());
        QDir(tmp_.path()).removeRecursively();
        QVERIFY(QDir().mkpath(tmp_.path() + "/merged"));
        rec_ = path("room.bin");
        writeBytes(rec_, recordingBytes(4096, 0));
    }

    void twoReviewersMerge()
    {
        using S = FrameStatus;
        const S A = S::Accepted, R = S::Rejected, F = S::Flagged, P = S::Pending;
        // Frame:              0  1  2  3  4  5  6  7  8  9
        const S first[10] = {A, A, R, F, A, P, P, A, R, P};
        const S second[10] = {A, R, R, A, A, A, P, A, A, P};
        ReviewProject a = ReviewProject::openOrCreate(rec_, 10, {}, path("alice.tofmpi.json"));
        ReviewProject b = ReviewProject::openOrCreate(rec_, 10, {}, path("bob.tofmpi.json"));
        for (int i = 0; i < 10; ++i) {
            if (first[i] != P)
                decide(a, "alice", i, first[i], i == 4 ? "floor ok" : "");
            if (second[i] != P)
                decide(b, "bob", i, second[i], i == 1 ? "box reflection" : i == 4 ? "slight bend" : "");
        }
        GroundTruthParams own = b.defaults();
        own.tightThresholdM = 0.02;
        qputenv("USER", "bob");
        b.setParams({5, 7}, own); // 7: an agreement made with other parameters
        // Bob changes his defaults, then decides frame 9 with them (no parameters of its own).
        GroundTruthParams bobDefaults = b.defaults();
        bobDefaults.looseThresholdM = 0.05;
        b.setDefaults(bobDefaults);
        decide(b, "bob", 9, A, "late");
        const QByteArray aBefore = readBytes(a.path()), bBefore = readBytes(b.path());

        qputenv("USER", "carol");
        ReviewMergeReport r;
        const std::string out = path("merged/both.tofmpi.json");
        const ReviewProject m = ReviewProject::merge(a, b, out, &r);
        // The counts, by hand from the table above.
        QCOMPARE(r.frames, 10);
        QCOMPARE(r.bothDecided, 7);  // 0 1 2 3 4 7 8
        QCOMPARE(r.agreements, 4);   // 0 2 4 7
        QCOMPARE(r.conflicts, 3);    // 1 3 8
        QCOMPARE(r.onlyFirst, 0);
        QCOMPARE(r.onlySecond, 2);   // 5 9
        QCOMPARE(r.neither, 1);      // 6
        QCOMPARE(r.conflictFrames, (std::vector<int>{1, 3, 8}));
        QCOMPARE(r.firstReviewer, std::string("alice"));
        QCOMPARE(r.secondReviewer, std::string("bob"));
        // Kappa: po = 4/7; first A 4, R 2, F 1; second A 5, R 2: pe = (4*5 + 2*2) / 49.
        QVERIFY(r.kappa.has_value());
        const double po = 4.0 / 7, pe = 24.0 / 49;
        QVERIFY2(std::abs(*r.kappa - (po - pe) / (1 - pe)) < 1e-12, std::to_string(*r.kappa).c_str());

        // The inputs are untouched; the merged project is on disk and reads back the same.
        QCOMPARE(readBytes(a.path()), aBefore);
        QCOMPARE(readBytes(b.path()), bBefore);
        const ReviewProject back = ReviewProject::load(out);
        QCOMPARE(QJsonDocument(back.toJson()).toJson(), QJsonDocument(m.toJson()).toJson());
        // Its recording is found from the other folder.
        QCOMPARE(QFileInfo(QString::fromStdString(back.recordingPath())).canonicalFilePath(),
                 QFileInfo(QString::fromStdString(rec_)).canonicalFilePath());
        ReviewProject reopened = ReviewProject::load(out);
        QVERIFY2(reopened.verifyRecording(10).matches, reopened.recordingCheck().message.c_str());

        const S expected[10] = {A, F, R, F, A, A, P, A, F, A};
        for (int i = 0; i < 10; ++i)
            QVERIFY2(back.frame(i).status == expected[i], std::to_string(i).c_str());
        // A conflict names both decisions, reviewers and notes.
        const std::string n1 = back.frame(1).note;
        QVERIFY2(n1.find("conflict") != std::string::npos && n1.find("accepted by alice") != std::string::npos &&
                     n1.find("rejected by bob ('box reflection')") != std::string::npos,
                 n1.c_str());
        QCOMPARE(back.frame(1).reviewer, std::string("carol"));
        // A decision only bob made is his, with his parameters.
        QCOMPARE(back.frame(5).reviewer, std::string("bob"));
        QVERIFY(back.frame(5).params.has_value());
        QCOMPARE(back.frame(5).params->tightThresholdM, 0.02);
        // A decision bob made with his (changed) defaults keeps them.
        QVERIFY(back.frame(9).params.has_value());
        QCOMPARE(back.frame(9).params->looseThresholdM, 0.05);
        QCOMPARE(back.paramsFor(6).looseThresholdM, a.defaults().looseThresholdM); // A's defaults
        // An agreement keeps alice's frame and adds bob's other note, or says that his parameters differ.
        QCOMPARE(back.frame(4).reviewer, std::string("alice"));
        QCOMPARE(back.frame(4).note, std::string("floor ok | slight bend"));
        QVERIFY2(back.frame(7).note.find("other parameters") != std::string::npos, back.frame(7).note.c_str());
        QVERIFY(!back.frame(7).params.has_value()); // alice's
        // The audit trail: alice's events, one "merge" event, bob's events, then one per changed frame.
        const auto& h = back.history();
        int merges = 0, frameEvents = 0, bobs = 0;
        for (const HistoryEvent& e : h) {
            if (e.action == "merge") {
                ++merges;
                QVERIFY(e.note.find("alice.tofmpi.json") != std::string::npos &&
                        e.note.find("bob.tofmpi.json") != std::string::npos);
            } else if (e.action.rfind("merge:", 0) == 0) {
                ++frameEvents;
                QCOMPARE(e.reviewer, std::string("carol"));
            } else if (e.action.rfind("second:", 0) == 0) {
                ++bobs;
                QCOMPARE(e.reviewer, std::string("bob"));
            }
        }
        QCOMPARE(merges, 1);
        QCOMPARE(bobs, int(b.history().size()));
        QCOMPARE(frameEvents, 7); // frames 1, 3, 8 flagged; 5, 9 taken; notes of 4 and 7
        QCOMPARE(int(h.size()), int(a.history().size()) + 1 + int(b.history().size()) + 7);
        for (std::size_t k = 1; k < h.size(); ++k)
            QCOMPARE(h[k].seq, h[k - 1].seq + 1);

        // The JSON report.
        const QJsonObject j = r.toJson();
        QCOMPARE(j["conflicts"].toInt(), 3);
        QVERIFY(std::abs(j["cohens_kappa"].toDouble() - *r.kappa) < 1e-12);
        QVERIFY(std::abs(j["agreement_fraction"].toDouble() - 4.0 / 7) < 1e-12);

        // An existing output is never overwritten.
        const QByteArray merged = readBytes(out);
        ErrorCode code{};
        std::string e = errorOf([&] { ReviewProject::merge(a, b, out); }, &code);
        QVERIFY2(e.find("both.tofmpi.json") != std::string::npos && e.find("exists") != std::string::npos, e.c_str());
        QCOMPARE(code, ErrorCode::Output);
        QCOMPARE(readBytes(out), merged);
    }

    void otherRecordingsAreRefused()
    {
        const std::string other = path("other.bin");
        writeBytes(other, recordingBytes(4096, 5));
        const ReviewProject a = ReviewProject::openOrCreate(rec_, 10, {}, path("a.tofmpi.json"));
        const ReviewProject b = ReviewProject::openOrCreate(other, 10, {}, path("b.tofmpi.json"));
        ErrorCode code{};
        const std::string out = path("merged/ab.tofmpi.json");
        const std::string e = errorOf([&] { ReviewProject::merge(a, b, out); }, &code);
        QVERIFY2(e.find("a.tofmpi.json") != std::string::npos && e.find("b.tofmpi.json") != std::string::npos &&
                     e.find("another recording") != std::string::npos,
                 e.c_str());
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY(!QFileInfo::exists(QString::fromStdString(out)));
        // The same bytes with another frame count are another recording too.
        const ReviewProject c = ReviewProject::openOrCreate(rec_, 9, {}, path("c.tofmpi.json"));
        QVERIFY(!errorOf([&] { ReviewProject::merge(a, c, out); }).empty());
        QVERIFY(!QFileInfo::exists(QString::fromStdString(out)));
    }

    void kappaAgainstHandValues()
    {
        QCOMPARE(*cohensKappa({0, 1, 2, 0}, {0, 1, 2, 0}, 3), 1.0);
        QVERIFY(!cohensKappa({}, {}, 3).has_value());
        QVERIFY(!cohensKappa({0, 0, 0}, {0, 0, 0}, 3).has_value()); // chance agreement is 1
        // Opposite raters on two categories, half each: po 0, pe 0.5 -> -1.
        QCOMPARE(*cohensKappa({0, 1, 0, 1}, {1, 0, 1, 0}, 2), -1.0);
        QVERIFY(!errorOf([] { cohensKappa({0}, {0, 1}, 2); }).empty());
        QVERIFY(!errorOf([] { cohensKappa({3}, {0}, 2); }).empty());
    }
};

QTEST_GUILESS_MAIN(TestReviewMerge)
#include "test_review_merge.moc"
