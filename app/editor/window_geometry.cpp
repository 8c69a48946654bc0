#include "editor/window_geometry.h"

#include <QComboBox>
#include <QDockWidget>
#include <QFormLayout>
#include <QGuiApplication>
#include <QMainWindow>
#include <QPushButton>
#include <QTimer>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QWidget>

#include <algorithm>
#include <cmath>

namespace lookbench::editor {

void placeOnFirstLaunch(QWidget* window, double fraction)
{
    QScreen* screen = window->screen() ? window->screen() : QGuiApplication::primaryScreen();
    if (!screen) {
        window->resize(1280, 800);
        return;
    }
    const QRect available = screen->availableGeometry();
    QSize size(int(std::lround(available.width() * fraction)), int(std::lround(available.height() * fraction)));
    size = size.expandedTo(window->minimumSizeHint()).boundedTo(available.size());
    window->resize(size);
    // The frame is not known before the window is shown: centre the client area, near enough.
    window->move(available.center() - QPoint(size.width() / 2, size.height() / 2));
}

void narrowSideDocks(QMainWindow* window, int width)
{
    // Per side, the widest minimum of the docks tabbed there: a dock that scrolls sideways is worse.
    QList<QDockWidget*> docks;
    QList<int> widths;
    for (Qt::DockWidgetArea area : {Qt::LeftDockWidgetArea, Qt::RightDockWidgetArea}) {
        QDockWidget* first = nullptr;
        int wanted = width;
        for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
            if (window->dockWidgetArea(dock) != area)
                continue;
            first = first ? first : dock;
            if (auto* scroll = qobject_cast<QScrollArea*>(dock->widget()); scroll && scroll->widget())
                wanted = std::max(wanted, scroll->widget()->minimumSizeHint().width() +
                                              scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth() + 2);
        }
        if (first) {
            docks << first;
            widths << wanted;
        }
    }
    window->resizeDocks(docks, widths, Qt::Horizontal);
}

namespace {
// Runs narrowSideDocks once more when the window is first shown: before that the main window's layout
// has not been activated and sizes the docks by their panels' size hints, not the width asked.
class NarrowOnFirstShow : public QObject {
public:
    NarrowOnFirstShow(QMainWindow* window, int width) : QObject(window), m_window(window), m_width(width) {}

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (watched == m_window && event->type() == QEvent::Show) {
            QMainWindow* window = m_window;
            const int width = m_width;
            QTimer::singleShot(0, window, [window, width] { narrowSideDocks(window, width); });
            deleteLater();
        }
        return false;
    }

private:
    QMainWindow* m_window;
    int m_width;
};
} // namespace

void narrowSideDocksWhenShown(QMainWindow* window, int width)
{
    window->installEventFilter(new NarrowOnFirstShow(window, width));
}

void compactDockPanels(QMainWindow* window)
{
    for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
        auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
        QWidget* panel = scroll ? scroll->widget() : dock->widget();
        if (!panel)
            continue;
        for (QComboBox* box : panel->findChildren<QComboBox*>()) {
            box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
            box->setMinimumContentsLength(4); // it still grows into the dock's width; only the minimum shrinks
        }
        // Text buttons as narrow as their text (the style's 80 px minimum is for dialog buttons).
        for (QPushButton* button : panel->findChildren<QPushButton*>())
            if (button->minimumWidth() == 0 && !button->text().isEmpty())
                button->setMinimumWidth(button->fontMetrics().horizontalAdvance(button->text()) + button->fontMetrics().height());
        for (QFormLayout* form : panel->findChildren<QFormLayout*>())
            form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    }
}

} // namespace lookbench::editor
