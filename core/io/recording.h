#pragma once
/// @file recording.h
/// Opening recordings: format detection from the content, a frame index built at open time
/// (memory-mapped, no frame is read), constant-time random access to any frame.

#include "io/frame.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tofmpi {

enum class Format {
    Auto,
    AdiBin,       ///< ToF SDK v5-v6 `.bin` (128-byte metadata per frame)
    AditofA0,     ///< aditof-demo v1.x: 12-byte header, 640x960 block (depth + IR)
    AditofA0Depth,///< aditof-demo v2.0.0: 12-byte header, depth only
    AditofA1a,    ///< aditof-demo v2.0.1: 77-byte header, depth only
    AditofA1b,    ///< aditof-demo v3.x: 86-byte header, depth + IR (+ RGB)
    RawPlane,     ///< headerless planes of a given width, height and type
    PngFolder,    ///< folder of 16-bit PNG depth images (or one PNG file)
    Pcd,          ///< PCD point cloud (organized, or unorganized with a given size)
    Interleaved,  ///< ADSD3500 interleaved depth/confidence/AB dumps (no header)
    Adcam,        ///< libaditof / ADCAM `.adcam` stream recordings
    RosBin,       ///< ADI ROS packages' `.bin` video (header, camera info, depth + AB pairs)
    Ros1Bag,      ///< ROS 1 bag (sensor_msgs/Image depth, CameraInfo, AB/IR, PointCloud2)
    Ros2Bag,      ///< rosbag2: a folder with metadata.yaml (sqlite3 or mcap storage), or a .db3
    Mcap,         ///< a single MCAP file (ROS 2 CDR or ROS 1 messages)
    Fsf,          ///< FSF (Frame Storage Format) of ADI's ToF viewer v2.1-v4.1
    ViewerRaw,    ///< the ToF viewer's `.raw` (12-byte header, AB then depth)
};

std::string formatName(Format f);
/// Parses a name as printed by formatName ("adi-bin", "aditof-a1b", "raw", "png", "pcd"...).
Format parseFormat(const std::string& name);
/// All names accepted by parseFormat, comma separated.
std::string formatNames();

/// Plane type of headerless raw files.
enum class RawPlaneType { Depth, Ab, Confidence, Xyz };
RawPlaneType parseRawPlaneType(const std::string& name);

/// How to open a recording. Everything is optional; the defaults detect what they can.
struct OpenOptions {
    Format format = Format::Auto;
    int width = 0, height = 0;                   ///< raw planes, unorganized PCD
    RawPlaneType rawType = RawPlaneType::Depth;  ///< raw planes
    std::optional<CameraModel> camera;           ///< user intrinsics (source User)
    std::string cameraPreset;                    ///< preset name instead of detection
    std::optional<DepthKind> depthKind;          ///< override the detected depth kind
    double pcdUnitMetres = 1.0;                  ///< PCD coordinates times this = metres
    std::string interleavedPacking;              ///< interleaved dumps: "16-8-16" (default) ...
    int abShiftPx = -1;                          ///< interleaved dumps: AB displacement to undo; -1 auto
    std::string topic;                           ///< ROS recordings: the depth topic ("" = choose)
};

struct RecordingInfo {
    std::string path;
    Format format = Format::Auto;
    std::string formatDetail;      ///< e.g. "aditof-demo v3 (86-byte header)"
    int frames = 0;
    int width = 0, height = 0;     ///< of the first frame
    std::vector<std::string> planes; ///< "depth", "ab", "ir", "confidence", "xyz", "points", "rgb"
    CameraModel camera;            ///< of the first frame
    std::vector<std::string> warnings; ///< e.g. truncated tail ignored
    std::map<std::string, std::string> header; ///< format-specific header fields for display
    std::string topic;             ///< ROS recordings: the depth topic read
    std::uint64_t bytes = 0;
};

class Recording {
public:
    virtual ~Recording() = default;
    const RecordingInfo& info() const { return info_; }
    int frameCount() const { return info_.frames; }
    /// Reads frame `index` (0-based); const and safe to call from several threads at once
    /// (readers keep no mutable state: files are memory-mapped or opened per call). Throws Error(InvalidInput) for an index out of range or
    /// a frame whose content is inconsistent (the message names file, frame and offset).
    Frame readFrame(int index) const;

protected:
    virtual Frame readFrameImpl(int index) const = 0;
    /// Called by readers once the header is known: fixes the recording camera from user
    /// options, the sidecar, the header, or presets, and records the source.
    void resolveCamera(const OpenOptions& options, const std::optional<CameraModel>& headerCamera,
                       DepthKind formatDepthKind);
    /// For formats with an XYZ plane or points: estimate intrinsics from the first frame when
    /// nothing better (user, sidecar, header) is known.
    void refineCameraFromFrame(const Frame& first, const OpenOptions& options);
    /// Camera for a frame of another size than the first (metadata can change per frame).
    CameraModel cameraFor(int width, int height) const;

    RecordingInfo info_;
};

/// Opens a recording. Throws Error(InvalidInput) when the file is missing, of unknown format,
/// or damaged before the first whole frame; a damaged tail after whole frames opens those
/// frames and adds a warning to info().warnings.
std::unique_ptr<Recording> openRecording(const std::string& path, const OpenOptions& options = {});

/// Detects the format from the content (and, for folders, the files inside): every reader of
/// the table in reader_table.h sniffs it, the most confident wins.
Format detectFormat(const std::string& path);

} // namespace tofmpi
