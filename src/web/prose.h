#pragma once
//! Every sentence the panel shows about the mathematics, in one place.

#include "normals.h"

namespace prose {

//! Under the schemes' list, the one shown: its term and what sets it apart (in the symbols of
//! lab::kGlyphRanges, which the panel's font has).
inline const char* const kSchemeNotes[ddg::kSchemeCount] = {
    "Σ N_f: every face counts the same, however small, so the normal changes when the faces "
    "around p are cut differently.",
    "Σ A_f N_f, the vector area (at an interior vertex of a closed triangle mesh, ⅓ of it is the volume "
    "gradient): large faces count more. "
    "At a vertex inside the surface it depends only on the ring of neighbours, not on where p is.",
    "Σ θ_f N_f, θ_f the tip angle at p: unchanged however the faces around p are cut "
    "into flat pieces.",
    "the area gradient ∇A = Σ ½ u_f⊥ (the cotan formula on triangles): outward on convex surfaces, "
    "inward on concave ones, undefined where the surface is flat.",
    "Σ (e_j × e_j+1) / (|e_j|² |e_j+1|²), e_j = p_j − p (Max 1999): exact when p and its "
    "neighbours lie on a sphere.",
    "Σ −½ φ_e ê over the edges e at p, φ_e the signed dihedral angle: away from the boundary, the "
    "gradient of the total mean curvature, outward where the Gauss curvature is positive (beyond the homework).",
};

//! The ranking's sentence: where each scheme is exact or close, and what breaks it (docs/shapes.md
//! has the measurements behind each).
inline const char* const kGoodAt[ddg::kSchemeCount] = {
    "faces around each vertex that are alike (regular grids)",
    "faces around each vertex of like size",
    "any cut of flat pieces: a planar polygon's tip angle at p is the same however it is split",
    "a mean curvature well away from zero",
    "a vertex whose neighbours lie with it on one sphere (spheres; the torus and the cylinder on their grids)",
    "a Gauss curvature well away from zero",
};
inline const char* const kBrokenBy[ddg::kSchemeCount] = {
    "an uneven cut: every face counts the same however small",
    "faces of very different sizes around a vertex: the large outweigh the small (the uv-sphere's poles)",
    "curved cells cut unevenly (random flips of the monkey saddle: 22 times its error on the regular grid)",
    "a small mean curvature: on a nearly flat piece or a saddle its direction is ill-conditioned",
    "neighbours far off one common sphere (long thin cells, flipped)",
    "a small Gauss curvature: on a nearly flat piece its direction is ill-conditioned",
};
inline const char* const kRanking =
    "Each scheme's angle to the exact normal of the shape shown, over its interior vertices (the curvature "
    "normals up to their sign, which is that of H or K), best first; it follows every edit.";

inline const char* const kDragTool =
    "Grab a vertex with the left button and move it in the view plane, or, up and down the screen, along the normal "
    "shown (with mean curvature shown: along the area gradient); the right button orbits. The gradient of the total "
    "area A with respect to the vertex is the sum over its faces of ½ u⊥, each "
    "face's opposite edge turned a quarter toward the vertex (orange arrows, one per face); on triangles it is the "
    "cotan formula ½ Σ (cot α + cot β)(p − p_j). Moving the vertex along it grows the area fastest. At an "
    "interior vertex of a closed triangle mesh the volume gradient ⅓ Σ A_f N_f (blue) is parallel to the "
    "area-weighted normal (green); on polygons and at the boundary the two differ, and the panel shows by how much.";

//! Beside the volume gradient in the drag readout: whether ⅓ Σ A_f N_f is it at the vertex dragged.
inline const char* const kVolumeIdentity[] = {
    "here ⅓ Σ A_f N_f is the volume gradient (the vertex is inside the surface, its faces triangles): it "
    "agrees with the finite differences",
    "not here: at a boundary vertex ⅓ Σ A_f N_f is not the volume gradient (an open surface encloses no volume)",
    "not here: beside a polygon ⅓ Σ A_f N_f is not the volume gradient (a polygon that is not planar bounds "
    "no single cone)",
};

inline const char* const kTessellationLab =
    "Flip edges of the triangulation without moving any vertex — at random, or by clicking one with the "
    "edge tool — or pick another tessellation of a shape above, and see which schemes' normals move. Flips that "
    "keep the surface take only edges between two triangles in one plane (a convex quad): the surface stays, "
    "only its cut changes. Flips of any edge bend the surface too.";

inline const char* const kConvergence =
    "The shape above with its tessellation, in triangles, refined five times (the resolution doubling from "
    "half its default): each scheme's RMS angle to the exact normal at interior vertices, and the order fitted to "
    "log error against log h (order 2: the error falls fourfold as h halves). Mean and Gauss curvature are "
    "compared with sign(H) N and sign(K) N, where |H| and |K| are at least a tenth of their largest.";

inline const char* const kSameShape =
    "same shape, other tessellation: regular, alternating and random-flips keep the vertices (fans too, at an even "
    "resolution, but not on the cube), and the panel reports how far each scheme moved; anisotropic and jitter move "
    "the vertices";
inline const char* const kRegionNote = "polygons in the region become triangles; then its edges flip";

}  // namespace prose
