// The Material panel's Opacity and Volume sections (issue 21): collapsed while off, opened when an
// edit turns them on, every control one undoable document edit, the cutoff shown in mask mode only,
// the attenuation distance infinite (no absorption) until the artist asks for absorption.
#include "editor/document/scene_document.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/material_volume_sections.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"

#include <QCheckBox>
#include <QComboBox>
#include <QTest>
#include <QToolButton>

#include <cmath>

using namespace lookbench;
using namespace lookbench::editor;

class MaterialVolumeSectionsTest : public QObject {
    Q_OBJECT
private slots:
    void opacitySectionFollowsTheModeAndUndoes()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        panel.show();
        MaterialVolumeSections* s = panel.volumeSections();
        QVERIFY(s);
        QVERIFY(!s->opacityHeader()->isChecked() && !s->volumeHeader()->isChecked());
        QVERIFY(panel.floatControl("opacity") == nullptr); // in its section, not among the factors

        const int steps = doc.undoStack()->count();
        const int blend = s->alphaMode()->findData(int(AlphaMode::Blend));
        s->alphaMode()->setCurrentIndex(blend);
        emit s->alphaMode()->activated(blend);
        QCOMPARE(doc.scene().material.alphaMode, AlphaMode::Blend);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(s->opacityHeader()->isChecked());
        QVERIFY(s->opacity()->isVisible());
        QVERIFY(!s->alphaCutoff()->isVisible()); // blend has no cutoff

        emit s->opacity()->valueEdited(0.4);
        emit s->opacity()->valueEdited(0.3); // one drag, one step
        emit s->opacity()->editFinished();
        QCOMPARE(doc.scene().material.opacity, 0.3f);
        QCOMPARE(doc.undoStack()->count(), steps + 2);

        const int mask = s->alphaMode()->findData(int(AlphaMode::Mask));
        emit s->alphaMode()->activated(mask);
        QVERIFY(s->alphaCutoff()->isVisible());
        emit s->alphaCutoff()->valueEdited(0.7);
        emit s->alphaCutoff()->editFinished();
        QCOMPARE(doc.scene().material.alphaCutoff, 0.7f);

        for (int i = 0; i < 4; ++i)
            doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.alphaMode, AlphaMode::Opaque);
        QCOMPARE(doc.scene().material.opacity, 1.0f);
        QCOMPARE(s->alphaMode()->currentData().toInt(), int(AlphaMode::Opaque));
        QVERIFY(!s->opacityHeader()->isChecked());
    }

    void volumeSectionOpensWithAVolume()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        panel.show();
        MaterialVolumeSections* s = panel.volumeSections();
        doc.edit("transmission", [](SceneDescription& d) { d.material.transmission = 1.0f; });
        QVERIFY(!s->volumeHeader()->isChecked()); // thin-walled: no volume yet
        emit s->thickness()->valueEdited(0.5);
        emit s->thickness()->editFinished();
        QCOMPARE(doc.scene().material.thickness, 0.5f);
        QVERIFY(s->volumeHeader()->isChecked());

        // Infinite at first: the distance control is off until absorption is asked for.
        QVERIFY(s->noAbsorption()->isChecked());
        QVERIFY(!s->attenuationDistance()->isEnabled());
        s->noAbsorption()->setChecked(false);
        QCOMPARE(doc.scene().material.attenuationDistance, 1.0f);
        QVERIFY(s->attenuationDistance()->isEnabled());
        emit s->attenuationDistance()->valueEdited(0.25);
        emit s->attenuationDistance()->editFinished();
        QCOMPARE(doc.scene().material.attenuationDistance, 0.25f);
        emit s->attenuationColor()->colorEdited(glm::vec3(0.2f, 0.6f, 0.5f));
        emit s->attenuationColor()->editFinished();
        QCOMPARE(doc.scene().material.attenuationColor, glm::vec3(0.2f, 0.6f, 0.5f));

        doc.undoStack()->undo(); // colour
        doc.undoStack()->undo(); // distance 0.25
        doc.undoStack()->undo(); // absorption on
        QVERIFY(std::isinf(doc.scene().material.attenuationDistance));
        QVERIFY(s->noAbsorption()->isChecked());
        doc.undoStack()->undo(); // thickness
        QCOMPARE(doc.scene().material.thickness, 0.0f);
        QVERIFY(!s->volumeHeader()->isChecked());

        // The thickness map's slot sits in the Volume section (not the Maps), shown and hidden with it,
        // and loading or clearing it is one undo step each.
        TextureSlotWidget* slot = panel.slotWidget(TextureSlot::Thickness);
        QVERIFY(slot);
        QCOMPARE(slot, s->thicknessSlot());
        QVERIFY(s->isAncestorOf(slot));
        QVERIFY(!slot->isVisible()); // the section closed with the thickness undone
        s->volumeHeader()->setChecked(true);
        QVERIFY(slot->isVisible());
        const int before = doc.undoStack()->index(); // steps done (the undone ones above are dropped)
        emit slot->textureChosen(TextureSlot::Thickness, "/tmp/thickness.png");
        QCOMPARE(doc.scene().material.texture(TextureSlot::Thickness).path, std::string("/tmp/thickness.png"));
        QCOMPARE(doc.undoStack()->index(), before + 1);
        emit slot->textureCleared(TextureSlot::Thickness);
        QVERIFY(doc.scene().material.texture(TextureSlot::Thickness).empty());
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.texture(TextureSlot::Thickness).path, std::string("/tmp/thickness.png"));
        doc.undoStack()->undo();
        QVERIFY(doc.scene().material.texture(TextureSlot::Thickness).empty());
        // Exactly one thickness slot in the whole panel.
        int thicknessSlots = 0;
        for (TextureSlotWidget* w : panel.findChildren<TextureSlotWidget*>())
            thicknessSlots += w->slot() == TextureSlot::Thickness ? 1 : 0;
        QCOMPARE(thicknessSlots, 1);
    }
};

QTEST_MAIN(MaterialVolumeSectionsTest)
#include "test_material_volume_sections.moc"
