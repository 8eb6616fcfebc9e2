#include "model_options.h"

#include "common/error.h"

#include <cstdio>

namespace tofmpi::cli {

void addModelOptions(Args& args)
{
    args.option("model", "MODEL", "a model written by 'tofmpi train', a training checkpoint, or a TorchScript file")
        .option("threads", "N", "CPU threads", "2")
        .option("device", "auto|cpu|cuda", "where to run the model (auto: CUDA when this libtorch has it)", "auto")
        .option("precision", "fp32|bf16",
                "bf16: the network in bfloat16, about twice as fast on a CPU with native bfloat16 (avx512_bf16);\n"
                "residual-head models only, the output differs from fp32 by about 0.1 mm (README)", "fp32");
}

CorrectionModel loadModelOption(const Args& args)
{
    if (!args.has("model"))
        throwUsageError("--model MODEL is required");
    torch::set_num_threads(int(args.integer("threads", 1, 256)));
    CorrectionModel m = CorrectionModel::load(args.str("model"), modelDevice(args.str("device")));
    m.setPrecision(parseInferencePrecision(args.str("precision")));
    return m;
}

std::vector<CorrectionModel> loadModelOptions(const Args& args)
{
    if (!args.has("model"))
        throwUsageError("--model MODEL is required");
    torch::set_num_threads(int(args.integer("threads", 1, 256)));
    std::vector<CorrectionModel> models;
    const InferencePrecision precision = parseInferencePrecision(args.str("precision"));
    for (const std::string& path : args.all("model")) {
        models.push_back(CorrectionModel::load(path, modelDevice(args.str("device"))));
        models.back().setPrecision(precision);
    }
    return models;
}

void parseSizeOption(const Args& args, int& width, int& height)
{
    if (std::sscanf(args.str("size").c_str(), "%dx%d", &width, &height) != 2)
        throwUsageError("--size must be WxH, e.g. 320x240");
}

} // namespace tofmpi::cli
