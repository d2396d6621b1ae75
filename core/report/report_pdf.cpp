#include "report/report_pdf.h"

#include "report/thesis_appendix.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>

#include <algorithm>
#include <functional>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

namespace accelnav::report {

namespace {

constexpr int kResolutionDpi = 300;
constexpr double kMarginMm = 16.0;
constexpr int kComparisonRowsPerPage = 20;
constexpr int kAppendixRowsPerPage = 50;
constexpr int kTitlePageSessions = 24;

const QColor kInk(0x20, 0x20, 0x20);
const QColor kGrid(0xd8, 0xd8, 0xd8);
const QColor kShade(0xf2, 0xf4, 0xf7);
const QColor kBar(0x4c, 0x72, 0xb0);
const QColor kLine(0x1f, 0x5f, 0xa8);
const QColor kRms(0xc4, 0x3c, 0x2e);

int pagesFor(std::size_t rows, int perPage)
{
    return std::max(1, static_cast<int>((rows + static_cast<std::size_t>(perPage) - 1) / static_cast<std::size_t>(perPage)));
}

/// Tick spacing of 1, 2 or 5 × 10^k giving about `ticks` intervals over span.
double niceStep(double span, int ticks)
{
    if (!(span > 0.0))
        return 1.0;
    const double raw = span / ticks;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * power)
            return m * power;
    return 10.0 * power;
}

/// A table column: its heading, width in mm and alignment.
struct Column {
    QString heading;
    double widthMm = 15.0;
    Qt::Alignment align = Qt::AlignRight;
};

/// Data coordinates of a plot mapped into its frame on the page.
struct Axes {
    QRectF frame;
    double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;

    [[nodiscard]] QPointF map(double x, double y) const
    {
        return {frame.left() + (x - x0) / (x1 - x0) * frame.width(),
                frame.bottom() - (y - y0) / (y1 - y0) * frame.height()};
    }
};

/// Length of the folder path (with its '/') that every session path starts with.
std::size_t commonFolderLength(const std::vector<SessionSummary>& sessions)
{
    if (sessions.empty())
        return 0;
    std::string prefix = sessions.front().path;
    for (const SessionSummary& s : sessions) {
        std::size_t k = 0;
        while (k < prefix.size() && k < s.path.size() && prefix[k] == s.path[k])
            ++k;
        prefix.resize(k);
    }
    const std::size_t slash = prefix.rfind('/');
    return slash == std::string::npos ? 0 : slash + 1;
}

/// Lays out and paints the report's pages.
class PdfReport {
    Q_DECLARE_TR_FUNCTIONS(accelnav::report::PdfReport)

public:
    PdfReport(const ExperimentReport& report, const QLocale& locale)
        : m_report(report)
        , m_locale(locale)
        , m_best(report.bestConfiguration())
    {
        for (const ConfigurationReport& c : report.configurations)
            if (!c.strokes.empty())
                m_figured.push_back(&c);
        m_commonPrefix = commonFolderLength(report.sessions);
    }

    [[nodiscard]] int comparisonPages() const { return pagesFor(m_report.configurations.size(), kComparisonRowsPerPage); }
    [[nodiscard]] int appendixPages() const
    {
        return m_best < 0 ? 0 : pagesFor(bestConfiguration().strokes.size(), kAppendixRowsPerPage);
    }
    [[nodiscard]] int pageCount() const
    {
        return 1 + comparisonPages() + static_cast<int>(m_figured.size()) + appendixPages();
    }

    /// Paints every page into the writer.
    bool paint(QPdfWriter& writer)
    {
        QPainter painter;
        if (!painter.begin(&writer))
            return false;
        begin(painter, QSizeF(writer.width(), writer.height()));
        const std::vector<std::function<void()>> pages = pageList();
        for (std::size_t k = 0; k < pages.size(); ++k) {
            if (k > 0)
                writer.newPage();
            startPage(static_cast<int>(k) + 1);
            pages[k]();
        }
        return painter.end();
    }

