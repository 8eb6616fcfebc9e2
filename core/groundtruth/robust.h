#pragma once
/// @file robust.h
/// The parts of the robust mode that use the organized image grid: a noise estimate, local
/// surface normals, the MPI-aware refinement of the tight plane and the connectivity filter.
/// They work on a grid of pixel blocks holding the first and second moments of their points,
/// so that a refinement round costs a few thousand operations instead of a pass over the cloud.
///
/// Why the refinement works: multipath only ever lengthens the measured path, so MPI moves
/// floor points away from the camera (to the negative side of a camera-facing plane), and it
/// does so smoothly over the image (near concave corners, and over much of a floor seen at
/// grazing angles). Sensor noise is symmetric and spatially white. Averaging plane residuals
/// over a window of pixels divides the noise by the square root of the point count but keeps
/// the MPI bias, so the undisturbed floor is the camera-side envelope of the window means.
/// The refinement finds that envelope by a high-quantile regression of the window means (it
/// has to touch the least disturbed windows all over the floor, so it neither follows the
/// bias like a plain fit nor collapses into a strip and tilts like a rejection loop), then
/// fits the plane by least squares on the cells whose window lies on it.

#include "groundtruth/plane.h"

#include <opencv2/core/mat.hpp>

#include <array>
#include <memory>
#include <cstdint>
#include <vector>

namespace tofmpi {

/// Relative depth noise (sigma / depth) from second differences along image rows of valid
/// pixels (MAD estimate). Returns 0 when too few pixels.
double estimateRelativeNoise(const cv::Mat& depthMm);

/// Sums of a block's points: count, x, y, z, xx, xy, xz, yy, yz, zz.
struct Moments {
    std::array<double, 10> s{};
    void add(double x, double y, double z)
    {
        s[0] += 1;
        s[1] += x;
        s[2] += y;
        s[3] += z;
        s[4] += x * x;
        s[5] += x * y;
        s[6] += x * z;
        s[7] += y * y;
        s[8] += y * z;
        s[9] += z * z;
    }
    void add(const Moments& o);
    double count() const { return s[0]; }
    Eigen::Vector3d centroid() const { return Eigen::Vector3d(s[1], s[2], s[3]) / s[0]; }
    /// Covariance of the points about their centroid (needs count() >= 1).
    Eigen::Matrix3d covariance() const;
    /// Least-squares plane (normal oriented like `orientLike`); false if degenerate.
    bool plane(const Plane& orientLike, Plane& out) const;
    /// Least-squares plane through the centroid whose normal is `normal`, tilted only along
    /// `tilt` (a unit vector perpendicular to it) when given, else fixed.
    bool heldPlane(const Eigen::Vector3d& normal, const Eigen::Vector3d* tilt, Plane& out) const;
};

/// The division of an image into block x block pixel cells, with a per-pixel cell table.
struct BlockLayout {
    BlockLayout(int width, int height, int block);
    int block, cols, rows;
    std::vector<std::uint32_t> cellOfPixel;
};

/// A shared, cached layout (thread-safe; layouts depend only on the image size and block).
std::shared_ptr<const BlockLayout> blockLayoutFor(int width, int height, int block);

/// Moments of a point subset on the cells of a layout.
class BlockGrid {
public:
    BlockGrid(const PointSet& pts, const std::vector<std::uint32_t>& indices, const BlockLayout& layout);
    int block() const { return layout_.block; }
    int cols() const { return layout_.cols; }
    int rows() const { return layout_.rows; }
    const Moments& at(int bx, int by) const { return cells_[std::size_t(by) * layout_.cols + bx]; }
    std::size_t cellCount() const { return cells_.size(); }
    const Moments& cell(std::size_t i) const { return cells_[i]; }

private:
    const BlockLayout& layout_;
    std::vector<Moments> cells_;
};

/// Per cell of `layout`: whether the local surface normal of the points `indices` (from the
/// centroids of the neighbouring cells) is within maxAngleDeg of `normal`. Cells without
/// enough support pass (the connectivity filter decides about them).
std::vector<std::uint8_t> blockNormalsAgree(const PointSet& pts, const std::vector<std::uint32_t>& indices,
                                            const BlockLayout& layout, const Eigen::Vector3d& normal,
                                            double maxAngleDeg);

/// The points within `threshold` of `plane` whose cell of `layout` is ok, in one branch-free
/// pass. When given: `residuals` receives their signed distances (float n . p + d), `withinMask`
/// (CV_8UC1, the cloud's size, made here) marks every point within `threshold` whatever its
/// cell, and `within` counts those.
RawVector<std::uint32_t> bandInOkCells(const PointSet& pts, const Plane& plane, double threshold,
                                       const BlockLayout& layout, const std::vector<std::uint8_t>& ok,
                                       RawVector<float>* residuals, cv::Mat* withinMask = nullptr,
                                       std::size_t* within = nullptr);

/// The points of `among` (indices into pts) within `threshold` of `plane`, in their order, with
/// their signed distances in `residuals`: bandInOkCells on a subset already judged by cell.
RawVector<std::uint32_t> bandAmong(const PointSet& pts, const RawVector<std::uint32_t>& among, const Plane& plane,
                                   double threshold, RawVector<float>& residuals);

/// The quantile of the window means that the refinement's envelope follows.
constexpr double kEnvelopeQuantile = 0.99;
/// A window whose mean lies more than this many of its noise units beyond the final plane
/// counts as displaced by multipath.
constexpr double kDisplacedNoiseUnits = 5.0;

struct SpatialRefineOutcome {
    Plane plane;
    std::size_t keptPoints = 0; ///< points in the blocks of the final fit
    int rounds = 0;             ///< 1 when the plane was refined, 0 when left as given
    double displacedShare = 0;  ///< of the windows' points: displaced by multipath (see above)
};

/// MPI-aware refinement (see the file comment) of `initial` over the points of `grid`;
/// `sigmaRel` is the relative noise, `windowBlocks` the odd smoothing window in blocks,
/// `rejectSigma` the far-side limit of the final fit's windows, in noise units of the window
/// mean. Without enough windows it returns `initial`; when the final fit keeps fewer than
/// `minKept` points, the envelope itself.
/// With `perpendicularTo` (plumbWallNormals: 1 or 2 wall normals) the plane's normal is held
/// perpendicular to them: the envelope and the final fit tilt only about the one wall's normal,
/// or (two walls) fit only the offset.
SpatialRefineOutcome refinePlaneSpatial(const BlockGrid& grid, const Plane& initial, double sigmaRel,
                                        int windowBlocks, double rejectSigma, std::size_t minKept,
                                        const std::vector<Eigen::Vector3d>& perpendicularTo = {});

/// The feet of vertical surfaces in a floor band: drops from `kept` (indices into pts) the
/// points whose image column rises: the least-squares slope, up the column, of the heights
/// above `floor` of the points two pixels up and down exceeds `riseSigma` times its noise
/// (from `sigmaHeight`, the heights' noise). Returns the number dropped.
constexpr double kFootRiseSigma = 3.0;
std::size_t dropRisingColumns(const PointSet& pts, const Plane& floor, RawVector<std::uint32_t>& kept,
                              double sigmaHeight, double riseSigma);

/// Keeps the 8-connected components of `mask` (CV_8UC1, 0/255) that hold at least
/// `minFraction` of the seed points (indices into pts); clears the others. Returns the number
/// of pixels removed.
std::size_t keepComponentsWithSeeds(cv::Mat& mask, const PointSet& pts,
                                    const std::vector<std::uint32_t>& seeds, double minFraction);

} // namespace tofmpi
