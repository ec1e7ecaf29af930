// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <boost/program_options.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * The command line of one twinmcs command, read with Boost.Program_options in the same way for every
     * command: named options, then operands (positional arguments) in a fixed order, and --help (-h), which
     * prints the whole usage on standard output. A word that no operand takes is refused by name.
     */
    class CommandLine
    {
    public:
        /**
         * @param synopsis the usage line, e.g. "twinmcs validate SCENARIO PLAN.json";
         * @param about what the command does (one or more lines, printed under the synopsis).
         */
        CommandLine(std::string synopsis, std::string about);

        /** Declares named options, as options_description::add_options() does (--help is declared already). */
        boost::program_options::options_description_easy_init options();

        /**
         * Declares the next operand, stored in `value` by parse(): `name` as the synopsis shows it (SCENARIO),
         * and a line of help. Required operands come before optional ones.
         */
        void operand(const std::string &name, std::string &value, const std::string &help, bool required = true);

        /**
         * Parses `args` (the words after the command word) and stores every option and operand.
         * @return false if --help was given, after printing usage() on standard output; true otherwise.
         * @throws boost::program_options::error for an unknown option, a bad or missing value, a missing
         *         required operand, or a word that no operand takes.
         */
        bool parse(const std::vector<std::string> &args);

        /** Whether `option` was given on the command line (not only defaulted). */
        bool given(const std::string &option) const;

        /** The parsed options, by name. */
        const boost::program_options::variables_map &values() const
        {
            return vm_;
        }

        /** The whole usage: the synopsis, what the command does, its operands and its options. */
        std::string usage() const;

    private:
        struct Operand
        {
            std::string name;
            std::string help;
            bool required;
        };

        std::string synopsis_;
        std::string about_;
        boost::program_options::options_description options_;
        boost::program_options::options_description hidden_;
        boost::program_options::positional_options_description positional_;
        std::vector<Operand> operands_;
        std::vector<std::string> extra_;
        boost::program_options::variables_map vm_;
    };

    /**
     * The value of an option that takes a count or seed, from its text: a decimal integer from 0 to 2^63 - 1,
     * read into a signed type so that "-1" is refused rather than wrapped round to 2^64 - 1.
     * @throws boost::program_options::error "--OPTION must be an integer from 0 to 9223372036854775807,
     *         got 'TEXT'" for anything else (a sign, a fraction, a number out of range, no digits).
     */
    std::uint64_t nonNegativeInteger(const std::string &option, const std::string &text);
}  // namespace twinmcs