    /// Paints one page (0-based) into an image of the page's proportions.
    bool paintPage(int page, QImage& image)
    {
        const std::vector<std::function<void()>> pages = pageList();
        if (page < 0 || page >= static_cast<int>(pages.size()))
            return false;
        const QSizeF a4 = QPageSize(QPageSize::A4).size(QPageSize::Millimeter);
        image = QImage(QSize(static_cast<int>(mm(a4.width())), static_cast<int>(mm(a4.height()))), QImage::Format_RGB32);
        image.fill(Qt::white);
        image.setDotsPerMeterX(static_cast<int>(kResolutionDpi / 0.0254));
        image.setDotsPerMeterY(static_cast<int>(kResolutionDpi / 0.0254));
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        begin(painter, QSizeF(image.size()));
        startPage(page + 1);
        pages[static_cast<std::size_t>(page)]();
        return painter.end();
    }

private:
    // --- pages ---

    /// The pages in order, each a call that paints it.
    [[nodiscard]] std::vector<std::function<void()>> pageList()
    {
        std::vector<std::function<void()>> pages;
        pages.emplace_back([this] { titlePage(); });
        for (int p = 0; p < comparisonPages(); ++p)
            pages.emplace_back([this, p] { comparisonPage(static_cast<std::size_t>(p) * kComparisonRowsPerPage); });
        for (const ConfigurationReport* c : m_figured)
            pages.emplace_back([this, c] { figurePage(*c); });
        for (int p = 0; p < appendixPages(); ++p)
            pages.emplace_back([this, p] {
                appendixPage(bestConfiguration(), static_cast<std::size_t>(p) * kAppendixRowsPerPage);
            });
        return pages;
    }

    void begin(QPainter& painter, const QSizeF& pageSize)
    {
        m_painter = &painter;
        m_pageSize = pageSize;
    }

    void titlePage()
    {
        QRectF area = content();
        text(area, tr("accelnav experiment report"), 22, true);
        text(area, tr("Accuracy of the stroke length on recorded sessions, as the seed's chapter 4 reports it: "
                      "Appendix A, Tables 4.2–4.3, Figures 4.10–4.11"), 11);
        text(area, tr("Made on %1").arg(m_locale.toString(QDateTime::currentDateTime(), QLocale::LongFormat)), 9);
        area.adjust(0, mm(4), 0, 0);
        text(area, tr("Data set"), 13, true);
        text(area, dataSetText(), 10);
        area.adjust(0, mm(2), 0, 0);
        text(area, tr("Calibration"), 13, true);
        text(area, calibrationText(), 10);
        area.adjust(0, mm(2), 0, 0);
        text(area, tr("Configurations"), 13, true);
        text(area, configurationsText(), 10);
        if (!m_report.skipped.empty() || !m_report.unmatched.empty()) {
            area.adjust(0, mm(2), 0, 0);
            text(area, tr("Not in the statistics"), 13, true);
            text(area, leftOutText(), 9);
        }
    }

    void comparisonPage(std::size_t first)
    {
        QRectF area = content();
        text(area, tr("Table 4.3 — distance error per configuration"), 15, true);
        text(area, tr("Errors in cm; shares of strokes in %. σ: the stated uncertainty of each stroke."), 9);
        std::vector<QStringList> rows;
        if (first == 0)
            rows.push_back(printedTable43Row());
        const std::size_t last = std::min(m_report.configurations.size(), first + kComparisonRowsPerPage);
        for (std::size_t k = first; k < last; ++k)
            rows.push_back(table43Row(m_report.configurations[k]));
        table(area, table43Columns(), rows, 7);

        area.adjust(0, mm(5), 0, 0);
        text(area, tr("Table 4.2 — averages of the strokes"), 13, true);
        rows.clear();
        if (first == 0)
            rows.push_back(printedTable42Row());
        for (std::size_t k = first; k < last; ++k)
            rows.push_back(table42Row(m_report.configurations[k]));
        table(area, table42Columns(), rows, 7);
        if (first == 0)
            notes(area);
    }

