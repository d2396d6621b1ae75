// The trajectory view (seed fig. 3.8/4.9): equal axis scales whatever the shape of the
// stroke or of the widget, the whole path and the uncertainty circle in view, markers at
// the true ends, a centimetre grid, provisional and compensated paths.

#include "ui/widgets/trajectory_view.h"
#include "console_test_support.h"

#include <qcustomplot.h>

#include <QTest>

#include <cmath>

using namespace accelnav;
using accelnav::ui::TrajectoryView;

namespace {

/// A straight stroke of lengthCm at directionDeg, 60 points, with an uncertainty.
dsp::StrokeResult straightStroke(double lengthCm, double directionDeg, double uncertaintyCm)
{
    dsp::StrokeResult r;
    r.index = 4;
    const double a = directionDeg * 3.14159265358979323846 / 180.0;
    for (int k = 0; k < 60; ++k) {
        const double s = dsp::minimumJerkPosition(k / 59.0) * lengthCm / 100.0;
        r.positionNavM.emplace_back(s * std::cos(a), s * std::sin(a), 0.0);
        r.trajectoryTS.push_back(k / 120.0);
    }
    r.displacementM = r.positionNavM.back();
    r.uncertaintyCm = uncertaintyCm;
    return r;
}

/// Replots until the layout has settled (the view corrects its ranges after a layout change).
void settle(TrajectoryView& view)
{
    for (int i = 0; i < 4; ++i) {
        view.plot()->replot(QCustomPlot::rpImmediateRefresh);
        QCoreApplication::processEvents();
    }
}

} // namespace

class TestTrajectoryView final : public QObject {
    Q_OBJECT

private slots:
    void axesHaveEqualScales_data()
    {
        QTest::addColumn<double>("lengthCm");
        QTest::addColumn<double>("directionDeg");
        QTest::addColumn<int>("width");
        QTest::addColumn<int>("height");
        QTest::newRow("3 cm along y, wide widget") << 3.0 << 90.0 << 640 << 360;
        QTest::newRow("3 cm along y, tall widget") << 3.0 << 90.0 << 300 << 700;
        QTest::newRow("12 cm along x, square") << 12.0 << 0.0 << 500 << 500;
        QTest::newRow("5 cm diagonal, wide") << 5.0 << 135.0 << 900 << 300;
        QTest::newRow("1 mm, small") << 0.1 << 30.0 << 260 << 260;
    }

    void axesHaveEqualScales()
    {
        QFETCH(double, lengthCm);
        QFETCH(double, directionDeg);
        QFETCH(int, width);
        QFETCH(int, height);
        TrajectoryView view;
        view.resize(width, height);
        view.show();
        view.showStroke(straightStroke(lengthCm, directionDeg, 0.3));
        settle(view);
        const double sx = view.cmPerPixelX();
        const double sy = view.cmPerPixelY();
        QVERIFY(sx > 0.0 && sy > 0.0);
        // One pixel of rounding in the axis rect: under 1 % for rects over 100 px.
        QVERIFY2(std::abs(sx / sy - 1.0) < 0.01, qPrintable(QStringLiteral("%1 vs %2 cm/px").arg(sx).arg(sy)));
    }

    void pathAndCircleStayInView_data()
    {
        QTest::addColumn<double>("lengthCm");
        QTest::addColumn<double>("directionDeg");
        QTest::addColumn<double>("uncertaintyCm");
        QTest::newRow("short, large uncertainty") << 1.0 << 60.0 << 2.5;
        QTest::newRow("long, backwards") << 15.0 << 200.0 << 0.4;
    }

