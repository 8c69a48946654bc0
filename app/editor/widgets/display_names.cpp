#include "editor/widgets/display_names.h"

#include <QCoreApplication>

namespace lookbench::editor {

QString tonemapperLabel(Tonemapper t)
{
    const auto tr = [](const char* text) { return QCoreApplication::translate("Tonemapper", text); };
    switch (t) {
    case Tonemapper::Linear: return tr("Linear (clamp)");
    case Tonemapper::Reinhard: return tr("Reinhard");
    case Tonemapper::ReinhardExtended: return tr("Reinhard (extended)");
    case Tonemapper::AcesNarkowicz: return tr("ACES (Narkowicz)");
    case Tonemapper::AcesNarkowiczPreExposed: return tr("ACES (Narkowicz, 0.6 pre-exposure)");
    case Tonemapper::AcesHill: return tr("ACES (Hill)");
    case Tonemapper::PbrNeutral: return tr("Khronos PBR Neutral");
    case Tonemapper::AgX: return tr("AgX");
    case Tonemapper::Hable: return tr("Hable (Uncharted 2)");
    }
    // An enumerator added without a label still shows, by its identifier.
    const std::string_view id = tonemapperName(t);
    return QString::fromLatin1(id.data(), qsizetype(id.size()));
}

} // namespace lookbench::editor
