#pragma once
// A full-viewport draw split by the frame's coverage rectangle (scene/screen_bounds.h): one draw when
// the rectangle is the whole viewport; otherwise `inside` scissored to the rectangle (unless it is
// empty) and `outside` to each band around it. Counts the draws it issues.

#include "gl/gl_objects.h"
#include "scene/screen_bounds.h"

namespace lookbench::render {

struct CoverageSplit {
    PixelRect coverage;
    PixelRect viewport;
    int* drawCalls = nullptr;

    template <class Inside, class Outside>
    void draw(const Inside& inside, const Outside& outside) const
    {
        if (coverage == viewport) {
            inside();
            ++*drawCalls;
            return;
        }
        const auto scissored = [&](const PixelRect& r, const auto& drawPart) {
            if (r.empty())
                return;
            glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
            drawPart();
            ++*drawCalls;
        };
        glEnable(GL_SCISSOR_TEST);
        scissored(coverage, inside);
        for (const PixelRect& band : bandsAround(viewport, coverage))
            scissored(band, outside);
        glDisable(GL_SCISSOR_TEST);
    }
};

} // namespace lookbench::render
