#pragma once
// Where on screen a frame's draws can put fragments: a conservative pixel rectangle, the union of
// each draw's projected bounds. A multisampled frame clears and resolves its samples only inside
// it and shows the sky alone outside (SceneRenderer): around a preview sphere that is half of a
// 1920x1080 frame whose samples are neither cleared nor loaded.
//
// Conservative means every sample a triangle inside the bounds can cover lies in the rectangle:
// a bound is used only when it lies wholly in front of the eye (w > 0 at every point), else the
// draw counts as covering the whole viewport. Non-finite data covers the whole viewport too.

#include <glm/glm.hpp>

#include <array>

namespace lookbench {

// Window pixels [x0, x1) x [y0, y1), GL's origin (bottom left).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long long area() const { return empty() ? 0 : (long long)(x1 - x0) * (y1 - y0); }
    bool operator==(const PixelRect&) const = default;
};

// `outer` less `inner` as four bands (below, above, left, right of it; some may be empty), or
// `outer` alone when `inner` is empty. `inner` must lie inside `outer`.
std::array<PixelRect, 4> bandsAround(const PixelRect& outer, const PixelRect& inner);

class ScreenCoverage {
public:
    // `view` and `projection` as the frame draws with; a `width` x `height` viewport.
    ScreenCoverage(const glm::mat4& view, const glm::mat4& projection, int width, int height);

    // A draw of a mesh with these local bounds (box, and the sphere about `centre` that holds every
    // vertex) under `world`. The tighter of the two projected rectangles is kept, i.e. their
    // intersection: both hold the mesh, so the intersection does.
    void add(const glm::mat4& world, const glm::vec3& boxMin, const glm::vec3& boxMax, const glm::vec3& centre,
             float radius);

    // The union so far, inside the viewport; empty if nothing was added or all of it is off-screen.
    PixelRect rect() const { return m_rect; }
    bool coversViewport() const { return m_rect == viewport(); }

private:
    PixelRect viewport() const { return {0, 0, m_width, m_height}; }
    // NDC bounds (x min, y min, x max, y max) of the box, or false if some corner is not in front.
    bool boxNdc(const glm::mat4& world, const glm::vec3& boxMin, const glm::vec3& boxMax, glm::vec4& ndc) const;
    bool sphereNdc(const glm::mat4& world, const glm::vec3& centre, float radius, glm::vec4& ndc) const;

    glm::mat4 m_view, m_projection;
    int m_width, m_height;
    PixelRect m_rect;
};

} // namespace lookbench
