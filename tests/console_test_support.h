#pragma once

// Shared by the console's tests: simulated raw samples of a hand-held pointer (poses,
// wobbles, slow turns), real strokes from the simulator through the pipeline, and a
// settings store of the test's own.

#include "dsp/calibration.h"
#include "dsp/pipeline_settings.h"
#include "dsp/simulator.h"
#include "dsp/stroke_pipeline.h"
#include "dsp/types.h"

#include <QSettings>
#include <QTemporaryDir>

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

namespace accelnav::test {

/// Raw readings of a device (raw = M·f + b) for a specific force given as a function of
/// time, with white noise and the ZSTAR3's 64 counts/g quantisation.
class RawSignal {
public:
    explicit RawSignal(const dsp::DeviceErrors& device = {}, std::uint64_t seed = 7, double noiseMg = 4.0,
                       double countsPerG = 64.0, double rateHz = 120.0)
        : m_device(device), m_rng(seed), m_noise(0.0, noiseMg / 1000.0), m_countsPerG(countsPerG), m_rateHz(rateHz)
    {
    }

    /// Appends durationS of samples of forceAt(t) (t from the start of this call, in g).
    void add(std::vector<dsp::Sample>& out, double durationS, const std::function<dsp::Vec3(double)>& forceAt)
    {
        const auto n = static_cast<std::size_t>(std::llround(durationS * m_rateHz));
        for (std::size_t k = 0; k < n; ++k) {
            const double local = static_cast<double>(k) / m_rateHz;
            const dsp::Vec3 f = forceAt(local);
            const dsp::Vec3 noise(m_noise(m_rng), m_noise(m_rng), m_noise(m_rng));
            dsp::Sample s;
            s.tS = static_cast<double>(m_index++) / m_rateHz;
            s.accelG = dsp::quantiseReading(m_device.sensorMatrix * f + m_device.biasG + noise, m_countsPerG, 2.0);
            out.push_back(s);
        }
    }

    /// Held still with gravity along `upBody` (a unit vector in the body frame).
    void hold(std::vector<dsp::Sample>& out, const dsp::Vec3& upBody, double durationS)
    {
        const dsp::Vec3 f = upBody.normalized();
        add(out, durationS, [f](double) { return f; });
    }

    /// A smooth turn from one orientation to another.
    void turn(std::vector<dsp::Sample>& out, const dsp::Vec3& from, const dsp::Vec3& to, double durationS)
    {
        const dsp::Vec3 a = from.normalized();
        const dsp::Vec3 b = to.normalized();
        add(out, durationS, [a, b, durationS](double t) {
            const double s = dsp::minimumJerkPosition(t / durationS);
            return dsp::Vec3((a * (1.0 - s) + b * s).normalized());
        });
    }

    [[nodiscard]] double rateHz() const { return m_rateHz; }

private:
    dsp::DeviceErrors m_device;
    std::mt19937_64 m_rng;
    std::normal_distribution<double> m_noise;
    double m_countsPerG;
    double m_rateHz;
    std::size_t m_index = 0;
};

/// A direction `deg` away from `axis` towards `towards` (both unit vectors).
inline dsp::Vec3 tilted(const dsp::Vec3& axis, const dsp::Vec3& towards, double deg)
{
    const double r = deg * 3.14159265358979323846 / 180.0;
    return std::cos(r) * axis + std::sin(r) * towards;
}

/// A device within the simulator's error bounds.
inline dsp::DeviceErrors randomTestDevice(std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    return dsp::randomDevice(rng, 0.05, 0.05, 0.03);
}

/// Strokes of the seed's experiment through the pipeline (the device's exact calibration).
inline std::vector<dsp::StrokeResult> simulatedStrokes(int count, std::uint64_t seed, bool keepTraces = false)
{
    dsp::SimulatorSettings sim;
    sim.seed = seed;
    sim.strokes = count;
    dsp::PointerSimulator simulator(sim);
    dsp::PipelineSettings settings = dsp::presetSettings(dsp::Preset::Improved);
    settings.keepTraces = keepTraces;
    dsp::StrokePipeline pipeline(settings, simulator.device().trueCalibration());
    std::vector<dsp::StrokeResult> out;
    dsp::Sample s;
    while (simulator.next(s))
        if (auto r = pipeline.push(s))
            out.push_back(std::move(*r));
    if (auto r = pipeline.finish())
        out.push_back(std::move(*r));
    return out;
}

/// A QSettings in a temporary folder, so tests never touch the user's settings.
struct TestSettings {
    QTemporaryDir dir;
    std::unique_ptr<QSettings> store{new QSettings(dir.filePath(QStringLiteral("accelnav.ini")), QSettings::IniFormat)};
};

} // namespace accelnav::test
