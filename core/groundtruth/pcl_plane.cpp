#include "groundtruth/pcl_plane.h"

#include <pcl/pcl_config.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

#include <cmath>

namespace tofmpi {

namespace {
/// The perpendicular-plane model with its sample generator seeded by us.
class SeededPerpendicularPlane : public pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ> {
public:
    SeededPerpendicularPlane(const PointCloudConstPtr& cloud, std::uint64_t seed)
        : pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>(cloud, false)
    {
        rng_alg_.seed(static_cast<unsigned>(seed ^ (seed >> 32)));
    }
};
/// RANSAC that tells how many iterations it ran.
class CountingRansac : public pcl::RandomSampleConsensus<pcl::PointXYZ> {
public:
    using pcl::RandomSampleConsensus<pcl::PointXYZ>::RandomSampleConsensus;
    int iterationsRun() const { return iterations_; }
};
} // namespace

PclPlaneOutcome pclPerpendicularPlane(const PointSet& pts, double threshold, const Eigen::Vector3d& axis,
                                      double angleDeg, int maxIterations, double probability,
                                      std::uint64_t seed)
{
    PclPlaneOutcome out;
    if (pts.size() < 3)
        return out;
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
        (*cloud)[i] = pcl::PointXYZ(pts.x[i], pts.y[i], pts.z[i]);
    auto model = std::make_shared<SeededPerpendicularPlane>(cloud, seed);
    const Eigen::Vector3d a = axis.normalized();
    model->setAxis(Eigen::Vector3f(float(a.x()), float(a.y()), float(a.z())));
    model->setEpsAngle(angleDeg * M_PI / 180.0);
    CountingRansac ransac(model, threshold);
    ransac.setMaxIterations(maxIterations);
    ransac.setProbability(probability);
    if (!ransac.computeModel())
        return out;
    pcl::Indices inliers;
    ransac.getInliers(inliers);
    Eigen::VectorXf coeff, refined;
    ransac.getModelCoefficients(coeff);
    if (coeff.size() != 4 || inliers.size() < 3)
        return out;
    model->optimizeModelCoefficients(inliers, coeff, refined);
    model->selectWithinDistance(refined, threshold, inliers);
    out.iterations = ransac.iterationsRun();
    Eigen::Vector3d n(refined[0], refined[1], refined[2]);
    const double len = n.norm();
    if (!(len > 0) || inliers.size() < 3)
        return out;
    out.plane.normal = n / len;
    out.plane.d = refined[3] / len;
    out.inliers.assign(inliers.begin(), inliers.end());
    out.found = true;
    return out;
}

std::string pclVersion() { return "PCL " PCL_VERSION_PRETTY; }

} // namespace tofmpi
