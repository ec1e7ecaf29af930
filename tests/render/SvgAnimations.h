// SPDX-License-Identifier: BSD-3-Clause
// Reads the SMIL animations of an SVG file with a real XML parser (Python's), for the render and CLI tests.
// Include after <boost/test/unit_test.hpp>.
#pragma once

#include "../TestText.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace twinmcs
{
    /** One SMIL animation element (`<animate>` or `<animateTransform>`) of an SVG file. */
    struct Animation
    {
        std::string tag;
        std::string target;  // the id of the animated element (the animation's parent)
        std::string attribute;
        std::string calcMode;
        std::string dur;
        std::string repeatCount;
        std::vector<double> keyTimes;
        std::vector<std::string> values;
    };

    /**
     * The animations of the SVG file `svg`, read by Python's xml.dom.minidom, which must accept the file as
     * well-formed XML with an `svg` root (the test fails otherwise). `scratchDir` (ending in '/') holds two
     * temporary files, removed again.
     */
    inline std::vector<Animation> listAnimations(const std::string &svg, const std::string &scratchDir)
    {
        static const char *const script = R"(import sys
import xml.dom.minidom
document = xml.dom.minidom.parse(sys.argv[1])
assert document.documentElement.tagName == 'svg'
names = ('attributeName', 'calcMode', 'dur', 'repeatCount', 'keyTimes', 'values')
with open(sys.argv[2], 'w') as out:
    for tag in ('animate', 'animateTransform'):
        for a in document.getElementsByTagName(tag):
            fields = [tag, a.parentNode.getAttribute('id')] + [a.getAttribute(n) for n in names]
            out.write('|'.join(fields) + '\n')
)";
        const std::string scriptPath = scratchDir + "list_animations.py";
        const std::string listing = scratchDir + "animations.txt";
        std::ofstream(scriptPath) << script;
        const std::string command = "python3 '" + scriptPath + "' '" + svg + "' '" + listing + "'";
        const int status = std::system(command.c_str());
        std::remove(scriptPath.c_str());
        BOOST_REQUIRE_MESSAGE(status == 0, svg + " is not well-formed SVG");
        std::vector<Animation> result;
        {
            std::ifstream in(listing);
            std::string line;
            while (std::getline(in, line))
            {
                const std::vector<std::string> f = splitText(line, '|');
                BOOST_REQUIRE_EQUAL(f.size(), 8u);
                Animation a{f[0], f[1], f[2], f[3], f[4], f[5], {}, splitText(f[7], ';')};
                for (const std::string &t : splitText(f[6], ';'))
                    a.keyTimes.push_back(std::stod(t));
                result.push_back(std::move(a));
            }
        }
        std::remove(listing.c_str());
        return result;
    }

    /** The one animation of the element with id `target` (the test fails if it has none or several). */
    inline const Animation &onlyAnimationOf(const std::vector<Animation> &animations, const std::string &target)
    {
        const Animation *found = nullptr;
        int count = 0;
        for (const Animation &a : animations)
            if (a.target == target)
            {
                found = &a;
                ++count;
            }
        BOOST_REQUIRE_MESSAGE(count == 1, target + " has " + std::to_string(count) + " animations, not 1");
        return *found;
    }

    /** The numbers of an animation value: "x,y" or "x1,y1 x2,y2 ...". */
    inline std::vector<double> valueNumbers(const std::string &value)
    {
        std::vector<double> result;
        for (const std::string &point : splitText(value, ' '))
            for (const std::string &n : splitText(point, ','))
                result.push_back(std::stod(n));
        return result;
    }
}  // namespace twinmcs
