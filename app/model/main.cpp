// tofmpi-model: the commands that need libtorch (train, predict; eval in cmd_eval.cpp). `tofmpi train`,
// `tofmpi predict` and `tofmpi eval` run this program, so that the other commands start without loading libtorch.

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "batch/batch_run.h"
#include "model_options.h"

#include "common/cancel.h"
#include "common/error.h"
#include "common/files.h"
#include "common/frame_range.h"
#include "common/memory.h"
#include "io/cloud_files.h"
#include "groundtruth/groundtruth.h"
#include "metrics/curvature.h"
#include "metrics/frame_curvature.h"
#include "model/inference.h"
#include "model/model_file.h"
#include "model/training.h"
#include "tofmpi/version.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <csignal>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace tofmpi::cli {

int runEval(const std::vector<std::string>& argv); // cmd_eval.cpp

namespace {

// Set by the signal handlers: SIGINT and SIGTERM cancel the training after its current step,
// SIGUSR1 stops it after its current epoch (the studio's Cancel and Stop and keep).
volatile std::sig_atomic_t gCancel = 0, gStop = 0;

extern "C" void onCancelSignal(int sig)
{
    gCancel = 1;
    std::signal(sig, SIG_DFL); // a second Ctrl+C ends the process at once
}

extern "C" void onStopSignal(int) { gStop = 1; }

/// One line of JSON on stdout (--progress-json): what the studio's training dialog reads.
void emitJson(const QJsonObject& o)
{
    std::cout << QJsonDocument(o).toJson(QJsonDocument::Compact).constData() << std::endl;
}

void printBar(const TrainProgress& p)
{
    const int width = 28;
    const double f = double(p.step) / std::max(1, p.steps);
    std::string bar(std::size_t(width * f), '#');
    bar.resize(std::size_t(width), '.');
    const int left = int(p.remainingS);
    std::fprintf(stderr, "\repoch %d/%d [%s] %d/%d loss %.4g  %ds elapsed, %dm%02ds left   ", p.epoch, p.epochs,
                 bar.c_str(), p.step, p.steps, p.loss, int(p.elapsedS), left / 60, left % 60);
    std::fflush(stderr);
}

int runTrain(const std::vector<std::string>& argv)
{
    Args a("tofmpi train",
           "Trains the FPN correction model with the paper's 3D point-cloud loss (equation 6) on\n"
           "ground truth made by the tool, as the reference code does (Adam, L2 weight decay, lr / 10\n"
           "every --lr-step epochs), and writes the model with its metadata.");
    a.option("dataset", "DIR", "a dataset in the reference layout (combined_ddd/, depth_gt/, camera.json)")
        .option("synthetic", "N", "train on N synthetic frames made on the fly (tofmpi synth + ground truth); with\n"
                                  "--dataset, N more training frames rendered through the dataset's camera")
        .option("size", "WxH", "size of the synthetic frames (without --dataset)", "320x240")
        .option("mpi-model", "heuristic|physical",
                "multipath of the synthetic frames: tofmpi synth's bending near corners, or the one-bounce\n"
                "light transport of a pulsed camera (biases the whole floor, by the albedos)", "heuristic")
        .option("target", "truth|gt",
                "what the synthetic frames teach: the exact geometry (every surface), or the engine's\n"
                "ground truth (the floor rectified, as in a curated dataset)", "truth")
        .option("input", "depth|depth+ab",
                "what the model sees: the depth (in three channels, the paper's), or the depth with the\n"
                "active brightness as an albedo proxy (a dataset needs ab/ beside combined_ddd/)", "depth")
        .option("validation-every", "K", "every K-th frame is held out for validation (the reference: 3)", "3")
        .option("backbone", "resnet18|34|50|101", "ResNet depth of the bottom-up path", "resnet18")
        .option("head", "reference|residual",
                "output head: reference (the paper's Sigmoid depth) or residual (tofmpi's: a correction\n"
                "added to the input depth, starting at zero)", "reference")
        .option("residual-scale", "F",
                "residual head: the correction's bound, a fraction of the frame's maximum depth (tanh x F;\n"
                "0.02, earlier models' bound, is 100 mm at 5 m: too little for physical multipath on dark floors)", "0.08")
        .option("upsampling", "bilinear|depth-guided",
                "residual head: how its quarter-resolution correction reaches the frame's resolution; depth-guided\n"
                "keeps a box's correction off the wall behind it and the floor's off a wall's foot, and the\n"
                "refinement off depth steps (README)",
                "bilinear")
        .option("epochs", "E", "epochs", "25")
        .option("batch", "B", "batch size (on the CPU, 1 is ~4x slower a frame for frames up to ~400x300:\n"
                              "libtorch's native kernel for small batch-1 convolutions)", "2")
        .option("lr", "RATE", "learning rate of the first epochs", "1e-4")
        .option("lr-step", "K", "lr x 0.1 every K epochs (0: constant)", "6")
        .option("weight-decay", "W", "Adam L2 weight decay", "4e-5")
        .option("clip-grad", "NORM", "clip the gradients' total L2 norm to NORM (0: off, as the reference)", "0")
        .option("loss", "paper|reference|l1|relative|pixel-relative",
                "loss: the paper's 3D loss, the reference code's (RMSE per axis, bracket x 10), l1 (tofmpi's:\n"
                "the mean 3D distance of the points, linear in the error), relative (l1 over the raw depth's own\n"
                "l1: every frame counts alike, however little multipath it has) or pixel-relative (the same per\n"
                "pixel: pixels the raw depth has nearly right weigh most); --loss-scale unused by the last three",
                "paper")
        .option("loss-scale", "S", "the loss scale s", "1e5")
        .option("seed", "S", "seed of the initialization, the data and the shuffling", "1")
        .option("threads", "N", "CPU threads", "2")
        .option("device", "auto|cpu|cuda", "where to train (auto: CUDA when this libtorch has it)", "auto")
        .option("checkpoint-every", "K", "write OUT.epochK.ckpt every K epochs (0: none)", "4")
        .option("crop", "WxH", "train each batch on a random WxH crop of its frames (the rays cropped with it;\n"
                               "validation on whole frames); 0: whole frames", "0")
        .option("max-minutes", "M", "stop after the epoch past which the next would end later than M minutes\n"
                                    "after the start of training (0: no limit)", "0")
        .option("preset", "quick",
                "quick: a useful model in at most 10 minutes on 2 cores (--head residual --residual-scale 0.02\n"
                "--crop 320x256 --epochs 90 --lr 1e-4 --lr-step 60 --clip-grad 1 --checkpoint-every 30\n"
                "--max-minutes 10);\n"
                "options given explicitly override it")
        .option("resume", "CKPT", "go on from a checkpoint (OUT.ckpt or OUT.epochK.ckpt)")
        .option("log", "CSV", "write the losses per epoch (default OUT.log.csv)")
        .option("out", "MODEL", "the model file to write")
        .flag("progress-json", "print the progress as JSON lines on stdout (events data, step, epoch, done)")
        .flag("quiet", "no progress bar");
    a.epilog("SIGINT or SIGTERM cancels after the current step: the weights go to MODEL.ckpt (resumable) and\n"
             "no model is written; SIGUSR1 stops after the current epoch and writes the model.\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    const bool scaleGiven = a.has("residual-scale"); // before the preset sets it
    if (a.has("preset")) {
        if (a.str("preset") != "quick")
            throwUsageError("tofmpi train: unknown --preset '" + a.str("preset") + "' (quick)");
        // Measured on the bundled sample (README "A quick model of your own frames").
        for (const auto& [name, value] :
             {std::pair<const char*, const char*>{"head", "residual"}, {"residual-scale", "0.02"}, {"crop", "320x256"},
              {"epochs", "90"},
              {"lr", "1e-4"}, {"lr-step", "60"}, {"clip-grad", "1"}, {"checkpoint-every", "30"}, {"max-minutes", "10"}})
            a.preset(name, value);
    }
    if (!a.has("out"))
        throwUsageError("tofmpi train: --out MODEL is required");
    if (!a.has("synthetic") && !a.has("dataset"))
        throwUsageError("tofmpi train: give --dataset DIR, --synthetic N or both");
    TrainParams p;
    std::string backbone = a.str("backbone");
    if (backbone.rfind("resnet", 0) == 0)
        backbone = backbone.substr(6);
    try {
        p.backbone = std::stoi(backbone);
    } catch (...) {
        throwUsageError("--backbone must be resnet18, resnet34, resnet50 or resnet101");
    }
    p.head = parseOutputHead(a.str("head"));
    p.residualScale = a.real("residual-scale");
    if (scaleGiven && p.head != OutputHead::Residual)
        throwUsageError("tofmpi train: --residual-scale bounds the residual head (--head residual)");
    p.upsampling = parseUpsampling(a.str("upsampling"));
    if (a.has("upsampling") && p.head != OutputHead::Residual)
        throwUsageError("tofmpi train: --upsampling is the residual head's (--head residual)");
    p.epochs = int(a.integer("epochs", 1, 100000));
    p.batch = int(a.integer("batch", 1, 256));
    p.lr = a.real("lr");
    p.lrStep = int(a.integer("lr-step", 0, 100000));
    p.weightDecay = a.real("weight-decay");
    p.clipGradNorm = a.real("clip-grad");
    p.loss.variant = parseLossVariant(a.str("loss"));
    p.loss.scale = a.real("loss-scale");
    p.seed = std::uint64_t(a.integer("seed", 0, (1ll << 62)));
    p.threads = int(a.integer("threads", 1, 256));
    p.device = a.str("device");
    p.checkpointEvery = int(a.integer("checkpoint-every", 0, 100000));
    p.maxMinutes = a.real("max-minutes");
    if (a.str("crop") != "0" && std::sscanf(a.str("crop").c_str(), "%dx%d", &p.cropWidth, &p.cropHeight) != 2)
        throwUsageError("--crop must be WxH (e.g. 320x256) or 0");
    p.input = parseModelInput(a.str("input"));
    p.validate();
    if (!a.has("synthetic") && (a.has("mpi-model") || a.has("target")))
        throwUsageError("tofmpi train: --mpi-model and --target describe --synthetic frames, not a --dataset");
    if (a.has("dataset") && a.has("synthetic") && a.has("size"))
        throwUsageError("tofmpi train: with --dataset the synthetic frames take the dataset's camera, not --size");
    int w = 0, h = 0;
    parseSizeOption(a, w, h);
    const std::string out = a.str("out");
    const bool json = a.has("progress-json");
    const bool quiet = a.has("quiet") || json;
    std::signal(SIGINT, onCancelSignal);
    std::signal(SIGTERM, onCancelSignal);
    std::signal(SIGUSR1, onStopSignal);

    const auto t0 = std::chrono::steady_clock::now();
    ProgressMeter reading("reading frames", quiet);
    const auto show = [&](int done, int total) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        reading.update(done, total, 0, 0, s);
        if (json)
            emitJson({{"event", "data"}, {"done", done}, {"total", total}, {"elapsed_s", s}});
        if (gCancel)
            throw Cancelled();
    };
    SyntheticSetParams set;
    if (a.has("synthetic")) {
        set.count = int(a.integer("synthetic", 2, 1000000));
        set.width = w;
        set.height = h;
        set.seed = p.seed;
        set.mpiModel = parseMpiModel(a.str("mpi-model"));
        set.target = parseSyntheticTarget(a.str("target"));
        set.validationEvery = int(a.integer("validation-every", 2, 1000));
    }
    Dataset data;
    try {
        if (a.has("dataset")) {
            data = loadReferenceDataset(a.str("dataset"), p.input, show);
            if (a.has("synthetic")) {
                set.camera = data.camera; // rendered through the dataset's camera, for training only
                set.validationEvery = 0;
                appendDataset(data, makeSyntheticDataset(set, p.input, show));
            }
        } else {
            data = makeSyntheticDataset(set, p.input, show);
        }
    } catch (const Cancelled&) {
        std::fprintf(stderr, "\ncancelled while reading the frames: nothing was written\n");
        if (json)
            emitJson({{"event", "cancelled"}, {"epochs_done", 0}});
        return kExitCancelled;
    }
    reading.finish();
    if (!quiet)
        std::fprintf(stderr, "%d training and %d validation frames (%d skipped) in %.1f s\n",
                     int(data.train.size()), int(data.validation.size()), data.summary["skipped"].toInt(),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

    const std::string logPath = a.has("log") ? a.str("log") : out + ".log.csv";
    // Rewritten from the start: a resumed run logs the checkpoint's epochs first (not the lines
    // an interrupted run may have added after that checkpoint).
    std::ofstream csv(logPath, std::ios::trunc);
    if (!csv)
        throwOutputError(logPath, "cannot write the training log");
    csv << "epoch,train_loss,validation_loss,lr,seconds\n";
    const bool terminal = ::isatty(STDERR_FILENO) == 1; // else only the epoch lines (logs of batch jobs)
    if (json)
        emitJson({{"event", "start"}, {"train", int(data.train.size())}, {"validation", int(data.validation.size())},
                  {"epochs", p.epochs}, {"max_minutes", p.maxMinutes}});
    int lastEpoch = 0;
    TrainControl control;
    control.cancel = [] { return gCancel != 0; };
    control.stop = [] { return gStop != 0; };
    std::vector<EpochStats> history;
    try {
        history = trainModel(
            data, p, out, a.str("resume"),
            [quiet, terminal, json](const TrainProgress& pr) {
                if (!quiet && terminal)
                    printBar(pr);
                if (json)
                    emitJson({{"event", "step"}, {"epoch", pr.epoch}, {"epochs", pr.epochs}, {"step", pr.step},
                              {"steps", pr.steps}, {"loss", pr.loss}, {"elapsed_s", pr.elapsedS},
                              {"remaining_s", pr.remainingS}});
            },
            [&csv, &lastEpoch, quiet, json](const EpochStats& e) {
                lastEpoch = e.epoch;
                csv << e.epoch << ',' << e.trainLoss << ',' << e.validationLoss << ',' << e.lr << ',' << e.seconds << '\n';
                csv.flush();
                if (!quiet)
                    std::fprintf(stderr, "\repoch %d: train loss %.5g, validation loss %.5g, lr %.0e, %.1f s%30s\n",
                                 e.epoch, e.trainLoss, e.validationLoss, e.lr, e.seconds, "");
                if (json)
                    emitJson({{"event", "epoch"}, {"epoch", e.epoch}, {"train_loss", e.trainLoss},
                              {"validation_loss", e.validationLoss}, {"lr", e.lr}, {"seconds", e.seconds}});
            },
            control);
    } catch (const Cancelled&) {
        std::fprintf(stderr, "\ncancelled during epoch %d: no model written; the weights as they stood are in %s.ckpt "
                             "(tofmpi train --resume %s.ckpt ... goes on, repeating that epoch)\n",
                     lastEpoch + 1, out.c_str(), out.c_str());
        if (json)
            emitJson({{"event", "cancelled"}, {"epochs_done", lastEpoch},
                      {"checkpoint", QString::fromStdString(out + ".ckpt")}});
        return kExitCancelled;
    }
    if (!history.empty() && history.back().epoch < p.epochs)
        std::fprintf(stderr, gStop ? "stopped after epoch %d of %d, as asked (SIGUSR1)\n"
                                   : "stopped after epoch %d of %d: the next would have ended past --max-minutes %g\n",
                     history.back().epoch, p.epochs, p.maxMinutes);
    std::fprintf(stderr, "wrote %s (and %s.ckpt, log %s)\n", out.c_str(), out.c_str(), logPath.c_str());
    if (json) {
        QJsonObject done{{"event", "done"}, {"model", QString::fromStdString(out)},
                         {"epochs_done", history.empty() ? 0 : history.back().epoch}, {"epochs", p.epochs}};
        if (!history.empty())
            done["validation_loss"] = history.back().validationLoss;
        emitJson(done);
    }
    return history.empty() ? 1 : 0;
}

/// predict --region floor: the frame's ground truth (the options' engine), and the curvature
/// gradient of the raw depth, the ground truth and the correction on the floor pixels valid in
/// all three (one pixel set, as eval and the studio's histograms), with how the correction moved
/// the floor and how far it stays from the ground truth there.
void reportFloor(QJsonObject& fo, const Frame& frame, const cv::Mat& corrected, const GroundTruthParams& gp)
{
    const GroundTruthResult gt = computeGroundTruth(frame, gp);
    CurvatureParams cp;
    cp.region = MetricRegion::Floor;
    const FrameCurvature c = frameCurvature(frame, &gt, &corrected, cp);
    fo["raw_curvature_gradient"] = c.raw.curvatureGradient;
    fo["ground_truth_curvature_gradient"] = c.groundTruth.curvatureGradient;
    fo["corrected_curvature_gradient"] = c.corrected.curvatureGradient;
    fo["raw_plane_rms_mm"] = c.raw.planeRms * 1000.0;
    fo["corrected_plane_rms_mm"] = c.corrected.planeRms * 1000.0;
    fo["cg_pixels"] = double(c.raw.inliers);
    double moved = 0, off = 0, rawOff = 0;
    std::size_t n = 0;
    for (int v = 0; v < frame.depth.rows; ++v)
        for (int u = 0; u < frame.depth.cols; ++u) {
            const float r = frame.depth.at<float>(v, u), k = corrected.at<float>(v, u);
            const double g = gt.depth.at<std::uint16_t>(v, u);
            if (!gt.floorMask.at<std::uint8_t>(v, u) || !(r > 0) || !(k > 0) || !(g > 0))
                continue;
            moved += k - r, off += (k - g) * (k - g), rawOff += (r - g) * (r - g), ++n;
        }
    // frameCurvature threw above when the floor has no pixel valid in all three, so n > 0.
    fo["floor_correction_mean_mm"] = moved / double(n); // corrected - raw
    fo["floor_corrected_vs_ground_truth_rms_mm"] = std::sqrt(off / double(n));
    fo["floor_raw_vs_ground_truth_rms_mm"] = std::sqrt(rawOff / double(n));
    fo["ground_truth"] = groundTruthSummary(gt); // planes, axis, floor height, warnings
}

int runPredict(const std::vector<std::string>& argv)
{
    Args a("tofmpi predict",
           "Runs a correction model on frames of a recording and writes the corrected depth as 16-bit\n"
           "PNG (mm); --json adds per-frame timing and the curvature gradient raw vs corrected, and with\n"
           "--region floor that of the frame's ground truth, the correction's mean shift of its floor and\n"
           "the RMS of raw and corrected from it there. The ground-truth options apply to every frame (a\n"
           "review project's per-frame parameters are not used). A frame whose floor is not found counts\n"
           "as failed (exit 5); its corrected depth is still written.");
    a.positional("FILE", "recording file, PNG folder or PCD file");
    addModelOptions(a);
    a.option("frames", "A-B", "frames: N, A-B, A-, -B or all", "all")
        .option("out", "DIR", "folder for frame_NNNNNN_corrected.png")
        .option("region", "largest-plane|floor",
                "pixels of --json's curvature gradient: each image's largest plane, or the floor of the\n"
                "frame's ground truth (the ground-truth options below), valid in raw, ground truth and\n"
                "corrected, with the ground truth's own gradient and the correction's shift of the floor",
                "largest-plane")
        .flag("json", "print JSON (timing, curvature gradient raw vs corrected)");
    addOpenOptions(a);
    addGroundTruthOptions(a);
    a.epilog(exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    if (!a.has("model") || !a.has("out"))
        throwUsageError("tofmpi predict: --model MODEL and --out DIR are required");
    const MetricRegion region = parseMetricRegion(a.str("region"));
    if (region == MetricRegion::LargestPlane && groundTruthOptionsGiven(a))
        throwUsageError("tofmpi predict: the ground-truth options need --region floor");
    if (a.has("region") && !a.has("json"))
        throwUsageError("tofmpi predict: --region chooses what --json measures; add --json");
    CorrectionModel m = loadModelOption(a);
    const auto rec = openForCli(a.positionalValue("FILE"), a);
    GroundTruthParams gp = groundTruthParamsFrom(a);
    if (region == MetricRegion::Floor)
        resolveRecordingAxis(gp, *rec);
    const FrameRange range = parseFrameRange(a.str("frames"), rec->frameCount());
    const std::string dir = a.str("out");
    ensureDirectory(dir);
    QJsonArray frames;
    int failures = 0;
    CurvatureParams cp; // no ground truth here: each image's largest plane (least squares)
    cp.region = MetricRegion::LargestPlane;
    for (int i = range.first; i <= range.last; ++i) {
        QJsonObject fo;
        fo["index"] = i;
        try {
            const Frame frame = rec->readFrame(i);
            const auto t = std::chrono::steady_clock::now();
            const cv::Mat corrected = correctFrame(m, frame);
            fo["ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
            char name[64];
            std::snprintf(name, sizeof name, "frame_%06d_corrected.png", i);
            const std::string file = QDir(QString::fromStdString(dir)).filePath(name).toStdString();
            writeDepthPng(file, corrected);
            fo["file"] = QString::fromStdString(file);
            if (a.has("json") && region == MetricRegion::Floor) {
                try {
                    reportFloor(fo, frame, corrected, gp);
                } catch (const Error& e) { // the correction is written; its floor is not measured
                    if (e.code() != ErrorCode::InvalidInput)
                        throw;
                    fo["floor_error"] = QString::fromStdString(e.what());
                    std::cerr << "error: " << e.what() << " (the corrected depth is written; its floor is not measured)\n";
                    ++failures;
                }
            } else if (a.has("json")) {
                const auto raw = curvatureGradient(frame.depth, frame.camera, cp, frameContext(frame) + " raw");
                const auto cor = curvatureGradient(corrected, frame.camera, cp, frameContext(frame) + " corrected");
                fo["raw_curvature_gradient"] = raw.curvatureGradient;
                fo["corrected_curvature_gradient"] = cor.curvatureGradient;
                fo["raw_plane_rms_mm"] = raw.planeRms * 1000.0;
                fo["corrected_plane_rms_mm"] = cor.planeRms * 1000.0;
            }
        } catch (const Error& e) {
            ++failures;
            fo["error"] = QString::fromStdString(e.what());
            std::cerr << "error: " << e.what() << "\n";
        }
        frames.append(fo);
    }
    if (a.has("json")) {
        QJsonObject out;
        out["model"] = QString::fromStdString(a.str("model"));
        out["model_kind"] = QString::fromStdString(m.description());
        out["threads"] = int(a.integer("threads", 1, 256));
        out["device"] = QString::fromStdString(m.device().str());
        out["region"] = metricRegionName(region);
        if (region == MetricRegion::Floor)
            out["ground_truth_params"] = paramsToJson(gp);
        out["frames"] = frames;
        std::cout << QJsonDocument(out).toJson(QJsonDocument::Indented).constData();
    }
    return failures ? kExitSomeItemsFailed : 0;
}

} // namespace

} // namespace tofmpi::cli

int main(int argc, char** argv)
{
    tofmpi::flushDenormals(); // before any thread starts: they inherit it
    tofmpi::keepFreedFrameBuffers();
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("tofmpi");
    std::vector<std::string> args(argv + 1, argv + argc);
    using namespace tofmpi;
    try {
        if (args.empty() || (args[0] != "train" && args[0] != "predict" && args[0] != "eval")) {
            std::cerr << "Usage: tofmpi-model train|predict|eval [options] (also as 'tofmpi train|predict|eval')\n";
            return int(ErrorCode::Usage);
        }
        const std::vector<std::string> sub(args.begin() + 1, args.end());
        if (args[0] == "eval")
            return cli::runEval(sub);
        return args[0] == "train" ? cli::runTrain(sub) : cli::runPredict(sub);
    } catch (const Error& e) {
        std::cerr << "\nerror: " << e.what() << "\n";
        return int(e.code());
    } catch (const c10::Error& e) {
        std::cerr << "\ninternal error (libtorch): " << e.what_without_backtrace() << "\n";
        return int(ErrorCode::Internal);
    } catch (const std::bad_alloc&) {
        std::cerr << "\nerror: out of memory\n";
        return int(ErrorCode::Internal);
    } catch (const std::exception& e) {
        std::cerr << "\ninternal error: " << e.what() << "\n";
        return int(ErrorCode::Internal);
    }
}
