// SessionReader's byte and line layer: opening a file or a buffer, refilling the fixed
// buffer, cutting lines (a UTF-8 BOM dropped, CRLF accepted, over-long lines reported
// and skipped) and checking that a line is text. The header and row grammar is in
// session_reader.cpp, the number parsing in text_fields.cpp.

#include "io/session_reader.h"

#include "io/text_fields.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace accelnav::io {

void SessionReader::close()
{
    if (m_file != nullptr) {
        std::fclose(m_file);
        m_file = nullptr;
    }
    m_memory.clear();
    m_memoryPos = 0;
    m_fromMemory = false;
}

bool SessionReader::open(const std::string& path)
{
    close();
    resetState();
    m_fileName = path;
    errno = 0;
    m_file = std::fopen(path.c_str(), "rb");
    if (m_file == nullptr) {
        const int errorNumber = errno;
        m_dataEnded = true;
        fail(FileErrorKind::OpenFailed, 0,
             "cannot open: " + (errorNumber != 0 ? systemMessage(errorNumber) : std::string("unknown error")));
        return false;
    }
    return start();
}

bool SessionReader::openBytes(std::string bytes, const std::string& name)
{
    close();
    resetState();
    m_fileName = name;
    m_memory = std::move(bytes);
    m_memoryPos = 0;
    m_fromMemory = true;
    return start();
}

bool SessionReader::refill()
{
    if (m_begin > 0) {
        const std::size_t remaining = m_end - m_begin;
        if (remaining > 0)
            std::memmove(m_buffer.data(), m_buffer.data() + m_begin, remaining);
        m_bufferOffset += static_cast<std::int64_t>(m_begin);
        m_end = remaining;
        m_begin = 0;
    }
    const std::size_t room = m_buffer.size() - m_end;
    if (room == 0)
        return true;
    std::size_t got = 0;
    if (m_fromMemory) {
        got = std::min(room, m_memory.size() - m_memoryPos);
        std::memcpy(m_buffer.data() + m_end, m_memory.data() + m_memoryPos, got);
        m_memoryPos += got;
    } else {
        errno = 0;
        got = std::fread(m_buffer.data() + m_end, 1, room, m_file);
        if (got < room && std::ferror(m_file) != 0) {
            const int errorNumber = errno;
            fail(FileErrorKind::ReadFailed, 0,
                 "read error: " + (errorNumber != 0 ? systemMessage(errorNumber) : std::string("unknown error")));
            m_error->byteOffset = m_bufferOffset + static_cast<std::int64_t>(m_end + got);
            return false;
        }
    }
    m_end += got;
    if (got == 0)
        m_eof = true;
    return true;
}

SessionReader::LineStatus SessionReader::nextLine(std::string_view& line)
{
    for (;;) {
        if (m_atStart) {
            // A UTF-8 byte order mark (written by some Windows editors) is not content.
            while (m_end - m_begin < 3 && !m_eof) {
                if (!refill())
                    return LineStatus::Failed;
            }
            m_atStart = false;
            if (m_end - m_begin >= 3 && std::memcmp(m_buffer.data() + m_begin, "\xEF\xBB\xBF", 3) == 0)
                m_begin += 3;
        }
        const char* start = m_buffer.data() + m_begin;
        const std::size_t available = m_end - m_begin;
        const void* newline = available > 0 ? std::memchr(start, '\n', available) : nullptr;
        if (newline != nullptr) {
            const std::size_t length = static_cast<std::size_t>(static_cast<const char*>(newline) - start);
            line = std::string_view(start, length);
            m_lineOffset = m_bufferOffset + static_cast<std::int64_t>(m_begin);
            m_begin += length + 1;
            m_lineUnterminated = false;
            ++m_diagnostics.lines;
            if (!line.empty() && line.back() == '\r')
                line.remove_suffix(1);
            return LineStatus::Line;
        }
        if (m_eof) {
            if (available == 0)
                return LineStatus::End;
            line = std::string_view(start, available);
            m_lineOffset = m_bufferOffset + static_cast<std::int64_t>(m_begin);
            m_begin = m_end;
            m_lineUnterminated = true;
            ++m_diagnostics.lines;
            if (!line.empty() && line.back() == '\r')
                line.remove_suffix(1);
            return LineStatus::Line;
        }
        if (m_begin == 0 && m_end == m_buffer.size()) {
            // The line does not fit the buffer: report it, then drop it up to its newline,
            // so memory stays bounded whatever the file holds.
            ++m_diagnostics.lines;
            m_lineOffset = m_bufferOffset;
            if (!reportBadLine(FileErrorKind::LineTooLong,
                               "line longer than " + std::to_string(m_buffer.size()) + " bytes")) {
                return LineStatus::Failed;
            }
            for (;;) {
                m_begin = m_end;
                if (m_eof)
                    break;
                if (!refill())
                    return LineStatus::Failed;
                const void* end = m_end > 0 ? std::memchr(m_buffer.data(), '\n', m_end) : nullptr;
                if (end != nullptr) {
                    m_begin = static_cast<std::size_t>(static_cast<const char*>(end) - m_buffer.data()) + 1;
                    break;
                }
            }
            continue;
        }
        if (!refill())
            return LineStatus::Failed;
    }
}

bool SessionReader::checkText(std::string_view line)
{
    // Eight bytes at a time while all are printable ASCII (the whole of a normal
    // session); the first word holding anything else is looked at byte by byte.
    constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
    constexpr std::uint64_t kHighBits = 0x8080808080808080ULL;
    std::size_t start = 0;
    for (; start + 8 <= line.size(); start += 8) {
        std::uint64_t word = 0;
        std::memcpy(&word, line.data() + start, sizeof word);
        const std::uint64_t belowSpace = (word - 0x20 * kOnes) & ~word & kHighBits;
        const std::uint64_t delOrHigh = ((word + kOnes) | word) & kHighBits;
        if ((belowSpace | delOrHigh) != 0)
            break;
    }
    for (std::size_t i = start; i < line.size(); ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        if (c >= 0x20 && c < 0x7F)
            continue;
        if (c == '\t')
            continue;
        if (c == '\r')   // a final CR is already gone: this one is inside the line
            return reportBadLine(FileErrorKind::BinaryData, "carriage return inside a line at column "
                                                                + std::to_string(i + 1)
                                                                + " (lines must end with LF or CRLF)");
        if (c >= 0x80) {
            const std::size_t length = utf8SequenceLength(line, i);
            if (length > 0) {
                i += length - 1;
                continue;
            }
            return reportBadLine(FileErrorKind::BinaryData,
                                 "not text: invalid UTF-8 at column " + std::to_string(i + 1));
        }
        std::array<char, 8> hex{};
        std::snprintf(hex.data(), hex.size(), "0x%02X", static_cast<unsigned>(c));
        return reportBadLine(FileErrorKind::BinaryData,
                             std::string("binary data: byte ") + hex.data() + " at column " + std::to_string(i + 1));
    }
    return true;
}

} // namespace accelnav::io
