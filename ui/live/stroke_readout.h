#pragma once

// The large readout of the last stroke's length ± uncertainty, to be read from a
// distance across an operating room: the number scales with the widget.

#include "dsp/stroke_estimator.h"

#include <QFrame>

class QLabel;

namespace accelnav::ui {

/// Shows "2.98 ± 0.20 cm" for the last finished stroke, or the running estimate while
/// the button is held.
class StrokeReadout final : public QFrame {
    Q_OBJECT
public:
    explicit StrokeReadout(QWidget* parent = nullptr);

    void showStroke(const dsp::StrokeResult& stroke);
    /// The stroke in progress: shown greyed, as a provisional value.
    void showProvisional(const dsp::StrokeResult& stroke);
    void clear();

    /// The number as shown ("2.98 ± 0.20 cm"), for tests and screen readers.
    [[nodiscard]] QString valueText() const;
    [[nodiscard]] bool isProvisional() const { return m_provisional; }

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void fitFont();

    QLabel* m_caption;
    QLabel* m_value;
    QLabel* m_detail;
    bool m_provisional = false;
};

} // namespace accelnav::ui
