#pragma once

// The console's icon, drawn rather than shipped: a pointer over a cm grid with its
// trajectory, so it needs no image plugin.

#include <QIcon>
#include <QImage>

namespace accelnav::ui {

/// The icon at one size, for the desktop file's PNG and the window icon.
[[nodiscard]] QImage appIconImage(int sizePx);
/// The window icon at the usual sizes.
[[nodiscard]] QIcon appIcon();

} // namespace accelnav::ui
