#include "dsp/inertial/sample_clock.h"

#include "dsp/statistics.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp::inertial {

SampleClock::SampleClock() : SampleClock(Settings{}) {}

SampleClock::SampleClock(const Settings& settings) : m_settings(settings) {}

double SampleClock::scatterS() const
{
    return std::sqrt(m_scatterSquaredS2);
}

bool SampleClock::repeatsPrevious(const Sample& sample) const
{
    return m_havePrevious && sample.tS == m_previous.tS && sample.accelG == m_previous.accelG
        && sample.gyroDps == m_previous.gyroDps && sample.button == m_previous.button;
}

std::optional<double> SampleClock::place(const Sample& sample)
{
    // A row repeated whole is the logger's double, unless the stamps come in a host's bursts:
    // then it is a still sensor's next reading.
    if (!m_bursts && repeatsPrevious(sample)) {
        ++m_repeats;
        return std::nullopt;
    }
    const bool first = !m_havePrevious;
    const double stepS = first ? 0.0 : sample.tS - m_previous.tS;
    m_previous = sample;
    m_havePrevious = true;
    if (!first && stepS == 0.0 && !m_bursts) {
        m_bursts = true;   // readings of their own under the stamp before: a host's stamps
        if (m_mode != Mode::Clock)
            startClock();
    }
    if (m_mode == Mode::Clock)
        return onClock(sample.tS);
    m_placedS = sample.tS;
    if (m_mode == Mode::Learning && stepS > 0.0) {
        m_periodS = m_periodS > 0.0 ? std::min(m_periodS, stepS) : stepS;
        m_learningStepsS.push_back(stepS);
        if (m_learningStepsS.size() >= m_settings.learningSteps)
            judgeStamps();
    }
    return m_placedS;
}

void SampleClock::judgeStamps()
{
    const double periodS = periodOfStepsS(m_learningStepsS);
    // How far each step is from a whole number of periods: a sensor's stamps within a tenth of
    // one; a host's by the difference of two stamps' jitters.
    std::vector<double> offWhole;
    offWhole.reserve(m_learningStepsS.size());
    for (const double stepS : m_learningStepsS)
        offWhole.push_back(std::abs(stepS - std::max(1.0, std::round(stepS / periodS)) * periodS));
    std::vector<double>().swap(m_learningStepsS);
    const auto sensorSteps = std::count_if(offWhole.begin(), offWhole.end(), [&](double offS) {
        return offS < m_settings.wholePeriodTolerance * periodS;
    });
    m_periodS = periodS;
    m_learntPeriodS = periodS;
    if (static_cast<double>(sensorSteps) >= m_settings.wholePeriodShare * static_cast<double>(offWhole.size())) {
        m_mode = Mode::SensorStamps;
        return;
    }
    startClock();
    // The stamps' own scatter, robustly (from the median distance; a lost row among the steps
    // does not move it), and from the steps': each the difference of two stamps' jitters.
    m_scatterSquaredS2 = std::pow(1.4826 * median(offWhole) / std::sqrt(2.0), 2);
    m_scatterKnown = true;
}

void SampleClock::startClock()
{
    // The clock's first row is the last one placed, at its stamp.
    m_mode = Mode::Clock;
    std::vector<double>().swap(m_learningStepsS);
    m_line = LineFit{};
    m_clockStartS = m_placedS;
    m_line.add(0.0, 0.0);
    m_clockPeriods = 0.0;
    m_lastStampSinceStartS = 0.0;
    m_scatterKnown = false;
    if (m_bursts)
        m_learntPeriodS = 0.0;   // learnt from one row per stamp: not the sensor's
}

double SampleClock::periodsSince(double lateS, double periodS, double scatterS) const
{
    // One period per row, unless the row comes later than the stamps' scatter explains: the
    // rows between were lost.
    if (!(periodS > 0.0) || !(lateS > std::max(m_settings.minGapPeriods * periodS, m_settings.gapScatters * scatterS)))
        return 1.0;
    return 1.0 + std::max(1.0, std::round(lateS / periodS));
}

