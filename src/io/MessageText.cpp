// SPDX-License-Identifier: BSD-3-Clause
#include "MessageText.h"

#include <cstdio>
#include <vector>

namespace twinmcs
{
    std::string messageText(const std::string &text, std::size_t maxLength)
    {
        // One piece per character: an escape, an ASCII byte, or a UTF-8 lead byte with its continuations.
        std::vector<std::string> pieces;
        std::size_t length = 0;
        for (const char c : text)
        {
            const auto byte = static_cast<unsigned char>(c);
            std::string piece;
            if (byte == '\n')
                piece = "\\n";
            else if (byte == '\r')
                piece = "\\r";
            else if (byte == '\t')
                piece = "\\t";
            else if (byte < 0x20 || byte == 0x7F)
            {
                char escape[5];
                std::snprintf(escape, sizeof escape, "\\x%02X", static_cast<unsigned>(byte));
                piece = escape;
            }
            else if ((byte & 0xC0) == 0x80 && !pieces.empty())
            {
                pieces.back() += c;
                ++length;
                continue;
            }
            else
                piece = std::string(1, c);
            length += piece.size();
            pieces.push_back(std::move(piece));
        }
        if (length <= maxLength)
        {
            std::string out;
            for (const std::string &piece : pieces)
                out += piece;
            return out;
        }
        const std::size_t room = maxLength > 3 ? maxLength - 3 : 0;
        std::string out;
        for (const std::string &piece : pieces)
        {
            if (out.size() + piece.size() > room)
                break;
            out += piece;
        }
        return out + "...";
    }
}  // namespace twinmcs
