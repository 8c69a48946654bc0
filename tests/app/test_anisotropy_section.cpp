// The Material panel's Anisotropy section (docs/lobe-anisotropy.md): collapsed while the strength is
// 0, opened when an edit turns it on, the rotation shown in degrees and stored in radians, the
// direction map in the section and not among the Maps, every change one undoable document edit.
#include "editor/document/scene_document.h"
#include "editor/panels/material_lobe_sections.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/float_control.h"

#include <QTest>
#include <QToolButton>

#include <cmath>

using namespace lookbench;
using namespace lookbench::editor;

class AnisotropySectionTest : public QObject {
    Q_OBJECT
private slots:
    void strengthRotationAndMapUndo()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        MaterialLobeSections* lobes = panel.lobeSections();
        QToolButton* header = lobes->header(MaterialLobe::Anisotropy);
        QVERIFY(header);
        QVERIFY(!header->isChecked()); // strength 0: collapsed
        QVERIFY(panel.floatControl("anisotropy") == nullptr); // in its section, not among the factors
        FloatControl* strength = lobes->floatControl("anisotropy");
        FloatControl* rotation = lobes->floatControl("anisotropyRotation");
        QVERIFY(strength && rotation);

        const int steps = doc.undoStack()->count();
        emit strength->valueEdited(0.75);
        emit strength->editFinished();
        QCOMPARE(doc.scene().material.anisotropy, 0.75f);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(header->isChecked());

        // 90 degrees on the control is pi / 2 in the document, and back.
        emit rotation->valueEdited(90.0);
        emit rotation->editFinished();
        QVERIFY(std::abs(doc.scene().material.anisotropyRotation - 1.5707964f) < 1e-6f);
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.anisotropyRotation, 0.0f);
        doc.undoStack()->redo();
        QVERIFY(std::abs(rotation->value() - 90.0) < 1e-3);

        TextureSlotWidget* slot = panel.slotWidget(TextureSlot::Anisotropy);
        QVERIFY(slot);
        QVERIFY(lobes->isAncestorOf(slot));
        emit slot->textureChosen(TextureSlot::Anisotropy, "/tmp/brushed_direction.png");
        QCOMPARE(doc.scene().material.texture(TextureSlot::Anisotropy).path, std::string("/tmp/brushed_direction.png"));
        doc.undoStack()->undo();
        QVERIFY(doc.scene().material.texture(TextureSlot::Anisotropy).empty());

        doc.undoStack()->undo(); // the rotation
        doc.undoStack()->undo(); // the strength
        QCOMPARE(doc.scene().material.anisotropy, 0.0f);
        QVERIFY(!header->isChecked());
    }
};

QTEST_MAIN(AnisotropySectionTest)
#include "test_anisotropy_section.moc"