    void figurePage(const ConfigurationReport& c)
    {
        QRectF area = content();
        text(area, tr("Figures 4.10 and 4.11 — %1").arg(QString::fromStdString(c.name)), 15, true);
        const dsp::AccuracySummary& s = c.statistics;
        text(area,
             tr("%1 strokes; RMS error %2 cm, mean %3 cm, median %4 cm, max %5 cm; %6 % under 1 cm.")
                 .arg(s.strokes)
                 .arg(number(s.rmsErrorCm), number(s.meanErrorCm), number(s.medianErrorCm), number(s.maxErrorCm),
                      number(100.0 * s.shareUnder1Cm, 0)),
             9.5);
        const double plotHeight = (area.height() - mm(20)) / 2.0;
        QRectF top(area.left(), area.top() + mm(2), area.width(), plotHeight);
        histogram(top, c);
        QRectF bottom(area.left(), top.bottom() + mm(14), area.width(), plotHeight);
        errorPlot(bottom, c);
    }

    void appendixPage(const ConfigurationReport& c, std::size_t first)
    {
        QRectF area = content();
        text(area, tr("Appendix A — the strokes of the best configuration, %1").arg(QString::fromStdString(c.name)),
             14, true);
        const std::size_t last = std::min(c.strokes.size(), first + kAppendixRowsPerPage);
        text(area, tr("Strokes %1–%2 of %3. Acceleration along the stroke, gravity removed, before ZVC.")
                       .arg(first + 1).arg(last).arg(c.strokes.size()), 9);
        std::vector<QStringList> rows;
        for (std::size_t k = first; k < last; ++k)
            rows.push_back(appendixRow(c.strokes[k], k));
        table(area, appendixColumns(), rows, 7);
    }

    // --- texts of the title page ---

    [[nodiscard]] QString dataSetText() const
    {
        std::int64_t samples = 0;
        double seconds = 0.0;
        for (const SessionSummary& s : m_report.sessions) {
            samples += s.samples;
            seconds += s.sampleRateHz > 0.0 ? static_cast<double>(s.samples) / s.sampleRateHz : 0.0;
        }
        QString t = tr("%1 sessions read (%2 samples, %3 min of recording), %4 skipped.")
                        .arg(m_report.sessions.size())
                        .arg(samples)
                        .arg(number(seconds / 60.0, 1))
                        .arg(m_report.skipped.size());
        t += QLatin1Char(' ') + truthText() + QLatin1Char('\n');
        const std::size_t shown = std::min<std::size_t>(m_report.sessions.size(), kTitlePageSessions);
        for (std::size_t k = 0; k < shown; ++k)
            t += QStringLiteral("• %1\n").arg(QString::fromStdString(m_report.sessions[k].path));
        if (shown < m_report.sessions.size())
            t += tr("  … and %1 more").arg(m_report.sessions.size() - shown);
        return t.trimmed();
    }

    [[nodiscard]] QString truthText() const
    {
        const TruthSettings& truth = m_report.truth;
        if (truth.kind == TruthKind::ExpectedLength)
            return tr("Truth: every stroke is %1 cm long.").arg(number(truth.expectedLengthCm, 2));
        return tr("Truth: a ground-truth file per session from %1, strokes matched by %2.")
            .arg(QString::fromStdString(truth.groundTruthDirectory),
                 truth.match == MatchMode::ByOrder ? tr("order") : tr("time"));
    }

    [[nodiscard]] QString calibrationText() const
    {
        if (m_report.calibrationPath.empty())
            return tr("None: the raw readings were taken as calibrated.");
        const dsp::Calibration& c = m_report.calibration;
        return tr("%1\nModel %2, device %3, made %4, residual %5 mg.")
            .arg(QString::fromStdString(m_report.calibrationPath), QString::fromLatin1(dsp::toString(c.model)),
                 c.device.empty() ? tr("not named") : QString::fromStdString(c.device),
                 c.created.empty() ? tr("at an unknown time") : QString::fromStdString(c.created),
                 number(c.residualMg, 2));
    }

