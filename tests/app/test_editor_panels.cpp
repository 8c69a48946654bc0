// The panels' controls as an artist uses them (issue 19), with QTest mouse and key events on the
// real widgets: swatches show their exact colour and open a colour dialog in the application's own
// style that previews live, is one undo step and takes hex and linear values; sliders drag finely
// with Shift and reset on a double-click; every material parameter has a control; tonemappers
// have readable names; status errors clear and the message log keeps them; the IBL maps' view
// exposure starts at 0 EV and a map opens large with its value under the cursor.
#include "editor/document/scene_document.h"
#include "editor/editor_main.h"
#include "editor/main_window.h"
#include "editor/message_log.h"
#include "editor/panels/display_panel.h"
#include "editor/panels/ibl_map_window.h"
#include "editor/panels/ibl_maps_panel.h"
#include "editor/panels/material_lobe_sections.h"
#include "editor/panels/material_volume_sections.h"
#include "editor/panels/material_panel.h"
#include "editor/viewport/viewport_widget.h"
#include "editor/widgets/color_button.h"
#include "editor/widgets/color_edit_dialog.h"
#include "editor/widgets/float_control.h"
#include "editor/widgets/hdr_image_view.h"
#include "material/material_parameters.h"
#include "support/editor/editor_fixture.h"
#include "support/test_support.h"

#include <QApplication>
#include <QColorDialog>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>

using namespace lookbench;
using namespace lookbench::editor;

namespace {
// Brings the dock holding `panel` to the front so its widgets are shown and can be clicked.
void raiseDockOf(QWidget* panel)
{
    for (QWidget* w = panel; w; w = w->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            dock->show();
            dock->raise();
            break;
        }
    QApplication::processEvents();
}

// Drags a slider from its centre by dx pixels, with `modifiers` held during the move.
void dragSlider(QSlider* slider, int dx, Qt::KeyboardModifiers modifiers)
{
    const QPoint start = slider->rect().center();
    QTest::mousePress(slider, Qt::LeftButton, modifiers, start);
    for (int step = 1; step <= 4; ++step)
        QTest::mouseEvent(QTest::MouseMove, slider, Qt::NoButton, modifiers, start + QPoint(dx * step / 4, 0));
    QTest::mouseRelease(slider, Qt::LeftButton, modifiers, start + QPoint(dx, 0));
}

double luminance(QRgb c)
{
    return 0.2126 * qRed(c) + 0.7152 * qGreen(c) + 0.0722 * qBlue(c);
}
} // namespace

