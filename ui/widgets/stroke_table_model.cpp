#include "ui/widgets/stroke_table_model.h"

#include "ui/widgets/stroke_warnings.h"

#include <QBrush>
#include <QHeaderView>
#include <QTableView>
#include <QColor>
#include <QLocale>

#include <algorithm>
#include <array>
#include <cmath>

namespace accelnav::ui {

StrokeRow StrokeRow::from(const dsp::StrokeResult& stroke)
{
    StrokeRow row;
    row.index = stroke.index;
    row.startS = stroke.startS;
    row.durationS = stroke.durationS();
    row.distanceCm = stroke.distanceCm();
    row.uncertaintyCm = stroke.uncertaintyCm;
    row.tiltChangeDeg = stroke.tiltChangeDeg;
    row.warnings = stroke.warnings;
    return row;
}

QString formatClockS(double timeS)
{
    const QLocale locale;
    if (!(timeS >= 60.0))
        return locale.toString(timeS, 'f', 2);
    const auto minutes = static_cast<long long>(std::floor(timeS / 60.0));
    const double seconds = timeS - 60.0 * static_cast<double>(minutes);
    QString secondsText = locale.toString(seconds, 'f', 1);
    if (seconds < 10.0)
        secondsText.prepend(QLatin1Char('0'));
    return QStringLiteral("%1:%2").arg(minutes).arg(secondsText);
}

void configureStrokeView(QTableView& view)
{
    view.setSelectionBehavior(QAbstractItemView::SelectRows);
    view.setSelectionMode(QAbstractItemView::SingleSelection);
    view.verticalHeader()->setVisible(false);
    view.verticalHeader()->setDefaultSectionSize(22);
    view.setAlternatingRowColors(true);
    QHeaderView* header = view.horizontalHeader();
    header->setStretchLastSection(true);
    header->setSectionResizeMode(QHeaderView::Interactive);
    // Wide enough for the longest value a column takes (an hour-long session, a 99 cm
    // stroke) or its title, whichever is wider.
    const QFontMetrics values(view.font());
    const QFontMetrics titles(header->font());
    const QLocale locale;
    const std::array<std::pair<int, QString>, 8> widest{{
        {StrokeTableModel::Index, QStringLiteral("99999")},
        {StrokeTableModel::Start, formatClockS(3599.9)},
        {StrokeTableModel::Duration, locale.toString(19.99, 'f', 2)},
        {StrokeTableModel::Distance, locale.toString(-99.99, 'f', 2)},
        {StrokeTableModel::Uncertainty, locale.toString(99.99, 'f', 2)},
        {StrokeTableModel::Previous, locale.toString(99.99, 'f', 2) + QStringLiteral(" ± ") + locale.toString(9.99, 'f', 2)},
        {StrokeTableModel::Difference, locale.toString(-99.99, 'f', 2)},
        {StrokeTableModel::TiltChange, locale.toString(99.9, 'f', 1)},
    }};
    QAbstractItemModel* model = view.model();
    for (const auto& [column, text] : widest) {
        const QString title = model != nullptr ? model->headerData(column, Qt::Horizontal).toString() : QString();
        const int width = std::max(values.horizontalAdvance(text), titles.horizontalAdvance(title)) + 18;
        header->resizeSection(column, width);
    }
}

StrokeTableModel::StrokeTableModel(QObject* parent)
    : QAbstractTableModel(parent)
{
}

int StrokeTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int StrokeTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

const StrokeRow* StrokeTableModel::comparisonFor(int r) const
{
    if (!m_hasComparison || r < 0 || static_cast<std::size_t>(r) >= m_match.size() || !m_match[static_cast<std::size_t>(r)])
        return nullptr;
    return &m_comparison[*m_match[static_cast<std::size_t>(r)]];
}

std::optional<std::size_t> StrokeTableModel::comparisonIndexFor(int r) const
{
    if (comparisonFor(r) == nullptr)
        return std::nullopt;
    return m_match[static_cast<std::size_t>(r)];
}

QVariant StrokeTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() < 0 || index.row() >= rowCount())
        return {};
    const StrokeRow& r = m_rows[static_cast<std::size_t>(index.row())];
    const StrokeRow* previous = comparisonFor(index.row());
    const QLocale locale;
    const int column = index.column();

    if (role == kValueRole) {
        switch (column) {
        case Index: return r.index;
        case Start: return r.startS;
        case Duration: return r.durationS;
        case Distance: return r.distanceCm;
        case Uncertainty: return r.uncertaintyCm;
        case Previous: return previous != nullptr ? QVariant(previous->distanceCm) : QVariant();
        case Difference: return previous != nullptr ? QVariant(r.distanceCm - previous->distanceCm) : QVariant();
        case TiltChange: return r.tiltChangeDeg;
        case Warnings: return static_cast<int>(r.warnings.size());
        default: return {};
        }
    }
    if (role == Qt::DisplayRole) {
        switch (column) {
        case Index: return r.index + 1;
        case Start: return formatClockS(r.startS);
        case Duration: return locale.toString(r.durationS, 'f', 2);
        case Distance: return locale.toString(r.distanceCm, 'f', 2);
        case Uncertainty: return locale.toString(r.uncertaintyCm, 'f', 2);
        case Previous:
            return previous != nullptr ? QStringLiteral("%1 ± %2")
                                             .arg(locale.toString(previous->distanceCm, 'f', 2),
                                                  locale.toString(previous->uncertaintyCm, 'f', 2))
                                       : QStringLiteral("—");
        case Difference:
            return previous != nullptr ? locale.toString(r.distanceCm - previous->distanceCm, 'f', 2)
                                       : QStringLiteral("—");
        case TiltChange: return locale.toString(r.tiltChangeDeg, 'f', 1);
        case Warnings: return StrokeWarnings::joined(r.warnings);
        default: return {};
        }
    }
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(column == Warnings ? Qt::AlignLeft | Qt::AlignVCenter : Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && column == Warnings && !r.warnings.empty())
        return StrokeWarnings::explained(r.warnings);
    if (role == Qt::ForegroundRole && column == Warnings && !r.warnings.empty())
        return QBrush(QColor(0xb3, 0x5c, 0x00));
    if (role == Qt::FontRole && column == Distance) {
        QFont font;
        font.setBold(true);
        return font;
    }
    return {};
}

