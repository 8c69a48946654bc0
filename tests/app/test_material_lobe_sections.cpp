// The Material panel's lobe sections (clearcoat, sheen, specular): collapsed while the lobe is off,
// opened when an edit turns it on, every control one undoable document edit, the coat's normal map
// in its section and not among the Maps.
#include "editor/document/scene_document.h"
#include "editor/panels/material_lobe_sections.h"
#include "editor/panels/material_panel.h"
#include "editor/panels/texture_slot_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/float_control.h"

#include <QTest>
#include <QToolButton>

using namespace lookbench;
using namespace lookbench::editor;

class MaterialLobeSectionsTest : public QObject {
    Q_OBJECT
private slots:
    void sectionsFollowTheLobesAndUndo()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        MaterialLobeSections* lobes = panel.lobeSections();
        QVERIFY(lobes);
        QToolButton* coat = lobes->header(MaterialLobe::Clearcoat);
        QToolButton* sheen = lobes->header(MaterialLobe::Sheen);
        QToolButton* specular = lobes->header(MaterialLobe::Specular);
        QVERIFY(coat && sheen && specular);
        QVERIFY(!coat->isChecked() && !sheen->isChecked() && !specular->isChecked()); // all off: collapsed

        // The lobe rows are in their sections, not among the factors.
        QVERIFY(panel.floatControl("clearcoat") == nullptr);
        FloatControl* amount = lobes->floatControl("clearcoat");
        QVERIFY(amount && lobes->floatControl("clearcoatRoughness") && lobes->floatControl("sheenRoughness") &&
                lobes->floatControl("specular"));
        QVERIFY(lobes->colourButton("sheenColor") && lobes->colourButton("specularColor"));

        // A coat edit is one undo step and opens the coat's section.
        const int steps = doc.undoStack()->count();
        emit amount->valueEdited(0.5);
        emit amount->editFinished();
        QCOMPARE(doc.scene().material.clearcoat, 0.5f);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(coat->isChecked());
        // The artist may close it while it is on; it stays closed through other edits.
        coat->setChecked(false);
        emit lobes->floatControl("clearcoatRoughness")->valueEdited(0.2);
        emit lobes->floatControl("clearcoatRoughness")->editFinished();
        QVERIFY(!coat->isChecked());
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.clearcoat, 0.0f);
        QCOMPARE(doc.scene().material.clearcoatRoughness, 0.0f);
        QVERIFY(!coat->isChecked());

        // A live colour session (three previews, then the editor closes) is one undo step.
        const int beforeColour = doc.undoStack()->index(); // the undone entries above go at the next push
        emit lobes->colourButton("sheenColor")->colorEdited(glm::vec3(0.9f, 0.1f, 0.1f));
        emit lobes->colourButton("sheenColor")->colorEdited(glm::vec3(0.7f, 0.3f, 0.2f));
        emit lobes->colourButton("sheenColor")->colorEdited(glm::vec3(0.5f, 0.4f, 0.3f));
        emit lobes->colourButton("sheenColor")->editFinished();
        QCOMPARE(doc.scene().material.sheenColor, glm::vec3(0.5f, 0.4f, 0.3f));
        QCOMPARE(doc.undoStack()->index(), beforeColour + 1);
        QCOMPARE(doc.undoStack()->count(), beforeColour + 1);
        QVERIFY(sheen->isChecked());
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().material.sheenColor, glm::vec3(0.0f));
        QVERIFY(!sheen->isChecked());

        // Redo from the document shows in the control: the sections redraw from the document.
        emit lobes->floatControl("specular")->valueEdited(0.25);
        emit lobes->floatControl("specular")->editFinished();
        QVERIFY(specular->isChecked());
        doc.undoStack()->undo();
        doc.undoStack()->redo();
        QCOMPARE(doc.scene().material.specular, 0.25f);
    }

    void coatNormalMapHasItsSlot()
    {
        SceneDocument doc;
        MaterialPanel panel(&doc);
        TextureSlotWidget* slot = panel.slotWidget(TextureSlot::ClearcoatNormal);
        QVERIFY(slot);
        QCOMPARE(slot, panel.lobeSections()->slotWidget(TextureSlot::ClearcoatNormal));
        QVERIFY(panel.lobeSections()->isAncestorOf(slot));
        emit slot->textureChosen(TextureSlot::ClearcoatNormal, "/tmp/coat_normal.png");
        QCOMPARE(doc.scene().material.texture(TextureSlot::ClearcoatNormal).path, std::string("/tmp/coat_normal.png"));
        doc.undoStack()->undo();
        QVERIFY(doc.scene().material.texture(TextureSlot::ClearcoatNormal).empty());
    }
};

QTEST_MAIN(MaterialLobeSectionsTest)
#include "test_material_lobe_sections.moc"
