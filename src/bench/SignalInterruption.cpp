// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/SignalInterruption.h>

#include <ompl/util/Exception.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

namespace twinmcs
{
    namespace
    {
        // The first signal caught; written only by the handler, read by signal().
        volatile std::sig_atomic_t caught = 0;
        // Whether a SignalInterruption lives.
        std::atomic<bool> installed{false};

        constexpr std::array<int, 2> kSignals{SIGINT, SIGTERM};
        // The handlers found at construction, in the order of kSignals.
        std::array<struct sigaction, 2> previous{};
        std::array<bool, 2> replaced{};

        extern "C" void onSignal(int signal)
        {
            if (caught == 0)
                caught = signal;
        }

        void restoreHandlers()
        {
            for (std::size_t k = 0; k < kSignals.size(); ++k)
                if (replaced[k])
                {
                    ::sigaction(kSignals[k], &previous[k], nullptr);
                    replaced[k] = false;
                }
            installed = false;
        }

        [[noreturn]] void fail(const char *what, int error)
        {
            restoreHandlers();
            throw ompl::Exception("SignalInterruption", std::string(what) + ": " + std::strerror(error));
        }
    }  // namespace

    SignalInterruption::SignalInterruption()
    {
        if (installed.exchange(true))
            throw ompl::Exception("SignalInterruption", "another SignalInterruption is installed");
        caught = 0;
        for (std::size_t k = 0; k < kSignals.size(); ++k)
        {
            replaced[k] = false;
            if (::sigaction(kSignals[k], nullptr, &previous[k]) != 0)
                fail("cannot read a signal handler", errno);
            if (previous[k].sa_handler == SIG_IGN)
                continue;
            struct sigaction action{};
            action.sa_handler = onSignal;
            sigemptyset(&action.sa_mask);
            action.sa_flags = SA_RESTART;
            if (::sigaction(kSignals[k], &action, nullptr) != 0)
                fail("cannot install a signal handler", errno);
            replaced[k] = true;
        }
    }

    SignalInterruption::~SignalInterruption()
    {
        restoreHandlers();
    }

    int SignalInterruption::signal() const
    {
        return caught;
    }

    std::string signalName(int signal)
    {
        switch (signal)
        {
            case SIGINT:
                return "SIGINT";
            case SIGTERM:
                return "SIGTERM";
            case SIGKILL:
                return "SIGKILL";
            case SIGHUP:
                return "SIGHUP";
            case SIGQUIT:
                return "SIGQUIT";
            default:
                return "signal " + std::to_string(signal);
        }
    }

    int exitStatusForSignal(int signal)
    {
        return 128 + signal;
    }
}  // namespace twinmcs
