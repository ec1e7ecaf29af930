// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/render/Renderer.h>

#include "Picture.h"
#include "RenderSupport.h"

#include <twinmcs/files/AtomicFile.h>
#include <twinmcs/model/NumberText.h>

#include <ompl/util/Exception.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace twinmcs
{
    namespace
    {
        void checkOptions(const RenderOptions &options)
        {
            if (!(std::isfinite(options.scale) && options.scale > 0.0))
                throw ompl::Exception("the render scale must be finite and positive, got " +
                                      formatNumber(options.scale));
            if (!std::isfinite(options.time))
                throw ompl::Exception("the render time must be finite, got " +
                                      formatNumber(options.time));
        }

        // `path` with "-NNNN" inserted before its ending (which imageFormatOf() has found).
        std::string framePath(const std::string &path, int index)
        {
            char number[16];
            std::snprintf(number, sizeof number, "-%04d", index);
            return path.substr(0, path.rfind('.')) + number + path.substr(path.rfind('.'));
        }
    }  // namespace

    std::string drawScenario(const Scenario &scenario, const Plan *plan, ImageFormat format,
                             const RenderOptions &options, const std::string &what)
    {
        checkOptions(options);
        const int width = detail::imageSide(scenario.bounds().width(), options.scale, "width");
        const int height = detail::imageSide(scenario.bounds().height(), options.scale, "height");
        return detail::drawPicture(scenario, plan, options, width, height, format, detail::PictureLayer::Whole, what)
            .bytes;
    }

    void renderScenario(const Scenario &scenario, const Plan *plan, const std::string &path,
                        const RenderOptions &options)
    {
        const ImageFormat format = detail::imageFormatOf(path);
        writeFileAtomically(path, drawScenario(scenario, plan, format, options, path), "");
    }

    std::vector<std::string> renderFrames(const Scenario &scenario, const Plan &plan, const std::string &path,
                                          int count, const RenderOptions &options)
    {
        if (detail::imageFormatOf(path) != ImageFormat::Png)
            throw ompl::Exception(path + ": frames are PNG pictures; the path must end in \".png\"");
        if (count < 1 || count > kMaxFrames)
            throw ompl::Exception("the frame count must be 1 to " + std::to_string(kMaxFrames) + ", got " +
                                  std::to_string(count));
        checkOptions(options);
        if (options.time >= 0.0)
            throw ompl::Exception("every frame has its own time; the render time must be negative, got " +
                                  formatNumber(options.time));
        const int width = detail::imageSide(scenario.bounds().width(), options.scale, "width");
        const int height = detail::imageSide(scenario.bounds().height(), options.scale, "height");
        const double duration = detail::displayDuration(detail::plannedPairs(scenario, &plan));

        std::vector<std::string> written;
        try
        {
            for (int k = 0; k < count; ++k)
            {
                RenderOptions frameOptions = options;
                frameOptions.time = count == 1 ? 0.0 : duration * k / (count - 1);
                const std::string file = framePath(path, k);
                const detail::Picture picture =
                    detail::drawPicture(scenario, &plan, frameOptions, width, height, ImageFormat::Png,
                                        detail::PictureLayer::Whole, file);
                writeFileAtomically(file, picture.bytes, "");
                written.push_back(file);
            }
        }
        catch (...)
        {
            for (const std::string &file : written)
            {
                std::error_code ignored;
                std::filesystem::remove(file, ignored);
            }
            throw;
        }
        return written;
    }
}  // namespace twinmcs
