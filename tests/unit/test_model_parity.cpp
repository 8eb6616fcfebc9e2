// The C++ FPN against the reference architecture in PyTorch (app/tools/tofmpi-fpn.py, run with
// Debian's python3-torch): a randomly initialized reference model is traced to TorchScript and
// saved as a state dict; the TorchScript file run from C++, and the C++ FPN loaded with the
// state dict, must both give the PyTorch output within 1e-4. Skips (with the reason) when
// python3-torch is missing.

#include "model/fpn.h"
#include "model/inference.h"
#include "model/model_file.h"

#include "support/test_support.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace {
torch::Tensor readFloats(const QString& path, std::vector<std::int64_t> shape)
{
    const QByteArray bytes = test::readBytes(path.toStdString());
    std::int64_t n = 1;
    for (auto s : shape)
        n *= s;
    if (bytes.size() != n * 4)
        return {};
    return torch::from_blob(const_cast<char*>(bytes.constData()), shape, torch::kFloat32).clone();
}
} // namespace

class TestModelParity : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private Q_SLOTS:
    void againstPyTorch_data()
    {
        QTest::addColumn<int>("backbone");
        QTest::addColumn<int>("width");
        QTest::addColumn<int>("height");
        QTest::addColumn<QString>("input");
        QTest::newRow("resnet18 96x64") << 18 << 96 << 64 << "random";
        QTest::newRow("resnet50 128x64") << 50 << 128 << 64 << "random"; // multiples of 32: no padding
        QTest::newRow("resnet18 96x64 depth") << 18 << 96 << 64 << "depth";
        QTest::newRow("resnet18 96x64 depth+ab") << 18 << 96 << 64 << "depth+ab";
    }

    void againstPyTorch()
    {
        QFETCH(int, backbone);
        QFETCH(int, width);
        QFETCH(int, height);
        QFETCH(QString, input);
        QProcess probe;
        probe.start(TOFMPI_PYTHON, {"-c", "import torch"});
        if (!probe.waitForFinished(60000) || probe.exitCode() != 0)
            QSKIP("python3-torch is not installed (apt-get install python3-torch): no PyTorch to compare with");
        const QString dir = tmp_.filePath(QString("r%1-%2").arg(backbone).arg(input == "depth+ab" ? "ab" : input));
        QProcess py;
        py.start(TOFMPI_PYTHON, {TOFMPI_FPN_SCRIPT, "parity", dir, "--backbone", QString::number(backbone),
                                 "--width", QString::number(width), "--height", QString::number(height),
                                 "--input", input});
        QVERIFY(py.waitForFinished(300000));
        QVERIFY2(py.exitCode() == 0, py.readAllStandardError().constData());
        torch::set_num_threads(2);
        const auto x = readFloats(dir + "/input.f32", {1, 3, height, width});
        const auto y = readFloats(dir + "/output.f32", {1, 1, height, width});
        QVERIFY(x.defined() && y.defined());
        if (input != "random") {
            // tofmpi's input from the same depth and AB is the script's.
            const auto depth = readFloats(dir + "/depth.f32", {height, width});
            const auto ab = readFloats(dir + "/ab.f32", {height, width});
            QVERIFY(depth.defined() && ab.defined());
            const cv::Mat d(height, width, CV_32FC1, depth.data_ptr<float>()), a(height, width, CV_32FC1, ab.data_ptr<float>());
            const NormalizedDepth n = normalizeInput(d, a, input == "depth+ab" ? ModelInput::DepthAb : ModelInput::Depth,
                                                     "parity input");
            const double dx = (n.input - x).abs().max().item<double>();
            qInfo("%s input: tofmpi vs make_input: max |diff| %.2e", qPrintable(input), dx);
            QVERIFY(dx < 1e-5);
            if (input == "depth+ab")
                QVERIFY((x.select(1, 2) - x.select(1, 0)).abs().max().item<double>() > 0.1); // AB is there
        }

        // TorchScript from C++.
        CorrectionModel script = CorrectionModel::load((dir + "/model.pt").toStdString());
        QVERIFY(script.isTorchScript());
        torch::Tensor ys;
        {
            torch::InferenceMode guard;
            ys = script.forward(x);
        }
        // (A traced model runs at its traced size; padding is a no-op when it is a multiple of 32.)
        if (ys.sizes() == y.sizes()) {
            const double d = (ys - y).abs().max().item<double>();
            qInfo("resnet%d %dx%d: TorchScript from C++ vs PyTorch: max |diff| %.2e", backbone, width, height, d);
            QVERIFY(d < 1e-4);
        }

        // The C++ FPN with the PyTorch weights: the same architecture.
        Fpn fpn(FpnConfig{backbone});
        loadStateDict(fpn, (dir + "/state_dict.pth").toStdString());
        fpn->eval();
        torch::Tensor yc;
        {
            torch::InferenceMode guard;
            yc = fpn->forward(x);
        }
        QCOMPARE(yc.sizes(), y.sizes());
        const double d = (yc - y).abs().max().item<double>();
        qInfo("resnet%d %dx%d: C++ FPN with the state dict vs PyTorch: max |diff| %.2e (output mean %.4f)", backbone,
              width, height, d, y.mean().item<double>());
        QVERIFY2(d < 1e-4, qPrintable(QString("max difference %1").arg(d)));

        // A state dict of another backbone is refused, naming the file and the tensor.
        Fpn other(FpnConfig{backbone == 18 ? 34 : 18});
        const std::string e = errorOf([&] { loadStateDict(other, (dir + "/state_dict.pth").toStdString()); });
        QVERIFY2(e.find("state_dict.pth") != std::string::npos, e.c_str());
    }
};

QTEST_GUILESS_MAIN(TestModelParity)
#include "test_model_parity.moc"
