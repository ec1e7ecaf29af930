// SPDX-License-Identifier: BSD-3-Clause
// Perfect mazes (the maze-* worlds).
#include "WorldKinds.h"
#include "WorldSupport.h"

namespace twinmcs::detail
{
    namespace
    {
        // Square cells of kCorridor px, walls kWall px thick between them.
        constexpr double kCorridor = 44.0;
        constexpr double kWall = 6.0;
        constexpr double kCellPitch = kCorridor + kWall;

        /** A perfect maze on a grid of cells: which walls between neighbouring cells stand. */
        struct Maze
        {
            int columns{0}, rows{0};
            /** eastWall[r * columns + c]: the wall between cells (c, r) and (c + 1, r). */
            std::vector<bool> eastWall;
            /** northWall[r * columns + c]: the wall between cells (c, r) and (c, r + 1). */
            std::vector<bool> northWall;
        };

        /** A perfect maze (a spanning tree of the grid) by randomised depth-first search from cell (0, 0). */
        Maze perfectMaze(int columns, int rows, std::uint64_t seed)
        {
            Maze maze{columns, rows, std::vector<bool>(columns * rows, true), std::vector<bool>(columns * rows, true)};
            WorldRandom random(seed);
            std::vector<bool> visited(columns * rows, false);
            std::vector<int> stack{0};
            visited[0] = true;
            while (!stack.empty())
            {
                const int cell = stack.back(), c = cell % columns, r = cell / columns;
                std::vector<int> next;
                if (c + 1 < columns && !visited[cell + 1])
                    next.push_back(cell + 1);
                if (r + 1 < rows && !visited[cell + columns])
                    next.push_back(cell + columns);
                if (c > 0 && !visited[cell - 1])
                    next.push_back(cell - 1);
                if (r > 0 && !visited[cell - columns])
                    next.push_back(cell - columns);
                if (next.empty())
                {
                    stack.pop_back();
                    continue;
                }
                const int to = next[random.below(next.size())];
                if (to == cell + 1)
                    maze.eastWall[cell] = false;
                else if (to == cell - 1)
                    maze.eastWall[to] = false;
                else if (to == cell + columns)
                    maze.northWall[cell] = false;
                else
                    maze.northWall[to] = false;
                visited[to] = true;
                stack.push_back(to);
            }
            return maze;
        }

        /** The number of cells on the maze's path from cell `from` to cell `to` (breadth-first search). */
        int mazePathCells(const Maze &maze, int from, int to)
        {
            const int columns = maze.columns;
            std::vector<int> depth(maze.columns * maze.rows, -1);
            std::vector<int> queue{from};
            depth[from] = 1;
            for (std::size_t k = 0; k < queue.size(); ++k)
            {
                const int cell = queue[k], c = cell % columns, r = cell / columns;
                const std::array<std::pair<bool, int>, 4> moves{
                    {{c + 1 < columns && !maze.eastWall[cell], cell + 1},
                     {c > 0 && !maze.eastWall[cell - 1], cell - 1},
                     {r + 1 < maze.rows && !maze.northWall[cell], cell + columns},
                     {r > 0 && !maze.northWall[cell - columns], cell - columns}}};
                for (const auto &[open, next] : moves)
                    if (open && depth[next] < 0)
                    {
                        depth[next] = depth[cell] + 1;
                        queue.push_back(next);
                    }
            }
            return depth[to];
        }

        /** Low edge of the wall band after cell index k (x or y), px: cell k spans [k * pitch, k * pitch + 44]. */
        double wallLow(int k)
        {
            return k * kCellPitch + kCorridor;
        }

        /**
         * The maze's walls as rectangles: each run of standing walls along one grid line is one rectangle,
         * which also covers the wall posts at both of its ends (every post touches a standing wall, since a
         * perfect maze has no cycle round a post, so no post is left open).
         */
        std::vector<Obstacle> mazeWalls(const Maze &maze, double width, double height)
        {
            std::vector<Obstacle> walls;
            // Start of a run along cells k..: the post below cell k (none below the first cell).
            const auto runLow = [](int k) { return k == 0 ? 0.0 : k * kCellPitch - kWall; };
            const auto runHigh = [](int k, int cells, double extent) {
                return k == cells - 1 ? extent : k * kCellPitch + kCellPitch;
            };
            for (int c = 0; c + 1 < maze.columns; ++c)
                for (int r = 0; r < maze.rows;)
                {
                    if (!maze.eastWall[r * maze.columns + c])
                    {
                        ++r;
                        continue;
                    }
                    int last = r;
                    while (last + 1 < maze.rows && maze.eastWall[(last + 1) * maze.columns + c])
                        ++last;
                    walls.push_back(box(wallLow(c), runLow(r), wallLow(c) + kWall, runHigh(last, maze.rows, height)));
                    r = last + 1;
                }
            for (int r = 0; r + 1 < maze.rows; ++r)
                for (int c = 0; c < maze.columns;)
                {
                    if (!maze.northWall[r * maze.columns + c])
                    {
                        ++c;
                        continue;
                    }
                    int last = c;
                    while (last + 1 < maze.columns && maze.northWall[r * maze.columns + last + 1])
                        ++last;
                    walls.push_back(box(runLow(c), wallLow(r), runHigh(last, maze.columns, width), wallLow(r) + kWall));
                    c = last + 1;
                }
            return walls;
        }
    }  // namespace

    GeneratedWorld mazeWorld(std::uint64_t seed, int columns, int rows)
    {
        const double width = columns * kCellPitch - kWall, height = rows * kCellPitch - kWall;
        const Maze maze = perfectMaze(columns, rows, seed);
        const int goalCell = columns * rows - 1;
        std::vector<Obstacle> walls = mazeWalls(maze, width, height);
        const auto cellCenter = [](int c, int r) {
            return Vec2(c * kCellPitch + kCorridor / 2.0, r * kCellPitch + kCorridor / 2.0);
        };
        const std::string count = std::to_string(walls.size());
        const std::string size = std::to_string(columns) + " x " + std::to_string(rows);
        const std::string name = "maze-" + std::to_string(seed) +
                                 (columns == kMazeColumns && rows == kMazeRows
                                      ? ""
                                      : "-" + std::to_string(columns) + "x" + std::to_string(rows));
        return makeWorld(
            name,
            "a perfect maze (randomised depth-first search, seed " + std::to_string(seed) + ") on " + size +
                " square cells of 44 px, with walls 6 px thick between them (" + count +
                " rectangles, each a run of walls with its posts); the world bounds, " +
                std::to_string(columns * 50 - 6) + " x " + std::to_string(rows * 50 - 6) +
                " px, are the outer wall, so every corridor is 44 px wide. Start in the lower left cell, goal in the "
                "upper right one; the maze's path between them passes " +
                std::to_string(mazePathCells(maze, 0, goalCell)) +
                " cells. The pair (30 px long) turns in any cell: its 15 px disc fits a 44 px cell with 7 px spare.",
            WorldBounds(0.0, 0.0, width, height), std::move(walls),
            {PairSpec("pair1", along(cellCenter(0, 0), kEast), along(cellCenter(columns - 1, rows - 1), kEast))});
    }
}  // namespace twinmcs::detail
