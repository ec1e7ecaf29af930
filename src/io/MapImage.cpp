// SPDX-License-Identifier: BSD-3-Clause
#include "MapImage.h"

#include <twinmcs/io/InputError.h>

#include <cairo.h>

#include <cctype>
#include <fstream>
#include <memory>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        void checkSides(const std::string &path, std::size_t width, std::size_t height, std::size_t maxSide)
        {
            if (width == 0 || height == 0 || width > maxSide || height > maxSide)
                throw InputError(path, "", "image is " + std::to_string(width) + " x " + std::to_string(height) +
                                               " pixels; each side must be 1 to " + std::to_string(maxSide));
        }

        /** The next header number of a PGM, after white space and comments. */
        std::size_t headerNumber(const std::string &bytes, std::size_t &at, const std::string &path, const char *what)
        {
            for (;;)
            {
                while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at])))
                    ++at;
                if (at < bytes.size() && bytes[at] == '#')
                {
                    while (at < bytes.size() && bytes[at] != '\n')
                        ++at;
                    continue;
                }
                break;
            }
            std::size_t value = 0, digits = 0;
            while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at])) && digits < 9)
            {
                value = value * 10 + static_cast<std::size_t>(bytes[at] - '0');
                ++at;
                ++digits;
            }
            if (digits == 0 || (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at]))))
                throw InputError(path, "", std::string("broken PGM: bad ") + what);
            return value;
        }

        MapImage readPgm(const std::string &path, const std::string &bytes, std::size_t maxSide)
        {
            const bool plain = bytes[1] == '2';
            std::size_t at = 2;
            MapImage image;
            image.width = headerNumber(bytes, at, path, "width");
            image.height = headerNumber(bytes, at, path, "height");
            const std::size_t maxval = headerNumber(bytes, at, path, "maxval");
            if (maxval == 0 || maxval > 255)
                throw InputError(path, "", "PGM maxval must be 1 to 255 (8-bit), got " + std::to_string(maxval));
            checkSides(path, image.width, image.height, maxSide);
            const std::size_t count = image.width * image.height;
            image.grey.resize(count);
            image.alpha.assign(count, 255);
            const auto scaled = [&](std::size_t v) {
                if (v > maxval)
                    throw InputError(path, "", "PGM pixel value " + std::to_string(v) + " is above maxval " +
                                                   std::to_string(maxval));
                return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
            };
            if (plain)
            {
                for (std::size_t k = 0; k < count; ++k)
                    image.grey[k] = scaled(headerNumber(bytes, at, path, "pixel value"));
                return image;
            }
            // One white space character ends the header.
            if (at >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[at])))
                throw InputError(path, "", "broken PGM: no white space after maxval");
            ++at;
            if (bytes.size() - at < count)
                throw InputError(path, "", "broken PGM: " + std::to_string(count) + " pixels expected, " +
                                               std::to_string(bytes.size() - at) + " bytes found");
            for (std::size_t k = 0; k < count; ++k)
                image.grey[k] = scaled(static_cast<unsigned char>(bytes[at + k]));
            return image;
        }

        struct SurfaceDeleter
        {
            void operator()(cairo_surface_t *s) const { cairo_surface_destroy(s); }
        };

        MapImage readPng(const std::string &path, std::size_t maxSide)
        {
            std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create_from_png(path.c_str()));
            const cairo_status_t status = cairo_surface_status(surface.get());
            if (status != CAIRO_STATUS_SUCCESS)
                throw InputError(path, "", std::string("cannot read the PNG: ") + cairo_status_to_string(status));
            MapImage image;
            image.width = static_cast<std::size_t>(cairo_image_surface_get_width(surface.get()));
            image.height = static_cast<std::size_t>(cairo_image_surface_get_height(surface.get()));
            checkSides(path, image.width, image.height, maxSide);
            const cairo_format_t format = cairo_image_surface_get_format(surface.get());
            if (format != CAIRO_FORMAT_ARGB32 && format != CAIRO_FORMAT_RGB24)
                throw InputError(path, "", "unsupported PNG pixel format");
            cairo_surface_flush(surface.get());
            const unsigned char *data = cairo_image_surface_get_data(surface.get());
            const std::size_t stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));
            image.grey.resize(image.width * image.height);
            image.alpha.resize(image.width * image.height);
            for (std::size_t y = 0; y < image.height; ++y)
                for (std::size_t x = 0; x < image.width; ++x)
                {
                    // Native-endian 32-bit words: alpha in the top byte, premultiplied colours below.
                    std::uint32_t word = 0;
                    std::copy(data + y * stride + 4 * x, data + y * stride + 4 * x + 4,
                              reinterpret_cast<unsigned char *>(&word));
                    const unsigned a = format == CAIRO_FORMAT_ARGB32 ? (word >> 24) & 0xFFu : 255u;
                    const unsigned r = (word >> 16) & 0xFFu, g = (word >> 8) & 0xFFu, b = word & 0xFFu;
                    const unsigned sum = r + g + b;
                    // Undo the premultiplication (rounded); a fully transparent pixel has no colour left.
                    const unsigned grey = a == 0 ? 0u : std::min(255u, (sum * 255u + 3u * a / 2u) / (3u * a));
                    image.grey[y * image.width + x] = static_cast<std::uint8_t>(grey);
                    image.alpha[y * image.width + x] = static_cast<std::uint8_t>(a);
                }
            return image;
        }
    }  // namespace

    MapImage readMapImage(const std::string &path, std::size_t maxSide)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw InputError(path, "", "cannot be read");
        char head[8] = {};
        in.read(head, sizeof head);
        const std::string start(head, static_cast<std::size_t>(in.gcount()));
        if (start == std::string("\x89PNG\r\n\x1a\n", 8))
            return readPng(path, maxSide);
        if (start.size() >= 2 && start[0] == 'P' && (start[1] == '5' || start[1] == '2'))
        {
            std::stringstream text;
            text << start << in.rdbuf();
            return readPgm(path, text.str(), maxSide);
        }
        throw InputError(path, "", "is not an 8-bit PGM (P5, P2) or PNG image");
    }
}  // namespace twinmcs
