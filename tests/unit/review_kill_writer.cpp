// Helper of test_review_kill: opens (or creates) a review project and makes decisions and
// parameter edits as fast as it can, printing "begin SEQ ..." before and "ack SEQ ..." after
// each mutation (flushed), until it is killed or has made STEPS of them.
//
//   review_kill_writer RECORDING PROJECT FRAMES STEPS ROUND

#include "common/error.h"
#include "review/project.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace tofmpi;

int main(int argc, char** argv)
{
    if (argc != 6) {
        std::fprintf(stderr, "usage: %s RECORDING PROJECT FRAMES STEPS ROUND\n", argv[0]);
        return 2;
    }
    const std::string recording = argv[1], project = argv[2];
    const int frames = std::atoi(argv[3]), steps = std::atoi(argv[4]), round = std::atoi(argv[5]);
    try {
        ReviewProject p = ReviewProject::openOrCreate(recording, frames, {}, project);
        auto lastSeq = [&] { return p.history().empty() ? 0LL : (long long)p.history().back().seq; };
        std::printf("open %lld\n", lastSeq());
        std::fflush(stdout);
        const FrameStatus cycle[] = {FrameStatus::Accepted, FrameStatus::Rejected, FrameStatus::Flagged};
        for (int k = 0; k < steps; ++k) {
            const int frame = (round * 7 + k) % p.frameCount();
            const long long seq = lastSeq() + 1;
            if (k % 4 == 3) {
                std::optional<GroundTruthParams> params;
                if ((k / 4) % 2 == 0) {
                    params = GroundTruthParams{};
                    params->looseThresholdM = 0.010 + 0.001 * (k % 10);
                    params->seed = std::uint64_t(round) * 100000 + std::uint64_t(k);
                }
                std::printf("begin %lld params %d\n", seq, frame);
                std::fflush(stdout);
                p.setParams({frame}, params);
                std::printf("ack %lld params %d %s\n", lastSeq(), frame, params ? "set" : "cleared");
            } else {
                const FrameStatus s = cycle[(round + k) % 3];
                const std::string note = "round " + std::to_string(round) + " step " + std::to_string(k);
                std::printf("begin %lld frame %d\n", seq, frame);
                std::fflush(stdout);
                p.setDecision(frame, s, note);
                std::printf("ack %lld frame %d %s\n", lastSeq(), frame, frameStatusName(s).c_str());
            }
            std::fflush(stdout);
        }
        std::printf("done %lld\n", lastSeq());
        std::fflush(stdout);
    } catch (const Error& e) {
        std::fprintf(stderr, "review_kill_writer: %s\n", e.what());
        return int(e.code());
    }
    return 0;
}
