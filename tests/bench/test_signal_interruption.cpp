// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_signal_interruption
#include <boost/test/unit_test.hpp>

#include <twinmcs/bench/SignalInterruption.h>

#include <ompl/util/Exception.h>

#include <csignal>

using namespace twinmcs;

namespace
{
    volatile std::sig_atomic_t earlierHandlerRan = 0;

    extern "C" void earlierHandler(int)
    {
        earlierHandlerRan = 1;
    }

    void (*handlerOf(int signal))(int)
    {
        struct sigaction action{};
        ::sigaction(signal, nullptr, &action);
        return action.sa_handler;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_first_signal_is_kept_and_the_earlier_handlers_come_back)
{
    std::signal(SIGINT, earlierHandler);
    std::signal(SIGTERM, earlierHandler);
    {
        const SignalInterruption interruption;
        BOOST_TEST(interruption.signal() == 0);
        BOOST_TEST(!interruption.interrupted());
        std::raise(SIGTERM);
        BOOST_TEST(interruption.signal() == SIGTERM);
        std::raise(SIGINT);
        BOOST_TEST(interruption.signal() == SIGTERM);
        BOOST_TEST(interruption.interrupted());
        BOOST_TEST(earlierHandlerRan == 0);
    }
    BOOST_TEST(handlerOf(SIGINT) == &earlierHandler);
    BOOST_TEST(handlerOf(SIGTERM) == &earlierHandler);
    std::raise(SIGINT);
    BOOST_TEST(earlierHandlerRan == 1);
    // A new one starts without a signal.
    const SignalInterruption again;
    BOOST_TEST(again.signal() == 0);
    std::raise(SIGINT);
    BOOST_TEST(again.signal() == SIGINT);
}

BOOST_AUTO_TEST_CASE(an_ignored_signal_stays_ignored)
{
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_DFL);
    {
        const SignalInterruption interruption;
        BOOST_TEST(handlerOf(SIGINT) == SIG_IGN);
        std::raise(SIGINT);
        BOOST_TEST(interruption.signal() == 0);
        std::raise(SIGTERM);
        BOOST_TEST(interruption.signal() == SIGTERM);
    }
    BOOST_TEST(handlerOf(SIGINT) == SIG_IGN);
    BOOST_TEST(handlerOf(SIGTERM) == SIG_DFL);
    std::signal(SIGINT, SIG_DFL);
}

BOOST_AUTO_TEST_CASE(only_one_lives_at_a_time)
{
    const SignalInterruption first;
    BOOST_CHECK_THROW(SignalInterruption(), ompl::Exception);
    // The refused one did not take the handlers away from the first.
    std::raise(SIGINT);
    BOOST_TEST(first.signal() == SIGINT);
}

BOOST_AUTO_TEST_CASE(names_and_exit_statuses)
{
    BOOST_TEST(signalName(SIGINT) == "SIGINT");
    BOOST_TEST(signalName(SIGTERM) == "SIGTERM");
    BOOST_TEST(signalName(SIGKILL) == "SIGKILL");
    BOOST_TEST(signalName(SIGUSR1) == "signal " + std::to_string(SIGUSR1));
    BOOST_TEST(exitStatusForSignal(SIGINT) == 130);
    BOOST_TEST(exitStatusForSignal(SIGTERM) == 143);
}
