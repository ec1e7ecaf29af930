// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/collision/ConvexDecomposition.h>

#include <twinmcs/collision/PlanarGeometry.h>
#include <twinmcs/model/ModelError.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace twinmcs
{
    namespace
    {
        using Indices = std::vector<std::size_t>;

        // Removes repeated consecutive vertices and vertices collinear with their neighbours (going straight
        // on or doubling back), until none is left.
        std::vector<Vec2> simplify(std::vector<Vec2> pts)
        {
            bool changed = true;
            while (changed && pts.size() >= 3)
            {
                changed = false;
                for (std::size_t i = 0; i < pts.size() && pts.size() >= 3; ++i)
                {
                    const std::size_t n = pts.size();
                    const Vec2 &prev = pts[(i + n - 1) % n];
                    const Vec2 &next = pts[(i + 1) % n];
                    if (pts[i] == prev || orientation(prev, pts[i], next) == 0.0)
                    {
                        pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(i));
                        changed = true;
                        break;
                    }
                }
            }
            return pts;
        }

        // True when p lies inside or on the triangle (a, b, c), which is counter-clockwise.
        bool inTriangle(const Vec2 &p, const Vec2 &a, const Vec2 &b, const Vec2 &c)
        {
            return orientation(a, b, p) >= 0.0 && orientation(b, c, p) >= 0.0 && orientation(c, a, p) >= 0.0;
        }

        // Ear clipping of the counter-clockwise simple polygon pts (no collinear vertices) into triangles,
        // each a counter-clockwise triple of indices into pts.
        std::vector<Indices> triangulate(const std::vector<Vec2> &pts)
        {
            Indices ring(pts.size());
            for (std::size_t i = 0; i < ring.size(); ++i)
            {
                ring[i] = i;
            }
            std::vector<Indices> triangles;
            while (ring.size() > 3)
            {
                const std::size_t n = ring.size();
                bool clipped = false;
                for (std::size_t k = 0; k < n && !clipped; ++k)
                {
                    const std::size_t ip = ring[(k + n - 1) % n];
                    const std::size_t ic = ring[k];
                    const std::size_t in = ring[(k + 1) % n];
                    const double turn = orientation(pts[ip], pts[ic], pts[in]);
                    if (turn == 0.0 && (pts[ic] - pts[ip]).dot(pts[in] - pts[ic]) > 0.0)
                    {
                        // Clipping made ic a straight-through vertex: dropping it keeps the region.
                        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
                        clipped = true;
                        break;
                    }
                    if (!(turn > 0.0))
                    {
                        continue;
                    }
                    bool empty = true;
                    for (std::size_t m = 0; m < n && empty; ++m)
                    {
                        const std::size_t iv = ring[m];
                        if (iv == ip || iv == ic || iv == in || pts[iv] == pts[ip] || pts[iv] == pts[ic] ||
                            pts[iv] == pts[in])
                        {
                            continue;
                        }
                        empty = !inTriangle(pts[iv], pts[ip], pts[ic], pts[in]);
                    }
                    if (empty)
                    {
                        triangles.push_back({ip, ic, in});
                        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
                        clipped = true;
                    }
                }
                if (!clipped)
                {
                    throw ModelError("points", "cannot be split into convex pieces (no ear found; is the polygon "
                                               "simple?)");
                }
            }
            if (orientation(pts[ring[0]], pts[ring[1]], pts[ring[2]]) > 0.0)
            {
                triangles.push_back(ring);
            }
            return triangles;
        }

        // Where edge (a, b) occurs in piece p (index of a, with b following), or p.size() if it does not.
        std::size_t findEdge(const Indices &p, std::size_t a, std::size_t b)
        {
            for (std::size_t k = 0; k < p.size(); ++k)
            {
                if (p[k] == a && p[(k + 1) % p.size()] == b)
                {
                    return k;
                }
            }
            return p.size();
        }

        // Tries to merge piece q into piece p across the diagonal p[k] -> p[k + 1] (which q holds reversed);
        // returns true and replaces p by the union when the union is convex at both ends of the diagonal.
        bool tryMerge(const std::vector<Vec2> &pts, Indices &p, std::size_t k, const Indices &q, std::size_t kq)
        {
            const std::size_t np = p.size();
            const std::size_t nq = q.size();
            const std::size_t a = p[k];
            const std::size_t b = p[(k + 1) % np];
            // In p: ... pa, a, b, pb ...; in q: ... qb, b, a, qa ...
            const std::size_t pa = p[(k + np - 1) % np];
            const std::size_t pb = p[(k + 2) % np];
            const std::size_t qa = q[(kq + 2) % nq];
            const std::size_t qb = q[(kq + nq - 1) % nq];
            if (orientation(pts[pa], pts[a], pts[qa]) < 0.0 || orientation(pts[qb], pts[b], pts[pb]) < 0.0)
            {
                return false;
            }
            // Union: p from b round to a, then q after a up to before b.
            Indices merged;
            merged.reserve(np + nq - 2);
            for (std::size_t s = 0; s < np; ++s)
            {
                merged.push_back(p[(k + 1 + s) % np]);
            }
            for (std::size_t s = 2; s < nq; ++s)
            {
                merged.push_back(q[(kq + s) % nq]);
            }
            p = std::move(merged);
            return true;
        }

        // Hertel-Mehlhorn: removes every diagonal whose removal keeps both sides' union convex.
        void mergePieces(const std::vector<Vec2> &pts, std::vector<Indices> &pieces)
        {
            bool merged = true;
            while (merged)
            {
                merged = false;
                for (std::size_t i = 0; i < pieces.size() && !merged; ++i)
                {
                    for (std::size_t k = 0; k < pieces[i].size() && !merged; ++k)
                    {
                        const std::size_t a = pieces[i][k];
                        const std::size_t b = pieces[i][(k + 1) % pieces[i].size()];
                        for (std::size_t j = 0; j < pieces.size() && !merged; ++j)
                        {
                            if (j == i)
                            {
                                continue;
                            }
                            const std::size_t kq = findEdge(pieces[j], b, a);
                            if (kq < pieces[j].size() && tryMerge(pts, pieces[i], k, pieces[j], kq))
                            {
                                pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(j));
                                merged = true;
                            }
                        }
                    }
                }
            }
        }
    }  // namespace

    std::vector<std::vector<Vec2>> decomposeSimplePolygon(const std::vector<Vec2> &points)
    {
        for (const Vec2 &p : points)
        {
            if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
            {
                throw ModelError("points", "must be finite");
            }
        }
        std::vector<Vec2> pts = points;
        if (signedArea(pts.data(), pts.size()) < 0.0)
        {
            std::reverse(pts.begin(), pts.end());
        }
        pts = simplify(std::move(pts));
        if (pts.size() < 3)
        {
            throw ModelError("points", "needs at least 3 distinct, non-collinear vertices");
        }
        if (!(signedArea(pts.data(), pts.size()) > 0.0))
        {
            throw ModelError("points", "must enclose a positive area");
        }

        std::vector<Indices> pieces = triangulate(pts);
        mergePieces(pts, pieces);

        std::vector<std::vector<Vec2>> result;
        result.reserve(pieces.size());
        for (const Indices &piece : pieces)
        {
            std::vector<Vec2> poly;
            poly.reserve(piece.size());
            for (std::size_t i : piece)
            {
                poly.push_back(pts[i]);
            }
            // Merging may leave a straight-through vertex where a diagonal met an edge in line.
            poly = simplify(std::move(poly));
            if (!isStrictlyConvex(poly.data(), poly.size()))
            {
                throw ModelError("points", "cannot be split into convex pieces (degenerate geometry)");
            }
            result.push_back(std::move(poly));
        }
        return result;
    }
}  // namespace twinmcs
