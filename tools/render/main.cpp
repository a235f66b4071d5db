// ppom-render: a cooked glTF rendered headless with prism POM, classic POM or the base mesh.
#include "render_app.h"

int main(int argc, char** argv) { return runRenderApp(argc, argv, false); }
