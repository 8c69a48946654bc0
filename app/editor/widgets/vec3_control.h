#pragma once
// Three spin boxes for a position, rotation or scale.

#include <glm/glm.hpp>

#include <QWidget>

#include <array>

class QDoubleSpinBox;

namespace lookbench::editor {

class Vec3Control : public QWidget {
    Q_OBJECT
public:
    Vec3Control(double minimum, double maximum, double step, QWidget* parent = nullptr);
    void setValue(const glm::vec3& v);
    glm::vec3 value() const;
    QDoubleSpinBox* component(int i) const { return m_spins[size_t(i)]; }

signals:
    void valueEdited(const glm::vec3& value);
    void editFinished();

private:
    std::array<QDoubleSpinBox*, 3> m_spins{};
    bool m_updating = false;
};

} // namespace lookbench::editor
