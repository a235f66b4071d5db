// render_app.h - the shared command line of ppom-render and ppom-reference.
#pragma once

// reference: render the displaced micro-mesh (ground truth) instead of the cooked shell.
int runRenderApp(int argc, char** argv, bool reference);