double SampleClock::periodsInLine(double sinceStartS) const
{
    if (!m_scatterKnown)
        return 1.0;
    // Lateness against the line once it rests on enough rows; before, against the row before
    // and the learnt period, with the scatter of a step (two stamps' jitters): a line through a
    // few rows would count a jitter as a lost row, and learn a period from its own count.
    if (m_line.n >= m_settings.learningSteps / 2) {
        if (const std::optional<LineFit::Line> line = m_line.fit(); line && line->slope > 0.0)
            return periodsSince(sinceStartS - (line->intercept + line->slope * (m_clockPeriods + 1.0)), m_periodS,
                                scatterS());
    }
    return periodsSince(sinceStartS - (m_lastStampSinceStartS + m_learntPeriodS), m_learntPeriodS,
                        std::sqrt(2.0) * scatterS());
}

double SampleClock::onClock(double stampS)
{
    const double sinceStartS = stampS - m_clockStartS;
    if (m_line.n < m_settings.clockLearningRows || !(m_linePeriodS > 0.0)) {
        // A least-squares line through the stamps against the periods counted, every row one
        // period on: a host's jitter and bursts average out over the rows.
        m_clockPeriods += periodsInLine(sinceStartS);
        m_line.add(m_clockPeriods, sinceStartS);
        m_lastStampSinceStartS = sinceStartS;
        if (const std::optional<LineFit::Line> line = m_line.fit(); line && line->slope > 0.0) {
            m_periodS = m_linePeriodS = line->slope;
            if (!m_scatterKnown && m_line.n >= m_settings.learningSteps) {
                // Bursts: their scatter is the line's.
                m_scatterSquaredS2 = line->residualVariance;
                m_scatterKnown = true;
            }
            m_placedS = std::max(m_placedS, m_clockStartS + line->intercept + line->slope * m_clockPeriods);
        } else {
            m_placedS += m_periodS;   // all under one stamp so far: a period on, if one is known
        }
        return m_placedS;
    }
    // Then an α–β tracker. The scatter stays the one learnt: a host's jitter does not change,
    // and leads measured against a clock that missed a lost row would hide the next ones.
    const double periods = periodsSince(stampS - (m_placedS + m_periodS), m_periodS, scatterS());
    const double predictedS = m_placedS + periods * m_periodS;
    const double leadS = stampS - predictedS;
    // Bounded for stamps that stall for seconds: time does not go back, nor the period turn.
    m_placedS = std::max(m_placedS, predictedS + m_settings.followGain * leadS);
    m_periodS = std::clamp(m_periodS + m_settings.periodGain * leadS / periods, 0.5 * m_linePeriodS, 2.0 * m_linePeriodS);
    return m_placedS;
}

void SampleClock::LineFit::add(double x, double y)
{
    ++n;
    sumX += x;
    sumY += y;
    sumXX += x * x;
    sumXY += x * y;
    sumYY += y * y;
}

std::optional<SampleClock::LineFit::Line> SampleClock::LineFit::fit() const
{
    const double count = static_cast<double>(n);
    const double sxx = sumXX - sumX * sumX / count;
    if (n < 2 || !(sxx > 0.0))
        return std::nullopt;
    const double sxy = sumXY - sumX * sumY / count;
    const double syy = sumYY - sumY * sumY / count;
    Line line;
    line.slope = sxy / sxx;
    line.intercept = (sumY - line.slope * sumX) / count;
    line.residualVariance = std::max(0.0, (syy - line.slope * sxy) / count);
    if (!std::isfinite(line.slope) || !std::isfinite(line.intercept) || !std::isfinite(line.residualVariance))
        return std::nullopt;   // stamps spanning more than a double's squares hold
    return line;
}

std::vector<Sample> onSampleClock(std::span<const Sample> samples, RepeatedRows repeated,
                                  const SampleClock::Settings& settings)
{
    SampleClock clock(settings);
    std::vector<Sample> out;
    out.reserve(samples.size());
    for (const Sample& s : samples) {
        const std::optional<double> placedS = clock.place(s);
        if (!placedS && repeated == RepeatedRows::Drop)
            continue;
        out.push_back(s);
        if (placedS)
            out.back().tS = *placedS;
        else
            out.back().tS = out[out.size() - 2].tS;   // a repeat follows its original
    }
    return out;
}

} // namespace accelnav::dsp::inertial
