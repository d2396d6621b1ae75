#pragma once

// The stroke list: one row per finished stroke (time, duration, distance, uncertainty,
// tilt change, warnings), optionally beside the same strokes from a previous run of the
// pipeline (session review: `thesis` against `improved`).

#include "dsp/stroke_estimator.h"

#include <QAbstractTableModel>

class QTableView;
#include <QString>

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace accelnav::ui {

/// The figures of one stroke the table shows, without its per-sample data.
struct StrokeRow {
    int index = 0;
    double startS = 0.0;
    double durationS = 0.0;
    double distanceCm = 0.0;
    double uncertaintyCm = 0.0;
    double tiltChangeDeg = 0.0;
    std::vector<dsp::Finding> warnings;

    [[nodiscard]] static StrokeRow from(const dsp::StrokeResult& stroke);
};

/// Table model of the strokes; bounded to the newest maxRows when maxRows > 0.
class StrokeTableModel final : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Index, Start, Duration, Distance, Uncertainty, Previous, Difference, TiltChange, Warnings, ColumnCount };
    /// Qt::UserRole gives the number behind a cell (distance in cm, …) for sorting and tests.
    static constexpr int kValueRole = Qt::UserRole;

    explicit StrokeTableModel(QObject* parent = nullptr);

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// Appends a live stroke, dropping the oldest beyond maxRows.
    void append(const dsp::StrokeResult& stroke);
    /// Replaces all rows (a review run); the comparison is matched again by time.
    void setStrokes(const std::vector<dsp::StrokeResult>& strokes);
    /// Rows of a previous run shown beside the current ones, under a label such as "thesis".
    void setComparison(const std::vector<dsp::StrokeResult>& strokes, const QString& label);
    void clearComparison();
    void clear();

    void setMaxRows(int maxRows) { m_maxRows = maxRows; }
    [[nodiscard]] bool hasComparison() const { return m_hasComparison; }
    [[nodiscard]] const StrokeRow& row(int r) const { return m_rows[static_cast<std::size_t>(r)]; }
    /// The previous run's stroke matched to row r, if any.
    [[nodiscard]] const StrokeRow* comparisonFor(int r) const;
    /// Index, in the strokes given to setComparison, of the stroke matched to row r.
    [[nodiscard]] std::optional<std::size_t> comparisonIndexFor(int r) const;

signals:
    /// A comparison run was set or cleared (views show or hide its columns).
    void comparisonChanged(bool hasComparison);

private:
    void rematch();

    std::deque<StrokeRow> m_rows;
    std::vector<StrokeRow> m_comparison;
    std::vector<std::optional<std::size_t>> m_match;   ///< per row: index into m_comparison
    QString m_comparisonLabel;
    bool m_hasComparison = false;
    int m_maxRows = 0;
};

/// A duration in seconds as the table shows a time: "12.34 s" or "3:05.2".
[[nodiscard]] QString formatClockS(double timeS);

/// Sets up a view of the stroke table: column widths that fit their longest values
/// from the start (no elided times as the session grows), rows, selection.
void configureStrokeView(QTableView& view);

} // namespace accelnav::ui