    [[nodiscard]] QString configurationsText() const
    {
        QString t;
        for (const ConfigurationReport& c : m_report.configurations) {
            QString line = QStringLiteral("• ") + QString::fromStdString(c.name);
            if (c.isThesisAppendix())
                line += QStringLiteral(" — ") + tr("the seed's own Appendix A (150 recorded strokes of 3 cm)");
            t += line + QLatin1Char('\n');
        }
        if (m_best >= 0)
            t += tr("Best (lowest RMS error): %1").arg(QString::fromStdString(bestConfiguration().name));
        return t.trimmed();
    }

    [[nodiscard]] QString leftOutText() const
    {
        QString t;
        for (const Skipped& s : m_report.skipped)
            t += tr("Skipped: %1").arg(QString::fromStdString(s.reason)) + QLatin1Char('\n');
        if (!m_report.unmatched.empty())
            t += tr("%1 strokes or sessions found no partner in the truth (listed in the JSON and CSV report).")
                     .arg(m_report.unmatched.size());
        return t.trimmed();
    }

    void notes(QRectF& area)
    {
        area.adjust(0, mm(5), 0, 0);
        text(area, tr("About the seed's rows"), 11, true);
        const auto appendix = std::find_if(m_report.configurations.begin(), m_report.configurations.end(),
                                           [](const ConfigurationReport& c) { return c.isThesisAppendix(); });
        if (appendix != m_report.configurations.end())
            text(area, printedTableNote(*appendix), 8.5);
        text(area, tr("thesis-appendix-a is computed here from the appendix's 150 rows; its errors are against "
                      "the nominal 3 cm and it states no uncertainty."), 8.5);
    }

    // --- table rows ---

    [[nodiscard]] static std::vector<Column> table43Columns()
    {
        return {{tr("configuration"), 52, Qt::AlignLeft}, {tr("n"), 9},     {tr("RMS"), 11},   {tr("mean"), 11},
                {tr("median"), 12}, {tr("std"), 10},      {tr("min"), 11},   {tr("max"), 11},   {tr("signed"), 12},
                {tr("<0.5"), 10},   {tr("<1"), 9},        {tr("≤1σ"), 10},   {tr("≤2σ"), 10}};
    }

    [[nodiscard]] QStringList table43Row(const ConfigurationReport& c) const
    {
        const dsp::AccuracySummary& s = c.statistics;
        const bool known = s.withUncertainty > 0;
        const QString dash = QStringLiteral("–");
        return {QString::fromStdString(c.name) + (static_cast<int>(&c - m_report.configurations.data()) == m_best
                                                      ? QStringLiteral("  ★") : QString()),
                QString::number(s.strokes), number(s.rmsErrorCm), number(s.meanErrorCm), number(s.medianErrorCm),
                number(s.stdErrorCm), number(s.minErrorCm), number(s.maxErrorCm), number(s.meanSignedErrorCm),
                number(100.0 * s.shareUnderHalfCm, 0), number(100.0 * s.shareUnder1Cm, 0),
                known ? number(100.0 * s.coveredAt1Sigma, 0) : dash,
                known ? number(100.0 * s.coveredByUncertainty, 0) : dash};
    }

    [[nodiscard]] QStringList printedTable43Row() const
    {
        const ThesisPrintedTables p;
        const QString dash = QStringLiteral("–");
        return {tr("thesis Table 4.3 (printed)"), QString::number(p.strokes), number(p.rmsCm, 4), number(p.meanCm, 4),
                dash, dash, number(p.minCm, 4), number(p.maxCm, 4), dash,
                number(100.0 * p.underHalfCm / p.strokes, 0),
                number(100.0 * (p.underHalfCm + p.halfToOneCm) / p.strokes, 0), dash, dash};
    }

    [[nodiscard]] static std::vector<Column> table42Columns()
    {
        return {{tr("configuration"), 52, Qt::AlignLeft}, {tr("time (s)"), 24}, {tr("mean accel. (cm/s²)"), 34},
                {tr("std accel. (cm/s²)"), 34}, {tr("distance (cm)"), 28}};
    }

