#include "model_options.h"

#include "common/error.h"

#include <cstdio>

namespace tofmpi::cli {

void addModelOptions(Args& args)
{
    args.option("model", "MODEL", "a model written by 'tofmpi train', a training checkpoint, or a TorchScript file")
        .option("threads", "N", "CPU threads", "2")
        .option("device", "auto|cpu|cuda", "where to run the model (auto: CUDA when this libtorch has it)", "auto");
}

CorrectionModel loadModelOption(const Args& args)
{
    if (!args.has("model"))
        throwUsageError("--model MODEL is required");
    torch::set_num_threads(int(args.integer("threads", 1, 256)));
    return CorrectionModel::load(args.str("model"), modelDevice(args.str("device")));
}

std::vector<CorrectionModel> loadModelOptions(const Args& args)
{
    if (!args.has("model"))
        throwUsageError("--model MODEL is required");
    torch::set_num_threads(int(args.integer("threads", 1, 256)));
    std::vector<CorrectionModel> models;
    for (const std::string& path : args.all("model"))
        models.push_back(CorrectionModel::load(path, modelDevice(args.str("device"))));
    return models;
}

void parseSizeOption(const Args& args, int& width, int& height)
{
    if (std::sscanf(args.str("size").c_str(), "%dx%d", &width, &height) != 2)
        throwUsageError("--size must be WxH, e.g. 320x240");
}

} // namespace tofmpi::cli
