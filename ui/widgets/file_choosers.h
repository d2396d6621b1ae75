#pragma once

// The file choices the console's windows share: a session to open, a calibration to
// read (refused with the file's own reason, said to the user), so each is asked and
// checked the same way wherever it is offered; and the one way the windows write an
// export, through the core's atomic whole-file writer.

#include "dsp/calibration.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QString>

#include <optional>

class QWidget;

namespace accelnav::ui {

/// A calibration read from the file the user chose.
struct ChosenCalibration {
    dsp::Calibration calibration;
    QString path;
};

/// Asks for files in the console's windows.
class FileChoosers final {
    Q_DECLARE_TR_FUNCTIONS(accelnav::ui::FileChoosers)
public:
    /// A session file (*.csv) to open; empty when the user cancelled.
    [[nodiscard]] static QString sessionToOpen(QWidget* parent, const QString& title, const QString& directory);
    /// A calibration file, read; nothing when cancelled or unreadable (then the user was told why).
    [[nodiscard]] static std::optional<ChosenCalibration> calibrationToRead(QWidget* parent, const QString& title,
                                                                           const QString& start);
    /// Writes an export whole (io::writeFileBytes); false with the file's own reason in `error`.
    [[nodiscard]] static bool writeWhole(const QString& path, const QByteArray& bytes, QString& error);
};

} // namespace accelnav::ui
