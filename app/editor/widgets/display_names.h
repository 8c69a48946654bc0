#pragma once
// What the editor calls things whose files and command line use identifiers: a tonemapper is
// "ACES (Narkowicz)" in every combo and label, `aces-narkowicz` in a look file and on `--tonemapper`.

#include "core/display_settings.h"

#include <QString>

namespace lookbench::editor {

QString tonemapperLabel(Tonemapper t);

} // namespace lookbench::editor
