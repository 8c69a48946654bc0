#pragma once
// One material texture slot: thumbnail, Load..., Clear, colour space, and drop target. A file is
// probed before it is offered to the document; a refused file leaves the slot as it was.

#include "material/material.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace lookbench::editor {

class TextureSlotWidget : public QWidget {
    Q_OBJECT
public:
    TextureSlotWidget(TextureSlot slot, QWidget* parent = nullptr);
    TextureSlot slot() const { return m_slot; }

    // Shows `ref` (from the document); reprobes only when the path changed.
    void showTexture(const TextureRef& ref);
    // Probes `path`; emits textureChosen when usable, otherwise refused with the reason. Returns ok.
    bool tryLoad(const QString& path);
    QString errorText() const;
    QComboBox* colorSpaceBox() const { return m_colorSpace; }
    // The channel choice of a separate roughness / metallic / occlusion map; nullptr on other slots.
    QComboBox* channelBox() const { return m_channel; }
    bool hasThumbnail() const;

    static QString slotLabel(TextureSlot slot);

signals:
    void textureChosen(lookbench::TextureSlot slot, const QString& path);
    void textureCleared(lookbench::TextureSlot slot);
    void colorSpaceChosen(lookbench::TextureSlot slot, lookbench::TextureColorSpace space);
    void channelChosen(lookbench::TextureSlot slot, lookbench::TextureChannel channel);
    void refused(const QString& message);

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    TextureSlot m_slot;
    QLabel* m_thumbnail;
    QLabel* m_name;
    QLabel* m_error;
    QPushButton* m_clear;
    QComboBox* m_colorSpace;
    QComboBox* m_channel = nullptr;
    QString m_shownPath;
};

} // namespace lookbench::editor
