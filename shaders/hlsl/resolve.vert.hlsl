// resolve.vert.hlsl - one triangle over the whole target, for hidden-fragment culling's resolve
// passes (resolve.frag.hlsl).
#define PPOM_HLSL 1
#include "../core/ppom_lang.h"

float4 main(int v : SV_VertexID) : SV_Position
{
    return float4(v == 1 ? 3.0f : -1.0f, v == 2 ? 3.0f : -1.0f, 0.0f, 1.0f);
}
