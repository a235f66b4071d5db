// meshopt_out.h - optional EXT_meshopt_compression of the output (--meshopt).
#pragma once

#include "write.h"

namespace ppom::cook {

// Compresses the output's bufferViews with meshoptimizer's codecs, losslessly (no filters, so every
// byte decodes back as it was): base-mesh attributes and the shell's streams as ATTRIBUTES with
// their element stride, index views as INDICES (exact order: the shell's per-edge data follows the
// base triangles' corner order, which TRIANGLES mode may rotate), height levels and any other
// view as 4-byte ATTRIBUTES. Image and Draco views stay as they are, and so does any view that
// would not shrink or whose length the codec cannot take. The raw views move to a fallback buffer
// without bytes, so EXT_meshopt_compression becomes required. Fills `stats.meshopt`, bytes before
// and after per stream. Runs after every view is added, before OutputBuilder::finish().
void applyMeshopt(OutputBuilder& out, CookStats& stats);

}  // namespace ppom::cook
