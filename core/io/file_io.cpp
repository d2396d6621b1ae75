#include "io/file_io.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace accelnav::io {

std::optional<FileError> readFileBytes(const std::string& path, qint64 maxBytes, QByteArray& out)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return makeFileError(FileErrorKind::OpenFailed, path, 0, "cannot open: " + file.errorString().toStdString());
    // Read one byte past the limit: sequential files (pipes) have no size to ask for.
    out = file.read(maxBytes + 1);
    if (file.error() != QFileDevice::NoError)
        return makeFileError(FileErrorKind::ReadFailed, path, 0, "read error: " + file.errorString().toStdString());
    if (out.size() > maxBytes)
        return makeFileError(FileErrorKind::FileTooLarge, path, 0,
                             "file too large (over " + std::to_string(maxBytes) + " bytes)");
    return std::nullopt;
}

namespace {

/// Into a device or a pipe, as it is: there is nothing to replace atomically.
std::optional<FileError> writeInto(const std::string& path, const QByteArray& bytes)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return makeFileError(FileErrorKind::OpenFailed, path, 0, "cannot open: " + file.errorString().toStdString());
    if (file.write(bytes) != bytes.size())
        return makeFileError(FileErrorKind::WriteFailed, path, 0, "cannot write: " + file.errorString().toStdString());
    return std::nullopt;
}

} // namespace

std::optional<FileError> writeFileBytes(const std::string& path, const QByteArray& bytes)
{
    // QSaveFile renames a finished temporary file over the target: right for a regular file,
    // wrong for /dev/null or a FIFO, which (as root) it would replace by a regular file.
    const QFileInfo target(QString::fromStdString(path));
    if (target.exists() && !target.isFile() && !target.isDir())
        return writeInto(path, bytes);
    QSaveFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly))
        return makeFileError(FileErrorKind::OpenFailed, path, 0, "cannot create: " + file.errorString().toStdString());
    if (file.write(bytes) != bytes.size()) {
        const std::string reason = "cannot write: " + file.errorString().toStdString();
        file.cancelWriting();
        return makeFileError(FileErrorKind::WriteFailed, path, 0, reason);
    }
    if (!file.commit())
        return makeFileError(FileErrorKind::WriteFailed, path, 0, "cannot write: " + file.errorString().toStdString());
    return std::nullopt;
}

} // namespace accelnav::io
