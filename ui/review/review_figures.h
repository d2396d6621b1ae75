#pragma once

// The seed's figures 4.1–4.9 for one stroke of a reviewed session: raw and filtered
// acceleration with the stroke bounds, roll/pitch and their estimate, the transformed
// acceleration, the acceleration and velocity before and after ZVC, and the trajectory.

#include "dsp/stroke_estimator.h"

#include <QString>
#include <QWidget>

#include <array>
#include <vector>

class QCustomPlot;

namespace accelnav::ui {

class TrajectoryView;

/// A 3 × 3 grid of the nine figures of one stroke.
class ReviewFigures final : public QWidget {
    Q_OBJECT
public:
    static constexpr int kFigureCount = 9;

    explicit ReviewFigures(QWidget* parent = nullptr);

    /// Draws a stroke with its traces; `previous` (may be null) is the same stroke from
    /// the previous run, drawn beside it in the trajectory.
    void showStroke(const dsp::StrokeResult& stroke, const dsp::StrokeResult* previous, const QString& previousLabel);
    void clear();

    /// Figure 4.(k+1), k = 0 … 8 (the last one is the trajectory view's plot).
    [[nodiscard]] QCustomPlot* figure(int k) const;
    [[nodiscard]] TrajectoryView* trajectory() const { return m_trajectory; }
    /// Data points drawn in figure k, summed over its curves.
    [[nodiscard]] int pointCount(int k) const;

    /// One PNG of all nine figures.
    [[nodiscard]] bool exportPng(const QString& path, QString& error);
    /// A PDF with one vector page per figure.
    [[nodiscard]] bool exportPdf(const QString& path, QString& error);

private:
    [[nodiscard]] std::vector<QCustomPlot*> figures() const;

    std::array<QCustomPlot*, 8> m_plots{};
    TrajectoryView* m_trajectory;
};

} // namespace accelnav::ui
