#include "report/thesis_appendix.h"

#include <QCoreApplication>
#include <QFile>
#include <QList>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace accelnav::report {

namespace {

constexpr int kColumns = 6;

bool parseNumber(const QByteArray& field, double& out)
{
    const QByteArray text = field.trimmed();
    const auto [ptr, ec] = std::from_chars(text.constData(), text.constData() + text.size(), out);
    return ec == std::errc() && ptr == text.constData() + text.size() && std::isfinite(out);
}

/// One data row as a stroke of the appendix; false with reason set when it is not one.
bool parseRow(const QByteArray& line, StrokeRow& row, std::string& reason)
{
    const QList<QByteArray> fields = line.split(',');
    if (fields.size() != kColumns) {
        reason = std::to_string(fields.size()) + " fields where " + std::to_string(kColumns) + " were expected";
        return false;
    }
    double values[kColumns] = {};
    for (int k = 0; k < kColumns; ++k) {
        if (!parseNumber(fields[k], values[k])) {
            reason = "field " + std::to_string(k + 1) + " is not a number: '" + fields[k].toStdString() + "'";
            return false;
        }
    }
    const int stroke = static_cast<int>(values[0]);
    row.session = kThesisAppendixName;
    row.durationS = values[1];
    row.accelMeanCmS2 = values[2];
    row.accelStdCmS2 = values[3];
    row.match.truthIndex = stroke - 1;
    row.match.resultIndex = stroke - 1;
    row.match.trueLengthCm = kThesisStrokeLengthCm;
    row.match.trueDurationS = values[1];
    row.match.estimatedCm = values[4];
    // The error as printed; the signed error is what the printed distance implies.
    row.match.errorCm = values[5];
    row.match.signedErrorCm = values[4] - kThesisStrokeLengthCm;
    row.match.hasUncertainty = false;
    return true;
}

/// The context of the appendix's texts in the translations.
struct ThesisAppendixTexts {
    Q_DECLARE_TR_FUNCTIONS(accelnav::report::ThesisAppendix)
};

QString number(double value, int decimals)
{
    return QString::number(value, 'f', decimals);
}

} // namespace

std::optional<io::FileError> parseThesisAppendix(const QByteArray& csv, const std::string& name,
                                                 ConfigurationReport& out)
{
    ConfigurationReport appendix;
    appendix.name = kThesisAppendixName;
    const QList<QByteArray> lines = csv.split('\n');
    bool header = true;
    for (qsizetype k = 0; k < lines.size(); ++k) {
        const QByteArray line = lines[k].trimmed();
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        if (header) {
            header = false;
            if (line.startsWith("stroke,"))
                continue;
        }
        StrokeRow row;
        std::string reason;
        if (!parseRow(line, row, reason))
            return io::makeFileError(io::FileErrorKind::NonNumeric, name, k + 1, reason);
        appendix.strokes.push_back(row);
    }
    if (appendix.strokes.empty())
        return io::makeFileError(io::FileErrorKind::NoSamples, name, 0, "no strokes");
    computeStatistics(appendix, appendix.strokes.size(), appendix.strokes.size());
    out = std::move(appendix);
    return std::nullopt;
}

ConfigurationReport thesisAppendix()
{
    QFile file(QString::fromLatin1(kThesisAppendixResource));
    ConfigurationReport appendix;
    appendix.name = kThesisAppendixName;
    if (file.open(QIODevice::ReadOnly))
        (void)parseThesisAppendix(file.readAll(), kThesisAppendixResource, appendix);
    return appendix;
}

QString printedTableNote(const ConfigurationReport& appendix, const ThesisPrintedTables& printed)
{
    const dsp::AccuracySummary& s = appendix.statistics;
    const auto above = std::count_if(appendix.strokes.begin(), appendix.strokes.end(),
                                     [&](const StrokeRow& r) { return r.match.errorCm > printed.maxCm; });
    const double printedUnder1 = 100.0 * (printed.underHalfCm + printed.halfToOneCm) / printed.strokes;
    return ThesisAppendixTexts::tr("The seed's Table 4.3 as printed (RMS %1 cm, mean %2, max %3, min %4, %5 % under 1 cm) is not what "
              "its own Appendix A gives: the %6 appendix rows give RMS %7 cm, mean %8, max %9, min %10 and %11 % "
              "under 1 cm. %12 appendix errors exceed the printed maximum, so the printed table was computed from "
              "another set of strokes than the appendix lists (the appendix also repeats some rows verbatim). "
              "Table 4.2's mean motion time, %13 s, agrees with the appendix's %14 s.")
        .arg(number(printed.rmsCm, 4), number(printed.meanCm, 4), number(printed.maxCm, 4), number(printed.minCm, 4),
             number(printedUnder1, 0))
        .arg(appendix.strokes.size())
        .arg(number(s.rmsErrorCm, 3), number(s.meanErrorCm, 3), number(s.maxErrorCm, 3), number(s.minErrorCm, 3),
             number(100.0 * s.shareUnder1Cm, 0))
        .arg(above)
        .arg(number(printed.meanDurationS, 4), number(appendix.averages.durationS, 4));
}

} // namespace accelnav::report
