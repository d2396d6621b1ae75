#pragma once

// Where the calibration wizard's raw samples come from: the live acquisition in the
// console (ControllerSampleFeed), or anything that publishes samples, such as a test
// replaying a simulated calibration recording.

#include "dsp/types.h"

#include <QObject>
#include <QString>

#include <vector>

namespace accelnav::ui {

/// A stream of raw (uncalibrated) samples of one sensor, in time order.
class RawSampleFeed : public QObject {
    Q_OBJECT
public:
    explicit RawSampleFeed(QObject* parent = nullptr);
    ~RawSampleFeed() override;

    /// Hands samples to whoever listens (the wizard).
    void publish(const std::vector<dsp::Sample>& samples);
    /// What the samples come from, for the wizard's introduction ("simulated pointer").
    [[nodiscard]] virtual QString description() const { return m_description; }
    void setDescription(const QString& description) { m_description = description; }

signals:
    void samplesArrived(const std::vector<accelnav::dsp::Sample>& samples);

private:
    QString m_description;
};

} // namespace accelnav::ui
