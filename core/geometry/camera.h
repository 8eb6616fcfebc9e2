#pragma once
/// @file camera.h
/// Camera model of a ToF frame: pinhole intrinsics, lens distortion, and the kind of depth the
/// sensor reports. Pixel coordinates are OpenCV's: integer pixel indices are pixel centres,
/// +X right, +Y down, +Z forward.

#include <array>
#include <string>

namespace tofmpi {

/// Lens distortion model, coefficients in OpenCV order.
enum class DistortionModel {
    None,         ///< no distortion
    BrownConrady, ///< k1 k2 p1 p2 k3
    Rational,     ///< k1 k2 p1 p2 k3 k4 k5 k6
};

struct Distortion {
    DistortionModel model = DistortionModel::None;
    /// OpenCV order: k1 k2 p1 p2 k3 k4 k5 k6 (unused entries are 0).
    std::array<double, 8> coeffs{};
    bool isZero() const;
};

struct Intrinsics {
    double fx = 0, fy = 0, cx = 0, cy = 0;
    /// Finite, positive focal lengths, finite principal point.
    bool valid() const;
};

/// What a depth pixel measures.
enum class DepthKind {
    Z,      ///< distance along the optical axis (aditof-demo, PNG datasets)
    Radial, ///< distance along the pixel's ray (ADSD3500 / ToF SDK v5-v6)
};

/// Where the intrinsics of a frame came from, in increasing order of trust.
enum class IntrinsicsSource {
    None,        ///< nothing known
    Preset,      ///< a named nominal preset chosen from the image size / format
    Estimated,   ///< least squares from the frame's XYZ plane or points
    Header,      ///< stored in the recording header
    Sidecar,     ///< JSON sidecar next to the recording
    User,        ///< given on the command line or in the GUI
};

struct CameraModel {
    int width = 0, height = 0;
    Intrinsics K;
    Distortion distortion;
    /// Undistort pixel coordinates when back-projecting. False keeps the coefficients as
    /// metadata only (aditof-demo depth from SDK v3.1 is already undistorted).
    bool undistort = true;
    DepthKind depthKind = DepthKind::Z;
    IntrinsicsSource source = IntrinsicsSource::None;
    /// Human-readable detail: preset name, sidecar path, estimate residual...
    std::string sourceDetail;

    bool valid() const { return width > 0 && height > 0 && K.valid(); }
    /// True if back-projection needs iterative undistortion.
    bool usesDistortion() const { return undistort && !distortion.isZero(); }
    /// Same intrinsics, scaled to another image size (principal point scaled about pixel
    /// centres). Used for preset adaptation.
    CameraModel scaledTo(int newWidth, int newHeight) const;
    /// Compares everything that changes back-projection.
    bool sameGeometry(const CameraModel& other) const;
};

std::string distortionModelName(DistortionModel m);
std::string depthKindName(DepthKind k);
std::string intrinsicsSourceName(IntrinsicsSource s);
/// Parse "z" / "radial" (case-insensitive); throws Error(Usage) otherwise.
DepthKind parseDepthKind(const std::string& text);
/// Parse "none" / "brown" / "rational"; throws Error(Usage) otherwise.
DistortionModel parseDistortionModel(const std::string& text);

/// Checks that a camera is usable for back-projection; throws Error(InvalidInput) naming
/// `context` (a file name) and the bad value otherwise.
void validateCamera(const CameraModel& cam, const std::string& context);

} // namespace tofmpi
