// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

namespace twinmcs
{
    /**
     * Catches SIGINT and SIGTERM while it lives, so that a bench can stop its runs and still write what finished.
     *
     * The handler only stores the number of the first of these signals in a `volatile std::sig_atomic_t`
     * (async-signal-safe); BenchRunner polls signal() in its run loop, and the long waits there (nanosleep)
     * return early when a signal arrives. Handlers are installed with SA_RESTART, so that the files written
     * after an interruption are not cut short by EINTR. A signal that the process ignored when the object was
     * made (SIG_IGN, e.g. SIGINT in a background job of a non-interactive shell) stays ignored, as is the custom
     * for programs that catch SIGINT. The destructor puts the previous handlers back.
     *
     * At most one SignalInterruption lives at a time (the flag is process-wide).
     */
    class SignalInterruption
    {
    public:
        /**
         * Installs the handlers.
         * @throws ompl::Exception if another SignalInterruption lives or sigaction() fails.
         */
        SignalInterruption();
        /** Restores the handlers found at construction. */
        ~SignalInterruption();
        SignalInterruption(const SignalInterruption &) = delete;
        SignalInterruption &operator=(const SignalInterruption &) = delete;

        /** The first of SIGINT and SIGTERM received since construction, or 0 if none has been. */
        int signal() const;

        /** True once signal() is not 0. */
        bool interrupted() const { return signal() != 0; }
    };

    /** "SIGINT", "SIGTERM", "SIGKILL", ... for the signals a bench meets, "signal N" for the others. */
    std::string signalName(int signal);

    /**
     * The exit status of a command that stops on `signal`, as a shell reports a process it ends: 128 + signal
     * (130 for SIGINT, 143 for SIGTERM).
     */
    int exitStatusForSignal(int signal);
}  // namespace twinmcs
