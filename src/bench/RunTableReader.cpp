// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/RunTableReader.h>

#include <twinmcs/io/InputError.h>

#include "TextFormat.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>

namespace twinmcs
{
    namespace
    {
        struct Row
        {
            std::vector<std::string> cells;
            bool ended{false};
        };

        // RFC 4180 rows: quoted cells may hold commas, doubled quotes and line breaks.
        std::vector<Row> parseCsv(const std::string &text)
        {
            std::vector<Row> rows;
            Row row;
            std::string cell;
            bool quoted = false, any = false;
            for (std::size_t i = 0; i < text.size(); ++i)
            {
                const char c = text[i];
                any = true;
                if (quoted)
                {
                    if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
                    {
                        cell += '"';
                        ++i;
                    }
                    else if (c == '"')
                        quoted = false;
                    else
                        cell += c;
                }
                else if (c == '"')
                    quoted = true;
                else if (c == ',')
                {
                    row.cells.push_back(cell);
                    cell.clear();
                }
                else if (c == '\n')
                {
                    row.cells.push_back(cell);
                    row.ended = true;
                    rows.push_back(row);
                    row = Row();
                    cell.clear();
                    any = false;
                }
                else
                    cell += c;
            }
            if (any)
            {
                row.cells.push_back(cell);
                rows.push_back(row);
            }
            return rows;
        }

        std::optional<RunStatus> statusOf(const std::string &text)
        {
            for (const RunStatus s : {RunStatus::Exact, RunStatus::Approximate, RunStatus::Timeout,
                                      RunStatus::InvalidStart, RunStatus::InvalidGoal, RunStatus::Error,
                                      RunStatus::Crash})
                if (text == toString(s))
                    return s;
            return std::nullopt;
        }

        class Cells
        {
        public:
            Cells(const std::map<std::string, std::size_t> &columns, const Row &row, std::string source,
                  std::string where)
              : columns_(columns), row_(row), source_(std::move(source)), where_(std::move(where))
            {
            }

            const std::string &text(const std::string &column) const
            {
                const auto it = columns_.find(column);
                if (it == columns_.end())
                    throw InputError(source_, column, "no such column");
                if (it->second >= row_.cells.size())
                    throw InputError(source_, where_ + "." + column, "the row has too few cells");
                return row_.cells[it->second];
            }

            [[noreturn]] void fail(const std::string &column, const std::string &reason) const
            {
                throw InputError(source_, where_ + "." + column, reason);
            }

            double number(const std::string &column) const
            {
                const std::string &t = text(column);
                double value = 0.0;
                const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
                if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
                    fail(column, "must be a number, got '" + t + "'");
                return value;
            }

            std::optional<double> maybeNumber(const std::string &column) const
            {
                return text(column).empty() ? std::nullopt : std::optional<double>(number(column));
            }

            std::uint64_t whole(const std::string &column) const
            {
                const std::string &t = text(column);
                std::uint64_t value = 0;
                const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
                if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
                    fail(column, "must be a whole number, got '" + t + "'");
                return value;
            }

            std::optional<std::uint64_t> maybeWhole(const std::string &column) const
            {
                return text(column).empty() ? std::nullopt : std::optional<std::uint64_t>(whole(column));
            }

            bool yes(const std::string &column) const
            {
                const std::string &t = text(column);
                if (t != "yes" && t != "no")
                    fail(column, "must be yes or no, got '" + t + "'");
                return t == "yes";
            }

            bool has(const std::string &column) const { return columns_.count(column) != 0; }

        private:
            const std::map<std::string, std::size_t> &columns_;
            const Row &row_;
            std::string source_;
            std::string where_;
        };
    }  // namespace

    RunTableReader::RunTableReader(std::vector<RunSpec> matrix) : matrix_(std::move(matrix))
    {
    }

    std::vector<RunRecord> RunTableReader::read(const std::string &text, const std::string &source,
                                                bool allowCutLastRow) const
    {
        std::vector<Row> rows = parseCsv(text);
        if (rows.empty() || !rows.front().ended)
            throw InputError(source, "", "has no header row");
        if (allowCutLastRow && !rows.back().ended)
            rows.pop_back();
        std::map<std::string, std::size_t> columns;
        for (std::size_t i = 0; i < rows.front().cells.size(); ++i)
            columns[rows.front().cells[i]] = i;
        std::map<std::string, const RunSpec *> byId;
        for (const RunSpec &spec : matrix_)
            byId[runId(spec)] = &spec;

        std::vector<RunRecord> records;
        std::set<std::string> seen;
        for (std::size_t r = 1; r < rows.size(); ++r)
        {
            const Cells row(columns, rows[r], source, "row " + std::to_string(r));
            const std::string id = row.text("scenario") + "__" + row.text("planner") + "__seed" + row.text("seed");
            const auto it = byId.find(id);
            if (it == byId.end())
                throw InputError(source, "row " + std::to_string(r), "run " + id + " is not in the run matrix");
            if (!seen.insert(id).second)
                throw InputError(source, "row " + std::to_string(r), "run " + id + " is given twice");
            const RunSpec &spec = *it->second;
            const Cells cells(columns, rows[r], source, id);
            const auto agree = [&](const std::string &column, const std::string &expected) {
                if (cells.text(column) != expected)
                    cells.fail(column, "is '" + cells.text(column) + "' but '" + expected + "' in the run matrix");
            };
            agree("scenario_file", spec.scenarioFile);
            agree("obstacles", std::to_string(spec.obstacleCount));
            agree("dynamic", spec.dynamic ? "yes" : "no");
            agree("time_limit", formatShortest(spec.timeLimit));

            RunOutcome out;
            const auto status = statusOf(cells.text("status"));
            if (!status)
                cells.fail("status", "is not a run status: '" + cells.text("status") + "'");
            out.status = *status;
            if (!cells.text("validated").empty())
                out.validated = cells.yes("validated");
            out.planningTime = cells.number("planning_time");
            out.wallTime = cells.number("wall_time");
            if (const auto code = cells.maybeWhole("exit_code"))
                out.exitCode = static_cast<int>(*code);
            if (const auto signal = cells.maybeWhole("signal"))
                out.signal = static_cast<int>(*signal);
            out.killed = cells.yes("killed");
            out.memoryMb = cells.maybeNumber("memory_mb");
            out.fitnessEvaluations = cells.maybeWhole("fitness_evaluations");
            out.firstExactTime = cells.maybeNumber("first_exact_time");
            out.finalTime = cells.maybeNumber("final_time");
            for (std::size_t k = 1; cells.has("pair" + std::to_string(k) + "_name"); ++k)
            {
                const std::string pair = "pair" + std::to_string(k) + "_";
                if (cells.text(pair + "name").empty())
                    break;
                PairRunMetrics m;
                m.name = cells.text(pair + "name");
                m.pathLength = cells.number(pair + "path_length");
                m.steps = static_cast<std::size_t>(cells.whole(pair + "steps"));
                m.turns = static_cast<std::size_t>(cells.whole(pair + "turns"));
                m.deviation = cells.number(pair + "deviation");
                m.performance = cells.number(pair + "performance");
                out.pairs.push_back(m);
            }
            out.message = cells.text("message");
            out.logFile = cells.text("log");
            try
            {
                records.emplace_back(spec, std::move(out));
            }
            catch (const std::exception &e)
            {
                throw InputError(source, id, e.what());
            }
        }
        return records;
    }
}  // namespace twinmcs
