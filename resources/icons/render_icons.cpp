// accelnav_render_icons: writes the console's icon at the hicolor theme's sizes, drawn at
// each size by the same code as the window icon (ui/app_icon.cpp) rather than scaled down
// from one bitmap, so the small sizes stay sharp and the two never drift apart.
//   accelnav_render_icons OUTDIR SIZE...   writes OUTDIR/<SIZE>x<SIZE>/apps/accelnav.png

#include "ui/app_icon.h"

#include <QDir>
#include <QImage>
#include <QString>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

/// The size in pixels named by one argument, or 0 when it is not a plausible icon size.
int sizeFromArgument(const char* text)
{
    char* end = nullptr;
    const long size = std::strtol(text, &end, 10);
    return (*end == '\0' && size >= 8 && size <= 1024) ? static_cast<int>(size) : 0;
}

/// Draws the icon at `sizePx` into the theme layout under `outDir`; false with a message on failure.
bool writeIcon(const QString& outDir, int sizePx)
{
    const QString dir = QStringLiteral("%1/%2x%2/apps").arg(outDir).arg(sizePx);
    const QString path = dir + QStringLiteral("/accelnav.png");
    if (!QDir().mkpath(dir) || !accelnav::ui::appIconImage(sizePx).save(path, "PNG")) {
        std::fprintf(stderr, "accelnav_render_icons: %s: cannot be written\n", qPrintable(path));
        return false;
    }
    return true;
}

} // namespace

int main(int argc, char* argv[])
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: accelnav_render_icons OUTDIR SIZE...\n");
        return 2;
    }
    const QString outDir = QString::fromLocal8Bit(argv[1]);
    for (int i = 2; i < argc; ++i) {
        const int sizePx = sizeFromArgument(argv[i]);
        if (sizePx == 0) {
            std::fprintf(stderr, "accelnav_render_icons: '%s' is not an icon size (8 to 1024)\n", argv[i]);
            return 2;
        }
        if (!writeIcon(outDir, sizePx))
            return 1;
    }
    return 0;
}
