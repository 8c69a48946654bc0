// The texture slots of issue 21 in the Material panel: each lobe factor's texture slot sits right under
// its factor in the lobe's section (glTF multiplies the two), the separate roughness / metallic /
// occlusion maps sit among the Maps with a channel choice each, and every change is one undo step.
#include "editor/document/scene_document.h"
#include "editor/panels/material_lobe_sections.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"

#include <QComboBox>
#include <QFormLayout>
#include <QTest>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
// The form row of `w` in its parent's QFormLayout, -1 when it is not in one.
int formRow(QWidget* w)
{
    auto* form = qobject_cast<QFormLayout*>(w->parentWidget()->layout());
    if (!form)
        return -1;
    int row = -1;
    QFormLayout::ItemRole role;
    form->getWidgetPosition(w, &row, &role);
    return row;
}
} // namespace

class TextureSlotWidgetsTest : public QObject {
    Q_OBJECT
private slots:
    void lobeFactorSlotsSitUnderTheirFactor()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        MaterialLobeSections* lobes = panel.lobeSections();
        const std::pair<const char*, TextureSlot> factorSlots[] = {
            {"clearcoat", TextureSlot::Clearcoat},   {"clearcoatRoughness", TextureSlot::ClearcoatRoughness},
            {"sheenColor", TextureSlot::SheenColor}, {"sheenRoughness", TextureSlot::SheenRoughness},
            {"specular", TextureSlot::Specular},     {"specularColor", TextureSlot::SpecularColor}};
        for (const auto& [key, slot] : factorSlots) {
            TextureSlotWidget* w = lobes->slotWidget(slot);
            QVERIFY2(w, key);
            QCOMPARE(panel.slotWidget(slot), w);
            QWidget* factor = lobes->floatControl(key);
            if (!factor)
                factor = lobes->colourButton(key);
            QVERIFY2(factor, key);
            QCOMPARE(w->parentWidget(), factor->parentWidget()); // in the same section
            QCOMPARE(formRow(w), formRow(factor) + 1);            // right under its factor
            QVERIFY(!w->channelBox());                              // glTF fixes the channel
            const int steps = doc.undoStack()->index();
            emit w->textureChosen(slot, "/tmp/lobe.png");
            QCOMPARE(doc.scene().material.texture(slot).path, std::string("/tmp/lobe.png"));
            QCOMPARE(doc.undoStack()->index(), steps + 1);
            doc.undoStack()->undo();
            QVERIFY(doc.scene().material.texture(slot).empty());
        }
        // Colour slots default to sRGB, as glTF's sheen and specular colour textures are.
        QCOMPARE(lobes->slotWidget(TextureSlot::SheenColor)->colorSpaceBox()->currentData().toInt(),
                 int(TextureColorSpace::Srgb));
        QCOMPARE(lobes->slotWidget(TextureSlot::Specular)->colorSpaceBox()->currentData().toInt(),
                 int(TextureColorSpace::Raw));
    }

    void separateMapsHaveAChannelChoice()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        for (TextureSlot slot : {TextureSlot::Roughness, TextureSlot::Metallic, TextureSlot::Occlusion}) {
            TextureSlotWidget* w = panel.slotWidget(slot);
            QVERIFY(w);
            QVERIFY(!panel.lobeSections()->isAncestorOf(w)); // among the Maps
            QComboBox* channel = w->channelBox();
            QVERIFY(channel);
            QCOMPARE(channel->count(), 4);
            QCOMPARE(channel->currentIndex(), int(doc.scene().material.texture(slot).channel)); // the default
            emit w->textureChosen(slot, "/tmp/map.png");
            const int steps = doc.undoStack()->index();
            channel->setCurrentIndex(3);
            emit channel->activated(3);
            QCOMPARE(doc.scene().material.texture(slot).channel, TextureChannel::A);
            QCOMPARE(doc.undoStack()->index(), steps + 1);
            doc.undoStack()->undo();
            QCOMPARE(doc.scene().material.texture(slot).channel, Material{}.texture(slot).channel);
            QCOMPARE(channel->currentIndex(), int(Material{}.texture(slot).channel)); // redrawn from the document
        }
    }
};

QTEST_MAIN(TextureSlotWidgetsTest)
#include "test_texture_slot_widgets.moc"