QVariant StrokeTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Start: return tr("Start of the motion, seconds since the source started (t1)");
        case Distance: return tr("Length of the net displacement Pn(t2)");
        case Uncertainty: return tr("1σ uncertainty of the distance from the error model");
        case TiltChange: return tr("Angle between the gravity directions before and after the stroke");
        case Previous: return tr("The same stroke in the previous run");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Index: return tr("#");
    case Start: return tr("Time");
    case Duration: return tr("Duration (s)");
    case Distance: return tr("Distance (cm)");
    case Uncertainty: return tr("± (cm)");
    case Previous: return m_comparisonLabel.isEmpty() ? tr("Previous (cm)") : tr("%1 (cm)").arg(m_comparisonLabel);
    case Difference: return tr("Δ (cm)");
    case TiltChange: return tr("Tilt change (°)");
    case Warnings: return tr("Warnings");
    default: return {};
    }
}

void StrokeTableModel::append(const dsp::StrokeResult& stroke)
{
    if (m_maxRows > 0 && static_cast<int>(m_rows.size()) >= m_maxRows) {
        beginRemoveRows({}, 0, 0);
        m_rows.pop_front();
        if (!m_match.empty())
            m_match.erase(m_match.begin());
        endRemoveRows();
    }
    const int row = static_cast<int>(m_rows.size());
    beginInsertRows({}, row, row);
    m_rows.push_back(StrokeRow::from(stroke));
    m_match.emplace_back();
    endInsertRows();
}

void StrokeTableModel::setStrokes(const std::vector<dsp::StrokeResult>& strokes)
{
    beginResetModel();
    m_rows.clear();
    for (const dsp::StrokeResult& s : strokes)
        m_rows.push_back(StrokeRow::from(s));
    rematch();
    endResetModel();
}

void StrokeTableModel::setComparison(const std::vector<dsp::StrokeResult>& strokes, const QString& label)
{
    beginResetModel();
    m_comparison.clear();
    for (const dsp::StrokeResult& s : strokes)
        m_comparison.push_back(StrokeRow::from(s));
    m_comparisonLabel = label;
    m_hasComparison = true;
    rematch();
    endResetModel();
    emit comparisonChanged(true);
}

void StrokeTableModel::clearComparison()
{
    beginResetModel();
    m_comparison.clear();
    m_comparisonLabel.clear();
    m_hasComparison = false;
    rematch();
    endResetModel();
    emit comparisonChanged(false);
}

void StrokeTableModel::clear()
{
    beginResetModel();
    m_rows.clear();
    m_match.clear();
    endResetModel();
}

void StrokeTableModel::rematch()
{
    // Another segmentation may move, merge or lose strokes: a row is the previous run's
    // stroke whose motion overlaps it most (the same stroke when only the numbers changed).
    m_match.assign(m_rows.size(), std::nullopt);
    if (!m_hasComparison)
        return;
    std::size_t j = 0;
    for (std::size_t i = 0; i < m_rows.size(); ++i) {
        const double a0 = m_rows[i].startS;
        const double a1 = a0 + std::max(m_rows[i].durationS, 1e-3);
        while (j < m_comparison.size() && m_comparison[j].startS + std::max(m_comparison[j].durationS, 1e-3) < a0 - 0.5)
            ++j;
        double bestOverlap = 0.0;
        for (std::size_t k = j; k < m_comparison.size() && m_comparison[k].startS < a1 + 0.5; ++k) {
            const double b0 = m_comparison[k].startS;
            const double b1 = b0 + std::max(m_comparison[k].durationS, 1e-3);
            // Overlap, or closeness of the starts within half a second when the bounds moved apart.
            const double overlap = std::min(a1, b1) - std::max(a0, b0);
            const double score = overlap > 0.0 ? 1.0 + overlap : 0.5 - std::abs(b0 - a0);
            if (score > bestOverlap) {
                bestOverlap = score;
                m_match[i] = k;
            }
        }
    }
}

} // namespace accelnav::ui
