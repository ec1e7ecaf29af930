// SPDX-License-Identifier: BSD-3-Clause
// Which contacts the contact check has reported already (private to src/validity).
#pragma once

#include <cstddef>
#include <vector>

namespace twinmcs::detail
{
    /**
     * The contacts reported so far, one flag per track and target (the world bounds, each obstacle, each
     * other track): each kind of contact is reported once per track and target, the earliest one found.
     */
    class ReportedContacts
    {
    public:
        /** What a track can come into contact with. */
        struct Target
        {
            /** The kind of target. */
            enum class Kind
            {
                Bounds,
                Obstacle,
                Track
            };

            /** The kind. */
            Kind kind;
            /** The index of the obstacle in the scenario or of the track; 0 for the bounds. */
            std::size_t index;

            /** The world bounds. */
            static Target bounds()
            {
                return {Kind::Bounds, 0};
            }

            /** Obstacle `o` of the scenario. */
            static Target obstacle(std::size_t o)
            {
                return {Kind::Obstacle, o};
            }

            /** Track `q`. */
            static Target track(std::size_t q)
            {
                return {Kind::Track, q};
            }
        };

        /** Nothing reported yet, for `tracks` tracks among `obstacles` obstacles. */
        ReportedContacts(std::size_t tracks, std::size_t obstacles)
          : obstacles_(obstacles), targets_(1 + obstacles + tracks), flags_(tracks * targets_, false)
        {
        }

        /** Whether the contact of track `p` with `target` has been reported. */
        bool contains(std::size_t p, const Target &target) const
        {
            return flags_[slot(p, target)];
        }

        /** Notes that the contact of track `p` with `target` has been reported. */
        void insert(std::size_t p, const Target &target)
        {
            flags_[slot(p, target)] = true;
        }

    private:
        std::size_t slot(std::size_t p, const Target &target) const
        {
            switch (target.kind)
            {
                case Target::Kind::Bounds:
                    return p * targets_;
                case Target::Kind::Obstacle:
                    return p * targets_ + 1 + target.index;
                case Target::Kind::Track:
                    break;
            }
            return p * targets_ + 1 + obstacles_ + target.index;
        }

        std::size_t obstacles_;
        std::size_t targets_;
        std::vector<bool> flags_;
    };
}  // namespace twinmcs::detail