    [[nodiscard]] QStringList table42Row(const ConfigurationReport& c) const
    {
        const MotionAverages& a = c.averages;
        return {QString::fromStdString(c.name), number(a.durationS, 4), number(a.accelMeanCmS2, 4),
                number(a.accelStdCmS2, 4), number(a.distanceCm, 4)};
    }

    [[nodiscard]] QStringList printedTable42Row() const
    {
        const ThesisPrintedTables p;
        return {tr("thesis Table 4.2 (printed)"), number(p.meanDurationS, 4), number(p.meanAccelCmS2, 4),
                number(p.meanAccelStdCmS2, 4), number(p.meanDistanceCm, 4)};
    }

    [[nodiscard]] static std::vector<Column> appendixColumns()
    {
        return {{tr("#"), 9},            {tr("session"), 42, Qt::AlignLeft}, {tr("stroke"), 11},
                {tr("time (s)"), 15},    {tr("mean (cm/s²)"), 23},           {tr("std (cm/s²)"), 23},
                {tr("distance (cm)"), 22}, {tr("error (cm)"), 19},           {tr("± (cm)"), 14}};
    }

    [[nodiscard]] QStringList appendixRow(const StrokeRow& r, std::size_t k) const
    {
        return {QString::number(k + 1), shortName(r.session),
                QString::number(r.match.resultIndex), number(r.durationS, 3), number(r.accelMeanCmS2, 2),
                number(r.accelStdCmS2, 2), number(r.match.estimatedCm, 3), number(r.match.errorCm, 3),
                r.match.hasUncertainty ? number(r.match.uncertaintyCm, 3) : QStringLiteral("–")};
    }

    // --- figures ---

    void histogram(const QRectF& box, const ConfigurationReport& c)
    {
        const std::vector<int>& counts = c.histogram;
        const int highest = counts.empty() ? 1 : *std::max_element(counts.begin(), counts.end());
        const double x1 = std::max(1.0, static_cast<double>(counts.size()) * kHistogramBinCm);
        const double y1 = std::max(1.0, highest * 1.15);
        QRectF plotBox = box;
        caption(plotBox, tr("Figure 4.10 — histogram of the distance error (bins of %1 cm)").arg(number(kHistogramBinCm, 1)));
        // Ticks on bin edges, so each bar reads as its range.
        const double xStep = kHistogramBinCm * std::max(1.0, std::round(niceStep(x1, 10) / kHistogramBinCm));
        const Axes axes = drawAxes(plotBox, 0.0, x1, xStep, 0.0, y1, std::max(1.0, std::round(niceStep(y1, 6))),
                                   tr("distance error (cm)"), tr("strokes"));
        QPainter& p = *m_painter;
        QFont small = font(7);
        p.setFont(small);
        for (std::size_t k = 0; k < counts.size(); ++k) {
            const double from = static_cast<double>(k) * kHistogramBinCm;
            const QRectF bar(axes.map(from, counts[k]), axes.map(from + kHistogramBinCm, 0.0));
            p.fillRect(bar.adjusted(mm(0.3), 0, -mm(0.3), 0), kBar);
            if (counts[k] > 0)
                p.drawText(QRectF(bar.left() - mm(5), bar.top() - mm(4.5), bar.width() + mm(10), mm(4)),
                           Qt::AlignHCenter | Qt::AlignBottom, QString::number(counts[k]));
        }
    }

