#include "cli/commands.h"

#include "common/error.h"
#include "io/export.h"

#include <iostream>

namespace tofmpi::cli {

int runExport(const std::vector<std::string>& argv)
{
    Args a("tofmpi export", "Write frames of a recording as 16-bit PNG depth (mm), organized PCD,\n"
                            "PLY of the valid points (metres) or NumPy arrays, plus camera.json.");
    a.positional("FILE", "recording file, PNG folder or PCD file")
        .option("frames", "A-B", "frames to export: N, A-B, A-, -B or all", "all")
        .option("to", "DIR", "output folder (created if missing)")
        .option("as", "FORMAT", "png16, pcd, ply or npy", "png16")
        .flag("quiet", "print nothing but errors");
    addOpenOptions(a);
    a.epilog("Files: frame_NNNNN.png | .pcd | .ply, or frame_NNNNN_depth.npy (float32 mm) and\n"
             "frame_NNNNN_xyz.npy (float32 m, HxWx3); NNNNN is the frame index.\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    if (!a.has("to"))
        throw Error(ErrorCode::Usage, "tofmpi export: --to DIR is required");
    ExportParams p;
    p.format = parseExportFormat(a.str("as"));
    p.outDir = a.str("to");
    const auto rec = openForCli(a.positionalValue("FILE"), a);
    p.frames = parseFrameRange(a.str("frames"), rec->frameCount());
    const bool quiet = a.has("quiet");
    const ExportResult r = exportFrames(*rec, p, [&](int done, int total) {
        if (!quiet)
            std::cerr << "\rexported " << done << "/" << total << std::flush;
    });
    if (!quiet)
        std::cerr << "\n" << r.framesWritten << " frames written to " << p.outDir << "\n";
    return 0;
}

} // namespace tofmpi::cli
