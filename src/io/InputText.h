// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <istream>
#include <string>

namespace twinmcs
{
    /** How readCapped() ended. */
    enum class CappedRead
    {
        /** All of the input is in the text. */
        Whole,
        /** The input holds more than the cap; the text holds a little more than the cap and no more. */
        TooLarge,
        /** The stream reported an input error (badbit). */
        Failed
    };

    /**
     * Reads `in` to its end into `text` in blocks, stopping as soon as more than `maxBytes` bytes are read, so
     * that a hostile or endless input (a pipe, /dev/zero) cannot exhaust memory. Works on any stream: regular
     * files, pipes, FIFOs, /dev/fd/N and standard input alike (it never seeks).
     */
    CappedRead readCapped(std::istream &in, std::size_t maxBytes, std::string &text);
}  // namespace twinmcs
