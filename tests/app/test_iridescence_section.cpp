// The Material panel's Iridescence section (docs/lobe-iridescence.md): collapsed while the factor is 0,
// opened when an edit turns it on, the factor, film IOR, thickness minimum and maximum and the two
// maps in the section and not among the Maps, every change one undoable document edit.
#include "editor/document/scene_document.h"
#include "editor/panels/material_lobe_sections.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/float_control.h"

#include <QTest>
#include <QToolButton>

using namespace lookbench;
using namespace lookbench::editor;

class IridescenceSectionTest : public QObject {
    Q_OBJECT
private slots:
    void factorIorThicknessAndMapsUndo()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        MaterialLobeSections* lobes = panel.lobeSections();
        QToolButton* header = lobes->header(MaterialLobe::Iridescence);
        QVERIFY(header);
        QVERIFY(!header->isChecked()); // factor 0: collapsed
        QVERIFY(panel.floatControl("iridescence") == nullptr); // in its section, not among the factors
        FloatControl* factor = lobes->floatControl("iridescence");
        FloatControl* ior = lobes->floatControl("iridescenceIor");
        FloatControl* minimum = lobes->floatControl("iridescenceThickness", 0);
        FloatControl* maximum = lobes->floatControl("iridescenceThickness", 1);
        QVERIFY(factor && ior && minimum && maximum);
        QCOMPARE(minimum->value(), 100.0); // glTF's defaults
        QCOMPARE(maximum->value(), 400.0);

        const int steps = doc.undoStack()->count();
        emit factor->valueEdited(0.8);
        emit factor->editFinished();
        QCOMPARE(doc.scene().material.iridescence, 0.8f);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(header->isChecked());

        emit ior->valueEdited(1.6);
        emit ior->editFinished();
        QCOMPARE(doc.scene().material.iridescenceIor, 1.6f);
        // A drag of one end is one step and leaves the other end alone.
        emit maximum->valueEdited(500.0);
        emit maximum->valueEdited(650.0);
        emit maximum->editFinished();
        emit minimum->valueEdited(250.0);
        emit minimum->editFinished();
        QCOMPARE(doc.scene().material.iridescenceThickness, glm::vec2(250.0f, 650.0f));
        QCOMPARE(doc.undoStack()->count(), steps + 4);
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.iridescenceThickness, glm::vec2(100.0f, 650.0f));
        QCOMPARE(minimum->value(), 100.0);
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.iridescenceThickness, glm::vec2(100.0f, 400.0f));
        doc.undoStack()->redo();
        QCOMPARE(maximum->value(), 650.0);

        for (TextureSlot s : {TextureSlot::Iridescence, TextureSlot::IridescenceThickness}) {
            TextureSlotWidget* slot = panel.slotWidget(s);
            QVERIFY(slot);
            QVERIFY(lobes->isAncestorOf(slot));
            emit slot->textureChosen(s, "/tmp/film.png");
            QCOMPARE(doc.scene().material.texture(s).path, std::string("/tmp/film.png"));
            doc.undoStack()->undo();
            QVERIFY(doc.scene().material.texture(s).empty());
        }

        doc.undoStack()->undo(); // the maximum
        doc.undoStack()->undo(); // the IOR
        doc.undoStack()->undo(); // the factor
        QCOMPARE(doc.scene().material, Material{});
        QVERIFY(!header->isChecked());
    }
};

QTEST_MAIN(IridescenceSectionTest)
#include "test_iridescence_section.moc"
