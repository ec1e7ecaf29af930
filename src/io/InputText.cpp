// SPDX-License-Identifier: BSD-3-Clause
#include "InputText.h"

namespace twinmcs
{
    CappedRead readCapped(std::istream &in, std::size_t maxBytes, std::string &text)
    {
        text.clear();
        char buffer[65536];
        while (in && text.size() <= maxBytes)
        {
            in.read(buffer, sizeof buffer);
            text.append(buffer, static_cast<std::size_t>(in.gcount()));
        }
        if (in.bad())
            return CappedRead::Failed;
        return text.size() > maxBytes ? CappedRead::TooLarge : CappedRead::Whole;
    }
}  // namespace twinmcs
