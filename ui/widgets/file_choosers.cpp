#include "ui/widgets/file_choosers.h"

#include "io/calibration_file.h"
#include "io/file_io.h"

#include <QFileDialog>
#include <QMessageBox>

namespace accelnav::ui {

QString FileChoosers::sessionToOpen(QWidget* parent, const QString& title, const QString& directory)
{
    return QFileDialog::getOpenFileName(parent, title, directory, tr("Sessions (*.csv);;All files (*)"));
}

std::optional<ChosenCalibration> FileChoosers::calibrationToRead(QWidget* parent, const QString& title, const QString& start)
{
    const QString path = QFileDialog::getOpenFileName(parent, title, start, tr("Calibrations (*.json);;All files (*)"));
    if (path.isEmpty())
        return std::nullopt;
    ChosenCalibration chosen{{}, path};
    if (const auto failure = io::readCalibration(path.toStdString(), chosen.calibration)) {
        QMessageBox::warning(parent, tr("Calibration not read"), QString::fromStdString(failure->toString()));
        return std::nullopt;
    }
    return chosen;
}

bool FileChoosers::writeWhole(const QString& path, const QByteArray& bytes, QString& error)
{
    if (const std::optional<io::FileError> failure = io::writeFileBytes(path.toStdString(), bytes)) {
        error = QString::fromStdString(failure->toString());
        return false;
    }
    return true;
}

} // namespace accelnav::ui
