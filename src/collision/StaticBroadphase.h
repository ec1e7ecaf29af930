// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/ConvexPiece.h>
#include <twinmcs/model/Vec2.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/detail/node_base.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace twinmcs
{
    /**
     * The broadphase over the static convex pieces of a world: one fcl::CollisionObjectd per piece (a z-axis
     * fcl::Cylinderd for a circle, an fcl::Convexd prism over z in [-1, 1] for a polygon), registered in an
     * fcl::DynamicAABBTreeCollisionManagerd. Queries walk the manager's AABB tree directly: they are const,
     * allocation-free and thread-safe, and never call FCL's collide() or distance().
     */
    class StaticBroadphase
    {
    public:
        /** Builds the tree over pieces[0, count), which must all be static and outlive this object. */
        StaticBroadphase(const std::vector<ConvexPiece> &pieces, std::size_t count);
        ~StaticBroadphase();
        StaticBroadphase(const StaticBroadphase &) = delete;
        StaticBroadphase &operator=(const StaticBroadphase &) = delete;

        /** Number of pieces in the tree. */
        std::size_t size() const
        {
            return objects_.size();
        }

        /** The FCL object of piece k (k < size()), at its place at t = 0, e.g. for an exact fcl::collide(). */
        const fcl::CollisionObjectd &object(std::size_t k) const
        {
            return *objects_[k];
        }

        /**
         * Calls visit(k) (k: the piece index) for every piece whose axis-aligned box overlaps (or touches) the
         * rectangle [lo - margin, hi + margin] (px), nearer subtrees first. `margin` is read again at every
         * tree node, so visit may shrink the variable it refers to; visit returns false to stop the walk.
         */
        template <typename Visitor>
        void forEachNear(const Vec2 &lo, const Vec2 &hi, const double &margin, Visitor &&visit) const
        {
            const Node *root = manager_.getTree().getRoot();
            if (root != nullptr)
            {
                walk(root, lo, hi, margin, visit);
            }
        }

        /** Calls visit(k) for every piece whose axis-aligned box overlaps or touches [lo, hi]; visit returns void. */
        template <typename Visitor>
        void forEachOverlapping(const Vec2 &lo, const Vec2 &hi, Visitor &&visit) const
        {
            const double margin = 0.0;
            forEachNear(lo, hi, margin, [&visit](std::size_t k) {
                visit(k);
                return true;
            });
        }

    private:
        using Node = fcl::detail::NodeBase<fcl::AABBd>;

        // The larger of the x and y gaps between the node's box and [lo, hi] (0 when they overlap).
        static double gap(const Node *node, const Vec2 &lo, const Vec2 &hi)
        {
            const fcl::Vector3d &bmin = node->bv.min_;
            const fcl::Vector3d &bmax = node->bv.max_;
            const double gx = std::max(bmin.x() - hi.x(), lo.x() - bmax.x());
            const double gy = std::max(bmin.y() - hi.y(), lo.y() - bmax.y());
            return std::max(0.0, std::max(gx, gy));
        }

        template <typename Visitor>
        static bool walk(const Node *node, const Vec2 &lo, const Vec2 &hi, const double &margin, Visitor &visit)
        {
            if (gap(node, lo, hi) > margin)
            {
                return true;
            }
            if (node->isLeaf())
            {
                const auto *object = static_cast<const fcl::CollisionObjectd *>(node->data);
                return visit(*static_cast<const std::size_t *>(object->getUserData()));
            }
            const Node *first = node->children[0];
            const Node *second = node->children[1];
            if (gap(second, lo, hi) < gap(first, lo, hi))
            {
                std::swap(first, second);
            }
            return walk(first, lo, hi, margin, visit) && walk(second, lo, hi, margin, visit);
        }

        std::vector<std::size_t> indices_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
        fcl::DynamicAABBTreeCollisionManagerd manager_;
    };
}  // namespace twinmcs
