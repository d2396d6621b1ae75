#pragma once

// A drawing of the pointer in one calibration pose: the sensor board as a box with its
// x, y and z axes, turned so that the pose's axis points up, and the pose's state
// (waiting, holding, captured, refused).

#include "dsp/types.h"

#include <QString>
#include <QWidget>

class QPainter;
class QRectF;

namespace accelnav::ui {

/// One pose tile of the calibration wizard.
class PosePicture final : public QWidget {
    Q_OBJECT
public:
    enum class State { Waiting, Current, Holding, Captured, Refused };

    /// `axisLabel` is "x+", "x-", … "z-": that axis of the sensor points up.
    explicit PosePicture(const QString& axisLabel, QWidget* parent = nullptr);

    void setState(State state);
    /// 0 … 1 of the hold time, drawn as a ring while holding.
    void setHoldProgress(double progress);
    /// Second caption line ("residual 0.3 mg", a refusal, …).
    void setDetail(const QString& detail);

    [[nodiscard]] QString axisLabel() const { return m_label; }
    [[nodiscard]] State state() const { return m_state; }
    [[nodiscard]] QSize sizeHint() const override { return {170, 170}; }
    [[nodiscard]] QSize minimumSizeHint() const override { return {120, 130}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void drawCaption(QPainter& p, const QRectF& caption) const;

    QString m_label;
    dsp::Mat3 m_bodyToWorld;   ///< turns the pose's axis to world up
    State m_state = State::Waiting;
    double m_holdProgress = 0.0;
    QString m_detail;
};

} // namespace accelnav::ui
