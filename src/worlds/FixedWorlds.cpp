// SPDX-License-Identifier: BSD-3-Clause
// The hand-placed worlds: cups, U-traps, doors, a parked pair, a sealed goal.
#include "WorldKinds.h"
#include "WorldSupport.h"

#include <stdexcept>

namespace twinmcs::detail
{
    namespace
    {
        // Cups and U-traps.
        void addCupWorlds(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "cup-1pair",
                "a U-shaped polygon (outer x = 220..320, y = 130..270, walls 15 px) in front of the "
                "start, its pocket (x = 220..305, y = 145..255) opening toward the start. The goal is straight "
                "behind the cup: moving greedily toward it the pair drives into the pocket and stops against the "
                "cup's bottom (front robot at x = 300); it has to back out and go round.",
                paperBounds(), {uShape(220.0, 130.0, 320.0, 270.0, 15.0, 15.0)},
                {PairSpec("pair1", along(Vec2(90.0, 200.0), kEast), along(Vec2(460.0, 200.0), kEast))}));
            worlds.push_back(makeWorld(
                "cup-2pairs",
                "two cups like cup-1pair's (outer x = 220..320, y = 40..160 and 240..360, walls 15 "
                "px; pockets y = 55..145 and 255..345, 80 px apart), each opening toward one pair's start, each "
                "pair's goal straight behind its cup. Both pairs run into a cup's bottom if greedy, and must "
                "go round without meeting each other (planned jointly).",
                paperBounds(),
                {uShape(220.0, 40.0, 320.0, 160.0, 15.0, 15.0), uShape(220.0, 240.0, 320.0, 360.0, 15.0, 15.0)},
                {PairSpec("pair1", along(Vec2(90.0, 100.0), kEast), along(Vec2(460.0, 100.0), kEast)),
                 PairSpec("pair2", along(Vec2(90.0, 300.0), kEast), along(Vec2(460.0, 300.0), kEast))}));
            worlds.push_back(makeWorld(
                "utrap-1pair",
                "a deep U-trap (a polygon, outer x = 150..380, y = 130..270; arms 30 px thick, back "
                "20 px) whose pocket (x = 150..360, y = 160..240: 210 px deep, 80 px wide) opens to the left, away "
                "from the goal. The pair starts deep in the pocket facing the goal, which is straight behind "
                "the back wall: to leave it has to drive about 200 px away from the goal, then go round. Like "
                "scenarios/concave-trap.yaml (pocket 90 px deep) but deeper and with longer arms.",
                paperBounds(), {uShape(150.0, 130.0, 380.0, 270.0, 30.0, 20.0)},
                {PairSpec("pair1", along(Vec2(330.0, 200.0), kEast), along(Vec2(480.0, 200.0), kEast))}));
            worlds.push_back(makeWorld(
                "utrap-2pairs",
                "one deep U-trap (a polygon, outer x = 130..400, y = 100..300; arms 30 px, back 20 px) "
                "whose pocket (x = 130..380, y = 130..270: 250 px deep, 140 px wide) opens to the left, away from "
                "the goals. Both pairs start side by side deep in the pocket facing their goals, which are "
                "straight behind the back wall: both have to leave through the one opening and go round.",
                paperBounds(), {uShape(130.0, 100.0, 400.0, 300.0, 30.0, 20.0)},
                {PairSpec("pair1", along(Vec2(340.0, 165.0), kEast), along(Vec2(480.0, 165.0), kEast)),
                 PairSpec("pair2", along(Vec2(340.0, 235.0), kEast), along(Vec2(480.0, 235.0), kEast))}));
        }
        // Doors, a parked pair, a sealed goal.
        void addDoorWorlds(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "door-narrow",
                "a horizontal wall across the world (y = 250..266, 16 px thick) with one door "
                "off-centre at x = 368.5..391.5 (23 px: narrower than the pair's 30 px length, wider than its "
                "10 px width). Start (below) and goal (above) have the stick horizontal, parallel to the wall: "
                "the pair must turn its stick upright, pass end-first with 6.5 px to spare on either side and "
                "turn back. Like scenarios/narrow-gap.yaml, with the wall elsewhere and the door off-centre.",
                paperBounds(), {box(0.0, 250.0, 368.5, 266.0), box(391.5, 250.0, 550.0, 266.0)},
                {PairSpec("pair1", along(Vec2(160.0, 120.0), kEast), along(Vec2(440.0, 330.0), kEast))}));
            worlds.push_back(makeWorld(
                "door-swap-2pairs",
                "a wall at x = 300..324 (24 px thick) with one door, y = 241..259 (18 px), off-centre. "
                "pair1 goes left to right, pair2 right to left, on the door's line y = 250, each to the "
                "other's start: they meet head-on. A pair passes end-first with 4 px to spare on either side; "
                "two pairs side by side need more than 20 px, so only one pair at a time fits in the door and "
                "the other must make way. (At 40-50 px, two 10 px wide pairs would pass each other in it.)",
                paperBounds(), {box(300.0, 0.0, 324.0, 241.0), box(300.0, 259.0, 324.0, 400.0)},
                {PairSpec("pair1", along(Vec2(70.0, 250.0), kEast), along(Vec2(490.0, 250.0), kEast)),
                 PairSpec("pair2", along(Vec2(490.0, 250.0), kWest), along(Vec2(70.0, 250.0), kWest))}));
        }

        void addParkedWorld(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "parked-2pairs",
                "a block x = 200..350 across the world, pierced by one corridor y = 191..209 "
                "(18 px: one pair end-first, 4 px to spare on either side; two pairs cannot pass each other in "
                "it), with a side niche above it at x = 265..315, y = 209..227. pair2 is parked in the corridor: "
                "its start (stick centre x = 235) and goal (x = 241) are 6 px apart. pair1 crosses from the "
                "left room to the right one through the corridor, its only route: it can only pass if pair2 "
                "moves aside, into the niche (or out of the corridor) and back.",
                paperBounds(),
                {box(200.0, 0.0, 350.0, 191.0), box(200.0, 209.0, 265.0, 400.0), box(265.0, 227.0, 315.0, 400.0),
                 box(315.0, 209.0, 350.0, 400.0)},
                {PairSpec("pair1", along(Vec2(70.0, 200.0), kEast), along(Vec2(480.0, 200.0), kEast)),
                 PairSpec("pair2", along(Vec2(235.0, 200.0), kEast), along(Vec2(241.0, 200.0), kEast))}));
        }

        void addSealedWorld(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "sealed-goal",
                "the goal lies inside a closed ring of four rectangles 15 px thick (outer box "
                "x = 365..485, y = 135..265; inner box x = 380..470, y = 150..250), each overlapping its two "
                "neighbours at the corners, so the ring has no gap at all. The start is outside: no plan can "
                "reach the goal (unsolvable by construction): a planner can return no plan or an approximate "
                "one, never an exact one (rrtconnect gives an approximate plan after its time limit).",
                paperBounds(),
                {box(365.0, 135.0, 485.0, 150.0), box(470.0, 135.0, 485.0, 265.0), box(365.0, 250.0, 485.0, 265.0),
                 box(365.0, 135.0, 380.0, 265.0)},
                {PairSpec("pair1", along(Vec2(100.0, 200.0), kEast), along(Vec2(425.0, 200.0), kEast))},
                false));
        }
    }  // namespace

    GeneratedWorld fixedWorld(const std::string &name)
    {
        std::vector<GeneratedWorld> worlds;
        addCupWorlds(worlds);
        addDoorWorlds(worlds);
        addParkedWorld(worlds);
        addSealedWorld(worlds);
        for (GeneratedWorld &world : worlds)
            if (world.scenario.name() == name)
                return std::move(world);
        throw std::logic_error("no hand-placed world named " + name);
    }
}  // namespace twinmcs::detail
