// The real ADSD3500 frame (a flat surface ~35 cm away, radial depth): converted as radial
// depth it is a plane; taken as Z depth it bends into a bowl. A RANSAC plane fit must find
// clearly more inliers with the radial conversion.

#include "geometry/cloud.h"
#include "geometry/presets.h"
#include "io/recording.h"
#include "support/test_support.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

using namespace tofmpi;

namespace {

struct Fit {
    std::size_t points = 0, inliers = 0;
};

Fit fitPlane(const PointCloud& cloud, double thresholdM)
{
    pcl::PointCloud<pcl::PointXYZ>::Ptr pc(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& p : cloud.points)
        if (PointCloud::isValid(p))
            pc->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    // Deterministic: PCL seeds its generators with a constant when `random` is false.
    pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model(
        new pcl::SampleConsensusModelPlane<pcl::PointXYZ>(pc, false));
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, thresholdM);
    ransac.setMaxIterations(500);
    ransac.computeModel();
    std::vector<int> inliers;
    ransac.getInliers(inliers);
    return {pc->size(), inliers.size()};
}

} // namespace

class TestPlaneReal : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void radialConversionGivesAFlatPlane()
    {
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_qmp_512x512_depth.u16");
        const auto rec = openRecording(test::sharedPath("data/real/adsd3500_qmp_512x512_depth.u16"));
        const Frame f = rec->readFrame(0);
        QCOMPARE(f.camera.depthKind, DepthKind::Radial);
        CameraModel asZ = f.camera;
        asZ.depthKind = DepthKind::Z;
        const Fit radial = fitPlane(depthToCloud(f.depth, f.camera), 0.01);
        const Fit z = fitPlane(depthToCloud(f.depth, asZ), 0.01);
        qInfo("plane inliers within 10 mm: radial %zu of %zu, as Z %zu of %zu", radial.inliers,
              radial.points, z.inliers, z.points);
        QCOMPARE(radial.points, z.points);
        QVERIFY(radial.inliers > 0.45 * radial.points);
        QVERIFY2(radial.inliers > 1.5 * z.inliers, "radial depth did not fit clearly better");
    }
};

QTEST_GUILESS_MAIN(TestPlaneReal)
#include "test_plane_real.moc"
