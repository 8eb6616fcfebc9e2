#include "model/training.h"

#include "common/cancel.h"
#include "common/error.h"
#include "common/files.h"
#include "groundtruth/groundtruth.h"
#include "model/inference.h"
#include "model/model_file.h"
#include "model/model_metadata.h"
#include "geometry/sidecar.h"
#include "synth/synth.h"

#include <QDir>
#include <QFileInfo>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <iterator>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

namespace tofmpi {

void TrainParams::validate() const
{
    fpn().validate();
    auto check = [](bool ok, const std::string& what) {
        if (!ok)
            throwUsageError(what);
    };
    check(epochs >= 1 && epochs <= 100000, "epochs must be 1..100000");
    check(batch >= 1 && batch <= 256, "batch must be 1..256");
    check(std::isfinite(lr) && lr > 0 && lr < 1, "lr must be in (0, 1)");
    check(lrStep >= 0, "lr-step must be >= 0");
    check(std::isfinite(weightDecay) && weightDecay >= 0 && weightDecay < 1, "weight-decay must be in [0, 1)");
    check(std::isfinite(clipGradNorm) && clipGradNorm >= 0 && clipGradNorm <= 1e6, "clip-grad must be in [0, 1e6]");
    check(checkpointEvery >= 0, "checkpoint-every must be >= 0");
    check(threads >= 1 && threads <= 256, "threads must be 1..256");
    check(std::isfinite(maxMinutes) && maxMinutes >= 0 && maxMinutes <= 1e6, "max-minutes must be 0..1e6");
    check((cropWidth == 0) == (cropHeight == 0) && cropWidth >= 0 && cropHeight >= 0 &&
              (cropWidth == 0 || (cropWidth >= 32 && cropHeight >= 32)),
          "crop must be 0 (whole frames) or at least 32x32");
    modelDevice(device); // throws for an unknown name or a missing CUDA
    loss.validate();
}

double learningRateAt(const TrainParams& p, int epoch)
{
    return p.lrStep > 0 ? p.lr * std::pow(0.1, epoch / p.lrStep) : p.lr;
}

const char* syntheticTargetName(SyntheticTarget t) { return t == SyntheticTarget::Truth ? "truth" : "gt"; }

SyntheticTarget parseSyntheticTarget(const std::string& text)
{
    if (text == "truth")
        return SyntheticTarget::Truth;
    if (text == "gt")
        return SyntheticTarget::GroundTruth;
    throwUsageError("unknown synthetic target '" + text + "' (truth or gt)");
}

void SyntheticSetParams::validate() const
{
    if (count < 1 || count > 10000000)
        throwUsageError("the number of synthetic frames must be 1..10000000");
    if (camera.valid())
        validateCamera(camera, "the synthetic frames' camera");
    const int w = camera.valid() ? camera.width : width, h = camera.valid() ? camera.height : height;
    if (w < 32 || h < 32 || w > 4096 || h > 4096)
        throwUsageError("synthetic frames must be 32..4096 pixels wide and high");
    if (validationEvery < 0 || validationEvery > 100000)
        throwUsageError("validation-every must be 0..100000");
}

std::vector<SynthParams> syntheticScenes(const SyntheticSetParams& set)
{
    set.validate();
    std::vector<SynthParams> scenes;
    std::mt19937_64 rng(set.seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    auto in = [&](double lo, double hi) { return lo + (hi - lo) * uni(rng); };
    for (int i = 0; i < set.count; ++i) {
        SynthParams sp;
        sp.width = set.width;
        sp.height = set.height;
        if (set.camera.valid()) {
            sp.sensor = set.camera;
            sp.width = set.camera.width;
            sp.height = set.camera.height;
            sp.depthKind = set.camera.depthKind;
        }
        sp.seed = set.seed * 7919 + std::uint64_t(i);
        sp.mpiModel = set.mpiModel;
        // Every draw is made whatever the model, so that a seed gives the same rooms to both.
        sp.pitchDeg = in(0, 45);
        sp.cameraHeightM = in(0.5, 1.4);
        const double yaw = in(-10, 10);
        sp.roomWidthM = in(3, 6);
        sp.wallDistanceM = in(2.5, 5);
        sp.boxes = int(in(0, 4)) % 4;
        sp.mpiAmplitudeMm = in(20, 70);
        sp.physical.floorAlbedo = in(0.15, 0.6);
        sp.physical.wallAlbedo = in(0.4, 0.9);
        sp.physical.ceilingAlbedo = in(0.5, 0.9);
        sp.physical.boxAlbedo = in(0.2, 0.8);
        // One frame of a two-frame sequence: frame 0 is at the start of the sweeps, so the yaw
        // sweep sets its yaw; no pitch sweep, no walk.
        sp.frames = 2;
        sp.pitchSweepDeg = 0;
        sp.yawSweepDeg = -2 * yaw;
        sp.walkM = 0;
        scenes.push_back(sp);
    }
    return scenes;
}

SyntheticFrame syntheticFrame(const SynthParams& scene, int index)
{
    SyntheticFrame s;
    s.rendered = renderSynthFrame(scene, 0);
    s.frame.index = index;
    s.rendered.depth.convertTo(s.frame.depth, CV_32FC1); // a Frame's depth is float mm (io/frame.h)
    s.frame.ab = s.rendered.ab;
    s.frame.camera = scene.camera();
    s.groundTruth.looseThresholdM = 0.10;
    s.groundTruth.axis = axisFromPitch(s.rendered.pitchDeg); // the rig's pitch, as a curator sets it
    s.groundTruth.axisSource = AxisSource::User;
    s.groundTruth.minInliers = std::max(50, scene.width * scene.height / 200);
    return s;
}

Dataset makeSyntheticDataset(const SyntheticSetParams& set, ModelInput input, const std::function<void(int, int)>& progress)
{
    if (set.count < 2)
        throwUsageError("--synthetic needs at least 2 frames (one to train on, one to validate)");
    const std::vector<SynthParams> scenes = syntheticScenes(set);
    Dataset d;
    d.input = input;
    int skipped = 0;
    for (int i = 0; i < set.count; ++i) {
        const SyntheticFrame sf = syntheticFrame(scenes[std::size_t(i)], i);
        const Frame& frame = sf.frame;
        d.camera = frame.camera;
        try {
            const NormalizedDepth n = normalizeInput(frame.depth, frame.ab, input, frameContext(frame));
            const cv::Mat target = set.target == SyntheticTarget::Truth
                                       ? sf.rendered.trueDepthF
                                       : cv::Mat(computeGroundTruth(frame, sf.groundTruth).depth);
            Sample s{n.input, n.mask, normalizeLike(target, n.scaleMm), n.scaleMm, i};
            ((set.validationEvery > 0 && i % set.validationEvery == set.validationEvery - 1) ? d.validation : d.train)
                .push_back(std::move(s));
        } catch (const Error&) {
            ++skipped;
        }
        if (progress)
            progress(i + 1, set.count);
    }
    if (d.train.empty() || (set.validationEvery > 0 && d.validation.empty()))
        throwInputError("synthetic dataset", "too few frames with a target to train and validate");
    d.rays = RayTensors::from(*rayTableFor(d.camera));
    d.summary["source"] = "synthetic";
    d.summary["frames"] = set.count;
    d.summary["skipped"] = skipped;
    d.summary["train"] = int(d.train.size());
    d.summary["validation"] = int(d.validation.size());
    d.summary["width"] = d.camera.width;
    d.summary["height"] = d.camera.height;
    if (set.camera.valid())
        d.summary["camera"] = QString::fromStdString(set.camera.sourceDetail.empty() ? "given" : set.camera.sourceDetail);
    d.summary["seed"] = QString::number(set.seed);
    d.summary["mpi_model"] = mpiModelName(set.mpiModel);
    d.summary["target"] = syntheticTargetName(set.target);
    d.summary["input"] = QString::fromStdString(modelInputName(input));
    return d;
}

void appendDataset(Dataset& into, Dataset&& extra)
{
    if (!into.camera.sameGeometry(extra.camera))
        throwUsageError("the datasets to train on together have different cameras (" + std::to_string(into.camera.width) +
                        "x" + std::to_string(into.camera.height) + " vs " + std::to_string(extra.camera.width) + "x" +
                        std::to_string(extra.camera.height) + " or other intrinsics)");
    if (into.input != extra.input)
        throwUsageError("the datasets to train on together have different inputs (" + modelInputName(into.input) +
                        " vs " + modelInputName(extra.input) + ")");
    const int base = int(into.train.size() + into.validation.size());
    for (auto* part : {&extra.train, &extra.validation})
        for (Sample& s : *part)
            s.index += base;
    std::move(extra.train.begin(), extra.train.end(), std::back_inserter(into.train));
    std::move(extra.validation.begin(), extra.validation.end(), std::back_inserter(into.validation));
    into.summary["added"] = extra.summary;
    into.summary["train"] = int(into.train.size());
    into.summary["validation"] = int(into.validation.size());
}

std::vector<DatasetFiles> listReferenceSplit(const std::string& dirPath, const std::string& split)
{
    const QDir dir(QString::fromStdString(dirPath));
    if (!dir.exists())
        throwInputError(dirPath, "no such dataset folder");
    const QString part = QString::fromStdString(split);
    const QDir in(dir.filePath(QStringLiteral("combined_ddd/%1").arg(part)));
    const QDir gt(dir.filePath(QStringLiteral("depth_gt/%1").arg(part)));
    if (!in.exists() || !gt.exists())
        throwInputError(dirPath, "needs combined_ddd/" + split + " and depth_gt/" + split);
    const QStringList names = in.entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
    const QStringList gtNames = gt.entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
    if (names != gtNames)
        throwInputError(gt.absolutePath().toStdString(),
                        "does not hold the same PNG names as " + in.absolutePath().toStdString() + " (" +
                            std::to_string(gtNames.size()) + " vs " + std::to_string(names.size()) + " files)");
    const QDir ab(dir.filePath(QStringLiteral("ab/%1").arg(part)));
    std::vector<DatasetFiles> files;
    for (const QString& name : names)
        files.push_back({in.filePath(name).toStdString(), gt.filePath(name).toStdString(), name.toStdString(),
                         ab.exists(name) ? ab.filePath(name).toStdString() : std::string()});
    return files;
}

CameraModel readDatasetCamera(const std::string& dirPath)
{
    const std::string cameraFile = QDir(QString::fromStdString(dirPath)).filePath("camera.json").toStdString();
    if (!QFileInfo::exists(QString::fromStdString(cameraFile)))
        throwInputError(cameraFile, "missing: the 3D loss needs the camera's intrinsics (a tofmpi camera.json, as "
                                    "'tofmpi export' and the studio's camera dialog write)");
    return readCameraJson(cameraFile);
}

void readDatasetPair(const DatasetFiles& f, const CameraModel& camera, cv::Mat& depth, cv::Mat& groundTruth,
                     cv::Mat* ab)
{
    const cv::Mat in = cv::imread(f.input, cv::IMREAD_UNCHANGED);
    groundTruth = cv::imread(f.groundTruth, cv::IMREAD_UNCHANGED);
    if (in.empty() || in.depth() != CV_16U)
        throwInputError(f.input, "not a 16-bit PNG");
    if (groundTruth.empty() || groundTruth.type() != CV_16UC1)
        throwInputError(f.groundTruth, "not a 1-channel 16-bit PNG");
    if (in.size() != groundTruth.size() || in.cols != camera.width || in.rows != camera.height)
        throwInputError(f.input, "its size does not match its ground truth or camera.json (" +
                                     std::to_string(camera.width) + "x" + std::to_string(camera.height) + ")");
    if (in.channels() == 1)
        depth = in;
    else
        cv::extractChannel(in, depth, 0);
    if (!ab)
        return;
    if (f.ab.empty())
        throwInputError(f.input, "has no AB image beside it (ab/<split>/" + f.name +
                                     "): a depth+ab model needs one per frame (export-dataset writes them "
                                     "from recordings with AB)");
    *ab = cv::imread(f.ab, cv::IMREAD_UNCHANGED);
    if (ab->empty() || ab->type() != CV_16UC1 || ab->size() != depth.size())
        throwInputError(f.ab, "not a 1-channel 16-bit PNG of the depth's size");
}

Dataset loadReferenceDataset(const std::string& dirPath, ModelInput input, const std::function<void(int, int)>& progress)
{
    Dataset d;
    d.input = input;
    d.camera = readDatasetCamera(dirPath);
    const std::vector<DatasetFiles> splits[2] = {listReferenceSplit(dirPath, "train"), listReferenceSplit(dirPath, "test")};
    const int total = int(splits[0].size() + splits[1].size());
    int done = 0;
    for (int k = 0; k < 2; ++k) {
        for (const DatasetFiles& f : splits[k]) {
            cv::Mat depth, gt, ab;
            readDatasetPair(f, d.camera, depth, gt, input == ModelInput::DepthAb ? &ab : nullptr);
            const NormalizedDepth n = normalizeInput(depth, ab, input, f.input);
            Sample s{n.input, n.mask, normalizeLike(gt, n.scaleMm), n.scaleMm, done};
            (k == 0 ? d.train : d.validation).push_back(std::move(s));
            if (progress)
                progress(++done, total);
        }
    }
    if (d.train.empty())
        throwInputError(dirPath, "combined_ddd/train has no PNG");
    d.rays = RayTensors::from(*rayTableFor(d.camera));
    d.summary["source"] = QString::fromStdString(dirPath);
    d.summary["train"] = int(d.train.size());
    d.summary["validation"] = int(d.validation.size());
    d.summary["width"] = d.camera.width;
    d.summary["height"] = d.camera.height;
    d.summary["input"] = QString::fromStdString(modelInputName(input));
    return d;
}

namespace {

torch::Tensor stackOf(const std::vector<const Sample*>& batch, torch::Tensor Sample::*member)
{
    std::vector<torch::Tensor> parts;
    for (const Sample* s : batch)
        parts.push_back(s->*member);
    return torch::cat(parts, 0);
}

RayTensors raysOn(const RayTensors& r, const torch::Device& device)
{
    return {r.x.to(device), r.y.to(device), r.s.to(device)};
}

double evaluate(Fpn& model, const std::vector<Sample>& samples, const RayTensors& rays, const LossParams& loss)
{
    const torch::Device device = deviceOf(*model);
    if (samples.empty())
        return 0;
    torch::NoGradGuard ng;
    model->eval();
    double sum = 0;
    for (const Sample& s : samples) {
        const torch::Tensor input = s.input.to(device), mask = s.mask.to(device);
        const torch::Tensor y = forwardSingle([&](const torch::Tensor& x) { return model->forward(x); }, input);
        const torch::Tensor raw = loss.needsRaw() ? input.narrow(1, 0, 1) * mask : torch::Tensor();
        sum += planarLoss(y * mask, s.target.to(device), rays, loss, raw).item<double>();
    }
    return sum / double(samples.size());
}

void writeCheckpoint(const std::string& path, Fpn& model, torch::optim::Adam& adam, int epochsDone,
                     const TrainParams& p, const QJsonObject& summary, const std::vector<EpochStats>& history)
{
    QJsonObject meta;
    // A bound other than 2 % renames the format, so that a tofmpi from before the option refuses
    // the checkpoint (as it refuses model format 4) instead of running or resuming it at 2 %.
    // Depth-guided upsampling renames it again, for the same reason (-3 was the first, refused since).
    meta["format"] = p.fpn().isGuided()      ? "tofmpi-checkpoint-4"
                     : p.fpn().hasNewBound() ? "tofmpi-checkpoint-2"
                                             : "tofmpi-checkpoint";
    meta["backbone"] = p.backbone;
    meta["head"] = QString::fromStdString(outputHeadName(p.head));
    meta["input"] = QString::fromStdString(modelInputName(p.input));
    if (p.head == OutputHead::Residual)
        meta["residual_scale"] = p.residualScale;
    if (p.fpn().isGuided())
        meta["upsampling"] = QString::fromStdString(upsamplingName(p.upsampling));
    meta["epochs_done"] = epochsDone;
    meta["dataset"] = summary;
    QJsonArray h;
    for (const auto& e : history)
        h.append(QJsonArray{e.epoch, e.trainLoss, e.validationLoss, e.lr, e.seconds});
    meta["history"] = h;
    std::ostringstream out;
    torch::serialize::OutputArchive archive, modelArchive, optimArchive;
    model->save(modelArchive);
    adam.save(optimArchive);
    archive.write("model", modelArchive);
    archive.write("optimizer", optimArchive);
    archive.write("tofmpi_checkpoint", c10::IValue(QJsonDocument(meta).toJson(QJsonDocument::Compact).toStdString()));
    archive.save_to(out);
    const std::string bytes = out.str();
    writeFileAtomically(path, QByteArray(bytes.data(), qsizetype(bytes.size())));
}

} // namespace

std::vector<EpochStats> trainModel(const Dataset& data, const TrainParams& p, const std::string& out,
                                   const std::string& resume,
                                   const std::function<void(const TrainProgress&)>& progress,
                                   const std::function<void(const EpochStats&)>& log, const TrainControl& control)
{
    p.validate();
    const auto started = std::chrono::steady_clock::now();
    if (data.train.empty())
        throwInputError("dataset", "has no training samples");
    if (data.input != p.input)
        throwUsageError("the dataset's inputs are " + modelInputName(data.input) + ", the model asked for takes " +
                        modelInputName(p.input));
    // Weight decay drives unused weights towards zero, into denormal floats, which the CPU
    // computes ~100x slower: epochs of the residual head went from 47 s to 216 s in 13 epochs.
    // Flushed to zero they cost nothing (inference.h).
    flushDenormals();
    torch::manual_seed(p.seed);
    torch::set_num_threads(p.threads);
    const torch::Device device = modelDevice(p.device);
    Fpn model(p.fpn());
    model->to(device);
    const RayTensors rays = raysOn(data.rays, device);
    torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(p.lr)
                                                     .betas({0.9, 0.999})
                                                     .eps(1e-8)
                                                     .weight_decay(p.weightDecay));
    std::vector<EpochStats> history;
    int start = 0;
    if (!resume.empty()) {
        const QByteArray bytes = readWholeFile(resume, std::int64_t(4) << 30);
        torch::serialize::InputArchive archive, modelArchive, optimArchive;
        c10::IValue metaValue;
        try {
            archive.load_from(bytes.constData(), std::size_t(bytes.size()), device);
        } catch (const c10::Error&) {
            throwInputError(resume, "not a tofmpi training checkpoint");
        }
        if (!archive.try_read("tofmpi_checkpoint", metaValue) || !metaValue.isString())
            throwInputError(resume, "not a tofmpi training checkpoint (no checkpoint metadata)");
        // Backbone, head and epoch checked as model loading checks them (model_metadata).
        const ModelMetadata checked = parseCheckpointMetadata(metaValue.toStringRef(), resume);
        const QJsonObject meta = QJsonDocument::fromJson(QByteArray::fromStdString(metaValue.toStringRef())).object();
        if (checked.backbone != p.backbone)
            throwUsageError(resume + ": the checkpoint is a resnet" + std::to_string(checked.backbone) +
                            ", not the resnet" + std::to_string(p.backbone) + " asked for (--backbone)");
        if (checked.head != outputHeadName(p.head))
            throwUsageError(resume + ": the checkpoint has the " + checked.head + " output head, not the " +
                            outputHeadName(p.head) + " head asked for (--head)");
        if (p.head == OutputHead::Residual && checked.residualScale != p.residualScale)
            throwUsageError(resume + ": the checkpoint's residual head is bounded at " +
                            QString::number(checked.residualScale).toStdString() + ", not at the " +
                            QString::number(p.residualScale).toStdString() + " asked for (--residual-scale)");
        if (p.head == OutputHead::Residual && checked.upsampling != p.upsampling)
            throwUsageError(resume + ": the checkpoint's residual head is upsampled " +
                            upsamplingName(checked.upsampling) + ", not " + upsamplingName(p.upsampling) +
                            " as asked for (--upsampling)");
        if (checked.input != p.input)
            throwUsageError(resume + ": the checkpoint's model takes " + modelInputName(checked.input) + ", not the " +
                            modelInputName(p.input) + " asked for (--input)");
        try {
            archive.read("model", modelArchive);
            archive.read("optimizer", optimArchive);
            model->load(modelArchive);
            model->to(device);
            adam.load(optimArchive);
        } catch (const c10::Error& e) {
            throwInputError(resume, std::string("the checkpoint cannot be restored: ") + e.what_without_backtrace());
        }
        start = checked.epochsDone;
        for (const auto& v : meta.value("history").toArray()) {
            const QJsonArray a = v.toArray();
            history.push_back({a[0].toInt(), a[1].toDouble(), a[2].toDouble(), a[3].toDouble(), a[4].toDouble()});
            if (log)
                log(history.back()); // the log restarts from the checkpoint's own history
        }
    }

    std::mt19937_64 rng(p.seed + std::uint64_t(start));
    std::vector<std::size_t> order(data.train.size());
    const auto t0 = std::chrono::steady_clock::now();
    const int steps = int((data.train.size() + std::size_t(p.batch) - 1) / std::size_t(p.batch));
    const std::int64_t fullH = data.rays.s.size(0), fullW = data.rays.s.size(1);
    const bool crop = p.cropWidth > 0 && (p.cropWidth < fullW || p.cropHeight < fullH);
    const std::int64_t cropW = std::min<std::int64_t>(p.cropWidth, fullW), cropH = std::min<std::int64_t>(p.cropHeight, fullH);
    int epochsDone = p.epochs;
    std::string stopped;
    for (int epoch = start; epoch < p.epochs; ++epoch) {
        const double lr = learningRateAt(p, epoch);
        for (auto& group : adam.param_groups())
            static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        std::shuffle(order.begin(), order.end(), rng);
        model->train();
        const auto te = std::chrono::steady_clock::now();
        double sum = 0;
        for (int step = 0; step < steps; ++step) {
            std::vector<const Sample*> batch;
            for (std::size_t k = std::size_t(step) * std::size_t(p.batch);
                 k < std::min(order.size(), std::size_t(step + 1) * std::size_t(p.batch)); ++k)
                batch.push_back(&data.train[order[k]]);
            adam.zero_grad();
            auto x = stackOf(batch, &Sample::input).to(device), m = stackOf(batch, &Sample::mask).to(device),
                 y = stackOf(batch, &Sample::target).to(device);
            RayTensors stepRays = rays;
            if (crop) {
                const std::int64_t oy = std::int64_t(rng() % std::uint64_t(fullH - cropH + 1));
                const std::int64_t ox = std::int64_t(rng() % std::uint64_t(fullW - cropW + 1));
                auto cut = [&](const torch::Tensor& t) { return t.narrow(-2, oy, cropH).narrow(-1, ox, cropW).contiguous(); };
                x = cut(x), m = cut(m), y = cut(y);
                stepRays = {cut(rays.x), cut(rays.y), cut(rays.s)};
            }
            // Channel 0 of the input is the raw depth (inference.h), which the relative losses need.
            const torch::Tensor raw = p.loss.needsRaw() ? x.narrow(1, 0, 1) * m : torch::Tensor();
            const auto loss = planarLoss(model->forward(x) * m, y, stepRays, p.loss, raw);
            const double value = loss.item<double>();
            if (!std::isfinite(value))
                throwInputError("training", "the loss became " + std::to_string(value) + " at epoch " +
                                                std::to_string(epoch) + " (lower --lr or --loss-scale)");
            loss.backward();
            if (p.clipGradNorm > 0)
                torch::nn::utils::clip_grad_norm_(model->parameters(), p.clipGradNorm);
            adam.step();
            sum += value;
            if (progress) {
                const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const double done = double(epoch - start) * steps + step + 1;
                const double total = double(p.epochs - start) * steps;
                progress({epoch + 1, p.epochs, step + 1, steps, sum / (step + 1), elapsed,
                          elapsed / done * (total - done)});
            }
            if (control.cancel && control.cancel()) {
                writeCheckpoint(out + ".ckpt", model, adam, epoch, p, data.summary, history);
                throw Cancelled();
            }
        }
        EpochStats e;
        e.epoch = epoch + 1;
        e.trainLoss = sum / steps;
        e.validationLoss = evaluate(model, data.validation, rays, p.loss);
        e.lr = lr;
        e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - te).count();
        history.push_back(e);
        if (log)
            log(e);
        if (p.checkpointEvery > 0 && (epoch + 1) % p.checkpointEvery == 0 && epoch + 1 < p.epochs)
            writeCheckpoint(out + ".epoch" + std::to_string(epoch + 1) + ".ckpt", model, adam, epoch + 1, p,
                            data.summary, history);
        if (control.stop && control.stop() && epoch + 1 < p.epochs) {
            epochsDone = epoch + 1;
            stopped = "the user after epoch " + std::to_string(epochsDone) + " of " + std::to_string(p.epochs);
            break;
        }
        if (p.maxMinutes > 0 && epoch + 1 < p.epochs) {
            // The next epoch takes about as long as the slowest of the last three.
            double next = 0;
            for (std::size_t k = history.size() >= 3 ? history.size() - 3 : 0; k < history.size(); ++k)
                next = std::max(next, history[k].seconds);
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            if (elapsed + next > 60.0 * p.maxMinutes) {
                epochsDone = epoch + 1;
                stopped = "the time limit (" + std::to_string(int(std::lround(p.maxMinutes * 60))) + " s) after epoch " +
                          std::to_string(epochsDone) + " of " + std::to_string(p.epochs);
                break;
            }
        }
    }
    ModelInfo info;
    info.fpn = p.fpn();
    info.input = p.input;
    QJsonObject training;
    training["dataset"] = data.summary;
    training["epochs"] = epochsDone;
    if (!stopped.empty()) {
        training["epochs_planned"] = p.epochs;
        training["stopped_by"] = QString::fromStdString(stopped);
    }
    training["max_minutes"] = p.maxMinutes;
    training["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    training["batch"] = p.batch;
    if (crop)
        training["crop"] = QString::number(cropW) + "x" + QString::number(cropH);
    training["head"] = QString::fromStdString(outputHeadName(p.head));
    if (p.head == OutputHead::Residual) {
        training["residual_scale"] = p.residualScale;
        training["upsampling"] = QString::fromStdString(upsamplingName(p.upsampling));
    }
    training["input"] = QString::fromStdString(modelInputName(p.input));
    training["lr"] = p.lr;
    training["lr_step"] = p.lrStep;
    training["weight_decay"] = p.weightDecay;
    training["clip_grad_norm"] = p.clipGradNorm;
    training["seed"] = QString::number(p.seed);
    training["loss"] = QString::fromStdString(lossVariantName(p.loss.variant));
    training["loss_scale"] = p.loss.scale;
    if (!history.empty()) {
        training["final_train_loss"] = history.back().trainLoss;
        training["final_validation_loss"] = history.back().validationLoss;
    }
    info.training = training;
    model->to(torch::kCPU); // model files load on any machine
    saveModel(out, model, info);
    // The last checkpoint is kept too, so that training can go on from the final epoch.
    writeCheckpoint(out + ".ckpt", model, adam, epochsDone, p, data.summary, history);
    return history;
}

} // namespace tofmpi
