// ppom_core.h - the prism geometry shared by the cooker, the runtime's CPU tests and the shaders.
// Pure functions only; compiles as C++, GLSL 450 and HLSL through ppom_lang.h.
#ifndef PPOM_CORE_H
#define PPOM_CORE_H

#include "ppom_lang.h"

PPOM_CORE_BEGIN

// Twist of the slab over base edge a -> b with extrusion directions na, nb, seen from the prism
// whose base triangle winds a -> b counter-clockwise.
//
// The slab is the bilinear patch between bottom corners a + lo*na, b + lo*nb and top corners
// a + hi*na, b + hi*nb. The patch lies inside the tetrahedron of its four corners, whose boundary
// is the two possible triangulations; the crease of diagonal bottom(a) -> top(b) sits at
// (hi - lo) * (nb - na) / 4 from the patch centre. The value returned is that offset's component
// along the slab's outward direction (b - a) x (na + nb): positive means the crease of the
// bottom(a) -> top(b) split points out of the prism, so that split bounds the patch from outside
// (Ramsey et al. 2004; the paper's "pointing outwards").
//
// Symmetry the shell relies on: the neighbour across the edge evaluates slabTwist(b, a, nb, na)
// and gets the bit-identical value (each factor flips sign exactly), so both sides agree on the
// geometry and each takes the split that is outward for itself.
PPOM_INLINE float slabTwist(vec3 a, vec3 b, vec3 na, vec3 nb)
{
    return dot(nb - na, cross(b - a, na + nb));
}

// True when slab a -> b should be split along bottom(a) -> top(b). A planar slab (twist exactly
// zero) takes bottom(b) -> top(a); both splits lie on the plane then.
PPOM_INLINE bool slabSplitsBottomStartToTopEnd(vec3 a, vec3 b, vec3 na, vec3 nb)
{
    return slabTwist(a, b, na, nb) > 0.0;
}

// Point of the prism over base triangle (v0, v1, v2) with directions (n0, n1, n2) at barycentrics
// (b0, b1, b2) and height w: P(b, w) = sum_k b_k (v_k + w n_k) (schemas/PPOM_prism_shell/README.md, "The prism").
PPOM_INLINE vec3 prismPoint(vec3 v0, vec3 v1, vec3 v2, vec3 n0, vec3 n1, vec3 n2, vec3 bary, float w)
{
    return bary.x * (v0 + w * n0) + bary.y * (v1 + w * n1) + bary.z * (v2 + w * n2);
}

PPOM_CORE_END

#endif
