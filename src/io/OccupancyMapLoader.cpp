// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/io/OccupancyMapLoader.h>

#include <twinmcs/io/InputError.h>
#include <twinmcs/model/NumberText.h>

#include "MapImage.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace twinmcs
{
    namespace
    {
        enum class MapImageMode
        {
            Trinary,
            Scale,
            Raw
        };

        const std::set<std::string> kKeys{"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh",
                                          "mode"};

        /** The number at `key` of `map`, or `fallback` (when given) if it is absent. */
        double number(const YAML::Node &map, const std::string &file, const std::string &key, const double *fallback)
        {
            const YAML::Node node = map[key];
            if (!node)
            {
                if (fallback)
                    return *fallback;
                throw InputError(file, key, "is required");
            }
            double value = 0.0;
            if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
                throw InputError(file, key, "must be a finite number, got '" + (node.IsScalar() ? node.Scalar() : "a collection") + "'");
            return value;
        }

        double threshold(const YAML::Node &map, const std::string &file, const std::string &key, double fallback)
        {
            const double value = number(map, file, key, &fallback);
            if (value < 0.0 || value > 1.0)
                throw InputError(file, key, "must be in [0, 1], got " + formatNumber(value));
            return value;
        }

        MapCell classify(int value, MapImageMode mode, double occupied, double free)
        {
            if (mode == MapImageMode::Raw)
            {
                if (value > 100)
                    return MapCell::Unknown;
                if (value > 100.0 * occupied)
                    return MapCell::Occupied;
                return value < 100.0 * free ? MapCell::Free : MapCell::Unknown;
            }
            const double p = (255.0 - value) / 255.0;
            if (p > occupied)
                return MapCell::Occupied;
            return p < free ? MapCell::Free : MapCell::Unknown;
        }
    }  // namespace

    OccupancyMap loadOccupancyMap(const std::string &yamlPath)
    {
        std::ifstream in(yamlPath, std::ios::binary);
        if (!in)
            throw InputError(yamlPath, "", "cannot be read");
        std::stringstream text;
        text << in.rdbuf();
        YAML::Node map;
        try
        {
            map = YAML::Load(text.str());
        }
        catch (const YAML::Exception &e)
        {
            throw InputError(yamlPath, "", "is not YAML: " + e.msg);
        }
        if (!map.IsMap())
            throw InputError(yamlPath, "", "must be a mapping of map_server keys (image, resolution, origin, ...)");
        for (const auto &entry : map)
        {
            const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
            if (!kKeys.count(key))
                throw InputError(yamlPath, key,
                                 "is not a map_server key (image, resolution, origin, negate, occupied_thresh, "
                                 "free_thresh, mode)");
        }
        if (!map["image"] || !map["image"].IsScalar() || map["image"].Scalar().empty())
            throw InputError(yamlPath, "image", map["image"] ? "must be a file name" : "is required");
        const double resolution = number(map, yamlPath, "resolution", nullptr);
        if (resolution <= 0.0)
            throw InputError(yamlPath, "resolution", "must be positive, got " + formatNumber(resolution));
        const YAML::Node origin = map["origin"];
        if (!origin)
            throw InputError(yamlPath, "origin", "is required");
        if (!origin.IsSequence() || origin.size() != 3)
            throw InputError(yamlPath, "origin", "must be [x, y, yaw] (metres, metres, radians)");
        double xyYaw[3];
        for (std::size_t k = 0; k < 3; ++k)
            if (!origin[k].IsScalar() || !YAML::convert<double>::decode(origin[k], xyYaw[k]) ||
                !std::isfinite(xyYaw[k]))
                throw InputError(yamlPath, "origin[" + std::to_string(k) + "]", "must be a finite number");
        int negate = 0;
        if (const YAML::Node node = map["negate"])
        {
            bool flag = false;
            const bool number = node.IsScalar() && YAML::convert<int>::decode(node, negate);
            if (!number && node.IsScalar() && YAML::convert<bool>::decode(node, flag))
                negate = flag ? 1 : 0;
            else if (!number || (negate != 0 && negate != 1))
                throw InputError(yamlPath, "negate", "must be 0 or 1, got '" + (node.IsScalar() ? node.Scalar() : "a collection") + "'");
        }
        const double occupied = threshold(map, yamlPath, "occupied_thresh", 0.65);
        const double free = threshold(map, yamlPath, "free_thresh", 0.196);
        if (!(free < occupied))
            throw InputError(yamlPath, "free_thresh",
                             "must be below occupied_thresh (" + formatNumber(occupied) + "), got " + formatNumber(free));
        MapImageMode mode = MapImageMode::Trinary;
        if (const YAML::Node node = map["mode"])
        {
            const std::string name = node.IsScalar() ? node.Scalar() : "";
            if (name == "trinary")
                mode = MapImageMode::Trinary;
            else if (name == "scale")
                mode = MapImageMode::Scale;
            else if (name == "raw")
                mode = MapImageMode::Raw;
            else
                throw InputError(yamlPath, "mode", "must be trinary, scale or raw, got '" + name + "'");
        }

        std::filesystem::path imagePath = map["image"].Scalar();
        if (imagePath.is_relative())
            imagePath = std::filesystem::path(yamlPath).parent_path() / imagePath;
        if (!std::filesystem::is_regular_file(imagePath))
            throw InputError(yamlPath, "image", "'" + imagePath.string() + "' does not exist or is not a file");
        const MapImage image = readMapImage(imagePath.string(), kMaxMapSide);

        std::vector<MapCell> cells(image.width * image.height);
        for (std::size_t row = 0; row < image.height; ++row)
        {
            // Image row 0 is the top of the map; cell row 0 is its bottom.
            const std::size_t imageRow = image.height - 1 - row;
            for (std::size_t column = 0; column < image.width; ++column)
            {
                const std::size_t at = imageRow * image.width + column;
                int value = image.grey[at];
                if (negate)
                    value = 255 - value;
                cells[row * image.width + column] =
                    image.alpha[at] == 0 ? MapCell::Unknown : classify(value, mode, occupied, free);
            }
        }
        return OccupancyMap(image.width, image.height, resolution, Vec2(xyYaw[0], xyYaw[1]), xyYaw[2],
                            std::move(cells));
    }
}  // namespace twinmcs
