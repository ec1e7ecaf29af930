// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Vec2.h>

#include <vector>

namespace twinmcs
{
    /**
     * Splits a simple polygon (px; either winding; convex or not) into strictly convex counter-clockwise
     * pieces that cover it exactly and overlap only along shared edges: an ear-clipping triangulation whose
     * diagonals are then removed wherever the two sides merge into a convex polygon (Hertel-Mehlhorn, at most
     * four times the minimum number of pieces). Collinear and repeated consecutive vertices are dropped, so
     * no piece has three collinear vertices. A convex input comes back as one piece.
     *
     * @throws ModelError ("points", reason) with fewer than 3 distinct non-collinear vertices, non-finite
     *         points, zero area, or when no ear can be found (the polygon is not simple).
     */
    std::vector<std::vector<Vec2>> decomposeSimplePolygon(const std::vector<Vec2> &points);
}  // namespace twinmcs
