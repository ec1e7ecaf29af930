// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/guide/GuideCache.h>

#include <algorithm>
#include <list>
#include <mutex>

namespace twinmcs
{
    namespace
    {
        struct Entry
        {
            std::weak_ptr<const CollisionWorld> world;
            const CollisionWorld *address;
            PairPose goal;
            PairGuideOptions options;
            std::shared_ptr<const PairGuide> guide;
        };

        struct Store
        {
            std::mutex mutex;
            std::list<Entry> entries;  // most recently used first
        };

        Store &store()
        {
            static Store s;
            return s;
        }

        bool samePose(const PairPose &a, const PairPose &b)
        {
            return a.center == b.center && a.heading == b.heading && a.separation == b.separation;
        }
    }  // namespace

    std::shared_ptr<const PairGuide> GuideCache::get(const std::shared_ptr<const CollisionWorld> &world,
                                                     const PairPose &goal, const PairGuideOptions &options, bool *built,
                                                     const std::function<bool()> &stop)
    {
        Store &s = store();
        {
            std::lock_guard<std::mutex> lock(s.mutex);
            // Entries of destroyed worlds go first (their addresses may be reused).
            s.entries.remove_if([](const Entry &e) { return e.world.expired(); });
            const auto hit = std::find_if(s.entries.begin(), s.entries.end(), [&](const Entry &e) {
                return e.address == world.get() && samePose(e.goal, goal) && e.options == options;
            });
            if (hit != s.entries.end())
            {
                s.entries.splice(s.entries.begin(), s.entries, hit);
                if (built != nullptr)
                    *built = false;
                return hit->guide;
            }
        }
        // Built outside the lock: two threads asking for the same new guide may both build it.
        auto guide = std::make_shared<const PairGuide>(*world, goal, options, stop);
        if (built != nullptr)
            *built = true;
        if (!guide->complete())
            return guide;
        std::lock_guard<std::mutex> lock(s.mutex);
        s.entries.push_front({world, world.get(), goal, options, guide});
        while (s.entries.size() > kCapacity)
            s.entries.pop_back();
        return guide;
    }

    void GuideCache::clear()
    {
        Store &s = store();
        std::lock_guard<std::mutex> lock(s.mutex);
        s.entries.clear();
    }
}  // namespace twinmcs
