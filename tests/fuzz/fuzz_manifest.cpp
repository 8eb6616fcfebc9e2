// Fuzz target of what --resume and tofmpi merge read back: batch manifests and (first byte
// odd) run journals.

#include "fuzz_support.h"

#include "batch/manifest.h"
#include "batch/slurm.h"

using namespace tofmpi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    const std::string path = fuzz::scratchFile(data + 1, size - 1, data[0] & 1 ? ".journal" : ".manifest.json");
    fuzz::onlyErrors([&] {
        if (data[0] & 1) {
            QJsonObject identity;
            identity["command"] = "export-dataset";
            RunJournal journal(path, identity, true);
            (void)journal.earlier().size();
        } else {
            const QJsonObject m = readManifest(path);
            (void)manifestEntries(m);
            const QJsonObject slurm = slurmRecordOf(m, path); // what merge reports
            (void)describeSlurmReport(slurmReport({{1, slurm}}, 2));
        }
    });
    return 0;
}
