#include "ui/live/source_messages.h"

#include <QLocale>
#include <QRegularExpression>

#include <array>
#include <vector>

namespace accelnav::ui {

namespace {

// The wording of core/acquisition's notes, mirrored on purpose: each entry is the
// English template the source fills (simulated_source.cpp, acquisition_worker.cpp,
// serial_source.cpp, file_replay_source.cpp, session_recorder.cpp). A note whose
// wording changed there is shown in English until its template here follows.
// The more specific template of two that could match the same note comes first.
constexpr std::array kTemplates{
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "simulated pointer"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "simulated pointer (seed %1)"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "simulated pointer holding calibration poses (seed %1)"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "simulated pointer pivoting about its tip (seed %1)"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "simulated pointer: %1 strokes done"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: data again"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: no data for %2 s"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "replaying %1 at recorded speed"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "replaying %1 as fast as possible"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "end of %1"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: cannot open: %2; retrying every %3 s"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: cannot open: %2"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: cannot open"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: open at %2 baud, starting the ZSTAR3 session"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: ZSTAR3 burst mode on"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: line protocol at %2 baud"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "%1: link lost (%2); retrying every %3 s"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "recording not started: %1"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "raw byte recording stopped: %1"),
    QT_TRANSLATE_NOOP("accelnav::ui::SourceMessages", "recording stopped: %1"),
};

/// A template with its %1… turned into captures, anchored at both ends.
struct Shape {
    const char* english;
    QRegularExpression pattern;
};

const std::vector<Shape>& shapes()
{
    static const std::vector<Shape> all = [] {
        std::vector<Shape> out;
        const QRegularExpression placeholder(QStringLiteral("%\\d"));
        for (const char* english : kTemplates) {
            const QString text = QString::fromUtf8(english);
            QString pattern;
            qsizetype from = 0;
            for (auto it = placeholder.globalMatch(text); it.hasNext();) {
                const QRegularExpressionMatch m = it.next();
                pattern += QRegularExpression::escape(text.mid(from, m.capturedStart() - from)) + QStringLiteral("(.+?)");
                from = m.capturedEnd();
            }
            pattern += QRegularExpression::escape(text.mid(from));
            out.push_back({english, QRegularExpression(QRegularExpression::anchoredPattern(pattern))});
        }
        return out;
    }();
    return all;
}

/// A value taken from a note: a plain number in the user's locale, a name translated.
QString localValue(const QString& value)
{
    static const QRegularExpression number(QStringLiteral("^-?\\d+(\\.(\\d+))?$"));
    const QRegularExpressionMatch m = number.match(value);
    if (!m.hasMatch())
        return SourceMessages::translate(value);
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(value.toDouble(), 'f', static_cast<int>(m.capturedLength(2)));
}

} // namespace

QString SourceMessages::translate(const QString& note)
{
    for (const Shape& shape : shapes()) {
        const QRegularExpressionMatch m = shape.pattern.match(note);
        if (!m.hasMatch())
            continue;
        const QString text = tr(shape.english);
        // All values at once, so a value that holds "%1" is never taken for a placeholder.
        switch (m.lastCapturedIndex()) {
        case 0: return text;
        case 1: return text.arg(localValue(m.captured(1)));
        case 2: return text.arg(localValue(m.captured(1)), localValue(m.captured(2)));
        default: return text.arg(localValue(m.captured(1)), localValue(m.captured(2)), localValue(m.captured(3)));
        }
    }
    return note;
}

} // namespace accelnav::ui