    void errorPlot(const QRectF& box, const ConfigurationReport& c)
    {
        const std::size_t n = c.strokes.size();
        const double rms = c.statistics.rmsErrorCm;
        const double x1 = std::max(2.0, static_cast<double>(n));
        // Headroom above the largest error keeps the legend off the data.
        const double y1 = std::max(0.1, std::max(c.statistics.maxErrorCm, rms) * 1.3);
        QRectF plotBox = box;
        caption(plotBox, tr("Figure 4.11 — distance error of each stroke, with the RMS error"));
        const Axes axes = drawAxes(plotBox, 1.0, x1, std::max(1.0, std::round(niceStep(x1 - 1.0, 10))), 0.0, y1,
                                   niceStep(y1, 6), tr("stroke"), tr("distance error (cm)"));
        QPainter& p = *m_painter;
        p.save();
        p.setClipRect(axes.frame);
        QPainterPath path;
        for (std::size_t k = 0; k < n; ++k) {
            const QPointF at = axes.map(static_cast<double>(k + 1), c.strokes[k].match.errorCm);
            k == 0 ? path.moveTo(at) : path.lineTo(at);
        }
        p.setPen(QPen(kLine, mm(0.25)));
        p.drawPath(path);
        if (n <= 400) {
            p.setBrush(kLine);
            const double r = mm(0.55);
            for (std::size_t k = 0; k < n; ++k)
                p.drawEllipse(axes.map(static_cast<double>(k + 1), c.strokes[k].match.errorCm), r, r);
        }
        p.setPen(QPen(kRms, mm(0.45), Qt::DashLine));
        p.drawLine(axes.map(1.0, rms), axes.map(x1, rms));
        p.restore();
        legend(axes.frame, {{tr("error of the stroke"), kLine, Qt::SolidLine},
                            {tr("RMS error = %1 cm").arg(number(rms)), kRms, Qt::DashLine}});
    }

    struct LegendEntry {
        QString label;
        QColor colour;
        Qt::PenStyle style;
    };

    void legend(const QRectF& frame, const std::vector<LegendEntry>& entries)
    {
        QPainter& p = *m_painter;
        p.setFont(font(7.5));
        const QFontMetricsF metrics(p.font(), m_painter->device());
        double width = 0.0;
        for (const LegendEntry& e : entries)
            width = std::max(width, metrics.horizontalAdvance(e.label));
        const double line = metrics.height() * 1.3;
        const QRectF box(frame.right() - width - mm(14), frame.top() + mm(2), width + mm(12),
                         line * static_cast<double>(entries.size()) + mm(2));
        p.setPen(QPen(kGrid, mm(0.2)));
        p.setBrush(Qt::white);
        p.drawRect(box);
        double y = box.top() + mm(1) + line / 2.0;
        for (const LegendEntry& e : entries) {
            p.setPen(QPen(e.colour, mm(0.45), e.style));
            p.drawLine(QPointF(box.left() + mm(1.5), y), QPointF(box.left() + mm(8), y));
            p.setPen(kInk);
            p.drawText(QRectF(box.left() + mm(10), y - line / 2.0, width + mm(2), line), Qt::AlignVCenter | Qt::AlignLeft,
                       e.label);
            y += line;
        }
    }

    /// Frame, grid, tick labels and axis titles; the returned axes map data into the frame.
    Axes drawAxes(const QRectF& box, double x0, double x1, double xStep, double y0, double y1, double yStep,
                  const QString& xTitle, const QString& yTitle)
    {
        QPainter& p = *m_painter;
        Axes axes;
        axes.frame = box.adjusted(mm(16), mm(2), -mm(2), -mm(12));
        axes.x0 = x0;
        axes.x1 = x1;
        axes.y0 = y0;
        axes.y1 = y1;
        p.setFont(font(7.5));
        const double labelW = mm(14);
        for (double y = y0; y <= y1 + 1e-9; y += yStep) {
            const QPointF at = axes.map(x0, y);
            p.setPen(QPen(kGrid, mm(0.15)));
            p.drawLine(at, axes.map(x1, y));
            p.setPen(kInk);
            p.drawText(QRectF(at.x() - labelW - mm(1.5), at.y() - mm(2.5), labelW, mm(5)), Qt::AlignRight | Qt::AlignVCenter,
                       number(y, decimalsFor(yStep)));
        }
        const double firstX = std::ceil(x0 / xStep) * xStep;
        for (double x = firstX; x <= x1 + 1e-9; x += xStep) {
            const QPointF at = axes.map(x, y0);
            p.setPen(QPen(kGrid, mm(0.15)));
            p.drawLine(at, axes.map(x, y1));
            p.setPen(kInk);
            p.drawText(QRectF(at.x() - mm(8), at.y() + mm(1), mm(16), mm(4)), Qt::AlignHCenter | Qt::AlignTop,
                       number(x, decimalsFor(xStep)));
        }
        p.setPen(QPen(kInk, mm(0.25)));
        p.setBrush(Qt::NoBrush);
        p.drawRect(axes.frame);
        p.setFont(font(8.5));
        p.drawText(QRectF(axes.frame.left(), axes.frame.bottom() + mm(5.5), axes.frame.width(), mm(5)), Qt::AlignHCenter,
                   xTitle);
        p.save();
        p.translate(box.left() + mm(1), axes.frame.center().y());
        p.rotate(-90.0);
        p.drawText(QRectF(-axes.frame.height() / 2.0, 0, axes.frame.height(), mm(5)), Qt::AlignHCenter | Qt::AlignTop,
                   yTitle);
        p.restore();
        return axes;
    }

