// ppom-reference: the ground truth of a cooked glTF (its displaced surface, micro-tessellated below a
// texel), rendered headless with the same camera, light and shading as ppom-render.
#include "render_app.h"

int main(int argc, char** argv) { return runRenderApp(argc, argv, true); }
