// Fuzz target of the metadata stored in model files and training checkpoints (the first byte
// picks which parser), the JSON text that model_file.cpp checks before it builds a model.

#include "fuzz_support.h"

#include "model/model_metadata.h"

using namespace tofmpi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    fuzz::onlyErrors([&] {
        if (data[0] & 1)
            (void)parseCheckpointMetadata(text, "model.ckpt");
        else
            (void)parseModelMetadata(text, "model.tofmpi", 1);
    });
    return 0;
}
