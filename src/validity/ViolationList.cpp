// SPDX-License-Identifier: BSD-3-Clause
#include "ViolationList.h"

#include <algorithm>
#include <sstream>
#include <utility>

namespace twinmcs::detail
{
    void ViolationList::add(double time, const std::string &pair, std::string what)
    {
        found_.push_back({time, pair, std::move(what)});
    }

    std::vector<Violation> ViolationList::sortedByTime() const
    {
        std::vector<Violation> sorted = found_;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [](const Violation &a, const Violation &b) { return a.time < b.time; });
        return sorted;
    }

    std::string messageNumber(double value, int digits)
    {
        std::ostringstream out;
        out.precision(digits);
        out << value;
        return out.str();
    }

    std::string messagePoint(const Vec2 &p)
    {
        return "[" + messageNumber(p.x()) + ", " + messageNumber(p.y()) + "]";
    }

    std::string quoted(const std::string &text)
    {
        return "\"" + text + "\"";
    }
}  // namespace twinmcs::detail
