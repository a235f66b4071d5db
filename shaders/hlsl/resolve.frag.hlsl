// resolve.frag.hlsl - hidden-fragment culling's resolve passes: the depth buffer from the hits
// the culling phases recorded (ppomResolvedDepth, ../frame/ppom_fragment.h; render_plan.h Phase).
#define PPOM_HLSL 1
#define PPOM_USE_RESOLVE 1
#include "../frame/ppom_fragment.h"

float main(float4 position : SV_Position) : SV_Depth
{
    if (ppomResolveKeeps(position)) discard;
    return ppomResolvedDepth(position);
}
