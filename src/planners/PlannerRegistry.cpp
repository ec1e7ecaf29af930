// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/ArtificialBeeColonyPlanner.h>
#include <twinmcs/planners/CuckooSearchPlanner.h>
#include <twinmcs/planners/ImperialistFireflyPlanner.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/PrioritizedPlanner.h>
#include <twinmcs/planners/STRRTstar.h>
#include <twinmcs/planners/ShortestDistancePlanner.h>
#include <twinmcs/planners/TwinMCS.h>

#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <utility>

namespace twinmcs
{
    namespace
    {
        template <typename PlannerT>
        PlannerInfo ompl(std::string name, std::string description, bool optimizing, bool dynamic = false)
        {
            return {std::move(name), std::move(description), optimizing, true,
                    [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr {
                        return std::make_shared<PlannerT>(si);
                    },
                    dynamic};
        }

        /**
         * OMPL 1.5.2's Lazy PRM (and Lazy PRM*) frees the states of its roadmap in clear() but not in its
         * destructor, so every state it sampled leaks when the planner is destroyed uncleared (LeakSanitizer
         * shows it). This subclass clears on destruction; it is the same planner otherwise.
         */
        template <typename LazyPlannerT>
        class ClearedOnDestruction final : public LazyPlannerT
        {
        public:
            using LazyPlannerT::LazyPlannerT;
            ClearedOnDestruction(const ClearedOnDestruction &) = delete;
            ClearedOnDestruction &operator=(const ClearedOnDestruction &) = delete;
            ~ClearedOnDestruction() override
            {
                LazyPlannerT::clear();
            }
        };

        // A step-wise planner: never simplified (that would destroy the steps the paper counts), dynamic.
        template <typename PlannerT>
        PlannerInfo stepwise(std::string name, std::string description)
        {
            return {std::move(name), std::move(description), false, false,
                    [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr {
                        return std::make_shared<PlannerT>(si);
                    },
                    true};
        }

        PlannerRegistry makeBuiltIn()
        {
            namespace og = ompl::geometric;
            PlannerRegistry registry;
            registry.add(ompl<og::RRT>("rrt", "OMPL RRT: rapidly-exploring random tree (LaValle 1998)", false, true));
            registry.add(ompl<og::RRTConnect>("rrtconnect", "OMPL RRT-Connect: bidirectional RRT (Kuffner & LaValle 2000)", false, true));
            registry.add(ompl<og::RRTstar>("rrtstar", "OMPL RRT*: asymptotically optimal RRT (Karaman & Frazzoli 2011)", true));
            registry.add(ompl<og::InformedRRTstar>("informedrrtstar", "OMPL Informed RRT* (Gammell et al. 2014), rejection-sampled informed set", true));
            registry.add(ompl<og::PRM>("prm", "OMPL PRM: probabilistic roadmap (Kavraki et al. 1996)", false));
            registry.add(ompl<og::PRMstar>("prmstar", "OMPL PRM*: asymptotically optimal PRM (Karaman & Frazzoli 2011)", true));
            registry.add(ompl<ClearedOnDestruction<og::LazyPRM>>("lazyprm", "OMPL Lazy PRM: roadmap with lazy collision checking (Bohlin & Kavraki 2000)", false));
            registry.add(ompl<ClearedOnDestruction<og::LazyPRMstar>>("lazyprmstar", "OMPL Lazy PRM*", true));
            registry.add(ompl<og::BITstar>("bitstar", "OMPL BIT*: batch informed trees (Gammell et al. 2015), rejection-sampled informed set", true));
            registry.add(ompl<og::KPIECE1>("kpiece", "OMPL KPIECE: projection-based exploration (Sucan & Kavraki 2009)", false));
            registry.add(ompl<og::BKPIECE1>("bkpiece", "OMPL bidirectional KPIECE", false));
            registry.add(ompl<og::LBTRRT>("lbtrrt", "OMPL LBT-RRT: lower-bound tree RRT, near-optimal (Salzman & Halperin 2014)", true));
            registry.add(ompl<og::TRRT>("trrt", "OMPL T-RRT: transition-based RRT (Jaillet et al. 2010)", false));
            registry.add(ompl<og::BiTRRT>("bitrrt", "OMPL bidirectional T-RRT", false));
            registry.add(stepwise<TwinMCS>("twin-mcs", "Twin-MCS: step-wise modified cuckoo search (Sahu, Das & Kabat)"));
            registry.add(stepwise<CuckooSearchPlanner>("cs", "CS: step-wise basic cuckoo search (Yang & Deb 2009), the paper's baseline"));
            registry.add(stepwise<ImperialistFireflyPlanner>("icfa", "ICFA: step-wise imperialist competitive firefly algorithm (Sadhu, Rakshit & Konar 2016), a paper competitor"));
            registry.add(stepwise<ArtificialBeeColonyPlanner>("abco", "ABCO: step-wise artificial bee colony (Karaboga & Basturk 2007), a paper competitor"));
            registry.add(stepwise<ShortestDistancePlanner>("sda", "SDA: step-wise shortest distance enumeration (Ali et al. 2016), a paper competitor"));
            registry.add({"strrtstar", "ST-RRT*: bidirectional, asymptotically optimal space-time RRT*, minimum arrival time (Grothe et al. 2022)",
                          true, false,
                          [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr {
                              return std::make_shared<STRRTstar>(si);
                          },
                          true});
            // Prioritised planning over every planner that plans in space-time.
            const std::vector<PlannerInfo> planners = registry.planners();
            for (const PlannerInfo &inner : planners)
                if (inner.dynamic)
                    registry.add({"prioritized:" + inner.name,
                                  "Prioritised planning: one pair at a time in space-time with " + inner.name +
                                      ", earlier pairs as moving obstacles (Erdmann & Lozano-Perez 1987; Cap et al. 2015)",
                                  false, false,
                                  [inner](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr {
                                      return std::make_shared<PrioritizedPlanner>(si, inner);
                                  },
                                  true});
            return registry;
        }
    }  // namespace

    const PlannerRegistry &PlannerRegistry::builtIn()
    {
        static const PlannerRegistry registry = makeBuiltIn();
        return registry;
    }

    namespace
    {
        // Names are compared as a user types them: surrounding blanks dropped, letters in either case.
        std::string normalized(const std::string &name)
        {
            const auto first = name.find_first_not_of(" \t\n\r");
            if (first == std::string::npos)
                return "";
            const auto last = name.find_last_not_of(" \t\n\r");
            std::string out = name.substr(first, last - first + 1);
            std::transform(out.begin(), out.end(), out.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return out;
        }
    }  // namespace

    void PlannerRegistry::add(PlannerInfo info)
    {
        if (normalized(info.name).empty())
            throw ompl::Exception("a planner needs a name");
        if (!info.make)
            throw ompl::Exception("planner '" + info.name + "' has no factory");
        if (contains(info.name))
            throw ompl::Exception("planner name '" + info.name + "' is already registered");
        planners_.push_back(std::move(info));
    }

    bool PlannerRegistry::contains(const std::string &name) const
    {
        const std::string wanted = normalized(name);
        return std::any_of(planners_.begin(), planners_.end(),
                           [&](const PlannerInfo &p) { return normalized(p.name) == wanted; });
    }

    const PlannerInfo &PlannerRegistry::find(const std::string &name) const
    {
        const std::string wanted = normalized(name);
        for (const auto &p : planners_)
            if (normalized(p.name) == wanted)
                return p;
        std::string known;
        for (const auto &p : planners_)
            known += (known.empty() ? "" : ", ") + p.name;
        throw ompl::Exception("unknown planner '" + name + "'; known planners: " + known);
    }
}  // namespace twinmcs