    void pathAndCircleStayInView()
    {
        QFETCH(double, lengthCm);
        QFETCH(double, directionDeg);
        QFETCH(double, uncertaintyCm);
        TrajectoryView view;
        view.resize(500, 420);
        view.show();
        const dsp::StrokeResult stroke = straightStroke(lengthCm, directionDeg, uncertaintyCm);
        view.showStroke(stroke);
        settle(view);
        const QCPRange x = view.plot()->xAxis->range();
        const QCPRange y = view.plot()->yAxis->range();
        for (const dsp::Vec3& p : stroke.positionNavM) {
            QVERIFY(x.contains(p.x() * 100.0));
            QVERIFY(y.contains(p.y() * 100.0));
        }
        const QPointF end = view.endPointCm();
        QVERIFY(x.contains(end.x() - uncertaintyCm) && x.contains(end.x() + uncertaintyCm));
        QVERIFY(y.contains(end.y() - uncertaintyCm) && y.contains(end.y() + uncertaintyCm));
    }

    void markersAndCircleSitAtTheEnds()
    {
        // A real stroke of the seed's experiment, simulated and estimated.
        const std::vector<dsp::StrokeResult> strokes = test::simulatedStrokes(2, 5);
        QVERIFY(!strokes.empty());
        const dsp::StrokeResult& stroke = strokes.front();
        TrajectoryView view;
        view.resize(400, 400);
        view.show();
        view.showStroke(stroke);
        settle(view);
        QVERIFY(view.hasStroke());
        QVERIFY(!view.isProvisional());
        QCOMPARE(view.pathPointCount(), static_cast<int>(stroke.positionNavM.size()));
        QCOMPARE(view.endPointCm().x(), stroke.positionNavM.back().x() * 100.0);
        QCOMPARE(view.endPointCm().y(), stroke.positionNavM.back().y() * 100.0);
        QCOMPARE(view.uncertaintyRadiusCm(), stroke.uncertaintyCm);
        // The simulated strokes are 3 cm along y (docs/simulator.md §2): the end point says so within
        // the estimator's error on this stroke.
        QVERIFY2(std::abs(view.endPointCm().y() - 3.0) < 1.0, qPrintable(QString::number(view.endPointCm().y())));
        // The circle item spans the end point ± the radius.
        QCPItemEllipse* circle = nullptr;
        for (int i = 0; i < view.plot()->itemCount(); ++i)
            if (auto* e = qobject_cast<QCPItemEllipse*>(view.plot()->item(i)))
                circle = e;
        QVERIFY(circle != nullptr && circle->visible());
        QCOMPARE(circle->topLeft->coords().x(), view.endPointCm().x() - stroke.uncertaintyCm);
        QCOMPARE(circle->bottomRight->coords().y(), view.endPointCm().y() - stroke.uncertaintyCm);
    }

    void gridIsInCentimetres()
    {
        TrajectoryView view;
        view.resize(500, 500);
        view.show();
        view.showStroke(straightStroke(3.0, 90.0, 0.2));
        settle(view);
        for (QCPAxis* axis : {view.plot()->xAxis, view.plot()->yAxis}) {
            const QVector<double> ticks = axis->tickVector();
            QVERIFY(ticks.size() >= 3);
            for (double t : ticks)
                QVERIFY2(std::abs(t - std::round(t)) < 1e-9, qPrintable(QString::number(t)));
            QCOMPARE(ticks[1] - ticks[0], 1.0);
        }
    }

    void provisionalPathGivesWayToTheCompensatedOne()
    {
        TrajectoryView view;
        view.resize(400, 400);
        view.show();
        dsp::StrokeResult provisional = straightStroke(2.0, 80.0, 0.0);
        provisional.positionNavM.resize(25);
        view.showProvisional(provisional);
        settle(view);
        QVERIFY(view.isProvisional());
        QVERIFY(!view.hasStroke());
        QCOMPARE(view.pathPointCount(), 25);
        QCOMPARE(view.uncertaintyRadiusCm(), 0.0);
        view.showStroke(straightStroke(3.0, 90.0, 0.25));
        QVERIFY(view.hasStroke());
        QVERIFY(!view.isProvisional());
        QCOMPARE(view.pathPointCount(), 60);
        QCOMPARE(view.uncertaintyRadiusCm(), 0.25);
        view.clear();
        QVERIFY(!view.hasStroke());
        QCOMPARE(view.pathPointCount(), 0);
    }
};

QTEST_MAIN(TestTrajectoryView)
#include "tst_trajectory_view.moc"