    void caption(QRectF& box, const QString& title)
    {
        text(box, title, 10.5, true);
    }

    // --- drawing primitives ---

    /// The page's footer; the page itself is new (a fresh image or after newPage()).
    void startPage(int number)
    {
        QPainter& p = *m_painter;
        p.setPen(kInk);
        p.setFont(font(7.5));
        const QRectF page = pageRect();
        p.drawText(QRectF(page.left() + mm(kMarginMm), page.bottom() - mm(11), page.width() - mm(2 * kMarginMm), mm(5)),
                   Qt::AlignRight | Qt::AlignVCenter,
                   tr("accelnav experiment report — page %1 of %2").arg(number).arg(pageCount()));
    }

    /// Draws wrapped text at the top of area and moves the area's top below it.
    void text(QRectF& area, const QString& body, double points, bool bold = false)
    {
        QPainter& p = *m_painter;
        p.setFont(font(points, bold));
        p.setPen(kInk);
        const QRectF used = p.boundingRect(area, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, body);
        p.drawText(area, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, body);
        area.setTop(used.bottom() + mm(points * 0.12));
    }

    void table(QRectF& area, const std::vector<Column>& columns, const std::vector<QStringList>& rows, double points)
    {
        QPainter& p = *m_painter;
        const QFont plain = font(points);
        const QFont bold = font(points, true);
        const double rowH = QFontMetricsF(plain, m_painter->device()).height() * 1.45;
        double y = area.top() + mm(1);
        auto drawRow = [&](const QStringList& cells, const QFont& f) {
            p.setFont(f);
            const QFontMetricsF metrics(f, m_painter->device());
            double x = area.left();
            for (std::size_t k = 0; k < columns.size() && k < static_cast<std::size_t>(cells.size()); ++k) {
                const double w = mm(columns[k].widthMm);
                const QRectF cell(x + mm(0.8), y, w - mm(1.6), rowH);
                p.drawText(cell, columns[k].align | Qt::AlignVCenter,
                           metrics.elidedText(cells[static_cast<qsizetype>(k)], Qt::ElideMiddle, cell.width()));
                x += w;
            }
        };
        double width = 0.0;
        QStringList headings;
        for (const Column& c : columns) {
            width += mm(c.widthMm);
            headings.append(c.heading);
        }
        p.setPen(kInk);
        drawRow(headings, bold);
        y += rowH;
        p.setPen(QPen(kInk, mm(0.25)));
        p.drawLine(QPointF(area.left(), y), QPointF(area.left() + width, y));
        for (std::size_t r = 0; r < rows.size(); ++r) {
            if (r % 2 == 1)
                p.fillRect(QRectF(area.left(), y, width, rowH), kShade);
            p.setPen(kInk);
            drawRow(rows[r], plain);
            y += rowH;
        }
        p.setPen(QPen(kInk, mm(0.25)));
        p.drawLine(QPointF(area.left(), y), QPointF(area.left() + width, y));
        area.setTop(y + mm(2));
    }

    [[nodiscard]] QFont font(double points, bool bold = false) const
    {
        QFont f(QStringLiteral("DejaVu Sans"));
        f.setPointSizeF(points);
        f.setBold(bold);
        return f;
    }

    [[nodiscard]] QString number(double value, int decimals = 3) const
    {
        return m_locale.toString(value, 'f', decimals);
    }

