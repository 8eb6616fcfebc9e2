#pragma once
/// @file model_options.h
/// Options shared by the libtorch commands (predict, eval; train takes --size and --threads).

#include "cli/args.h"
#include "model/model_file.h"

namespace tofmpi::cli {

/// --model MODEL, --threads N and --device auto|cpu|cuda.
void addModelOptions(Args& args);
/// Sets libtorch's threads and loads --model onto --device; throws Error naming the problem.
CorrectionModel loadModelOption(const Args& args);
/// The same for every --model given (eval compares several), in order.
std::vector<CorrectionModel> loadModelOptions(const Args& args);
/// --size WxH; throws Error(Usage) when it is not two numbers.
void parseSizeOption(const Args& args, int& width, int& height);

} // namespace tofmpi::cli
