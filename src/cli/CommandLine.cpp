// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"

#include <cctype>
#include <charconv>
#include <iostream>
#include <limits>
#include <sstream>
#include <utility>

namespace twinmcs
{
    namespace po = boost::program_options;

    namespace
    {
        constexpr const char *kExtra = "unexpected-operands";

        // The option name of an operand: its synopsis name in lower case ("PLAN.json" gives "plan.json").
        std::string keyOf(const std::string &name)
        {
            std::string key = "operand-";
            for (const char c : name)
                key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            return key;
        }
    }  // namespace

    CommandLine::CommandLine(std::string synopsis, std::string about)
      : synopsis_(std::move(synopsis)), about_(std::move(about)), options_("options")
    {
        options_.add_options()("help,h", "show this help and exit");
        hidden_.add_options()(kExtra, po::value(&extra_));
    }

    po::options_description_easy_init CommandLine::options()
    {
        return options_.add_options();
    }

    void CommandLine::operand(const std::string &name, std::string &value, const std::string &help, bool required)
    {
        const std::string key = keyOf(name);
        hidden_.add_options()(key.c_str(), po::value(&value));
        positional_.add(key.c_str(), 1);
        operands_.push_back({name, help, required});
    }

    bool CommandLine::parse(const std::vector<std::string> &args)
    {
        po::options_description all;
        all.add(options_).add(hidden_);
        po::positional_options_description positional = positional_;
        positional.add(kExtra, -1);
        po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm_);
        if (vm_.count("help"))
        {
            std::cout << usage();
            return false;
        }
        po::notify(vm_);
        if (!extra_.empty())
            throw po::error("unexpected argument '" + extra_.front() + "' (see --help)");
        for (const Operand &operand : operands_)
            if (operand.required && vm_.count(keyOf(operand.name)) == 0)
                throw po::error("missing " + operand.name + " (see --help)");
        return true;
    }

    bool CommandLine::given(const std::string &option) const
    {
        const auto it = vm_.find(option);
        return it != vm_.end() && !it->second.defaulted();
    }

    std::string CommandLine::usage() const
    {
        std::ostringstream out;
        out << "usage: " << synopsis_ << "\n" << about_ << "\n";
        if (!operands_.empty())
        {
            out << "\noperands:\n";
            for (const Operand &operand : operands_)
                out << "  " << operand.name << std::string(operand.name.size() < 20 ? 20 - operand.name.size() : 1, ' ')
                    << operand.help << "\n";
        }
        out << "\n" << options_;
        return out.str();
    }

    std::uint64_t nonNegativeInteger(const std::string &option, const std::string &text)
    {
        std::int64_t value = 0;
        const char *end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end || value < 0)
            throw po::error("--" + option + " must be an integer from 0 to " +
                            std::to_string(std::numeric_limits<std::int64_t>::max()) + ", got '" + text + "'");
        return static_cast<std::uint64_t>(value);
    }
}  // namespace twinmcs