    [[nodiscard]] static int decimalsFor(double step)
    {
        return step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    }

    /// A session as the tables name it: its path below the folder all sessions share.
    [[nodiscard]] QString shortName(const std::string& session) const
    {
        return QString::fromStdString(session.substr(std::min(m_commonPrefix, session.size())));
    }

    [[nodiscard]] double mm(double v) const { return v * kResolutionDpi / 25.4; }
    [[nodiscard]] QRectF pageRect() const
    {
        return QRectF(QPointF(0, 0), m_pageSize);
    }
    [[nodiscard]] QRectF content() const
    {
        return pageRect().adjusted(mm(kMarginMm), mm(kMarginMm), -mm(kMarginMm), -mm(kMarginMm + 6));
    }
    [[nodiscard]] const ConfigurationReport& bestConfiguration() const
    {
        return m_report.configurations[static_cast<std::size_t>(m_best)];
    }

    const ExperimentReport& m_report;
    QLocale m_locale;
    int m_best;
    std::vector<const ConfigurationReport*> m_figured;
    QPainter* m_painter = nullptr;
    QSizeF m_pageSize;
    std::size_t m_commonPrefix = 0;
};

/// Drops, while it lives, Qt's note that XDG_RUNTIME_DIR is unset: on a headless machine Qt
/// prints it when its platform starts, about a directory accelnav never uses (Qt only looks
/// there for a Flatpak marker). Every other message goes on to the handler installed before.
class RuntimeDirNoteFilter final {
public:
    RuntimeDirNoteFilter() { s_previous = qInstallMessageHandler(&RuntimeDirNoteFilter::handle); }
    ~RuntimeDirNoteFilter() { qInstallMessageHandler(s_previous); }
    RuntimeDirNoteFilter(const RuntimeDirNoteFilter&) = delete;
    RuntimeDirNoteFilter& operator=(const RuntimeDirNoteFilter&) = delete;

private:
    static void handle(QtMsgType type, const QMessageLogContext& context, const QString& message)
    {
        if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
            return;
        if (s_previous)
            s_previous(type, context, message);
        else
            std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
    }

    static inline QtMessageHandler s_previous = nullptr;
};

/// A QGuiApplication on the offscreen platform for the length of a call when the process
/// has no application (accelnav-cli), started without Qt's runtime-directory note.
class GuiForFonts final {
public:
    GuiForFonts()
    {
        if (QCoreApplication::instance())
            return;
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        static int argc = 1;
        static char name[] = "accelnav-cli";
        static char* argv[] = {name, nullptr};
        m_filter.emplace();
        m_app = std::make_unique<QGuiApplication>(argc, argv);
    }
    GuiForFonts(const GuiForFonts&) = delete;
    GuiForFonts& operator=(const GuiForFonts&) = delete;

private:
    std::optional<RuntimeDirNoteFilter> m_filter;   ///< outlives the application: its farewell is filtered too
    std::unique_ptr<QGuiApplication> m_app;
};

} // namespace

bool renderReportPage(const ExperimentReport& report, int page, QImage& image, const QLocale& locale)
{
    const GuiForFonts app;
    return PdfReport(report, locale).paintPage(page, image);
}

int reportPdfPageCount(const ExperimentReport& report)
{
    return PdfReport(report, QLocale::c()).pageCount();
}

std::optional<io::FileError> writeReportPdf(const ExperimentReport& report, const std::string& path,
                                            const QLocale& locale)
{
    const GuiForFonts app;
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance()))
        return io::makeFileError(io::FileErrorKind::WriteFailed, path, 0,
                                 "a PDF needs a QGuiApplication, and this process has a QCoreApplication");
    QPdfWriter writer(QString::fromStdString(path));
    writer.setResolution(kResolutionDpi);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setTitle(PdfReport::tr("accelnav experiment report"));
    writer.setCreator(QStringLiteral("accelnav"));
    PdfReport document(report, locale);
    if (!document.paint(writer))
        return io::makeFileError(io::FileErrorKind::WriteFailed, path, 0, "cannot write the PDF");
    return std::nullopt;
}

} // namespace accelnav::report