class EditorPanelsTest : public QObject {
    Q_OBJECT
    test::EditorFixture m_editor;
    MainWindow* window() { return m_editor.window(); }
    SceneDocument* doc() { return m_editor.document(); }
    MaterialPanel* material() { return window()->materialPanel(); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_editor.open(QSize(1600, 1000)));
        raiseDockOf(material());
    }

    void swatchShowsItsExactColour()
    {
        const QColor wanted(0xB0, 0x30, 0x20);
        const glm::vec3 linear = linearOf(wanted);
        // The material stores linear values: #B03020 is about (0.434, 0.030, 0.014).
        QVERIFY(std::abs(linear.r - 0.4342f) < 1e-3f && std::abs(linear.g - 0.0296f) < 1e-3f);
        doc()->edit("colour", [&](SceneDescription& s) { s.material.baseColor = linear; });
        ColorButton* swatch = material()->baseColor();
        QVERIFY(swatch->isVisible());
        const QImage grab = swatch->grab().toImage();
        const QPoint centre(grab.width() / 2, grab.height() / 2);
        QCOMPARE(QColor(grab.pixel(centre)).name(), wanted.name());
        // Flat: every pixel of the middle half of the swatch is that colour (no gradient).
        for (int x = grab.width() / 4; x < 3 * grab.width() / 4; ++x)
            for (int y = grab.height() / 3; y < 2 * grab.height() / 3; ++y)
                QVERIFY2(grab.pixel(x, y) == wanted.rgb(), qPrintable(QString("%1, %2: %3").arg(x).arg(y)
                                                                            .arg(QColor(grab.pixel(x, y)).name())));
        m_editor.undoAll();
    }

    void colourDialogKeepsTheApplicationStyle()
    {
        // The emissive colour is black; its dialog must not be.
        ColorButton* emissive = material()->colourControl("emissiveColor");
        QVERIFY(emissive && emissive->linearColor() == glm::vec3(0.0f));
        QTest::mouseClick(emissive, Qt::LeftButton);
        ColorEditDialog* dialog = emissive->dialog();
        QVERIFY(dialog);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        const QPalette app = QApplication::palette();
        QCOMPARE(dialog->palette().color(QPalette::Window), app.color(QPalette::Window));
        QCOMPARE(dialog->palette().color(QPalette::WindowText), app.color(QPalette::WindowText));
        QCOMPARE(dialog->picker()->palette().color(QPalette::Button), app.color(QPalette::Button));
        QVERIFY(dialog->styleSheet().isEmpty() && emissive->styleSheet().isEmpty());
        // What is drawn: mostly the application's window colour, not the swatch's black.
        const QImage grab = dialog->grab().toImage();
        int likeWindow = 0, samples = 0;
        for (int y = 0; y < grab.height(); y += 4)
            for (int x = 0; x < grab.width(); x += 4, ++samples)
                likeWindow += std::abs(luminance(grab.pixel(x, y)) - luminance(app.color(QPalette::Window).rgb())) < 8.0;
        qInfo("dialog %dx%d: %d of %d samples in the window colour", grab.width(), grab.height(), likeWindow, samples);
        QVERIFY(likeWindow > samples / 4);
        const int steps = doc()->undoStack()->index();
        dialog->reject();
        QTRY_VERIFY(!emissive->dialog());
        QCOMPARE(doc()->undoStack()->index(), steps);
    }

    void colourEditsPreviewLiveAsOneUndoStep()
    {
        ColorButton* swatch = material()->baseColor();
        const glm::vec3 before = doc()->scene().material.baseColor;
        const int steps = doc()->undoStack()->index();
        QTest::mouseClick(swatch, Qt::LeftButton);
        ColorEditDialog* dialog = swatch->dialog();
        QVERIFY(dialog && QTest::qWaitForWindowExposed(dialog));
        dialog->activateWindow(); // typed keys need the focus: the dialog must be the active window
        QVERIFY(QTest::qWaitForWindowActive(dialog));
        // Hex is sRGB: typed into the field and confirmed with Return, the document has it at once.
        dialog->hexField()->setFocus();
        dialog->hexField()->selectAll();
        QTest::keyClicks(dialog->hexField(), "#B03020");
        QTest::keyClick(dialog->hexField(), Qt::Key_Tab);
        QCOMPARE(srgbColorOf(doc()->scene().material.baseColor).name(), QString("#b03020"));
        QCOMPARE(doc()->scene().material.baseColor, linearOf(QColor(0xB0, 0x30, 0x20)));
        // Linear floats are stored as typed, not through 8 bits.
        QDoubleSpinBox* red = dialog->linearField(0);
        red->setFocus();
        red->selectAll();
        QTest::keyClicks(red, "0.1234");
        QTest::keyClick(red, Qt::Key_Tab);
        QCOMPARE(doc()->scene().material.baseColor.r, 0.1234f);
        QCOMPARE(QColor(swatch->grab().toImage().pixel(swatch->width() / 2, swatch->height() / 2)),
                 srgbColorOf(doc()->scene().material.baseColor));
        // The viewport shows it while the dialog is still open: the sphere at the centre turns red.
        dialog->setLinearColor(glm::vec3(0.8f, 0.05f, 0.05f));
        const int frames = m_editor.viewport()->framesRendered();
        QTRY_VERIFY(m_editor.viewport()->framesRendered() > frames);
        const glm::vec3 shown = m_editor.lastHdrFrame().centre();
        QVERIFY2(shown.r > 3.0f * shown.g && shown.r > 0.1f, test::str(shown).constData());
        // The picker's own fields (HSV, RGB) drive it too.
        dialog->picker()->setCurrentColor(QColor(10, 200, 30));
        QCOMPARE(doc()->scene().material.baseColor, linearOf(QColor(10, 200, 30)));
        // OK: the whole session is one undo step, which takes it back to where it started.
        auto* buttons = dialog->findChild<QDialogButtonBox*>();
        QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
        QTRY_VERIFY(!swatch->dialog());
        QCOMPARE(doc()->undoStack()->index(), steps + 1);
        doc()->undoStack()->undo();
        QCOMPARE(doc()->scene().material.baseColor, before);
        // Cancel: back to the colour it opened on, and no step at all.
        QTest::mouseClick(swatch, Qt::LeftButton);
        dialog = swatch->dialog();
        QVERIFY(dialog);
        dialog->setLinearColor(glm::vec3(0.5f, 0.25f, 0.125f));
        QCOMPARE(doc()->scene().material.baseColor, glm::vec3(0.5f, 0.25f, 0.125f)); // previewed
        QTest::keyClick(dialog, Qt::Key_Escape);
        QTRY_VERIFY(!swatch->dialog());
        QCOMPARE(doc()->scene().material.baseColor, before);
        QCOMPARE(doc()->undoStack()->index(), steps);
        QCOMPARE(doc()->undoStack()->count(), steps); // the previewed step was dropped, not left to redo
        m_editor.undoAll();
    }

    void slidersDragFinelyWithShift()
    {
        FloatControl* roughness = material()->roughness();
        QVERIFY(roughness->slider()->isVisible());
        const int steps = doc()->undoStack()->index();
        const double start = roughness->value();
        dragSlider(roughness->slider(), 80, Qt::NoModifier);
        const double coarse = roughness->value() - start;
        qInfo("80 px: roughness %+.4f (slider %d px wide)", coarse, roughness->slider()->width());
        QVERIFY2(coarse > 0.05 && coarse <= 0.2 + 1e-3, qPrintable(QString::number(coarse)));
        QCOMPARE(doc()->scene().material.roughness, float(roughness->value()));
        const double mid = roughness->value();
        dragSlider(roughness->slider(), -80, Qt::ShiftModifier);
        const double fine = roughness->value() - mid;
        qInfo("80 px with Shift: roughness %+.4f", fine);
        QVERIFY2(std::abs(fine + coarse / 10.0) < 0.0015, qPrintable(QString::number(fine)));
        // Each drag is one undo step.
        QCOMPARE(doc()->undoStack()->index(), steps + 2);
        m_editor.undoAll();
    }

    void doubleClickResetsToTheParameterDefault()
    {
        doc()->edit("rough", [](SceneDescription& s) { s.material.roughness = 0.9f; s.material.ior = 2.2f; });
        FloatControl* roughness = material()->roughness();
        QCOMPARE(roughness->value(), 0.9);
        QTest::mouseDClick(roughness->slider(), Qt::LeftButton);
        const double wanted = parameterDefault(*findMaterialParameter("roughness"));
        QCOMPARE(wanted, double(Material{}.roughness));
        QCOMPARE(double(doc()->scene().material.roughness), wanted);
        QCOMPARE(doc()->scene().material.ior, 2.2f); // only that one
        FloatControl* ior = material()->floatControl("ior");
        QTest::mouseDClick(ior->slider(), Qt::LeftButton);
        QCOMPARE(doc()->scene().material.ior, Material{}.ior);
        m_editor.undoAll();
    }

    void everyMaterialParameterHasAControl()
    {
        for (const MaterialParameter& p : materialParameters()) {
            const std::string_view key = p.key;
            QWidget* control = nullptr;
            if (p.lobe == MaterialLobe::Opacity || p.lobe == MaterialLobe::Volume) { // material_volume_sections.h
                control = material()->volumeSections()->findChild<QWidget*>(QString::fromLatin1(p.key));
                QVERIFY2(control, p.key);
                continue;
            }
            if (p.lobe != MaterialLobe::Base) { // in its lobe's section (material_lobe_sections.h)
                MaterialLobeSections* lobes = material()->lobeSections();
                control = p.kind == ParameterKind::Colour ? static_cast<QWidget*>(lobes->colourButton(p.key))
                          : p.kind == ParameterKind::Vec2 ? static_cast<QWidget*>(lobes->floatControl(p.key, 1)) // a range's maximum
                                                          : static_cast<QWidget*>(lobes->floatControl(p.key));
                QVERIFY2(control, p.key);
                continue;
            }
            switch (p.kind) {
            case ParameterKind::Number: control = material()->floatControl(key); break;
            case ParameterKind::Vec2: control = material()->vec2Control(key, 1); break;
            case ParameterKind::Integer: control = material()->integerControl(key); break;
            case ParameterKind::Colour: control = material()->colourControl(key); break;
            case ParameterKind::Boolean: control = material()->findChild<QWidget*>(QString::fromLatin1(p.key)); break;
            }
            QVERIFY2(control, p.key);
        }
        // The three the issue names, driven through their controls.
        FloatControl* transmission = material()->floatControl("transmission");
        transmission->spinBox()->setFocus();
        transmission->spinBox()->selectAll();
        QTest::keyClicks(transmission->spinBox(), "0.6");
        QTest::keyClick(transmission->spinBox(), Qt::Key_Return);
        QCOMPARE(doc()->scene().material.transmission, 0.6f);
        material()->vec2Control("uvOffset", 1)->setValue(0.0);
        QDoubleSpinBox* offsetV = material()->vec2Control("uvOffset", 1)->spinBox();
        offsetV->setFocus();
        offsetV->selectAll();
        QTest::keyClicks(offsetV, "0.25");
        QTest::keyClick(offsetV, Qt::Key_Return);
        QCOMPARE(doc()->scene().material.uvOffset, glm::vec2(0.0f, 0.25f));
        QTest::mouseDClick(material()->floatControl("specularOcclusion")->slider(), Qt::LeftButton);
        doc()->edit("so", [](SceneDescription& s) { s.material.specularOcclusion = 0.3f; });
        QCOMPARE(material()->floatControl("specularOcclusion")->value(), 0.3);
        QTest::mouseDClick(material()->floatControl("specularOcclusion")->slider(), Qt::LeftButton);
        QCOMPARE(doc()->scene().material.specularOcclusion, 1.0f);
        m_editor.undoAll();
    }

    void tonemappersHaveReadableNames()
    {
        QComboBox* box = window()->displayPanel()->findChildren<QComboBox*>().value(0);
        QStringList names;
        for (QComboBox* combo : window()->displayPanel()->findChildren<QComboBox*>())
            for (int i = 0; i < combo->count(); ++i)
                names << combo->itemText(i);
        QVERIFY(box);
        for (const char* name : {"ACES (Narkowicz)", "AgX", "Khronos PBR Neutral", "ACES (Hill)"})
            QVERIFY2(names.contains(name), name);
        const QRegularExpression identifier("^[a-z0-9.]+(-[a-z0-9.]+)+$"); // aces-narkowicz-0.6
        for (const QString& n : names)
            QVERIFY2(!identifier.match(n).hasMatch(), qPrintable(n));
    }

    void statusErrorsClearAndTheLogKeepsThem()
    {
        QStatusBar* status = window()->statusBar();
        MessageLog* log = window()->messageLog();
        const size_t logged = log->entries().size();
        const QString missing = m_editor.filePath("missing.json");
        QVERIFY(!window()->openMaterial(missing));
        QVERIFY2(status->currentMessage().contains("missing.json"), qPrintable(status->currentMessage()));
        // The next success replaces it.
        QVERIFY(window()->saveMaterialAs(m_editor.filePath("saved.json")));
        QVERIFY(!status->currentMessage().contains("missing.json"));
        // Left alone, an error clears after a few seconds.
        QVERIFY(!window()->openMaterial(missing));
        QVERIFY(!status->currentMessage().isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(status->currentMessage().isEmpty(), MessageLog::kErrorShownMs + 3000);
        // The log has kept both errors and the success between them, with their times.
        QCOMPARE(log->entries().size(), logged + 3);
        const auto& e = log->entries();
        QVERIFY(e[logged].error && e[logged].text.contains("missing.json"));
        QVERIFY(!e[logged + 1].error);
        QVERIFY(e[logged + 2].error);
        QVERIFY(MessageLog::lineOf(e[logged]).contains(QRegularExpression("^\\d\\d:\\d\\d:\\d\\d  error: ")));
        // View > Messages shows it.
        QAction* show = nullptr;
        for (QDockWidget* dock : window()->docks())
            if (dock->widget() && dock->findChild<MessageLog*>() == log)
                show = dock->toggleViewAction();
        QVERIFY(show && show->text() == "Messages");
        show->trigger();
        QTRY_VERIFY(log->isVisible());
        auto* text = log->findChild<QWidget*>("messageLogText");
        QVERIFY(text);
    }

    void iblExposureStartsAtZeroAndAMapOpensLarge()
    {
        QVERIFY(m_editor.waitForRenderer() && m_editor.waitForEnvironment());
        IblMapsPanel* ibl = window()->iblMapsPanel();
        raiseDockOf(ibl);
        FloatControl* exposure = ibl->exposure();
        QCOMPARE(exposure->value(), 0.0);
        // The handle sits at the centre of the -10..10 range.
        QCOMPARE(exposure->slider()->value(), (exposure->slider()->minimum() + exposure->slider()->maximum()) / 2);
        ibl->reload();
        QTest::mouseClick(ibl->showLargeButton(), Qt::LeftButton);
        IblMapWindow* large = ibl->largeWindow();
        QVERIFY(large && QTest::qWaitForWindowExposed(large));
        QCOMPARE(large->view()->image().width, 1024);
        large->resize(1400, 760); // resizable, and the map follows the window
        QTRY_VERIFY(large->view()->imageRect().width() > 1200);
        // The value under the cursor is the texel's.
        HdrImageView* view = large->view();
        const QRect r = view->imageRect();
        const QPoint at = r.topLeft() + QPoint(r.width() * 3 / 4, r.height() / 3);
        QMouseEvent move(QEvent::MouseMove, QPointF(at), view->mapToGlobal(QPointF(at)), Qt::NoButton, Qt::NoButton,
                         Qt::NoModifier);
        QApplication::sendEvent(view, &move);
        const QPoint texel = view->texelAt(QPointF(at));
        QVERIFY2(std::abs(texel.x() - 768) <= 1 && std::abs(texel.y() - 170) <= 1,
                 qPrintable(QString("%1 %2").arg(texel.x()).arg(texel.y())));
        QVERIFY(!large->readout().isEmpty());
        QCOMPARE(large->readout(), view->valueText(texel.x(), texel.y()));
        const glm::vec3 v = view->image().at(texel.x(), texel.y());
        QVERIFY(large->readout().contains(QString::number(double(v.g), 'f', 4)));
        large->close();
    }
};

// The editor's GL 4.5 core format must be the default before QTEST_MAIN makes the application.
Q_CONSTRUCTOR_FUNCTION(configureSurfaceFormat)
QTEST_MAIN(EditorPanelsTest)
#include "test_editor_panels.moc"
