#pragma once

// Small shared pieces of the acquisition tests: simulator settings that keep the runs short,
// a unique link path per test, and collecting what a controller emits.

#include "acquisition/acquisition_controller.h"
#include "acquisition/live_types.h"
#include "dsp/simulator.h"
#include "dsp/stroke_pipeline.h"

#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

#include <vector>

/// QCOMPARE for link states (QTest cannot print them: the namespace's toString returns a QString).
#define ACCELNAV_COMPARE_STATE(actual, expected)                                                                      \
    QVERIFY2((actual) == (expected),                                                                                 \
             qPrintable(QStringLiteral("state %1, expected %2")                                                      \
                            .arg(::accelnav::acquisition::toString(actual), ::accelnav::acquisition::toString(expected))))

namespace accelnav::testing {

/// The seed's experiment (docs/simulator.md §2) with a fixed number of strokes and a short rest jitter.
[[nodiscard]] inline dsp::SimulatorSettings shortSimulation(int strokes, std::uint64_t seed = 11)
{
    dsp::SimulatorSettings s;
    s.seed = seed;
    s.strokes = strokes;
    return s;
}

/// A link path inside dir, unique in this process and over concurrent test processes.
[[nodiscard]] inline std::string linkPathIn(const QTemporaryDir& dir, const char* name)
{
    return dir.filePath(QStringLiteral("%1-%2").arg(QString::fromLatin1(name)).arg(::getpid())).toStdString();
}

/// Everything an AcquisitionController emitted, gathered on the test's thread.
struct ControllerLog {
    std::vector<acquisition::LinkHealth> health;
    std::vector<dsp::StrokeResult> strokes;
    std::vector<acquisition::RecorderStatus> recorder;
    std::size_t blocks = 0;
    std::size_t blockSamples = 0;
    std::size_t blocksInStroke = 0;
    std::size_t blocksWithTrajectory = 0;
    std::size_t emptyBlocks = 0;
    bool stopped = false;

    void attach(acquisition::AcquisitionController& controller, QObject* context)
    {
        QObject::connect(&controller, &acquisition::AcquisitionController::linkHealthChanged, context,
                         [this](const acquisition::LinkHealth& h) { health.push_back(h); });
        QObject::connect(&controller, &acquisition::AcquisitionController::strokeFinished, context,
                         [this](const dsp::StrokeResult& r) { strokes.push_back(r); });
        QObject::connect(&controller, &acquisition::AcquisitionController::recorderStatusChanged, context,
                         [this](const acquisition::RecorderStatus& s) { recorder.push_back(s); });
        QObject::connect(&controller, &acquisition::AcquisitionController::blockReady, context,
                         [this](const acquisition::LiveBlock& b) {
                             ++blocks;
                             blockSamples += b.tS.size();
                             if (b.tS.empty())
                                 ++emptyBlocks;
                             if (b.inStroke)
                                 ++blocksInStroke;
                             if (b.provisional && !b.provisional->positionNavM.empty())
                                 ++blocksWithTrajectory;
                             lastBlockHealth = b.health;
                         });
        QObject::connect(&controller, &acquisition::AcquisitionController::stopped, context,
                         [this] { stopped = true; });
    }

    /// True if the link went through `state` at some point.
    [[nodiscard]] bool saw(acquisition::LinkHealth::State state) const
    {
        for (const acquisition::LinkHealth& h : health)
            if (h.state == state)
                return true;
        return false;
    }
    /// Index of the first report of `state` at or after `from`, or −1.
    [[nodiscard]] long indexOf(acquisition::LinkHealth::State state, std::size_t from = 0) const
    {
        for (std::size_t i = from; i < health.size(); ++i)
            if (health[i].state == state)
                return static_cast<long>(i);
        return -1;
    }
    [[nodiscard]] acquisition::LinkHealth::State state() const
    {
        return health.empty() ? acquisition::LinkHealth::State::Stopped : health.back().state;
    }

    acquisition::LinkHealth lastBlockHealth;
};

/// The strokes StrokePipeline gives for samples, finish() included.
[[nodiscard]] inline std::vector<dsp::StrokeResult> strokesOf(const std::vector<dsp::Sample>& samples,
                                                              const dsp::PipelineSettings& settings,
                                                              const dsp::Calibration& calibration)
{
    dsp::StrokePipeline pipeline(settings, calibration);
    std::vector<dsp::StrokeResult> out;
    for (const dsp::Sample& s : samples)
        if (std::optional<dsp::StrokeResult> r = pipeline.push(s))
            out.push_back(std::move(*r));
    if (std::optional<dsp::StrokeResult> r = pipeline.finish())
        out.push_back(std::move(*r));
    return out;
}

} // namespace accelnav::testing
