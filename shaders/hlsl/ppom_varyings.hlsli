// ppom_varyings.hlsli - what the HLSL vertex entries pass to the fragment entries, declared once
// for both stages (the GLSL entries declare theirs by location; the shader tests check both agree).

struct PrismVaryings {
    float4 position : SV_Position;  // the fragment stage reads gl_FragCoord here
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vPrism : TEXCOORD1;
};

struct BaseVaryings {
    float4 position : SV_Position;
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vTriangle : TEXCOORD1;
    [[vk::location(2)]] float3 vBary : TEXCOORD2;
};
