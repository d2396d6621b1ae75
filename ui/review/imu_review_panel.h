#pragma once

// The review of a 6-axis session's stroke (preset imu, docs/pipeline.md §14): what the pointer
// read around it — acceleration (g) and angular rate (deg/s), the motion's bounds marked —
// and the tip's path since the reference at its end, as the live console's top and side views.
// The accelerometer pipeline's figures 4.1–4.9 do not apply: the filter keeps no such traces.

#include "ui/review/review_job.h"

#include <QString>
#include <QWidget>

#include <cstddef>
#include <vector>

class QCustomPlot;

namespace accelnav::ui {

class ChainedPathView;

/// Readings around one stroke and the path since the reference at its end.
class ImuReviewPanel final : public QWidget {
    Q_OBJECT
public:
    explicit ImuReviewPanel(QWidget* parent = nullptr);

    /// Stroke `row` of an imu run over its session.
    void showStroke(const ReviewSession& session, const ReviewRun& run, std::size_t row);
    void clear();

    [[nodiscard]] QCustomPlot* accelerationPlot() const { return m_accel; }
    [[nodiscard]] QCustomPlot* ratePlot() const { return m_rate; }
    [[nodiscard]] ChainedPathView* pathView() const { return m_path; }

    /// One PNG of the panel as shown.
    [[nodiscard]] bool exportPng(const QString& path, QString& error);
    /// A PDF: the readings, then the top and the side view, a vector page each.
    [[nodiscard]] bool exportPdf(const QString& path, QString& error);

private:
    void showReadings(const ReviewSession& session, const dsp::StrokeResult& stroke);
    void showPath(const ReviewRun& run, std::size_t row);
    [[nodiscard]] std::vector<QCustomPlot*> plots() const;

    QCustomPlot* m_accel;
    QCustomPlot* m_rate;
    ChainedPathView* m_path;
};

} // namespace accelnav::ui
